<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="id_ID" sourcelanguage="en">
<context>
    <name>hexamill::ui::Autosave</name>
    <message>
        <location filename="../ui/autosave.cpp" line="+100"/>
        <source>Cannot lock %1 for the recovery file.</source>
        <translation>%1 tidak dapat dikunci untuk berkas pemulihan.</translation>
    </message>
    <message>
        <location line="+80"/>
        <source>Cannot open the recovery file %1: %2</source>
        <translation>Berkas pemulihan %1 tidak dapat dibuka: %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The recovery file %1 is too large to be one (%2 MB).</source>
        <translation>%1 terlalu besar untuk sebuah berkas pemulihan (%2 MB).</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The recovery file %1 is damaged (%2 at byte %3); its text cannot be recovered.</source>
        <translation>Berkas pemulihan %1 rusak (%2 pada bita %3); teksnya tidak dapat dipulihkan.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 is not a HexaMill recovery file of this version.</source>
        <translation>%1 bukan berkas pemulihan HexaMill versi ini.</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Cannot write the recovery file %1: %2</source>
        <translation>Berkas pemulihan %1 tidak dapat ditulis: %2</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::BudgetPanel</name>
    <message>
        <location filename="../ui/budget/budget_panel.cpp" line="+86"/>
        <source>Simulating… %1 %</source>
        <translation>Menyimulasikan… %1 %</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>max tool-tip error</source>
        <translation>galat maks. ujung pahat</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS tool-tip error</source>
        <translation>galat RMS ujung pahat</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Compute budget</source>
        <comment>run the accuracy budget</comment>
        <translation>Hitung anggaran</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Realistic profile</source>
        <comment>use the realistic drive profile</comment>
        <translation>Profil realistis</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Effect</source>
        <comment>accuracy budget column</comment>
        <translation>Efek</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Max tool-tip error [mm]</source>
        <translation>Galat ujung pahat maks. [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Worst line</source>
        <translation>Baris terburuk</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RMS tool-tip error [mm]</source>
        <translation>Galat RMS ujung pahat [mm]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Max length error [mm]</source>
        <translation>Galat panjang maks. [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>tool-tip error [mm]</source>
        <translation>galat ujung pahat [mm]</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::ChartsPanel</name>
    <message>
        <location filename="../ui/charts/chart_metrics.cpp" line="+70"/>
        <location line="+42"/>
        <source>—</source>
        <comment>metrics table: no value yet</comment>
        <translation>—</translation>
    </message>
    <message>
        <location filename="../ui/charts/chart_toolbar.cpp" line="+83"/>
        <source>Actuators:</source>
        <translation>Aktuator:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Show actuator %1</source>
        <translation>Tampilkan aktuator %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Window:</source>
        <comment>width of the time axis while following</comment>
        <translation>Jendela waktu:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time shown while following the newest samples</source>
        <translation>Rentang waktu yang ditampilkan saat mengikuti sampel terbaru</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Follow</source>
        <comment>scroll with the newest samples</comment>
        <translation>Ikuti</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scroll with the newest samples</source>
        <translation>Gulir mengikuti sampel terbaru</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit all</source>
        <translation>Paskan semua</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Show the whole run (double-click in a chart does the same)</source>
        <translation>Tampilkan seluruh jalannya simulasi (klik ganda pada grafik melakukan hal yang sama)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export PNG…</source>
        <translation>Ekspor PNG…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the current tab as a PNG image</source>
        <translation>Simpan tab ini sebagai gambar PNG</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export CSV…</source>
        <translation>Ekspor CSV…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save every sample of the run as CSV</source>
        <translation>Simpan semua sampel jalannya simulasi sebagai CSV</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Wheel: zoom time. Ctrl+wheel, or wheel over the value axis: zoom values.
Drag: pan time. Ctrl+drag, or drag on the value axis: pan values.
Double-click: fit all.</source>
        <translation>Roda tetikus: zoom sumbu waktu. Ctrl+roda, atau roda di atas sumbu nilai: zoom nilai.
Seret: geser sumbu waktu. Ctrl+seret, atau seret pada sumbu nilai: geser nilai.
Klik ganda: paskan semua.</translation>
    </message>
    <message>
        <location filename="../ui/charts/chart_plot_tab.cpp" line="+206"/>
        <source>Lengths</source>
        <translation>Panjang</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Length error</source>
        <translation>Galat panjang</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Rates</source>
        <translation>Laju</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+18"/>
        <source>Tool-tip error</source>
        <translation>Galat ujung pahat</translation>
    </message>
    <message>
        <location line="-16"/>
        <source>Actuator lengths: desired (dashed) and actual (solid)</source>
        <translation>Panjang aktuator: target (putus-putus) dan aktual (garis penuh)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Actuator length error (desired − actual)</source>
        <translation>Galat panjang aktuator (target − aktual)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Actuator rates: desired (dashed) and actual (solid)</source>
        <translation>Laju aktuator: target (putus-putus) dan aktual (garis penuh)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tool-tip error |actual − desired| (forward kinematics)</source>
        <translation>Galat ujung pahat |aktual − target| (kinematika maju)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Length [mm]</source>
        <translation>Panjang [mm]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Length error [mm]</source>
        <translation>Galat panjang [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rate [mm/s]</source>
        <translation>Laju [mm/s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Tool-tip error [mm]</source>
        <translation>Galat ujung pahat [mm]</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Time [s]</source>
        <translation>Waktu [s]</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Actuator %1 desired</source>
        <translation>Aktuator %1 target</translation>
    </message>
    <message>
        <location filename="../ui/charts/chart_metrics.cpp" line="-23"/>
        <location filename="../ui/charts/chart_plot_tab.cpp" line="+1"/>
        <source>Actuator %1</source>
        <translation>Aktuator %1</translation>
    </message>
    <message>
        <location filename="../ui/charts/chart_plot_tab.cpp" line="+2"/>
        <source>Desired</source>
        <comment>legend: the dashed set points</comment>
        <translation>Target</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Actual</source>
        <comment>legend: the solid measured lines</comment>
        <translation>Aktual</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Metrics</source>
        <translation>Metrik</translation>
    </message>
    <message>
        <location filename="../ui/charts/chart_metrics.cpp" line="-8"/>
        <source>Mean error
[mm]</source>
        <translation>Galat rata-rata
[mm]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Mean |error|
[mm]</source>
        <translation>Rata-rata |galat|
[mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS error
[mm]</source>
        <translation>Galat RMS
[mm]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Max |error|
[mm]</source>
        <translation>Maks. |galat|
[mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mean |rate error|
[mm/s]</source>
        <translation>Rata-rata |galat laju|
[mm/s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Max |rate error|
[mm/s]</source>
        <translation>Maks. |galat laju|
[mm/s]</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Mean of desired − actual length, signed: the figure the paper reports</source>
        <translation>Rata-rata panjang target − aktual, bertanda: angka yang dilaporkan makalah</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>All actuators</source>
        <translation>Semua aktuator</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Value</source>
        <translation>Nilai</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max tool-tip error [mm]</source>
        <translation>Galat ujung pahat maks. [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mean tool-tip error [mm]</source>
        <translation>Galat ujung pahat rata-rata [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cycle time [s]</source>
        <translation>Waktu siklus [s]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time until stopped [s]</source>
        <comment>metrics of a run ended by Stop or an alarm</comment>
        <translation>Waktu sampai berhenti [s]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max voltage [V]</source>
        <translation>Tegangan maks. [V]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Control samples</source>
        <translation>Sampel kendali</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max FK iterations</source>
        <translation>Iterasi kinematika maju maks.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Length error = desired − actual. The mean error is signed, as the paper reports it; the other columns are magnitudes.</source>
        <translation>Galat panjang = target − aktual. Galat rata-rata bertanda, seperti yang dilaporkan makalah; kolom lainnya berupa nilai mutlak.</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/charts/chart_toolbar.cpp" line="+12"/>
        <source>%Ln sample(s) · %1 s</source>
        <comment>chart status</comment>
        <translation>
            <numerusform>%Ln sampel · %1 s</numerusform>
        </translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Export chart as PNG</source>
        <translation>Ekspor grafik sebagai PNG</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>PNG images (*.png)</source>
        <translation>Gambar PNG (*.png)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export PNG</source>
        <translation>Ekspor PNG</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not write %1.</source>
        <translation>Tidak dapat menulis %1.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Export run as CSV</source>
        <translation>Ekspor hasil simulasi sebagai CSV</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>CSV files (*.csv)</source>
        <translation>Berkas CSV (*.csv)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export CSV</source>
        <translation>Ekspor CSV</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not write %1: %2</source>
        <translation>Tidak dapat menulis %1: %2</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::DiagnosticsModel</name>
    <message>
        <location filename="../ui/diagnostics/diagnostics_model.cpp" line="+180"/>
        <source>Line %1 of %2 (a subroutine file of the program; double-click to see it)</source>
        <translation>Baris %1 dari %2 (berkas subrutin program ini; klik ganda untuk melihatnya)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>error</source>
        <comment>diagnostic severity</comment>
        <translation>kesalahan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>warning</source>
        <comment>diagnostic severity</comment>
        <translation>peringatan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>note</source>
        <comment>diagnostic severity</comment>
        <translation>catatan</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Severity</source>
        <translation>Tingkat</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Line</source>
        <comment>table header: program line number</comment>
        <translation>Baris</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Col</source>
        <comment>table header, short for column: position in the program line</comment>
        <translation>Kol.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Code</source>
        <comment>table header: the diagnostic&apos;s stable code, e.g. stroke.max</comment>
        <translation>Kode</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Message</source>
        <translation>Pesan</translation>
    </message>
    <message>
        <location line="-141"/>
        <source>Line %1 is out of reach where the program sits now. Let Program ▸ Place on the Machine find a work offset where it fits, or set one with Machine ▸ Work Offsets.</source>
        <translation>Baris %1 di luar jangkauan pada posisi program saat ini. Biarkan Program ▸ Tempatkan di Mesin mencari offset benda kerja yang pas, atau atur sendiri lewat Mesin ▸ Offset Benda Kerja.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Line %1 is too fast for actuator %2. Lower the feed F on that line, or turn off Program ▸ Strict Rate Check so that the machine slows down there by itself.</source>
        <translation>Baris %1 terlalu cepat untuk aktuator %2. Turunkan laju pemakanan F pada baris itu, atau matikan Program ▸ Pemeriksaan Laju Ketat agar mesin melambat sendiri di sana.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Line %1 runs slower than programmed: actuator %2 cannot go faster. Nothing to fix; lower F there if the time estimate should match the program.</source>
        <translation>Baris %1 berjalan lebih lambat dari yang diprogram: aktuator %2 tidak bisa lebih cepat. Tidak perlu diperbaiki; turunkan F di sana bila perkiraan waktu harus sesuai dengan program.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Line %1 runs slower than programmed: the machine&apos;s speed limits cap it. Nothing to fix; lower F there if the time estimate should match the program.</source>
        <translation>Baris %1 berjalan lebih lambat dari yang diprogram: batas kecepatan mesin menahannya. Tidak perlu diperbaiki; turunkan F di sana bila perkiraan waktu harus sesuai dengan program.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>At line %1 the platform would come too close to a pose where it goes soft or the legs touch. Move the program (Program ▸ Place on the Machine, or a work offset) or tilt the tool less (A, B) there.</source>
        <translation>Pada baris %1 platform akan terlalu dekat dengan pose di mana ia kehilangan kekakuan atau kaki-kakinya bersentuhan. Geser program (Program ▸ Tempatkan di Mesin, atau offset benda kerja) atau kurangi kemiringan pahat (A, B) di sana.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Correct the G-code at line %1 (double-click the row to go there).</source>
        <translation>Perbaiki G-code pada baris %1 (klik ganda entri ini untuk menuju ke sana).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Correct the program file and open it again.</source>
        <translation>Perbaiki berkas program, lalu buka lagi.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::DiagnosticsPanel</name>
    <message>
        <location filename="../ui/diagnostics/diagnostics_panel.cpp" line="+91"/>
        <source>Show or hide notes</source>
        <translation>Tampilkan atau sembunyikan catatan</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Show or hide warnings</source>
        <translation>Tampilkan atau sembunyikan peringatan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show or hide errors</source>
        <translation>Tampilkan atau sembunyikan kesalahan</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Filter by code or message</source>
        <translation>Saring kode/pesan</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>No program loaded.</source>
        <translation>Belum ada program yang dimuat.</translation>
    </message>
    <message numerus="yes">
        <location line="-25"/>
        <source>%n note(s)</source>
        <translation>
            <numerusform>%n catatan</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+9"/>
        <source>%1 of %n warning(s) shown</source>
        <comment>%1 listed of %n found</comment>
        <translation>
            <numerusform>%1 dari %n peringatan ditampilkan</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <location line="+26"/>
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n peringatan</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="-23"/>
        <source>%1 of %n error(s) shown</source>
        <comment>%1 listed of %n found</comment>
        <translation>
            <numerusform>%1 dari %n kesalahan ditampilkan</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <location line="+21"/>
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n kesalahan</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&lt;b style=&apos;color:#2a8a3a&apos;&gt;Valid&lt;/b&gt; on this machine</source>
        <translation>&lt;b style=&apos;color:#2a8a3a&apos;&gt;Valid&lt;/b&gt; pada mesin ini</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b style=&apos;color:#2a8a3a&apos;&gt;Valid&lt;/b&gt; on this machine, %1</source>
        <comment>%1 = warnings</comment>
        <translation>&lt;b style=&apos;color:#2a8a3a&apos;&gt;Valid&lt;/b&gt; pada mesin ini, %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&lt;b style=&apos;color:#c03030&apos;&gt;Not valid&lt;/b&gt;: %1</source>
        <comment>%1 = errors</comment>
        <translation>&lt;b style=&apos;color:#c03030&apos;&gt;Tidak valid&lt;/b&gt;: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b style=&apos;color:#c03030&apos;&gt;Not valid&lt;/b&gt;: %1, %2</source>
        <comment>%1 = errors, %2 = warnings</comment>
        <translation>&lt;b style=&apos;color:#c03030&apos;&gt;Tidak valid&lt;/b&gt;: %1, %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cycle time &lt;b&gt;%1&lt;/b&gt;, path %2 mm, %3, %4</source>
        <comment>%3 = lines, %4 = moves</comment>
        <translation>Waktu siklus &lt;b&gt;%1&lt;/b&gt;, panjang lintasan %2 mm, %3, %4</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>%n line(s)</source>
        <comment>program lines</comment>
        <translation>
            <numerusform>%n baris</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n move(s)</source>
        <comment>motion blocks</comment>
        <translation>
            <numerusform>%n gerakan</numerusform>
        </translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Smallest stroke margin: %1 mm (actuator %2, line %3)</source>
        <translation>Sisa langkah terkecil: %1 mm (aktuator %2, baris %3)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Smallest joint angle margin: %1°</source>
        <translation>Sisa sudut sendi terkecil: %1°</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Speed bound by: %1</source>
        <translation>Kecepatan dibatasi oleh: %1</translation>
    </message>
    <message>
        <location line="-72"/>
        <source>The tool tip moves within X %1…%2  Y %3…%4  Z %5…%6 mm</source>
        <translation>Ujung pahat bergerak dalam X %1…%2  Y %3…%4  Z %5…%6 mm</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Actuator</source>
        <translation>Aktuator</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>shortest [mm]</source>
        <translation>terpendek [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>longest [mm]</source>
        <translation>terpanjang [mm]</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Stiffness: condition number up to %1 (1 is ideal; the larger, the closer the platform comes to a pose where it goes soft)</source>
        <translation>Kekakuan: bilangan kondisi hingga %1 (1 ideal; makin besar, makin dekat platform ke pose di mana ia kehilangan kekakuan)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Closest two legs come to each other: %1 mm (surface to surface)</source>
        <translation>Jarak terdekat antara dua kaki: %1 mm (permukaan ke permukaan)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>What to do:</source>
        <translation>Yang perlu dilakukan:</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::DroPanel</name>
    <message>
        <location filename="../ui/dro_panel.cpp" line="+245"/>
        <source>Tool (machine coordinates)</source>
        <translation>Pahat (koordinat mesin)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Commanded</source>
        <comment>read-out column: commanded position</comment>
        <translation>Target</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Actual</source>
        <comment>read-out column: actual (measured) position</comment>
        <translation>Aktual</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Actuators</source>
        <translation>Aktuator</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stroke</source>
        <comment>actuator travel range, shown as a bar</comment>
        <translation>Langkah</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length [mm]</source>
        <translation>Panjang [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rate [mm/s]</source>
        <comment>actuator speed</comment>
        <translation>Laju [mm/s]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Program</source>
        <comment>read-out group: the running program</comment>
        <translation>Program</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Line</source>
        <comment>program line being executed</comment>
        <translation>Baris</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Elapsed</source>
        <comment>time since Cycle Start</comment>
        <translation>Berlalu</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remaining</source>
        <comment>time left in the program</comment>
        <translation>Sisa waktu</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Feed override</source>
        <comment>the feed in use, in percent of the programmed</comment>
        <translation>Override pemakanan</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Idle</source>
        <comment>machine state before the first status</comment>
        <translation>Siaga</translation>
    </message>
    <message>
        <location line="+126"/>
        <source>%1 · LinuxCNC %2</source>
        <comment>HexaMill&apos;s system, LinuxCNC&apos;s active one</comment>
        <translation>%1 · LinuxCNC %2</translation>
    </message>
    <message>
        <location line="-149"/>
        <source>Tool (work coordinates)</source>
        <translation>Pahat (koordinat benda kerja)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Work</source>
        <comment>read-out toggle: work (program) coordinates</comment>
        <translation>Benda kerja</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the position in work coordinates: from program zero of the active coordinate system (G54 ... G59.3, G92)</source>
        <translation>Tampilkan posisi dalam koordinat benda kerja: dari titik nol program pada sistem koordinat yang aktif (G54 ... G59.3, G92)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Machine</source>
        <comment>read-out toggle: machine coordinates</comment>
        <translation>Mesin</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the position in machine coordinates</source>
        <translation>Tampilkan posisi dalam koordinat mesin</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The coordinate system in effect (Machine ▸ Work Offsets…)</source>
        <translation>Sistem koordinat yang berlaku (Mesin ▸ Offset Benda Kerja…)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>To go</source>
        <comment>read-out column: distance to go of the current move</comment>
        <translation>Sisa jarak</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Distance to go: what is left of the move executing, per axis</source>
        <translation>Sisa jarak: sisa gerakan yang sedang berjalan, per sumbu</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::HelpDialog</name>
    <message>
        <location filename="../ui/help/help_dialog.cpp" line="+71"/>
        <source>Drilling cycle with chip breaking</source>
        <translation>Siklus pengeboran dengan pemutus tatal</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Left-hand tapping cycle with dwell</source>
        <translation>Siklus penguliran kiri dengan jeda</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Drilling cycle</source>
        <translation>Siklus pengeboran</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Drilling cycle with dwell</source>
        <translation>Siklus pengeboran dengan jeda</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Peck drilling cycle</source>
        <translation>Siklus pengeboran bertahap (peck)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Right-hand tapping cycle with dwell</source>
        <translation>Siklus penguliran kanan dengan jeda</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Boring cycle, feed out</source>
        <translation>Siklus boring, keluar dengan laju pemakanan</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Boring cycle, spindle stop, rapid out</source>
        <translation>Siklus boring, spindel berhenti, keluar dengan gerak cepat</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Back boring cycle</source>
        <translation>Siklus boring balik</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Boring cycle with dwell, feed out</source>
        <translation>Siklus boring dengan jeda, keluar dengan laju pemakanan</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Canned cycle</source>
        <translation>Siklus baku</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Rapid move</source>
        <translation>Gerak cepat</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Linear move at feed</source>
        <translation>Gerak lurus dengan laju pemakanan</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Arc or helix, clockwise</source>
        <translation>Busur atau heliks, searah jarum jam</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Arc or helix, counter-clockwise</source>
        <translation>Busur atau heliks, berlawanan arah jarum jam</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel the canned cycle (no motion mode)</source>
        <translation>Batalkan siklus baku (tanpa mode gerak)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Spline (cubic, quadratic or NURBS)</source>
        <translation>Spline (kubik, kuadratik, atau NURBS)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Other motion</source>
        <translation>Gerak lain</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Straight probe (the simulated probe never trips)</source>
        <translation>Probe lurus (probe simulasi tidak pernah terpicu)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Select the arc plane (XY, ZX, YZ)</source>
        <translation>Pilih bidang busur (XY, ZX, YZ)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Select a UV, UW or VW plane (no arcs)</source>
        <translation>Pilih bidang UV, UW, atau VW (tanpa busur)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Inch units</source>
        <translation>Satuan inci</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Millimetre units</source>
        <translation>Satuan milimeter</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Incremental distance mode</source>
        <translation>Mode jarak inkremental</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Absolute distance mode</source>
        <translation>Mode jarak absolut</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Absolute arc centres (I J K)</source>
        <translation>Pusat busur absolut (I J K)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Incremental arc centres (I J K)</source>
        <translation>Pusat busur inkremental (I J K)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Inverse-time feed mode</source>
        <translation>Mode laju pemakanan waktu-terbalik</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Units-per-minute feed mode</source>
        <translation>Mode laju pemakanan satuan per menit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Feed per revolution</source>
        <translation>Laju pemakanan per putaran</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cutter compensation off</source>
        <translation>Kompensasi radius pahat mati</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cutter radius compensation (left or right)</source>
        <translation>Kompensasi radius pahat (kiri atau kanan)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tool length offset from the tool table</source>
        <translation>Offset panjang pahat dari tabel pahat</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tool length offset as written</source>
        <translation>Offset panjang pahat sesuai yang ditulis</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Add another tool&apos;s length offset</source>
        <translation>Tambahkan offset panjang pahat lain</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel the tool length offset</source>
        <translation>Batalkan offset panjang pahat</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Select work coordinate system %1</source>
        <translation>Pilih sistem koordinat benda kerja %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Path control mode (exact path, exact stop, blending)</source>
        <translation>Mode kendali lintasan (lintasan tepat, berhenti tepat, penghalusan)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Canned cycle return to the R plane</source>
        <translation>Siklus baku kembali ke bidang R</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Canned cycle return to the start level</source>
        <translation>Siklus baku kembali ke ketinggian awal</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Dwell for P seconds</source>
        <translation>Jeda selama P detik</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Set a work offset or tool table entry (L2, L20, …)</source>
        <translation>Atur offset benda kerja atau entri tabel pahat (L2, L20, …)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Go to a stored position (%1)</source>
        <translation>Ke posisi tersimpan (%1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Store the current position</source>
        <translation>Simpan posisi saat ini</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move in machine coordinates (this line)</source>
        <translation>Gerak dalam koordinat mesin (baris ini)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Local coordinate offset</source>
        <translation>Offset koordinat lokal</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Coordinate system offset (the current point gets the values)</source>
        <translation>Offset sistem koordinat (titik saat ini mendapat nilainya)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reset the G92 offset</source>
        <translation>Setel ulang offset G92</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Suspend the G92 offset</source>
        <translation>Tangguhkan offset G92</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Restore the G92 offset</source>
        <translation>Pulihkan offset G92</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Optional program stop</source>
        <translation>Berhenti program opsional</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Program pause</source>
        <translation>Jeda program</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Program end</source>
        <translation>Akhir program</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Spindle clockwise, counter-clockwise or stop</source>
        <translation>Spindel searah jarum jam, berlawanan, atau berhenti</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tool change</source>
        <translation>Ganti pahat</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Set the tool in the spindle (no change)</source>
        <translation>Atur pahat di spindel (tanpa penggantian)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save the modal state</source>
        <translation>Simpan keadaan modal</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Invalidate the saved modal state</source>
        <translation>Batalkan keadaan modal yang tersimpan</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Restore the saved modal state</source>
        <translation>Pulihkan keadaan modal yang tersimpan</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Coolant (no effect on the path)</source>
        <translation>Cairan pendingin (tidak memengaruhi lintasan)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Override switches (no effect on the path)</source>
        <translation>Sakelar override (tidak memengaruhi lintasan)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Spindle speed in RPM</source>
        <translation>Kecepatan spindel dalam RPM</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Accepted</source>
        <translation>Diterima</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Not supported (an error at the code)</source>
        <translation>Tidak didukung (galat pada kode)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>M-codes</source>
        <translation>Kode M</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Non-modal (group 0)</source>
        <translation>Non-modal (grup 0)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Motion and canned cycles (group 1)</source>
        <translation>Gerak dan siklus baku (grup 1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Plane (group 2)</source>
        <translation>Bidang (grup 2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Distance mode (group 3)</source>
        <translation>Mode jarak (grup 3)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Arc distance mode (group 4)</source>
        <translation>Mode jarak busur (grup 4)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Feed mode (group 5)</source>
        <translation>Mode laju pemakanan (grup 5)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Units (group 6)</source>
        <translation>Satuan (grup 6)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cutter compensation (group 7)</source>
        <translation>Kompensasi radius pahat (grup 7)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tool length offset (group 8)</source>
        <translation>Offset panjang pahat (grup 8)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Canned cycle return (group 10)</source>
        <translation>Titik kembali siklus baku (grup 10)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Coordinate system (group 12)</source>
        <translation>Sistem koordinat (grup 12)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Path control (group 13)</source>
        <translation>Kendali lintasan (grup 13)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Spindle speed mode (group 14)</source>
        <translation>Mode kecepatan spindel (grup 14)</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+81"/>
        <source>Other</source>
        <translation>Lainnya</translation>
    </message>
    <message>
        <location line="-30"/>
        <source>HexaMill Help</source>
        <translation>Bantuan HexaMill</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>User Guide</source>
        <translation>Panduan Pengguna</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+33"/>
        <source>Keyboard Shortcuts</source>
        <translation>Pintasan Papan Ketik</translation>
    </message>
    <message>
        <location line="-32"/>
        <location line="+48"/>
        <source>Supported G-codes</source>
        <translation>Kode G yang Didukung</translation>
    </message>
    <message>
        <location line="-38"/>
        <source>The user guide is missing from this build.</source>
        <translation>Panduan pengguna tidak ada dalam build ini.</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Menu</source>
        <translation>Menu</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Command</source>
        <translation>Perintah</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Keys</source>
        <translation>Tombol</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>The codes HexaMill&apos;s interpreter knows, read from its code table. The dialect is LinuxCNC&apos;s.</source>
        <translation>Kode yang dikenal interpreter HexaMill, dibaca dari tabel kodenya. Dialeknya adalah dialek LinuxCNC.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::JogPanel</name>
    <message>
        <location filename="../ui/jog_panel.cpp" line="+43"/>
        <source>Continuous</source>
        <comment>jog mode</comment>
        <translation>Kontinu</translation>
    </message>
    <message>
        <location line="+87"/>
        <source>X Y Z step</source>
        <comment>jog increment of the linear axes</comment>
        <translation>Inkremen X Y Z</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A B C step</source>
        <comment>jog increment of the rotary axes</comment>
        <translation>Inkremen A B C</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Jog speed</source>
        <translation>Kecepatan jog</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Home all</source>
        <translation>Ke posisi awal</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+67"/>
        <source>Move every axis to the machine&apos;s home position (Ctrl+Home)</source>
        <translation>Gerakkan semua sumbu ke posisi awal (home) mesin (Ctrl+Home)</translation>
    </message>
    <message>
        <location line="-65"/>
        <source>Keys (when the editor and the MDI line do not have the focus): ←/→ X, ↓/↑ Y, PgDn/PgUp Z, [ ] A, ; &apos; B, , . C; I step, C continuous, Ctrl+Home Home all.</source>
        <translation>Tombol (saat fokus tidak di editor maupun baris MDI): ←/→ X, ↓/↑ Y, PgDn/PgUp Z, [ ] A, ; &apos; B, , . C; I inkremen, C kontinu, Ctrl+Home ke posisi awal (home).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Jog %1 %2: held for continuous, one step per press otherwise</source>
        <translation>Jog %1 %2: tahan untuk kontinu, selain itu satu inkremen per tekan</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>positive</source>
        <comment>jog direction</comment>
        <translation>positif</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>negative</source>
        <comment>jog direction</comment>
        <translation>negatif</translation>
    </message>
    <message>
        <location line="+86"/>
        <source>Homed</source>
        <translation>Di posisi awal</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>&lt;b style=&apos;color:#b07000&apos;&gt;NOT HOMED&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#b07000&apos;&gt;BELUM DI POSISI AWAL&lt;/b&gt;</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::LargeProgramView</name>
    <message>
        <location filename="../ui/editor/large_program_view.cpp" line="+63"/>
        <source>Cannot open %1: %2</source>
        <translation>Tidak dapat membuka %1: %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 is too large to show.</source>
        <translation>%1 terlalu besar untuk ditampilkan.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Reading %1 failed: %2</source>
        <translation>Gagal membaca %1: %2</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::Limit</name>
    <message>
        <location filename="../ui/diagnostics/diagnostics_panel.cpp" line="+34"/>
        <source>rapid rate</source>
        <comment>speed bound by: G0</comment>
        <translation>laju gerak cepat</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>maximum feed</source>
        <comment>speed bound by: the machine&apos;s maximum feed</comment>
        <translation>laju pemakanan maksimum</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>F (actuator limits ignored)</source>
        <comment>speed bound by: the programmed feed, strict mode off</comment>
        <translation>F (batas aktuator diabaikan)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>none</source>
        <comment>speed bound by: nothing</comment>
        <translation>tidak ada</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>actuator %1 speed</source>
        <comment>speed bound by: an actuator&apos;s velocity limit</comment>
        <translation>kecepatan aktuator %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>actuator %1 acceleration</source>
        <comment>speed bound by: an actuator&apos;s acceleration limit</comment>
        <translation>percepatan aktuator %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>actuator %1 jerk</source>
        <comment>speed bound by: an actuator&apos;s jerk limit</comment>
        <translation>sentakan aktuator %1</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::LinuxcncBackend</name>
    <message>
        <location filename="../ui/linuxcnc_backend.cpp" line="+41"/>
        <source>the link to LinuxCNC dropped: %1</source>
        <translation>tautan ke LinuxCNC terputus: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>LinuxCNC disconnected: %1</source>
        <translation>LinuxCNC terputus: %1</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>disconnected from LinuxCNC</source>
        <translation>terputus dari LinuxCNC</translation>
    </message>
    <message>
        <location line="+25"/>
        <location line="+330"/>
        <source>LinuxCNC refused &apos;set %1&apos;: %2</source>
        <translation>LinuxCNC menolak &apos;set %1&apos;: %2</translation>
    </message>
    <message>
        <location line="-315"/>
        <location line="+8"/>
        <source>HexaMill refuses to run on LinuxCNC: %1</source>
        <translation>HexaMill menolak berjalan di LinuxCNC: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>LinuxCNC is not ready: connect and home it first</source>
        <translation>LinuxCNC belum siap: sambungkan dan bawa ke posisi awal (home) dahulu</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>linuxcncrsh&apos;s &apos;set open&apos; takes a path without spaces: %1</source>
        <translation>&apos;set open&apos; dari linuxcncrsh hanya menerima path tanpa spasi: %1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>LinuxCNC opened &apos;%1&apos;, not %2</source>
        <translation>LinuxCNC membuka &apos;%1&apos;, bukan %2</translation>
    </message>
    <message>
        <location line="+100"/>
        <source>Set the same offsets in Machine ▸ Work Offsets, or in LinuxCNC.</source>
        <translation>Atur offset yang sama di Mesin ▸ Offset Benda Kerja, atau di LinuxCNC.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>LinuxCNC&apos;s active coordinate system is %1, HexaMill validated in %2. Select %2 on LinuxCNC (MDI %2) or the program&apos;s system in HexaMill.</source>
        <translation>Sistem koordinat aktif LinuxCNC adalah %1, HexaMill memvalidasi dalam %2. Pilih %2 di LinuxCNC (MDI %2) atau sistem program di HexaMill.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>LinuxCNC has a tool length offset in effect (G43), HexaMill validated without one (G49). Send G49 on LinuxCNC, or G43 in HexaMill&apos;s MDI.</source>
        <translation>LinuxCNC memiliki offset panjang pahat yang berlaku (G43), HexaMill memvalidasi tanpanya (G49). Kirim G49 ke LinuxCNC, atau G43 di MDI HexaMill.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>HexaMill validated with a tool length offset of %1 mm (G43), LinuxCNC has none (G49). Send G43 on LinuxCNC, or G49 in HexaMill&apos;s MDI.</source>
        <translation>HexaMill memvalidasi dengan offset panjang pahat %1 mm (G43), LinuxCNC tidak memilikinya (G49). Kirim G43 ke LinuxCNC, atau G49 di MDI HexaMill.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>LinuxCNC&apos;s %1 offset in %2 is %3 %4, HexaMill validated with %5 %4 (the origin of %1 plus G92/G52). %6</source>
        <translation>Offset %1 LinuxCNC pada %2 adalah %3 %4, HexaMill memvalidasi dengan %5 %4 (titik asal %1 ditambah G92/G52). %6</translation>
    </message>
    <message>
        <location line="+112"/>
        <source>LinuxCNC is not connected.</source>
        <translation>LinuxCNC tidak terhubung.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>LinuxCNC&apos;s configuration does not match the machine file.</source>
        <translation>Konfigurasi LinuxCNC tidak cocok dengan berkas mesin.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>LinuxCNC is not homed: press Home all first.</source>
        <translation>LinuxCNC belum di-home: tekan Home semua terlebih dahulu.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>LinuxCNC is in E-stop: Machine ▸ LinuxCNC: Estop Reset and Machine On.</source>
        <translation>LinuxCNC dalam E-stop: Mesin ▸ LinuxCNC: Reset E-stop dan Mesin Nyala.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>LinuxCNC&apos;s machine is off: Machine ▸ LinuxCNC: Estop Reset and Machine On.</source>
        <translation>Mesin LinuxCNC mati: Mesin ▸ LinuxCNC: Reset E-stop dan Mesin Nyala.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>LinuxCNC is still running the last manual command.</source>
        <translation>LinuxCNC masih menjalankan perintah manual terakhir.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Not while a program runs or is held on LinuxCNC.</source>
        <translation>Tidak selama program berjalan atau ditahan di LinuxCNC.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>One line at a time.</source>
        <translation>Satu baris setiap kali.</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>the link to LinuxCNC dropped</source>
        <translation>tautan ke LinuxCNC terputus</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>No such jog.</source>
        <translation>Jog tersebut tidak ada.</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>LinuxCNC stopped %1 from the target</source>
        <translation>LinuxCNC berhenti %1 dari target</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>LinuxCNC is not connected</source>
        <translation>LinuxCNC tidak tersambung</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::LinuxcncDialog</name>
    <message>
        <location filename="../ui/settings/linuxcnc_dialog.cpp" line="+41"/>
        <source>Remember the passwords in the system keyring</source>
        <translation>Simpan kata sandi di keyring sistem</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Connect to LinuxCNC</source>
        <translation>Sambungkan ke LinuxCNC</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>(LinuxCNC sees the same paths)</source>
        <translation>(LinuxCNC melihat path yang sama)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the same folder as LinuxCNC sees it</source>
        <translation>folder yang sama seperti dilihat LinuxCNC</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Browse…</source>
        <translation>Telusuri…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Local folder</source>
        <translation>Folder lokal</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Host:</source>
        <translation>&amp;Host:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Port:</source>
        <translation>&amp;Port:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Connect password:</source>
        <translation>Kata sandi &amp;sambung:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Enable password:</source>
        <translation>Kata sandi &amp;aktifkan:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Local folder:</source>
        <translation>Folder &amp;lokal:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>LinuxCNC &amp;sees it as:</source>
        <translation>LinuxCNC &amp;melihatnya sebagai:</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>This HexaMill was built without a keyring: the passwords are not stored; type them each time.</source>
        <translation>HexaMill ini dibangun tanpa keyring: kata sandi tidak disimpan; ketikkan setiap kali.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>C&amp;onnect</source>
        <translation>Samb&amp;ungkan</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>linuxcncrsh, LinuxCNC&apos;s text protocol on TCP (DISPLAY = linuxcncrsh in its INI, or linuxcncrsh started beside it).</source>
        <translation>linuxcncrsh, protokol teks LinuxCNC lewat TCP (DISPLAY = linuxcncrsh di INI-nya, atau linuxcncrsh dijalankan di sampingnya).</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>%1 is not this computer: linuxcncrsh sends its passwords in clear text, so anyone on the network between can read them.</source>
        <translation>%1 bukan komputer ini: linuxcncrsh mengirim kata sandinya sebagai teks biasa, siapa pun di jaringan di antaranya dapat membacanya.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::MachineDialog</name>
    <message>
        <location filename="../ui/settings/machine_dialog.cpp" line="+252"/>
        <source>Fidelity</source>
        <comment>tab: sensor, friction, backlash, load</comment>
        <translation>Fidelitas</translation>
    </message>
    <message>
        <location line="+186"/>
        <source>ideal</source>
        <comment>drive-fidelity profile</comment>
        <translation>ideal</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>realistic</source>
        <comment>drive-fidelity profile</comment>
        <translation>realistis</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Set all fields below to the profile</source>
        <translation>Atur semua kolom di bawah ke profil</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Profile</source>
        <translation>Profil</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Potentiometer and ADC</source>
        <translation>Potensiometer dan ADC</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Span on the ADC (0: the stroke)</source>
        <translation>Rentang pada ADC (0: langkah)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Noise in ADC steps</source>
        <translation>Derau dalam tingkat ADC (LSB)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Anti-alias filter (0: none)</source>
        <translation>Filter anti-alias (0: tidak ada)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rate filter (0: none)</source>
        <translation>Filter laju (0: tidak ada)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Drive train</source>
        <translation>Sistem penggerak</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Breakaway friction (0: none)</source>
        <translation>Gesekan awal (0: tidak ada)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stribeck speed</source>
        <translation>Kecepatan Stribeck</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Screw viscous friction</source>
        <translation>Gesekan viskos ulir</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Nut backlash</source>
        <translation>Backlash mur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Backlash compensation</source>
        <translation>Kompensasi backlash</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Current limit (0: none)</source>
        <translation>Batas arus (0: tidak ada)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Load: weight and cutting force</source>
        <translation>Beban: berat dan gaya potong</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Platform and spindle mass</source>
        <translation>Massa platform dan spindel</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Gravity</source>
        <translation>Gravitasi</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Centre of mass (platform frame)</source>
        <translation>Pusat massa (kerangka platform)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Constant cutting force</source>
        <translation>Gaya potong konstan</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Specific cutting force k_c (0: constant)</source>
        <translation>Gaya potong spesifik k_c (0: konstan)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Feed per tooth</source>
        <translation>Pemakanan per gigi</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Depth of cut</source>
        <translation>Kedalaman potong</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Width of cut</source>
        <translation>Lebar potong</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tool diameter</source>
        <translation>Diameter pahat</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Teeth</source>
        <translation>Gigi</translation>
    </message>
    <message>
        <location line="-259"/>
        <location line="+385"/>
        <source>Machine settings</source>
        <translation>Pengaturan mesin</translation>
    </message>
    <message>
        <location line="-383"/>
        <source>Geometry</source>
        <translation>Geometri</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Name</source>
        <comment>name of the machine</comment>
        <translation>Nama</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Base joints (universal, in the base frame)</source>
        <translation>Sendi dasar (universal, dalam kerangka dasar)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Platform joints (spherical, in the platform frame)</source>
        <translation>Sendi platform (sferis, dalam kerangka platform)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Radius</source>
        <translation>Jari-jari</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Height z</source>
        <comment>z of the joint circle</comment>
        <translation>Tinggi z</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Angle %1</source>
        <translation>Sudut %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>This machine gives the joints as explicit points; edit them in the machine file.</source>
        <translation>Mesin ini memberikan sendi sebagai titik eksplisit; sunting titik-titik itu di berkas mesin.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Offsets and home</source>
        <translation>Offset dan posisi awal (home)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Machine offset M (base origin)</source>
        <translation>Offset mesin M (titik asal dasar)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tool offset C (tip to platform)</source>
        <translation>Offset pahat C (ujung ke platform)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Home position</source>
        <translation>Posisi awal (home)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Home orientation A B C</source>
        <translation>Orientasi posisi awal A B C</translation>
    </message>
    <message>
        <location line="-70"/>
        <source>Actuators</source>
        <comment>tab</comment>
        <translation>Aktuator</translation>
    </message>
    <message>
        <location line="+92"/>
        <source>Stroke and limits (all six actuators)</source>
        <translation>Langkah dan batas (keenam aktuator)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Shortest length</source>
        <translation>Panjang terpendek</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Longest length</source>
        <translation>Panjang terpanjang</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max speed</source>
        <translation>Kecepatan maks.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max acceleration</source>
        <translation>Percepatan maks.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max jerk</source>
        <translation>Sentakan maks.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Derive limits from the drive</source>
        <translation>Hitung batas dari penggerak</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>DC motor (paper, Equation 17) and ball screw</source>
        <translation>Motor DC (makalah, Persamaan 17) dan ulir bola</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Armature resistance R_a</source>
        <translation>Resistansi jangkar R_a</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Armature inductance L_a</source>
        <translation>Induktansi jangkar L_a</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Viscous friction B_m</source>
        <translation>Gesekan viskos B_m</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Rotor inertia J_m</source>
        <translation>Inersia rotor J_m</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Torque constant K_t</source>
        <translation>Konstanta torsi K_t</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Back-EMF constant K_v</source>
        <translation>Konstanta GGL balik K_v</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Screw lead r_bs</source>
        <translation>Kisar ulir r_bs</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Supply voltage</source>
        <translation>Tegangan catu</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Dry friction</source>
        <translation>Gesekan kering</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Load torque</source>
        <translation>Torsi beban</translation>
    </message>
    <message>
        <location line="-132"/>
        <source>Control</source>
        <comment>tab: controller and sensor</comment>
        <translation>Kendali</translation>
    </message>
    <message>
        <location line="+140"/>
        <source>Cascade PI per actuator</source>
        <translation>PI kaskade per aktuator</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Control period</source>
        <translation>Periode kendali</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Plant steps per period</source>
        <translation>Iterasi plant per periode</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length loop Kp</source>
        <translation>Kp kendali panjang aktuator</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Length loop Ki</source>
        <translation>Ki kendali panjang aktuator</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rate loop Kp</source>
        <translation>Kp kendali laju aktuator</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rate loop Ki</source>
        <translation>Ki kendali laju aktuator</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Feed forward the planned rate</source>
        <translation>Umpan maju laju terencana</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Feed forward the drive&apos;s model voltage</source>
        <translation>Umpan maju tegangan model penggerak</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Following-error limit</source>
        <translation>Batas galat pelacakan (following error)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tune the gains for this drive</source>
        <translation>Setel penguatan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cascade design: the fastest loops with a gain margin of 2, damping 0.5 and at most 10 % overshoot</source>
        <translation>Desain kaskade: loop tercepat dengan margin penguatan 2, redaman 0,5 dan lonjakan (overshoot) paling banyak 10 %</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Linear potentiometer</source>
        <translation>Potensiometer linier</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Offset</source>
        <comment>sensor zero offset</comment>
        <translation>Offset sensor</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Gain error</source>
        <translation>Galat penguatan</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Noise (std. dev.)</source>
        <translation>Derau (simpangan baku)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>ideal</source>
        <comment>ADC resolution 0: no quantisation</comment>
        <translation>ideal</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ADC resolution</source>
        <translation>Resolusi ADC</translation>
    </message>
    <message>
        <location line="-176"/>
        <source>Checks</source>
        <comment>tab: validation and planning limits</comment>
        <translation>Pemeriksaan</translation>
    </message>
    <message>
        <location line="+284"/>
        <source>Validation and planning</source>
        <translation>Validasi dan perencanaan</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Base joint limit</source>
        <translation>Batas sudut sendi dasar</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Platform joint limit</source>
        <translation>Batas sudut sendi platform</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Maximum feed</source>
        <translation>Laju pemakanan maksimum</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Default G64 tolerance</source>
        <translation>Toleransi bawaan G64</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Leg diameter</source>
        <translation>Diameter kaki</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Minimum leg gap</source>
        <translation>Celah antarkaki minimum</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max condition number</source>
        <translation>Bilangan kondisi maks.</translation>
    </message>
    <message>
        <location line="-295"/>
        <source>Load…</source>
        <translation>Muat…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save As…</source>
        <translation>Simpan Sebagai…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Problems:</source>
        <translation>Masalah:</translation>
    </message>
    <message>
        <location line="+276"/>
        <source>Rapid rate</source>
        <translation>Laju gerak cepat</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>The file gives per-actuator limits; the values here replace them for all six.</source>
        <translation>Berkas ini memberi batas per aktuator; nilai di sini menggantikannya untuk keenam aktuator.</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>None: the machine is consistent.</source>
        <translation>Tidak ada: mesin konsisten.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The machine cannot be used as it is:

%1</source>
        <translation>Mesin tidak dapat digunakan seperti ini:

%1</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+8"/>
        <source>Load machine file</source>
        <translation>Muat berkas mesin</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>Machine files (*.json);;All files (*)</source>
        <translation>Berkas mesin (*.json);;Semua berkas (*)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 cannot be used:

%2</source>
        <translation>%1 tidak dapat digunakan:

%2</translation>
    </message>
    <message>
        <location line="+13"/>
        <location line="+5"/>
        <location line="+5"/>
        <source>Save machine file</source>
        <translation>Simpan berkas mesin</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>Fix the machine first:

%1</source>
        <translation>Perbaiki mesin terlebih dahulu:

%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Machine files (*.json)</source>
        <translation>Berkas mesin (*.json)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Saving failed; nothing was overwritten:

%1</source>
        <translation>Penyimpanan gagal; tidak ada yang ditimpa:

%1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>80 % of the no-load speed (%1 mm/s), half the voltage headroom for acceleration, full acceleration in 50 ms.</source>
        <translation>80 % dari kecepatan tanpa beban (%1 mm/s), separuh cadangan tegangan untuk percepatan, percepatan penuh dalam 50 ms.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Tune</source>
        <comment>message box title: tuning the gains</comment>
        <translation>Penyetelan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fix the machine first.</source>
        <translation>Perbaiki mesin terlebih dahulu.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::MachineState</name>
    <message>
        <location filename="../ui/format.cpp" line="+69"/>
        <source>STOPPED</source>
        <comment>the program was ended by Stop</comment>
        <translation>DIHENTIKAN</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 (paused)</source>
        <comment>machine state while the simulation is paused</comment>
        <translation>%1 (dijeda)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>IDLE</source>
        <translation>SIAGA</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>RUNNING</source>
        <translation>BERJALAN</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>STEPPING</source>
        <comment>single block: running to the end of the block</comment>
        <translation>BLOK TUNGGAL</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>FEED HOLD</source>
        <comment>feed hold: decelerating along the path</comment>
        <translation>TAHAN PEMAKANAN</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>HELD</source>
        <comment>stopped on the path by feed hold, M0 or single block</comment>
        <translation>TERTAHAN</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>STOPPING</source>
        <translation>BERHENTI</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>ALARM</source>
        <translation>ALARM</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>FINISHED</source>
        <comment>the program ran to its end</comment>
        <translation>SELESAI</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::MachineView3D</name>
    <message>
        <location filename="../ui/view3d/gl_probe.cpp" line="+26"/>
        <source>3D view unavailable: disabled by HEXAMILL_NO_3D=1</source>
        <translation>Tampilan 3D tidak tersedia: dinonaktifkan oleh HEXAMILL_NO_3D=1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>3D view unavailable: no OpenGL context (running offscreen)</source>
        <translation>Tampilan 3D tidak tersedia: tidak ada konteks OpenGL (berjalan offscreen)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>3D view unavailable: cannot create an OpenGL context</source>
        <translation>Tampilan 3D tidak tersedia: konteks OpenGL tidak dapat dibuat</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>3D view unavailable: the OpenGL context cannot be made current</source>
        <translation>Tampilan 3D tidak tersedia: konteks OpenGL tidak dapat diaktifkan</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>3D view unavailable: no GUI application</source>
        <translation>Tampilan 3D tidak tersedia: tidak ada aplikasi GUI</translation>
    </message>
    <message>
        <location filename="../ui/view3d/machine_view3d.cpp" line="+221"/>
        <source>Software OpenGL (%1): the tool path is drawn simplified and one pixel thin; while the view moves, coarser and without the workspace.</source>
        <translation>OpenGL perangkat lunak (%1): lintasan pahat digambar disederhanakan dan setipis satu piksel; saat tampilan bergerak, lebih kasar dan tanpa ruang kerja.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="+766"/>
        <source>The budget needs a valid program.</source>
        <translation>Anggaran memerlukan program yang valid.</translation>
    </message>
    <message>
        <location filename="../ui/main_window_layout.cpp" line="+101"/>
        <source>Accuracy budget</source>
        <comment>dock title</comment>
        <translation>Anggaran akurasi</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>Program</source>
        <comment>dock title: the program editor</comment>
        <translation>Program</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Validation</source>
        <comment>dock title: the diagnostics of the program</comment>
        <translation>Validasi</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Read-out</source>
        <comment>dock title: digital read-out (DRO)</comment>
        <translation>Pembacaan posisi</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Charts</source>
        <translation>Grafik</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel</source>
        <comment>stop the validation in progress</comment>
        <translation>Batal</translation>
    </message>
    <message>
        <location line="+101"/>
        <source>&amp;File</source>
        <translation>&amp;Berkas</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;New</source>
        <comment>new program</comment>
        <translation>&amp;Baru</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Open…</source>
        <translation>B&amp;uka…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open &amp;Recent</source>
        <translation>Buka Berkas &amp;Terakhir</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Save</source>
        <translation>&amp;Simpan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save &amp;As…</source>
        <translation>Simpan Seb&amp;agai…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export Chart as &amp;PNG…</source>
        <translation>Ekspor Grafik sebagai &amp;PNG…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export Run as &amp;CSV…</source>
        <translation>Ekspor Hasil Simulasi sebagai &amp;CSV…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Quit</source>
        <translation>&amp;Keluar</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>&amp;Edit</source>
        <translation>&amp;Sunting</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Undo</source>
        <translation>&amp;Urungkan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Redo</source>
        <translation>U&amp;langi</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cu&amp;t</source>
        <translation>&amp;Potong</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Copy</source>
        <translation>&amp;Salin</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Paste</source>
        <translation>&amp;Tempel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Go to Line…</source>
        <translation>Pergi ke &amp;Baris…</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>&amp;Program</source>
        <comment>menu</comment>
        <translation>&amp;Program</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Validate</source>
        <translation>&amp;Validasi</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Strict Rate Check</source>
        <translation>Pemeriksaan Laju &amp;Ketat</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The paper&apos;s rule: a feed the actuators cannot give is an error, not a slow-down</source>
        <translation>Aturan makalah: laju pemakanan yang tidak sanggup diberikan aktuator adalah kesalahan, bukan perlambatan</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Place on the Machine…</source>
        <translation>&amp;Tempatkan di Mesin…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Find the work offset that puts every point in reach with the largest margin</source>
        <translation>Cari offset benda kerja yang membuat setiap titik terjangkau dengan sisa langkah terbesar</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Run from &amp;Line…</source>
        <translation>Jalankan dari &amp;Baris…</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>&amp;Machine</source>
        <translation>&amp;Mesin</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Machine Setti&amp;ngs…</source>
        <translation>Pen&amp;gaturan Mesin…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tool T&amp;able…</source>
        <translation>Tabel &amp;Pahat…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Load Machine File…</source>
        <translation>&amp;Muat Berkas Mesin…</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>&amp;View</source>
        <translation>&amp;Tampilan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Iso</source>
        <comment>isometric view of the machine</comment>
        <translation>&amp;Isometrik</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Top</source>
        <comment>view from above</comment>
        <translation>Tampak &amp;Atas</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Front</source>
        <comment>view from the operator&apos;s side</comment>
        <translation>Tampak &amp;Depan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Side</source>
        <comment>view from the right</comment>
        <translation>Tampak &amp;Samping</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Zoom to P&amp;rogram</source>
        <translation>Zoom ke &amp;Program</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Zoom to &amp;Machine</source>
        <translation>Zoom ke &amp;Mesin</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show &amp;Workspace</source>
        <translation>Tampilkan &amp;Ruang Kerja</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show Program &amp;Envelope</source>
        <translation>Tampilkan S&amp;elubung Program</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Preferences…</source>
        <translation>Pre&amp;ferensi…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Help</source>
        <translation>Ba&amp;ntuan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;About HexaMill</source>
        <translation>&amp;Tentang HexaMill</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Main</source>
        <comment>name of the main toolbar</comment>
        <translation>Bilah alat utama</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Machine</source>
        <comment>toolbar label of the machine selector</comment>
        <translation>Mesin</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="-214"/>
        <location filename="../ui/main_window_layout.cpp" line="+25"/>
        <source>Machine</source>
        <translation>Mesin</translation>
    </message>
    <message>
        <location filename="../ui/main_window_layout.cpp" line="+1"/>
        <source>%1 cannot be used:

%2</source>
        <translation>%1 tidak dapat digunakan:

%2</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="-459"/>
        <source>Line %1</source>
        <comment>status bar: the program line executing</comment>
        <translation>Baris %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Line %1 (%2:%3)</source>
        <comment>status bar: the program line executing, a call; then the subroutine file and its line executing</comment>
        <translation>Baris %1 (%2:%3)</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Subroutine file</source>
        <translation>Berkas subrutin</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1:%2 (a subroutine file, shown read-only)</source>
        <translation>%1:%2 (berkas subrutin, ditampilkan hanya baca)</translation>
    </message>
    <message>
        <location line="+170"/>
        <location line="+79"/>
        <source>Validating %1…</source>
        <translation>Memvalidasi %1…</translation>
    </message>
    <message>
        <location filename="../ui/main_window_files.cpp" line="+47"/>
        <source>Unsaved changes</source>
        <translation>Perubahan belum disimpan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 has unsaved changes. Save them?</source>
        <translation>%1 memiliki perubahan yang belum disimpan. Simpan?</translation>
    </message>
    <message>
        <location line="+42"/>
        <location line="+15"/>
        <location line="+48"/>
        <location line="+172"/>
        <source>Open</source>
        <translation>Buka</translation>
    </message>
    <message>
        <location line="-234"/>
        <source>A program is running. Stop it before opening another.</source>
        <translation>Sebuah program sedang berjalan. Hentikan dulu sebelum membuka yang lain.</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Long program: syntax colouring is off</source>
        <translation>Program panjang: pewarnaan sintaks dimatikan</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Reading %1…</source>
        <translation>Membaca %1…</translation>
    </message>
    <message numerus="yes">
        <location line="+35"/>
        <source>%1: %Ln lines, shown read-only (programs over %2 MB are not edited here, so that opening them stays instant).</source>
        <translation>
            <numerusform>%1: %Ln baris, ditampilkan hanya-baca (program di atas %2 MB tidak disunting di sini agar tetap terbuka seketika).</numerusform>
        </translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Open G-code program</source>
        <translation>Buka program G-code</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>G-code programs (*.nc *.ngc *.gcode *.tap *.cnc);;All files (*)</source>
        <translation>Program G-code (*.nc *.ngc *.gcode *.tap *.cnc);;Semua berkas (*)</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+16"/>
        <source>Save</source>
        <translation>Simpan</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>Saved %1</source>
        <translation>%1 disimpan</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Save program as</source>
        <translation>Simpan program sebagai</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>G-code programs (*.nc *.ngc *.gcode)</source>
        <translation>Program G-code (*.nc *.ngc *.gcode)</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Built-in: %1</source>
        <translation>Bawaan: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Load machine file…</source>
        <translation>Muat berkas mesin…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Quit</source>
        <translation>Keluar</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>A program is running. Stop it and quit?</source>
        <translation>Sebuah program sedang berjalan. Hentikan dan keluar?</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>HexaMill opens G-code programs (.nc, .ngc, .gcode, .tap, .cnc); %1 is not one.</source>
        <translation>HexaMill membuka program G-code (.nc, .ngc, .gcode, .tap, .cnc); %1 bukan program G-code.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="+34"/>
        <source>Validated in %1 s</source>
        <translation>Divalidasi dalam %1 s</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>no program is loaded</source>
        <translation>belum ada program yang dimuat</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the program is being validated</source>
        <translation>program sedang divalidasi</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the program was edited; it is validated again after a pause</source>
        <translation>program telah disunting; program divalidasi ulang setelah jeda sejenak</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the program is not valid on this machine (%1:%2: %3)</source>
        <comment>%1 = a subroutine file, %2 its line</comment>
        <translation>program tidak valid pada mesin ini (%1:%2: %3)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the program is not valid on this machine (line %1: %2)</source>
        <translation>program tidak valid pada mesin ini (baris %1: %2)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the program is not valid on this machine</source>
        <translation>program tidak valid pada mesin ini</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the simulation is still running the previous program</source>
        <translation>simulasi masih menjalankan program sebelumnya</translation>
    </message>
    <message>
        <location line="+16"/>
        <location filename="../ui/main_window_linuxcnc.cpp" line="+319"/>
        <source>LinuxCNC&apos;s configuration does not match the machine file</source>
        <translation>Konfigurasi LinuxCNC tidak cocok dengan berkas mesin</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../ui/main_window_linuxcnc.cpp" line="+2"/>
        <source>LinuxCNC is not homed: press Home all first</source>
        <translation>LinuxCNC belum di posisi awal (home): tekan Ke posisi awal dahulu</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>&lt;span style=&apos;color:#2a8a3a&apos;&gt;valid&lt;/span&gt; · cycle %1</source>
        <translation>&lt;span style=&apos;color:#2a8a3a&apos;&gt;valid&lt;/span&gt; · waktu siklus %1</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>&lt;span style=&apos;color:#c03030&apos;&gt;%n error(s)&lt;/span&gt;</source>
        <translation>
            <numerusform>&lt;span style=&apos;color:#c03030&apos;&gt;%n kesalahan&lt;/span&gt;</numerusform>
        </translation>
    </message>
    <message>
        <location line="+40"/>
        <source>The machine cannot change while a program runs.</source>
        <translation>Mesin tidak dapat diganti selama program berjalan.</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Cycle Start is disabled: %1</source>
        <translation>Mulai Siklus dinonaktifkan: %1</translation>
    </message>
    <message>
        <location line="+62"/>
        <source>stopped at line %1 after %2, not finished</source>
        <comment>status bar: a program ended by Stop</comment>
        <translation>dihentikan di baris %1 setelah %2, tidak selesai</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 / %2 left</source>
        <comment>status bar: elapsed / remaining time</comment>
        <translation>%1 / sisa %2</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>ALARM: %1</source>
        <translation>ALARM: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Alarm</source>
        <translation>Alarm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1
Press Reset to clear it.</source>
        <comment>%1 = the alarm</comment>
        <translation>%1
Tekan Reset untuk menghapusnya.</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+14"/>
        <location line="+13"/>
        <source>Run from line</source>
        <translation>Jalankan dari baris</translation>
    </message>
    <message>
        <location line="-27"/>
        <source>Start at line:</source>
        <translation>Mulai pada baris:</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+13"/>
        <source>Starting at line %1 is not possible:

%2</source>
        <translation>Tidak dapat mulai pada baris %1:

%2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Running from line %1 (approach from home first)</source>
        <translation>Berjalan dari baris %1 (terlebih dahulu mendekat dari posisi awal)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Searching for a placement…</source>
        <translation>Mencari penempatan…</translation>
    </message>
    <message>
        <location line="+48"/>
        <location filename="../ui/main_window_offsets.cpp" line="+131"/>
        <source>Place program</source>
        <translation>Tempatkan program</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1

Lines out of reach: %2</source>
        <translation>%1

Baris di luar jangkauan: %2</translation>
    </message>
    <message>
        <location line="+19"/>
        <location line="+8"/>
        <source>Load machine file</source>
        <translation>Muat berkas mesin</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>Machine files (*.json);;All files (*)</source>
        <translation>Berkas mesin (*.json);;Semua berkas (*)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 cannot be used; the machine in use stays:

%2</source>
        <translation>%1 tidak dapat digunakan; mesin yang sedang dipakai tetap digunakan:

%2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Tool table</source>
        <translation>Tabel pahat</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Go to line</source>
        <translation>Pergi ke baris</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Line:</source>
        <translation>Baris:</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Export run as CSV</source>
        <translation>Ekspor hasil simulasi sebagai CSV</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Export chart as PNG</source>
        <translation>Ekspor grafik sebagai PNG</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV files (*.csv)</source>
        <translation>Berkas CSV (*.csv)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>PNG images (*.png)</source>
        <translation>Gambar PNG (*.png)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export</source>
        <translation>Ekspor</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Could not write %1</source>
        <translation>Tidak dapat menulis %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>About HexaMill</source>
        <translation>Tentang HexaMill</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;h3&gt;HexaMill %1&lt;/h3&gt;&lt;p&gt;CNC HMI and simulator for a five-axis milling machine on a 6-UPS Stewart platform.&lt;/p&gt;&lt;p&gt;G-code → interpolation → modified inverse kinematics → feeds planned within every actuator&apos;s limits → cascade PI on six DC-motor ball-screw drives.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;HexaMill %1&lt;/h3&gt;&lt;p&gt;HMI CNC dan simulator untuk mesin frais lima sumbu pada platform Stewart 6-UPS.&lt;/p&gt;&lt;p&gt;G-code → interpolasi → kinematika balik termodifikasi → laju pemakanan direncanakan dalam batas setiap aktuator → PI kaskade pada enam penggerak ulir bola bermotor DC.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/main_window_manual.cpp" line="+72"/>
        <source>MDI and jog</source>
        <comment>dock title: manual data input, jogging</comment>
        <translation>MDI dan jog</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Active codes</source>
        <comment>dock title: the modal G-codes in effect</comment>
        <translation>Kode aktif</translation>
    </message>
    <message>
        <location line="+67"/>
        <location filename="../ui/main_window_linuxcnc_manual.cpp" line="+165"/>
        <location line="+18"/>
        <source>Jog: %1</source>
        <translation>Jog: %1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Home all: %1</source>
        <translation>Ke posisi awal: %1</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>The machine is in alarm: press Reset first.</source>
        <translation>Mesin dalam alarm: tekan Reset dulu.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Not while the machine moves or a program is held.</source>
        <translation>Tidak bisa selama mesin bergerak atau program sedang ditahan.</translation>
    </message>
    <message>
        <location line="+59"/>
        <location filename="../ui/main_window_linuxcnc_manual.cpp" line="-43"/>
        <source>MDI</source>
        <comment>manual data input running</comment>
        <translation>MDI</translation>
    </message>
    <message>
        <location line="+3"/>
        <location filename="../ui/main_window_linuxcnc_manual.cpp" line="+21"/>
        <source>Jogging</source>
        <translation>Jog berjalan</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Homing</source>
        <translation>Menuju posisi awal</translation>
    </message>
    <message>
        <location filename="../ui/main_window_session.cpp" line="+34"/>
        <source>The program is too large to autosave: save it yourself (Ctrl+S).</source>
        <translation>Program terlalu besar untuk disimpan otomatis: simpan sendiri (Ctrl+S).</translation>
    </message>
    <message>
        <location line="+66"/>
        <location line="+8"/>
        <source>Recover Unsaved Changes</source>
        <translation>Pulihkan Perubahan yang Belum Disimpan</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>%1

The file was kept as %2.</source>
        <translation>%1

Berkas itu disimpan sebagai %2.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>HexaMill did not close properly. Unsaved changes to %1 were autosaved at %2.

Recover them? They open as unsaved changes; the file on disk stays as it is until you save.</source>
        <translation>HexaMill tidak ditutup dengan benar. Perubahan yang belum disimpan pada %1 disimpan otomatis pada %2.

Pulihkan? Perubahan itu dibuka sebagai perubahan yang belum disimpan; berkas di disk tetap seperti semula sampai Anda menyimpannya.</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Recovered unsaved changes to %1</source>
        <translation>Perubahan yang belum disimpan pada %1 telah dipulihkan</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>&amp;User Guide</source>
        <translation>&amp;Panduan Pengguna</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>Pintasan Papan &amp;Ketik</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Supported &amp;G-codes</source>
        <translation>Kode &amp;G yang Didukung</translation>
    </message>
    <message>
        <location filename="../ui/main_window_layout.cpp" line="-123"/>
        <source>Work O&amp;ffsets…</source>
        <translation>O&amp;ffset Benda Kerja…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>G54 ... G59.3 and G92: edit, touch off</source>
        <translation>G54 ... G59.3 dan G92: ubah, sentuh benda kerja (touch off)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="-386"/>
        <source>the machine is not homed: press Home all first</source>
        <translation>mesin belum di posisi awal (home): tekan “Ke posisi awal” dulu</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>The work offset the program is validated and run with (Machine ▸ Work Offsets…)</source>
        <translation>Offset benda kerja yang dipakai untuk memvalidasi dan menjalankan program (Mesin ▸ Offset Benda Kerja…)</translation>
    </message>
    <message>
        <location filename="../ui/main_window_offsets.cpp" line="-61"/>
        <source>G54 is the placement stored with %1 (Place on the Machine); it applies while that program is open, and an edit of G54 is stored with it.</source>
        <translation>G54 adalah penempatan yang disimpan bersama %1 (Tempatkan di Mesin); berlaku selama program itu terbuka, dan perubahan G54 disimpan bersamanya.</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>G54 is the placement stored with %1: %2</source>
        <translation>G54 adalah penempatan yang disimpan bersama %1: %2</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>The program is not saved: the offset is used, not stored.</source>
        <translation>Program belum disimpan: offset dipakai, tetapi tidak disimpan.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>It is stored with %1 and comes back when you open it again; other programs keep the machine&apos;s G54.</source>
        <translation>Offset disimpan bersama %1 dan kembali saat program dibuka lagi; program lain tetap memakai G54 mesin.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Validated there from where the machine stands: smallest stroke margin %1 mm (actuator %2, line %3).</source>
        <translation>Diperiksa di sana dari posisi mesin saat ini: sisa langkah terkecil %1 mm (aktuator %2, baris %3).</translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>Validated there from where the machine stands, the program is not valid: %n error(s); the validation panel lists them after Yes.</source>
        <translation>
            <numerusform>Diperiksa di sana dari posisi mesin saat ini, program tidak valid: %n kesalahan; panel pemeriksaan menampilkannya setelah Ya.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Work offset found: %1
%2

Use it as G54 for this program? %3</source>
        <comment>%1 = the G10 line, %2 = its validation, %3 = where it is stored</comment>
        <translation>Offset benda kerja ditemukan: %1
%2

Gunakan sebagai G54 untuk program ini? %3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Placement not used: the work offsets are unchanged.</source>
        <translation>Penempatan tidak dipakai: offset benda kerja tidak berubah.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&lt;b style=&apos;color:#c03030&apos;&gt;NOT HOMED&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#c03030&apos;&gt;BELUM DI POSISI AWAL&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Programs and MDI moves are refused until the machine is homed (Home all); jogging works.</source>
        <translation>Program dan gerakan MDI ditolak sampai mesin di posisi awal (home): tekan “Ke posisi awal”; jog tetap bisa.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Refused: the machine is not homed. Press Home all first.</source>
        <translation>Ditolak: mesin belum di posisi awal (home). Tekan “Ke posisi awal” dulu.</translation>
    </message>
    <message>
        <location filename="../ui/main_window_linuxcnc.cpp" line="-244"/>
        <source>Run programs on a real machine: LinuxCNC moves, HexaMill validates</source>
        <translation>Jalankan program di mesin nyata: LinuxCNC menggerakkan, HexaMill memvalidasi</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Connect to Linux&amp;CNC…</source>
        <translation>Sambungkan ke Linux&amp;CNC…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>LinuxCNC: Estop Reset and &amp;Machine On</source>
        <translation>LinuxCNC: Reset Estop dan Mesin &amp;Nyala</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>LinuxCNC: Chec&amp;k the Configuration Again</source>
        <translation>LinuxCNC: Periksa &amp;Konfigurasi Lagi</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Compare LinuxCNC&apos;s joints with the machine file again (after a refusal), without reconnecting</source>
        <translation>Bandingkan lagi sendi LinuxCNC dengan berkas mesin (setelah penolakan), tanpa menyambung ulang</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Disconnect from LinuxCNC</source>
        <translation>Putuskan &amp;dari LinuxCNC</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>LinuxCNC finished the program</source>
        <translation>LinuxCNC selesai menjalankan program</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>The passwords were not stored in the keyring: %1</source>
        <translation>Kata sandi tidak disimpan di keyring: %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+101"/>
        <source>LinuxCNC</source>
        <translation>LinuxCNC</translation>
    </message>
    <message>
        <location line="-100"/>
        <source>Stop the simulation before connecting to LinuxCNC.</source>
        <translation>Hentikan simulasi sebelum menyambung ke LinuxCNC.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>the built-in machine</source>
        <translation>mesin bawaan</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>LinuxCNC&apos;s configuration is checked again once it is homed</source>
        <translation>Konfigurasi LinuxCNC diperiksa lagi setelah di-home</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Disconnected from LinuxCNC</source>
        <translation>Terputus dari LinuxCNC</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+56"/>
        <source>LinuxCNC %1: disconnected</source>
        <translation>LinuxCNC %1: terputus</translation>
    </message>
    <message>
        <location line="-54"/>
        <source>LinuxCNC %1: connecting…</source>
        <translation>LinuxCNC %1: menyambung…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>LinuxCNC %1: configuration does not match, refused</source>
        <translation>LinuxCNC %1: konfigurasi tidak cocok, ditolak</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>ESTOP</source>
        <translation>ESTOP</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>machine off</source>
        <translation>mesin mati</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>running</source>
        <translation>berjalan</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>held</source>
        <comment>LinuxCNC paused: stopped on the path</comment>
        <translation>tertahan</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>idle</source>
        <translation>siaga</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>not homed</source>
        <translation>belum di posisi awal</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>LinuxCNC %1: %2</source>
        <comment>%1 = host:port, %2 = its state</comment>
        <translation>LinuxCNC %1: %2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>LinuxCNC %1 matches the machine file: programs run on it</source>
        <translation>LinuxCNC %1 cocok dengan berkas mesin: program berjalan di sana</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>HexaMill refuses to run programs on this LinuxCNC.

%1</source>
        <translation>HexaMill menolak menjalankan program di LinuxCNC ini.

%1</translation>
    </message>
    <message>
        <location line="+80"/>
        <source>LinuxCNC error: %1</source>
        <translation>Kesalahan LinuxCNC: %1</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>LinuxCNC stands elsewhere than where the program was validated from; it is validated again from there once LinuxCNC stands still</source>
        <translation>LinuxCNC berada di tempat lain daripada tempat program divalidasi; program divalidasi lagi dari sana setelah LinuxCNC diam</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>save the program first: LinuxCNC reads it from its file</source>
        <translation>simpan program dahulu: LinuxCNC membacanya dari berkasnya</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+20"/>
        <source>HexaMill refuses to send the program to LinuxCNC: %1</source>
        <translation>HexaMill menolak mengirim program ke LinuxCNC: %1</translation>
    </message>
    <message>
        <location line="-6"/>
        <location filename="../ui/main_window_linuxcnc_manual.cpp" line="-45"/>
        <source>LinuxCNC&apos;s offsets could not be read</source>
        <translation>offset LinuxCNC tidak dapat dibaca</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the program was validated again meanwhile: press Cycle Start again</source>
        <translation>program telah divalidasi ulang sementara itu: tekan Mulai Siklus lagi</translation>
    </message>
    <message>
        <location filename="../ui/main_window_layout.cpp" line="-25"/>
        <source>S&amp;tock…</source>
        <translation>Ba&amp;han Baku…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The raw part: from the program&apos;s (STOCK …) comment, its extents, or your numbers</source>
        <translation>Bahan baku benda kerja: dari komentar (STOCK …) program, dari batas gerakannya, atau dari angka Anda</translation>
    </message>
    <message>
        <location line="+97"/>
        <source>Show Stoc&amp;k</source>
        <translation>Tampilkan Bahan Ba&amp;ku</translation>
    </message>
    <message>
        <location filename="../ui/main_window_stock.cpp" line="+41"/>
        <source>Stock set for this program (not saved: not stored).</source>
        <translation>Bahan baku diatur untuk program ini (program belum disimpan: tidak ikut disimpan).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stock stored with %1.</source>
        <translation>Bahan baku disimpan bersama %1.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stock from the program.</source>
        <translation>Bahan baku diambil dari program.</translation>
    </message>
    <message>
        <location filename="../ui/main_window_linuxcnc_manual.cpp" line="-60"/>
        <source>The simulation&apos;s: not available while connected to LinuxCNC, which runs the program whole</source>
        <translation>Milik simulasi: tidak tersedia selama terhubung ke LinuxCNC, yang menjalankan program secara utuh</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Not while connected to LinuxCNC: a continuous jog could not be stopped for sure when the link drops; LinuxCNC jogs by increments</source>
        <translation>Tidak selama terhubung ke LinuxCNC: jog kontinu tidak dapat dihentikan dengan pasti bila tautan terputus; LinuxCNC melakukan jog per langkah</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Select %1 on a line of its own first: LinuxCNC&apos;s offsets of a system are compared only while it is active.</source>
        <translation>Pilih %1 pada baris tersendiri terlebih dahulu: offset suatu sistem di LinuxCNC hanya dibandingkan selama sistem itu aktif.</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Not sent to LinuxCNC: %1</source>
        <translation>Tidak dikirim ke LinuxCNC: %1</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Running on LinuxCNC: %1</source>
        <translation>Berjalan di LinuxCNC: %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>LinuxCNC jogs by increments only: choose a step.</source>
        <translation>LinuxCNC hanya melakukan jog per langkah: pilih satu langkah.</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Done on LinuxCNC: %1</source>
        <translation>Selesai di LinuxCNC: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location line="-58"/>
        <location line="+63"/>
        <source>MDI on LinuxCNC: %1</source>
        <translation>MDI di LinuxCNC: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Jog %1.</source>
        <translation>Jog %1.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::ManualControl</name>
    <message>
        <location filename="../ui/manual_control.cpp" line="+55"/>
        <source>the stroke maximum of actuator %1</source>
        <translation>batas langkah maksimum aktuator %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the stroke minimum of actuator %1</source>
        <translation>batas langkah minimum aktuator %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the base joint angle limit of actuator %1</source>
        <translation>batas sudut sendi dasar aktuator %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the platform joint angle limit of actuator %1</source>
        <translation>batas sudut sendi platform aktuator %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the singularity margin</source>
        <translation>batas aman singularitas</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the minimum gap between two legs</source>
        <translation>celah minimum antara dua kaki</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no limit</source>
        <translation>tanpa batas</translation>
    </message>
    <message>
        <location line="+67"/>
        <location line="+5"/>
        <source>MDI</source>
        <translation>MDI</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>No such jog.</source>
        <translation>Jog ini tidak ada.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The machine is at %1: it cannot move further this way.</source>
        <translation>Mesin berada di %1: tidak bisa bergerak lebih jauh ke arah ini.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>stopped short of %1</source>
        <translation>berhenti sebelum %1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Jog</source>
        <translation>Jog</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Home</source>
        <translation>Posisi awal (home)</translation>
    </message>
    <message>
        <location line="+14"/>
        <location line="+24"/>
        <source>The machine is busy.</source>
        <translation>Mesin sedang sibuk.</translation>
    </message>
    <message>
        <location line="-22"/>
        <source>The machine is in alarm: press Reset first.</source>
        <translation>Mesin dalam alarm: tekan Reset dulu.</translation>
    </message>
    <message>
        <location line="+106"/>
        <source>Alarm: %1</source>
        <translation>Alarm: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Homed.</source>
        <translation>Sudah di posisi awal.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Jog %1.</source>
        <translation>Jog %1.</translation>
    </message>
    <message>
        <location line="-300"/>
        <source>The machine is not homed: press Home all first.</source>
        <translation>Mesin belum di posisi awal (home): tekan “Ke posisi awal” dulu.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::MdiPanel</name>
    <message>
        <location filename="../ui/mdi_panel.cpp" line="+60"/>
        <source>Send</source>
        <comment>MDI: run the command</comment>
        <translation>Jalankan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>MDI: a G-code line, e.g. G0 X10 Y20</source>
        <comment>placeholder</comment>
        <translation>MDI: satu baris G-code, mis. G0 X10 Y20</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Manual data input: Enter runs the line from where the machine is, after it is validated; Up and Down browse the history.</source>
        <translation>Input data manual (MDI): Enter menjalankan baris dari posisi mesin sekarang setelah divalidasi; panah atas/bawah menelusuri riwayat.</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Column %1: %2</source>
        <comment>MDI error</comment>
        <translation>Kolom %1: %2</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::ModalStateBar</name>
    <message>
        <location filename="../ui/modal_state_bar.cpp" line="+114"/>
        <source>in/min</source>
        <translation>in/mnt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>mm/min</source>
        <translation>mm/mnt</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>F rapid</source>
        <comment>the move executing is a rapid (G0)</comment>
        <translation>F gerak cepat</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>F %1 (inverse time)</source>
        <translation>F %1 (waktu terbalik)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>F %1 %2</source>
        <translation>F %1 %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>F –</source>
        <comment>no feed rate</comment>
        <translation>F –</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>actual %1 %2</source>
        <comment>the tool tip&apos;s speed now</comment>
        <translation>aktual %1 %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>S %1 M3 (clockwise)</source>
        <translation>S %1 M3 (searah jarum jam)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>S %1 M4 (counter-clockwise)</source>
        <translation>S %1 M4 (berlawanan jarum jam)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>S %1 M5 (off)</source>
        <translation>S %1 M5 (mati)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Tool T%1</source>
        <translation>Pahat T%1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>No tool</source>
        <comment>in the spindle</comment>
        <translation>Tanpa pahat</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Line %1 of %2</source>
        <translation>Baris %1 dari %2</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::PasswordStore</name>
    <message>
        <location filename="../ui/password_store.cpp" line="+64"/>
        <source>HexaMill was built without a keyring (QtKeychain)</source>
        <translation>HexaMill dibangun tanpa keyring (QtKeychain)</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::PreferencesDialog</name>
    <message>
        <location filename="../ui/settings/preferences_dialog.cpp" line="+63"/>
        <source>Preferences</source>
        <translation>Preferensi</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>System</source>
        <comment>language: follow the system&apos;s locale</comment>
        <translation>Sistem</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>System (%1)</source>
        <comment>language: follow the system&apos;s locale; %1 = its language</comment>
        <translation>Sistem (%1)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Millimetres</source>
        <translation>Milimeter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Inches</source>
        <translation>Inci</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Language</source>
        <translation>Bahasa</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The language changes as soon as you press OK. Diagnostic and alarm messages stay in English.</source>
        <translation>Bahasa berganti begitu Anda menekan OK. Pesan diagnostik dan alarm tetap dalam bahasa Inggris.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Read-out units</source>
        <translation>Satuan pembacaan posisi</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Chart and read-out updates</source>
        <translation>Pembaruan grafik dan pembacaan</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Subroutine folders</source>
        <translation>Folder subrutin</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Where &lt;tt&gt;o&amp;lt;name&amp;gt; call&lt;/tt&gt; looks for &lt;tt&gt;name.ngc&lt;/tt&gt; when the program does not define the subroutine itself: the program&apos;s own folder first, then these folders from the top (drag to reorder).</source>
        <translation>Tempat &lt;tt&gt;o&amp;lt;name&amp;gt; call&lt;/tt&gt; mencari &lt;tt&gt;name.ngc&lt;/tt&gt; bila program tidak mendefinisikan subrutin itu sendiri: pertama folder program itu sendiri, lalu folder-folder ini dari atas (seret untuk mengubah urutan).</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Add…</source>
        <comment>add a subroutine folder</comment>
        <translation>Tambah…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove</source>
        <comment>remove the selected subroutine folder</comment>
        <translation>Hapus</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Subroutine folder</source>
        <translation>Folder subrutin</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>This folder does not exist (now): it is searched all the same</source>
        <translation>Folder ini (saat ini) tidak ada: tetap akan dicari</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::ProgramDocument</name>
    <message>
        <location filename="../ui/program_document.cpp" line="+34"/>
        <source>untitled.nc</source>
        <comment>file name of a new program; keep the .nc</comment>
        <translation>tanpa-judul.nc</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Cannot open %1: %2</source>
        <translation>Tidak dapat membuka %1: %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 is %2 MB; HexaMill opens programs up to %3 MB.</source>
        <translation>%1 berukuran %2 MB; HexaMill membuka program hingga %3 MB.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Reading %1 failed: %2</source>
        <translation>Gagal membaca %1: %2</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Cannot write %1: %2</source>
        <translation>Tidak dapat menulis %1: %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 is still being read; save it when it is shown.</source>
        <translation>%1 masih dibaca; simpan setelah program ditampilkan.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Saving %1 failed: %2. The file on disk is unchanged and your edits are still here.</source>
        <translation>Gagal menyimpan %1: %2. Berkas di disk tidak berubah dan suntingan Anda masih ada.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::Prompter</name>
    <message>
        <location filename="../ui/prompter.cpp" line="+15"/>
        <source>&amp;Recover</source>
        <translation>&amp;Pulihkan</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Discard</source>
        <translation>&amp;Buang</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::RunControls</name>
    <message>
        <location filename="../ui/run_controls.cpp" line="+58"/>
        <source>Start the program (or resume it)</source>
        <translation>Mulai program (atau lanjutkan)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cycle &amp;Start</source>
        <translation>Mulai &amp;Siklus</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Feed &amp;Hold</source>
        <translation>&amp;Tahan Pemakanan</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Decelerate along the path and hold</source>
        <translation>Perlambat di sepanjang lintasan lalu tahan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Resume</source>
        <comment>continue after a feed hold</comment>
        <translation>&amp;Lanjutkan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Resume after a feed hold or M0</source>
        <translation>Lanjutkan setelah tahan pemakanan atau M0</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Single &amp;Block</source>
        <translation>Blok T&amp;unggal</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Hold at the end of every block</source>
        <translation>Tahan di akhir setiap blok</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>S&amp;tep</source>
        <comment>run one block</comment>
        <translation>Maju Satu &amp;Blok</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Run one block, then hold</source>
        <translation>Jalankan satu blok, lalu tahan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>St&amp;op</source>
        <translation>&amp;Hentikan</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Decelerate and end the program</source>
        <translation>Perlambat lalu akhiri program</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>R&amp;eset</source>
        <translation>&amp;Reset</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Clear an alarm or end a held program; the machine stays where it is</source>
        <translation>Hapus alarm atau akhiri program yang ditahan; mesin tetap di posisinya</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Feed</source>
        <comment>toolbar label of the feed override slider</comment>
        <translation>Pemakanan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Feed override, 0-200 % (actuator limits still apply)</source>
        <translation>Override laju pemakanan, 0–200 % (batas aktuator tetap berlaku)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Speed</source>
        <comment>toolbar label of the simulation speed selector</comment>
        <translation>Kecepatan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Simulation speed against real time</source>
        <translation>Kecepatan simulasi terhadap waktu nyata</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>As fast as possible</source>
        <comment>simulation speed</comment>
        <translation>Secepat mungkin</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Cycle Start is disabled: %1</source>
        <translation>Mulai Siklus dinonaktifkan: %1</translation>
    </message>
    <message>
        <location line="+86"/>
        <source>Alarm: %1 - press Reset</source>
        <translation>Alarm: %1 – tekan Reset</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::RunPanel</name>
    <message>
        <location filename="../ui/run_panel.cpp" line="+118"/>
        <source>STOP</source>
        <comment>the on-screen stop button of the run controls</comment>
        <translation>STOP</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::SourceViewer</name>
    <message>
        <location filename="../ui/editor/source_viewer.cpp" line="+50"/>
        <source>Cannot read %1: %2</source>
        <translation>Tidak dapat membaca %1: %2</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>%1 (read-only)</source>
        <comment>window title: a subroutine file shown</comment>
        <translation>%1 (hanya baca)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;%1&lt;/b&gt; is a subroutine file that the program calls. It is shown read-only here; to change it, open it in the editor.</source>
        <comment>%1 = the file&apos;s path</comment>
        <translation>&lt;b&gt;%1&lt;/b&gt; adalah berkas subrutin yang dipanggil program. Berkas ini ditampilkan hanya baca di sini; untuk mengubahnya, buka di editor.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Open in the editor</source>
        <translation>Buka di editor</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::StockDialog</name>
    <message>
        <location filename="../ui/settings/stock_dialog.cpp" line="+28"/>
        <source>Stock</source>
        <translation>Bahan Baku</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>From the program: its (STOCK …) comment, else the extents of its cutting moves</source>
        <translation>Dari program: komentar (STOCK …)-nya, jika tidak ada dari batas gerakan potongnya</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>These dimensions (work coordinates):</source>
        <translation>Ukuran berikut (koordinat benda kerja):</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>X min</source>
        <translation>X min</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Y min</source>
        <translation>Y min</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Z min</source>
        <translation>Z min</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Width (X)</source>
        <translation>Lebar (X)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Length (Y)</source>
        <translation>Panjang (Y)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Height (Z)</source>
        <translation>Tinggi (Z)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Shown now: %1, %2 × %3 × %4 mm.</source>
        <translation>Yang tampil sekarang: %1, %2 × %3 × %4 mm.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The program gives no stock (no cutting moves).</source>
        <translation>Program tidak menghasilkan bahan baku (tidak ada gerakan potong).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>It sits %1 mm above the table: clamp it on a fixture that high.</source>
        <translation>Letaknya %1 mm di atas meja: jepit di atas dudukan (fixture) setinggi itu.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Z min is usually minus the height: CAM programs have Z0 on the top of the stock.</source>
        <translation>Z min biasanya sama dengan minus tinggi: program CAM menaruh Z0 di permukaan atas bahan baku.</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>the program&apos;s STOCK comment</source>
        <translation>komentar STOCK pada program</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the extents of the cutting moves</source>
        <translation>batas gerakan potong</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the operator&apos;s numbers</source>
        <translation>angka dari operator</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>none</source>
        <translation>tidak ada</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::ToolTableDialog</name>
    <message>
        <location filename="../ui/settings/tool_table.cpp" line="+42"/>
        <source>Cannot read the tool table %1</source>
        <translation>Tidak dapat membaca tabel pahat %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The tool table %1 is not valid JSON: %2</source>
        <translation>Tabel pahat %1 bukan JSON yang valid: %2</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Cannot save the tool table %1: %2</source>
        <translation>Tidak dapat menyimpan tabel pahat %1: %2</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+144"/>
        <source>Tool table</source>
        <translation>Tabel pahat</translation>
    </message>
    <message>
        <location line="-142"/>
        <source>Tool</source>
        <comment>table header: tool number</comment>
        <translation>Pahat</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Length [mm]</source>
        <translation>Panjang [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Diameter [mm]</source>
        <translation>Diameter [mm]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Description</source>
        <translation>Keterangan</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Add tool</source>
        <translation>Tambah pahat</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove</source>
        <comment>remove the selected tool</comment>
        <translation>Hapus</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Import .tbl…</source>
        <comment>import a LinuxCNC tool table file</comment>
        <translation>Impor .tbl…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Export .tbl…</source>
        <comment>export as a LinuxCNC tool table file</comment>
        <translation>Ekspor .tbl…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Replace the table with the tools of a LinuxCNC tool table (T, Z as the length, D and the remark; lengths in mm)</source>
        <translation>Ganti tabel dengan pahat dari tabel pahat LinuxCNC (T, Z sebagai panjang, D dan keterangan; panjang dalam mm)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save the table as a LinuxCNC tool table (lengths in mm)</source>
        <translation>Simpan tabel sebagai tabel pahat LinuxCNC (panjang dalam mm)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>LinuxCNC tool tables (*.tbl);;All files (*)</source>
        <translation>Tabel pahat LinuxCNC (*.tbl);;Semua berkas (*)</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+6"/>
        <location line="+4"/>
        <source>Import tool table</source>
        <translation>Impor tabel pahat</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>%1 was not imported; the table is unchanged:

%2</source>
        <translation>%1 tidak diimpor; tabel tidak berubah:

%2</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>%n tool(s) imported from %1, with warnings:

%2</source>
        <translation>
            <numerusform>%n pahat diimpor dari %1, dengan peringatan:

%2</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+8"/>
        <source>Export tool table</source>
        <translation>Ekspor tabel pahat</translation>
    </message>
    <message numerus="yes">
        <location line="+33"/>
        <source>… and %n more</source>
        <translation>
            <numerusform>… dan %n lainnya</numerusform>
        </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The file holds no tools.</source>
        <translation>Berkas ini tidak berisi pahat.</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>The table is not exported; correct these rows first:

%1</source>
        <translation>Tabel tidak diekspor; perbaiki dulu baris-baris ini:

%1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Cannot write the tool table %1: %2</source>
        <translation>Tidak dapat menulis tabel pahat %1: %2</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Row %1: the tool number must be 0-99999</source>
        <translation>Baris %1: nomor pahat harus 0–99999</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Row %1: tool %2 is listed twice</source>
        <translation>Baris %1: pahat %2 tercantum dua kali</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Row %1: the length must be a number within ±1000 mm</source>
        <translation>Baris %1: panjang harus berupa angka dalam rentang ±1000 mm</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Row %1: the diameter must be within 0-1000 mm</source>
        <translation>Baris %1: diameter harus dalam rentang 0–1000 mm</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::WelcomePage</name>
    <message>
        <location filename="../ui/help/welcome_page.cpp" line="+147"/>
        <source>Welcome to HexaMill</source>
        <translation>Selamat datang di HexaMill</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>New Program</source>
        <translation>Program Baru</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open a Program…</source>
        <translation>Buka Program…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Examples</source>
        <comment>example programs shipped with HexaMill</comment>
        <translation>Contoh</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recent Files</source>
        <translation>Berkas Terakhir</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>None yet: the programs you open are listed here.</source>
        <translation>Belum ada: program yang Anda buka tercantum di sini.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::WorkOffset</name>
    <message>
        <location filename="../ui/format.cpp" line="-51"/>
        <source>Work offset none</source>
        <comment>status bar: no work offset applies</comment>
        <translation>Offset benda kerja: tidak ada</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Work offset %1</source>
        <comment>status bar: %1 = the offset&apos;s axes, X10 Z-5</comment>
        <translation>Offset benda kerja %1</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>Work offset %1 none</source>
        <comment>status bar: %1 = G55, its offset is zero</comment>
        <translation>Offset benda kerja %1: tidak ada</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::WorkOffsetsDialog</name>
    <message>
        <location filename="../ui/settings/work_offsets_dialog.cpp" line="+168"/>
        <source>Work Offsets</source>
        <translation>Offset Benda Kerja</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Where program zero is for each coordinate system, in machine coordinates; G92 is added to the system in use. A program that runs in G55 is validated and run with the G55 row.</source>
        <translation>Letak titik nol program untuk setiap sistem koordinat, dalam koordinat mesin; G92 ditambahkan ke sistem yang aktif. Program yang berjalan di G55 divalidasi dan dijalankan dengan baris G55.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Touch off: the current point is</source>
        <comment>followed by: X = 0 in G55</comment>
        <translation>Sentuh benda kerja (touch off): titik saat ini adalah</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>in</source>
        <comment>touch off: ... X = 0 in G55</comment>
        <translation>di</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Touch Off</source>
        <translation>Sentuh (Touch Off)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sets the offset so that the machine&apos;s current position reads this value</source>
        <translation>Mengatur offset agar posisi mesin saat ini terbaca sebagai nilai ini</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Use these offsets: the program is validated again with them</source>
        <translation>Gunakan offset ini: program divalidasi ulang dengannya</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Revert</source>
        <comment>work offsets: back to the offsets in use</comment>
        <translation>Batalkan perubahan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Back to the offsets in use</source>
        <translation>Kembali ke offset yang sedang dipakai</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>Machine position: %1</source>
        <translation>Posisi mesin: %1</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../ui/application.cpp" line="+148"/>
        <source>CNC HMI and simulator for a five-axis hexapod mill</source>
        <translation>HMI CNC dan simulator untuk mesin frais heksapod lima sumbu</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>G-code program to open</source>
        <translation>Program G-code yang akan dibuka</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Print the translation files in use and the buttons of a standard dialog, then exit</source>
        <translation>Cetak berkas terjemahan yang dipakai dan tombol dialog standar, lalu keluar</translation>
    </message>
</context>
</TS>
