<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>hexamill::ui::Autosave</name>
    <message>
        <location filename="../ui/autosave.cpp" line="+100"/>
        <source>Cannot lock %1 for the recovery file.</source>
        <translation>%1 kann für die Wiederherstellungsdatei nicht gesperrt werden.</translation>
    </message>
    <message>
        <location line="+80"/>
        <source>Cannot open the recovery file %1: %2</source>
        <translation>Die Wiederherstellungsdatei %1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The recovery file %1 is too large to be one (%2 MB).</source>
        <translation>%1 ist zu groß für eine Wiederherstellungsdatei (%2 MB).</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The recovery file %1 is damaged (%2 at byte %3); its text cannot be recovered.</source>
        <translation>Die Wiederherstellungsdatei %1 ist beschädigt (%2 bei Byte %3); ihr Text kann nicht wiederhergestellt werden.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 is not a HexaMill recovery file of this version.</source>
        <translation>%1 ist keine HexaMill-Wiederherstellungsdatei dieser Version.</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Cannot write the recovery file %1: %2</source>
        <translation>Die Wiederherstellungsdatei %1 kann nicht geschrieben werden: %2</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::BudgetPanel</name>
    <message>
        <location filename="../ui/budget/budget_panel.cpp" line="+86"/>
        <source>Simulating… %1 %</source>
        <translation>Simulation läuft… %1 %</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>max tool-tip error</source>
        <translation>max. TCP-Abweichung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS tool-tip error</source>
        <translation>RMS der TCP-Abweichung</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Compute budget</source>
        <comment>run the accuracy budget</comment>
        <translation>Budget berechnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Realistic profile</source>
        <comment>use the realistic drive profile</comment>
        <translation>Realistisches Profil</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Effect</source>
        <comment>accuracy budget column</comment>
        <translation>Effekt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Max tool-tip error [mm]</source>
        <translation>Max. TCP-Abweichung [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Worst line</source>
        <translation>Ungünstigste Zeile</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RMS tool-tip error [mm]</source>
        <translation>RMS der TCP-Abweichung [mm]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Max length error [mm]</source>
        <translation>Max. Längenabweichung [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>tool-tip error [mm]</source>
        <translation>TCP-Abweichung [mm]</translation>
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
        <translation>Aktoren:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Show actuator %1</source>
        <translation>Aktor %1 anzeigen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Window:</source>
        <comment>width of the time axis while following</comment>
        <translation>Zeitfenster:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time shown while following the newest samples</source>
        <translation>Angezeigte Zeitspanne, solange das Diagramm den neuesten Messwerten folgt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Follow</source>
        <comment>scroll with the newest samples</comment>
        <translation>Folgen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scroll with the newest samples</source>
        <translation>Mit den neuesten Messwerten mitlaufen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit all</source>
        <translation>Alles einpassen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Show the whole run (double-click in a chart does the same)</source>
        <translation>Den ganzen Lauf zeigen (ein Doppelklick ins Diagramm bewirkt dasselbe)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export PNG…</source>
        <translation>PNG exportieren…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the current tab as a PNG image</source>
        <translation>Den aktuellen Reiter als PNG-Bild speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export CSV…</source>
        <translation>CSV exportieren…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save every sample of the run as CSV</source>
        <translation>Alle Messwerte des Laufs als CSV speichern</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Wheel: zoom time. Ctrl+wheel, or wheel over the value axis: zoom values.
Drag: pan time. Ctrl+drag, or drag on the value axis: pan values.
Double-click: fit all.</source>
        <translation>Mausrad: Zeitachse zoomen. Strg+Mausrad oder Mausrad über der Werteachse: Werte zoomen.
Ziehen: Zeitachse verschieben. Strg+Ziehen oder Ziehen an der Werteachse: Werte verschieben.
Doppelklick: alles einpassen.</translation>
    </message>
    <message>
        <location filename="../ui/charts/chart_plot_tab.cpp" line="+206"/>
        <source>Lengths</source>
        <translation>Längen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Length error</source>
        <translation>Längenabweichung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Rates</source>
        <translation>Geschwindigkeiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+18"/>
        <source>Tool-tip error</source>
        <translation>TCP-Abweichung</translation>
    </message>
    <message>
        <location line="-16"/>
        <source>Actuator lengths: desired (dashed) and actual (solid)</source>
        <translation>Aktorlängen: Soll (gestrichelt) und Ist (durchgezogen)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Actuator length error (desired − actual)</source>
        <translation>Längenabweichung der Aktoren (Soll − Ist)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Actuator rates: desired (dashed) and actual (solid)</source>
        <translation>Aktorgeschwindigkeiten: Soll (gestrichelt) und Ist (durchgezogen)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tool-tip error |actual − desired| (forward kinematics)</source>
        <translation>TCP-Abweichung |Ist − Soll| (Vorwärtskinematik)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Length [mm]</source>
        <translation>Länge [mm]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Length error [mm]</source>
        <translation>Längenabweichung [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rate [mm/s]</source>
        <translation>Geschwindigkeit [mm/s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Tool-tip error [mm]</source>
        <translation>TCP-Abweichung [mm]</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Time [s]</source>
        <translation>Zeit [s]</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Actuator %1 desired</source>
        <translation>Aktor %1 Soll</translation>
    </message>
    <message>
        <location filename="../ui/charts/chart_metrics.cpp" line="-23"/>
        <location filename="../ui/charts/chart_plot_tab.cpp" line="+1"/>
        <source>Actuator %1</source>
        <translation>Aktor %1</translation>
    </message>
    <message>
        <location filename="../ui/charts/chart_plot_tab.cpp" line="+2"/>
        <source>Desired</source>
        <comment>legend: the dashed set points</comment>
        <translation>Soll</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Actual</source>
        <comment>legend: the solid measured lines</comment>
        <translation>Ist</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Metrics</source>
        <translation>Kennwerte</translation>
    </message>
    <message>
        <location filename="../ui/charts/chart_metrics.cpp" line="-8"/>
        <source>Mean error
[mm]</source>
        <translation>Mittlere Abweichung
[mm]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Mean |error|
[mm]</source>
        <translation>Mittlere |Abweichung|
[mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS error
[mm]</source>
        <translation>RMS-Abweichung
[mm]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Max |error|
[mm]</source>
        <translation>Max. |Abweichung|
[mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mean |rate error|
[mm/s]</source>
        <translation>Mittlere |Geschw.-Abweichung|
[mm/s]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Max |rate error|
[mm/s]</source>
        <translation>Max. |Geschw.-Abweichung|
[mm/s]</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Mean of desired − actual length, signed: the figure the paper reports</source>
        <translation>Mittelwert von Soll- minus Istlänge, vorzeichenbehaftet: der Wert, den die Veröffentlichung angibt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>All actuators</source>
        <translation>Alle Aktoren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max tool-tip error [mm]</source>
        <translation>Max. TCP-Abweichung [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mean tool-tip error [mm]</source>
        <translation>Mittlere TCP-Abweichung [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cycle time [s]</source>
        <translation>Zykluszeit [s]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time until stopped [s]</source>
        <comment>metrics of a run ended by Stop or an alarm</comment>
        <translation>Laufzeit bis zum Stopp [s]</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max voltage [V]</source>
        <translation>Max. Spannung [V]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Control samples</source>
        <translation>Regeltakte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max FK iterations</source>
        <translation>Max. Iterationen der Vorwärtskinematik</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Length error = desired − actual. The mean error is signed, as the paper reports it; the other columns are magnitudes.</source>
        <translation>Längenabweichung = Soll − Ist. Die mittlere Abweichung ist vorzeichenbehaftet, wie in der Veröffentlichung angegeben; die übrigen Spalten sind Beträge.</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/charts/chart_toolbar.cpp" line="+12"/>
        <source>%Ln sample(s) · %1 s</source>
        <comment>chart status</comment>
        <translation>
            <numerusform>%Ln Messwert · %1 s</numerusform>
            <numerusform>%Ln Messwerte · %1 s</numerusform>
        </translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Export chart as PNG</source>
        <translation>Diagramm als PNG exportieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export PNG</source>
        <translation>PNG exportieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not write %1.</source>
        <translation>%1 konnte nicht geschrieben werden.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Export run as CSV</source>
        <translation>Lauf als CSV exportieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export CSV</source>
        <translation>CSV exportieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not write %1: %2</source>
        <translation>%1 konnte nicht geschrieben werden: %2</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::DiagnosticsModel</name>
    <message>
        <location filename="../ui/diagnostics/diagnostics_model.cpp" line="+180"/>
        <source>Line %1 of %2 (a subroutine file of the program; double-click to see it)</source>
        <translation>Zeile %1 von %2 (eine Unterprogrammdatei des Programms; Doppelklick zeigt sie)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>error</source>
        <comment>diagnostic severity</comment>
        <translation>Fehler</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>warning</source>
        <comment>diagnostic severity</comment>
        <translation>Warnung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>note</source>
        <comment>diagnostic severity</comment>
        <translation>Hinweis</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Severity</source>
        <translation>Schweregrad</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Line</source>
        <comment>table header: program line number</comment>
        <translation>Zeile</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Col</source>
        <comment>table header, short for column: position in the program line</comment>
        <translation>Sp.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Code</source>
        <comment>table header: the diagnostic&apos;s stable code, e.g. stroke.max</comment>
        <translation>Code</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Message</source>
        <translation>Meldung</translation>
    </message>
    <message>
        <location line="-141"/>
        <source>Line %1 is out of reach where the program sits now. Let Program ▸ Place on the Machine find a work offset where it fits, or set one with Machine ▸ Work Offsets.</source>
        <translation>Zeile %1 liegt an der jetzigen Stelle des Programms außerhalb der Reichweite. Lassen Sie mit Programm ▸ Auf der Maschine platzieren eine Nullpunktverschiebung suchen, bei der es passt, oder legen Sie eine mit Maschine ▸ Nullpunktverschiebungen fest.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Line %1 is too fast for actuator %2. Lower the feed F on that line, or turn off Program ▸ Strict Rate Check so that the machine slows down there by itself.</source>
        <translation>Zeile %1 ist für Aktor %2 zu schnell. Senken Sie den Vorschub F in dieser Zeile, oder schalten Sie Programm ▸ Strenge Geschwindigkeitsprüfung aus, damit die Maschine dort von selbst langsamer fährt.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Line %1 runs slower than programmed: actuator %2 cannot go faster. Nothing to fix; lower F there if the time estimate should match the program.</source>
        <translation>Zeile %1 läuft langsamer als programmiert: Aktor %2 kann nicht schneller. Kein Fehler; senken Sie dort F, wenn die Zeitschätzung zum Programm passen soll.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Line %1 runs slower than programmed: the machine&apos;s speed limits cap it. Nothing to fix; lower F there if the time estimate should match the program.</source>
        <translation>Zeile %1 läuft langsamer als programmiert: Die Geschwindigkeitsgrenzen der Maschine bremsen sie. Kein Fehler; senken Sie dort F, wenn die Zeitschätzung zum Programm passen soll.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>At line %1 the platform would come too close to a pose where it goes soft or the legs touch. Move the program (Program ▸ Place on the Machine, or a work offset) or tilt the tool less (A, B) there.</source>
        <translation>In Zeile %1 käme die Plattform einer Stellung zu nahe, in der sie nachgiebig wird oder sich Beine berühren. Verschieben Sie das Programm (Programm ▸ Auf der Maschine platzieren oder eine Nullpunktverschiebung) oder neigen Sie das Werkzeug dort weniger (A, B).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Correct the G-code at line %1 (double-click the row to go there).</source>
        <translation>Korrigieren Sie den G-Code in Zeile %1 (ein Doppelklick auf den Eintrag springt dorthin).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Correct the program file and open it again.</source>
        <translation>Korrigieren Sie die Programmdatei und öffnen Sie sie erneut.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::DiagnosticsPanel</name>
    <message>
        <location filename="../ui/diagnostics/diagnostics_panel.cpp" line="+91"/>
        <source>Show or hide notes</source>
        <translation>Hinweise ein- oder ausblenden</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Show or hide warnings</source>
        <translation>Warnungen ein- oder ausblenden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show or hide errors</source>
        <translation>Fehler ein- oder ausblenden</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Filter by code or message</source>
        <translation>Filter (Code, Meldung)</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>No program loaded.</source>
        <translation>Kein Programm geladen.</translation>
    </message>
    <message numerus="yes">
        <location line="-25"/>
        <source>%n note(s)</source>
        <translation>
            <numerusform>%n Hinweis</numerusform>
            <numerusform>%n Hinweise</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+9"/>
        <source>%1 of %n warning(s) shown</source>
        <comment>%1 listed of %n found</comment>
        <translation>
            <numerusform>%1 von %n Warnung angezeigt</numerusform>
            <numerusform>%1 von %n Warnungen angezeigt</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <location line="+26"/>
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n Warnung</numerusform>
            <numerusform>%n Warnungen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="-23"/>
        <source>%1 of %n error(s) shown</source>
        <comment>%1 listed of %n found</comment>
        <translation>
            <numerusform>%1 von %n Fehler angezeigt</numerusform>
            <numerusform>%1 von %n Fehlern angezeigt</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <location line="+21"/>
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n Fehler</numerusform>
            <numerusform>%n Fehler</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&lt;b style=&apos;color:#2a8a3a&apos;&gt;Valid&lt;/b&gt; on this machine</source>
        <translation>&lt;b style=&apos;color:#2a8a3a&apos;&gt;Gültig&lt;/b&gt; auf dieser Maschine</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b style=&apos;color:#2a8a3a&apos;&gt;Valid&lt;/b&gt; on this machine, %1</source>
        <comment>%1 = warnings</comment>
        <translation>&lt;b style=&apos;color:#2a8a3a&apos;&gt;Gültig&lt;/b&gt; auf dieser Maschine, %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&lt;b style=&apos;color:#c03030&apos;&gt;Not valid&lt;/b&gt;: %1</source>
        <comment>%1 = errors</comment>
        <translation>&lt;b style=&apos;color:#c03030&apos;&gt;Ungültig&lt;/b&gt;: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b style=&apos;color:#c03030&apos;&gt;Not valid&lt;/b&gt;: %1, %2</source>
        <comment>%1 = errors, %2 = warnings</comment>
        <translation>&lt;b style=&apos;color:#c03030&apos;&gt;Ungültig&lt;/b&gt;: %1, %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cycle time &lt;b&gt;%1&lt;/b&gt;, path %2 mm, %3, %4</source>
        <comment>%3 = lines, %4 = moves</comment>
        <translation>Zykluszeit &lt;b&gt;%1&lt;/b&gt;, Bahnlänge %2 mm, %3, %4</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>%n line(s)</source>
        <comment>program lines</comment>
        <translation>
            <numerusform>%n Zeile</numerusform>
            <numerusform>%n Zeilen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n move(s)</source>
        <comment>motion blocks</comment>
        <translation>
            <numerusform>%n Bewegung</numerusform>
            <numerusform>%n Bewegungen</numerusform>
        </translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Smallest stroke margin: %1 mm (actuator %2, line %3)</source>
        <translation>Kleinste Hubreserve: %1 mm (Aktor %2, Zeile %3)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Smallest joint angle margin: %1°</source>
        <translation>Kleinste Gelenkwinkelreserve: %1°</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Speed bound by: %1</source>
        <translation>Geschwindigkeit begrenzt durch: %1</translation>
    </message>
    <message>
        <location line="-72"/>
        <source>The tool tip moves within X %1…%2  Y %3…%4  Z %5…%6 mm</source>
        <translation>Die Werkzeugspitze bewegt sich in X %1…%2  Y %3…%4  Z %5…%6 mm</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Actuator</source>
        <translation>Aktor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>shortest [mm]</source>
        <translation>kürzeste [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>longest [mm]</source>
        <translation>längste [mm]</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Stiffness: condition number up to %1 (1 is ideal; the larger, the closer the platform comes to a pose where it goes soft)</source>
        <translation>Steifigkeit: Konditionszahl bis %1 (1 ist ideal; je größer, desto näher kommt die Plattform einer Stellung, in der sie nachgiebig wird)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Closest two legs come to each other: %1 mm (surface to surface)</source>
        <translation>Kleinster Abstand zweier Beine: %1 mm (Oberfläche zu Oberfläche)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>What to do:</source>
        <translation>Was zu tun ist:</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::DroPanel</name>
    <message>
        <location filename="../ui/dro_panel.cpp" line="+245"/>
        <source>Tool (machine coordinates)</source>
        <translation>Werkzeug (Maschinenkoordinaten)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Commanded</source>
        <comment>read-out column: commanded position</comment>
        <translation>Soll</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Actual</source>
        <comment>read-out column: actual (measured) position</comment>
        <translation>Ist</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Actuators</source>
        <translation>Aktoren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stroke</source>
        <comment>actuator travel range, shown as a bar</comment>
        <translation>Hub</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length [mm]</source>
        <translation>Länge [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rate [mm/s]</source>
        <comment>actuator speed</comment>
        <translation>Geschw. [mm/s]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Program</source>
        <comment>read-out group: the running program</comment>
        <translation>Programm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Line</source>
        <comment>program line being executed</comment>
        <translation>Zeile</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Elapsed</source>
        <comment>time since Cycle Start</comment>
        <translation>Verstrichen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remaining</source>
        <comment>time left in the program</comment>
        <translation>Restzeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Feed override</source>
        <comment>the feed in use, in percent of the programmed</comment>
        <translation>Vorschub-Override</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Idle</source>
        <comment>machine state before the first status</comment>
        <translation>Bereit</translation>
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
        <translation>Werkzeug (Werkstückkoordinaten)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Work</source>
        <comment>read-out toggle: work (program) coordinates</comment>
        <translation>Werkstück</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the position in work coordinates: from program zero of the active coordinate system (G54 ... G59.3, G92)</source>
        <translation>Position in Werkstückkoordinaten zeigen: vom Programmnullpunkt des aktiven Koordinatensystems aus (G54 ... G59.3, G92)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Machine</source>
        <comment>read-out toggle: machine coordinates</comment>
        <translation>Maschine</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the position in machine coordinates</source>
        <translation>Position in Maschinenkoordinaten zeigen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The coordinate system in effect (Machine ▸ Work Offsets…)</source>
        <translation>Das aktive Koordinatensystem (Maschine ▸ Nullpunktverschiebungen…)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>To go</source>
        <comment>read-out column: distance to go of the current move</comment>
        <translation>Restweg</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Distance to go: what is left of the move executing, per axis</source>
        <translation>Restweg: was von der laufenden Bewegung je Achse noch bleibt</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::HelpDialog</name>
    <message>
        <location filename="../ui/help/help_dialog.cpp" line="+71"/>
        <source>Drilling cycle with chip breaking</source>
        <translation>Bohrzyklus mit Spanbruch</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Left-hand tapping cycle with dwell</source>
        <translation>Linksgewindebohrzyklus mit Verweilzeit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Drilling cycle</source>
        <translation>Bohrzyklus</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Drilling cycle with dwell</source>
        <translation>Bohrzyklus mit Verweilzeit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Peck drilling cycle</source>
        <translation>Tieflochbohrzyklus mit Entspanen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Right-hand tapping cycle with dwell</source>
        <translation>Rechtsgewindebohrzyklus mit Verweilzeit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Boring cycle, feed out</source>
        <translation>Ausdrehzyklus, Rückzug im Vorschub</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Boring cycle, spindle stop, rapid out</source>
        <translation>Ausdrehzyklus, Spindelhalt, Rückzug im Eilgang</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Back boring cycle</source>
        <translation>Rückwärts-Ausdrehzyklus</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Boring cycle with dwell, feed out</source>
        <translation>Ausdrehzyklus mit Verweilzeit, Rückzug im Vorschub</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Canned cycle</source>
        <translation>Festzyklus</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Rapid move</source>
        <translation>Eilgangbewegung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Linear move at feed</source>
        <translation>Linearbewegung im Vorschub</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Arc or helix, clockwise</source>
        <translation>Kreisbogen oder Helix im Uhrzeigersinn</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Arc or helix, counter-clockwise</source>
        <translation>Kreisbogen oder Helix gegen den Uhrzeigersinn</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel the canned cycle (no motion mode)</source>
        <translation>Festzyklus aufheben (keine Bewegungsart)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Spline (cubic, quadratic or NURBS)</source>
        <translation>Spline (kubisch, quadratisch oder NURBS)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Other motion</source>
        <translation>Andere Bewegung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Straight probe (the simulated probe never trips)</source>
        <translation>Gerade Antastbewegung (der simulierte Taster löst nie aus)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Select the arc plane (XY, ZX, YZ)</source>
        <translation>Kreisebene wählen (XY, ZX, YZ)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Select a UV, UW or VW plane (no arcs)</source>
        <translation>UV-, UW- oder VW-Ebene wählen (keine Kreisbögen)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Inch units</source>
        <translation>Einheit Zoll</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Millimetre units</source>
        <translation>Einheit Millimeter</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Incremental distance mode</source>
        <translation>Kettenmaß (inkrementell)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Absolute distance mode</source>
        <translation>Absolutmaß</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Absolute arc centres (I J K)</source>
        <translation>Kreismittelpunkte absolut (I J K)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Incremental arc centres (I J K)</source>
        <translation>Kreismittelpunkte inkrementell (I J K)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Inverse-time feed mode</source>
        <translation>Vorschub als inverse Zeit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Units-per-minute feed mode</source>
        <translation>Vorschub in Einheiten pro Minute</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Feed per revolution</source>
        <translation>Vorschub pro Umdrehung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cutter compensation off</source>
        <translation>Werkzeugradiuskorrektur aus</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cutter radius compensation (left or right)</source>
        <translation>Werkzeugradiuskorrektur (links oder rechts)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tool length offset from the tool table</source>
        <translation>Werkzeuglängenkorrektur aus der Werkzeugtabelle</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tool length offset as written</source>
        <translation>Werkzeuglängenkorrektur wie angegeben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Add another tool&apos;s length offset</source>
        <translation>Längenkorrektur eines anderen Werkzeugs addieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel the tool length offset</source>
        <translation>Werkzeuglängenkorrektur aufheben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Select work coordinate system %1</source>
        <translation>Werkstückkoordinatensystem %1 wählen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Path control mode (exact path, exact stop, blending)</source>
        <translation>Bahnsteuerung (genaue Bahn, Genauhalt, Überschleifen)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Canned cycle return to the R plane</source>
        <translation>Festzyklus: Rückzug auf die R-Ebene</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Canned cycle return to the start level</source>
        <translation>Festzyklus: Rückzug auf die Ausgangshöhe</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Dwell for P seconds</source>
        <translation>P Sekunden verweilen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Set a work offset or tool table entry (L2, L20, …)</source>
        <translation>Nullpunktverschiebung oder Werkzeugtabelleneintrag setzen (L2, L20, …)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Go to a stored position (%1)</source>
        <translation>Gespeicherte Position anfahren (%1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Store the current position</source>
        <translation>Aktuelle Position speichern</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move in machine coordinates (this line)</source>
        <translation>In Maschinenkoordinaten verfahren (diese Zeile)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Local coordinate offset</source>
        <translation>Lokale Koordinatenverschiebung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Coordinate system offset (the current point gets the values)</source>
        <translation>Koordinatenverschiebung (der aktuelle Punkt erhält die Werte)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reset the G92 offset</source>
        <translation>G92-Verschiebung zurücksetzen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Suspend the G92 offset</source>
        <translation>G92-Verschiebung aussetzen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Restore the G92 offset</source>
        <translation>G92-Verschiebung wiederherstellen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Optional program stop</source>
        <translation>Wahlweiser Programmhalt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Program pause</source>
        <translation>Programmhalt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Program end</source>
        <translation>Programmende</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Spindle clockwise, counter-clockwise or stop</source>
        <translation>Spindel im Uhrzeigersinn, gegen den Uhrzeigersinn oder Halt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tool change</source>
        <translation>Werkzeugwechsel</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Set the tool in the spindle (no change)</source>
        <translation>Werkzeug in der Spindel setzen (ohne Wechsel)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save the modal state</source>
        <translation>Modalen Zustand speichern</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Invalidate the saved modal state</source>
        <translation>Gespeicherten modalen Zustand ungültig machen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Restore the saved modal state</source>
        <translation>Gespeicherten modalen Zustand wiederherstellen</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Coolant (no effect on the path)</source>
        <translation>Kühlmittel (ohne Einfluss auf die Bahn)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Override switches (no effect on the path)</source>
        <translation>Override-Schalter (ohne Einfluss auf die Bahn)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Spindle speed in RPM</source>
        <translation>Spindeldrehzahl in 1/min</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Accepted</source>
        <translation>Angenommen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Not supported (an error at the code)</source>
        <translation>Nicht unterstützt (ein Fehler am Code)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>M-codes</source>
        <translation>M-Codes</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Non-modal (group 0)</source>
        <translation>Nicht modal (Gruppe 0)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Motion and canned cycles (group 1)</source>
        <translation>Bewegung und Festzyklen (Gruppe 1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Plane (group 2)</source>
        <translation>Ebene (Gruppe 2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Distance mode (group 3)</source>
        <translation>Maßangabe (Gruppe 3)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Arc distance mode (group 4)</source>
        <translation>Maßangabe der Kreismittelpunkte (Gruppe 4)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Feed mode (group 5)</source>
        <translation>Vorschubart (Gruppe 5)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Units (group 6)</source>
        <translation>Einheiten (Gruppe 6)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cutter compensation (group 7)</source>
        <translation>Werkzeugradiuskorrektur (Gruppe 7)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tool length offset (group 8)</source>
        <translation>Werkzeuglängenkorrektur (Gruppe 8)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Canned cycle return (group 10)</source>
        <translation>Rückzug der Festzyklen (Gruppe 10)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Coordinate system (group 12)</source>
        <translation>Koordinatensystem (Gruppe 12)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Path control (group 13)</source>
        <translation>Bahnsteuerung (Gruppe 13)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Spindle speed mode (group 14)</source>
        <translation>Spindeldrehzahlart (Gruppe 14)</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+81"/>
        <source>Other</source>
        <translation>Sonstige</translation>
    </message>
    <message>
        <location line="-30"/>
        <source>HexaMill Help</source>
        <translation>HexaMill-Hilfe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>User Guide</source>
        <translation>Benutzerhandbuch</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+33"/>
        <source>Keyboard Shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <location line="-32"/>
        <location line="+48"/>
        <source>Supported G-codes</source>
        <translation>Unterstützte G-Codes</translation>
    </message>
    <message>
        <location line="-38"/>
        <source>The user guide is missing from this build.</source>
        <translation>Das Benutzerhandbuch fehlt in diesem Build.</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Menu</source>
        <translation>Menü</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Command</source>
        <translation>Befehl</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Keys</source>
        <translation>Tasten</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>The codes HexaMill&apos;s interpreter knows, read from its code table. The dialect is LinuxCNC&apos;s.</source>
        <translation>Die Codes, die der Interpreter von HexaMill kennt, aus seiner Codetabelle gelesen. Der Dialekt ist der von LinuxCNC.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::JogPanel</name>
    <message>
        <location filename="../ui/jog_panel.cpp" line="+43"/>
        <source>Continuous</source>
        <comment>jog mode</comment>
        <translation>Kontinuierlich</translation>
    </message>
    <message>
        <location line="+87"/>
        <source>X Y Z step</source>
        <comment>jog increment of the linear axes</comment>
        <translation>Schrittmaß X Y Z</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A B C step</source>
        <comment>jog increment of the rotary axes</comment>
        <translation>Schrittmaß A B C</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Jog speed</source>
        <translation>Tippvorschub</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Home all</source>
        <translation>Alle referenzieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+67"/>
        <source>Move every axis to the machine&apos;s home position (Ctrl+Home)</source>
        <translation>Alle Achsen in die Grundstellung der Maschine fahren (Strg+Pos1)</translation>
    </message>
    <message>
        <location line="-65"/>
        <source>Keys (when the editor and the MDI line do not have the focus): ←/→ X, ↓/↑ Y, PgDn/PgUp Z, [ ] A, ; &apos; B, , . C; I step, C continuous, Ctrl+Home Home all.</source>
        <translation>Tasten (wenn weder der Editor noch die MDI-Zeile den Fokus hat): ←/→ X, ↓/↑ Y, Bild↓/Bild↑ Z, [ ] A, ; &apos; B, , . C; I Schrittmaß, C kontinuierlich, Strg+Pos1 alle referenzieren.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Jog %1 %2: held for continuous, one step per press otherwise</source>
        <translation>%1 %2 tippen: gedrückt halten für kontinuierliches Verfahren, sonst ein Schrittmaß je Druck</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>positive</source>
        <comment>jog direction</comment>
        <translation>positiv</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>negative</source>
        <comment>jog direction</comment>
        <translation>negativ</translation>
    </message>
    <message>
        <location line="+86"/>
        <source>Homed</source>
        <translation>Referenziert</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>&lt;b style=&apos;color:#b07000&apos;&gt;NOT HOMED&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#b07000&apos;&gt;NICHT REFERENZIERT&lt;/b&gt;</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::LargeProgramView</name>
    <message>
        <location filename="../ui/editor/large_program_view.cpp" line="+63"/>
        <source>Cannot open %1: %2</source>
        <translation>%1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 is too large to show.</source>
        <translation>%1 ist zu groß für die Anzeige.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Reading %1 failed: %2</source>
        <translation>Lesen von %1 fehlgeschlagen: %2</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::Limit</name>
    <message>
        <location filename="../ui/diagnostics/diagnostics_panel.cpp" line="+34"/>
        <source>rapid rate</source>
        <comment>speed bound by: G0</comment>
        <translation>Eilganggeschwindigkeit</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>maximum feed</source>
        <comment>speed bound by: the machine&apos;s maximum feed</comment>
        <translation>Maximalvorschub</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>F (actuator limits ignored)</source>
        <comment>speed bound by: the programmed feed, strict mode off</comment>
        <translation>F (Aktorgrenzen ignoriert)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>none</source>
        <comment>speed bound by: nothing</comment>
        <translation>keine</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>actuator %1 speed</source>
        <comment>speed bound by: an actuator&apos;s velocity limit</comment>
        <translation>Geschwindigkeit Aktor %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>actuator %1 acceleration</source>
        <comment>speed bound by: an actuator&apos;s acceleration limit</comment>
        <translation>Beschleunigung Aktor %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>actuator %1 jerk</source>
        <comment>speed bound by: an actuator&apos;s jerk limit</comment>
        <translation>Ruck Aktor %1</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::LinuxcncBackend</name>
    <message>
        <location filename="../ui/linuxcnc_backend.cpp" line="+41"/>
        <source>the link to LinuxCNC dropped: %1</source>
        <translation>die Verbindung zu LinuxCNC ist abgebrochen: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>LinuxCNC disconnected: %1</source>
        <translation>LinuxCNC getrennt: %1</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>disconnected from LinuxCNC</source>
        <translation>von LinuxCNC getrennt</translation>
    </message>
    <message>
        <location line="+25"/>
        <location line="+330"/>
        <source>LinuxCNC refused &apos;set %1&apos;: %2</source>
        <translation>LinuxCNC hat „set %1“ abgelehnt: %2</translation>
    </message>
    <message>
        <location line="-315"/>
        <location line="+8"/>
        <source>HexaMill refuses to run on LinuxCNC: %1</source>
        <translation>HexaMill verweigert den Lauf auf LinuxCNC: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>LinuxCNC is not ready: connect and home it first</source>
        <translation>LinuxCNC ist nicht bereit: zuerst verbinden und referenzieren</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>linuxcncrsh&apos;s &apos;set open&apos; takes a path without spaces: %1</source>
        <translation>„set open“ von linuxcncrsh nimmt nur Pfade ohne Leerzeichen: %1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>LinuxCNC opened &apos;%1&apos;, not %2</source>
        <translation>LinuxCNC hat „%1“ geöffnet, nicht %2</translation>
    </message>
    <message>
        <location line="+100"/>
        <source>Set the same offsets in Machine ▸ Work Offsets, or in LinuxCNC.</source>
        <translation>Stellen Sie dieselben Nullpunktverschiebungen in Maschine ▸ Nullpunktverschiebungen oder in LinuxCNC ein.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>LinuxCNC&apos;s active coordinate system is %1, HexaMill validated in %2. Select %2 on LinuxCNC (MDI %2) or the program&apos;s system in HexaMill.</source>
        <translation>Das aktive Koordinatensystem von LinuxCNC ist %1, HexaMill hat in %2 geprüft. Wählen Sie %2 in LinuxCNC (MDI %2) oder das System des Programms in HexaMill.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>LinuxCNC has a tool length offset in effect (G43), HexaMill validated without one (G49). Send G49 on LinuxCNC, or G43 in HexaMill&apos;s MDI.</source>
        <translation>In LinuxCNC ist eine Werkzeuglängenkorrektur aktiv (G43), HexaMill hat ohne geprüft (G49). Senden Sie G49 an LinuxCNC oder G43 im MDI von HexaMill.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>HexaMill validated with a tool length offset of %1 mm (G43), LinuxCNC has none (G49). Send G43 on LinuxCNC, or G49 in HexaMill&apos;s MDI.</source>
        <translation>HexaMill hat mit einer Werkzeuglängenkorrektur von %1 mm geprüft (G43), LinuxCNC hat keine (G49). Senden Sie G43 an LinuxCNC oder G49 im MDI von HexaMill.</translation>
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
        <translation>Der %1-Nullpunkt von LinuxCNC in %2 ist %3 %4, HexaMill hat mit %5 %4 geprüft (der Ursprung von %1 plus G92/G52). %6</translation>
    </message>
    <message>
        <location line="+112"/>
        <source>LinuxCNC is not connected.</source>
        <translation>LinuxCNC ist nicht verbunden.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>LinuxCNC&apos;s configuration does not match the machine file.</source>
        <translation>Die Konfiguration von LinuxCNC passt nicht zur Maschinendatei.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>LinuxCNC is not homed: press Home all first.</source>
        <translation>LinuxCNC ist nicht referenziert: bitte zuerst „Alle referenzieren“.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>LinuxCNC is in E-stop: Machine ▸ LinuxCNC: Estop Reset and Machine On.</source>
        <translation>LinuxCNC ist im Not-Aus: Maschine ▸ LinuxCNC: Not-Aus quittieren und Maschine ein.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>LinuxCNC&apos;s machine is off: Machine ▸ LinuxCNC: Estop Reset and Machine On.</source>
        <translation>Die Maschine von LinuxCNC ist aus: Maschine ▸ LinuxCNC: Not-Aus quittieren und Maschine ein.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>LinuxCNC is still running the last manual command.</source>
        <translation>LinuxCNC führt noch den letzten Handbefehl aus.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Not while a program runs or is held on LinuxCNC.</source>
        <translation>Nicht, solange auf LinuxCNC ein Programm läuft oder angehalten ist.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>One line at a time.</source>
        <translation>Eine Zeile nach der anderen.</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>the link to LinuxCNC dropped</source>
        <translation>die Verbindung zu LinuxCNC ist abgebrochen</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>No such jog.</source>
        <translation>Diese Tippbewegung gibt es nicht.</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>LinuxCNC stopped %1 from the target</source>
        <translation>LinuxCNC hielt %1 vor dem Ziel an</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>LinuxCNC is not connected</source>
        <translation>LinuxCNC ist nicht verbunden</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::LinuxcncDialog</name>
    <message>
        <location filename="../ui/settings/linuxcnc_dialog.cpp" line="+41"/>
        <source>Remember the passwords in the system keyring</source>
        <translation>Passwörter im Schlüsselbund des Systems speichern</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Connect to LinuxCNC</source>
        <translation>Mit LinuxCNC verbinden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>(LinuxCNC sees the same paths)</source>
        <translation>(LinuxCNC sieht dieselben Pfade)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the same folder as LinuxCNC sees it</source>
        <translation>derselbe Ordner, wie LinuxCNC ihn sieht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Local folder</source>
        <translation>Lokaler Ordner</translation>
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
        <translation>&amp;Verbindungspasswort:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Enable password:</source>
        <translation>&amp;Freigabepasswort:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Local folder:</source>
        <translation>&amp;Lokaler Ordner:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>LinuxCNC &amp;sees it as:</source>
        <translation>LinuxCNC &amp;sieht ihn als:</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>This HexaMill was built without a keyring: the passwords are not stored; type them each time.</source>
        <translation>Dieses HexaMill wurde ohne Schlüsselbund gebaut: Die Passwörter werden nicht gespeichert; bitte jedes Mal eingeben.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>C&amp;onnect</source>
        <translation>Verb&amp;inden</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>linuxcncrsh, LinuxCNC&apos;s text protocol on TCP (DISPLAY = linuxcncrsh in its INI, or linuxcncrsh started beside it).</source>
        <translation>linuxcncrsh, das Textprotokoll von LinuxCNC über TCP (DISPLAY = linuxcncrsh in seiner INI, oder linuxcncrsh daneben gestartet).</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>%1 is not this computer: linuxcncrsh sends its passwords in clear text, so anyone on the network between can read them.</source>
        <translation>%1 ist nicht dieser Rechner: linuxcncrsh sendet seine Passwörter im Klartext, jeder im Netz dazwischen kann sie lesen.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::MachineDialog</name>
    <message>
        <location filename="../ui/settings/machine_dialog.cpp" line="+252"/>
        <source>Fidelity</source>
        <comment>tab: sensor, friction, backlash, load</comment>
        <translation>Modelltreue</translation>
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
        <translation>realistisch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Set all fields below to the profile</source>
        <translation>Alle Felder unten auf das Profil setzen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Profile</source>
        <translation>Profil</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Potentiometer and ADC</source>
        <translation>Potentiometer und ADU</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Span on the ADC (0: the stroke)</source>
        <translation>Messbereich am ADU (0: der Hub)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Noise in ADC steps</source>
        <translation>Rauschen in ADU-Stufen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Anti-alias filter (0: none)</source>
        <translation>Anti-Aliasing-Filter (0: keiner)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rate filter (0: none)</source>
        <translation>Geschwindigkeitsfilter (0: keiner)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Drive train</source>
        <translation>Antriebsstrang</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Breakaway friction (0: none)</source>
        <translation>Losbrechreibung (0: keine)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stribeck speed</source>
        <translation>Stribeck-Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Screw viscous friction</source>
        <translation>Viskose Reibung des Gewindetriebs</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Nut backlash</source>
        <translation>Umkehrspiel der Mutter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Backlash compensation</source>
        <translation>Umkehrspielkompensation</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Current limit (0: none)</source>
        <translation>Strombegrenzung (0: keine)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Load: weight and cutting force</source>
        <translation>Last: Gewicht und Schnittkraft</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Platform and spindle mass</source>
        <translation>Masse von Plattform und Spindel</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Gravity</source>
        <translation>Schwerebeschleunigung</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Centre of mass (platform frame)</source>
        <translation>Schwerpunkt (Plattformsystem)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Constant cutting force</source>
        <translation>Konstante Schnittkraft</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Specific cutting force k_c (0: constant)</source>
        <translation>Spezifische Schnittkraft k_c (0: konstant)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Feed per tooth</source>
        <translation>Vorschub pro Zahn</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Depth of cut</source>
        <translation>Schnitttiefe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Width of cut</source>
        <translation>Schnittbreite</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tool diameter</source>
        <translation>Werkzeugdurchmesser</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Teeth</source>
        <translation>Zähne</translation>
    </message>
    <message>
        <location line="-259"/>
        <location line="+385"/>
        <source>Machine settings</source>
        <translation>Maschineneinstellungen</translation>
    </message>
    <message>
        <location line="-383"/>
        <source>Geometry</source>
        <translation>Geometrie</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Name</source>
        <comment>name of the machine</comment>
        <translation>Name</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Base joints (universal, in the base frame)</source>
        <translation>Basisgelenke (Kardangelenke, im Basiskoordinatensystem)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Platform joints (spherical, in the platform frame)</source>
        <translation>Plattformgelenke (Kugelgelenke, im Plattformkoordinatensystem)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Radius</source>
        <translation>Radius</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Height z</source>
        <comment>z of the joint circle</comment>
        <translation>Höhe z</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Angle %1</source>
        <translation>Winkel %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>This machine gives the joints as explicit points; edit them in the machine file.</source>
        <translation>Diese Maschine gibt die Gelenke als explizite Punkte an; bearbeiten Sie sie in der Maschinendatei.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Offsets and home</source>
        <translation>Versätze und Grundstellung</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Machine offset M (base origin)</source>
        <translation>Maschinenversatz M (Basisursprung)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tool offset C (tip to platform)</source>
        <translation>Werkzeugkorrektur C (Spitze bis Plattform)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Home position</source>
        <translation>Position der Grundstellung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Home orientation A B C</source>
        <translation>Orientierung der Grundstellung A B C</translation>
    </message>
    <message>
        <location line="-70"/>
        <source>Actuators</source>
        <comment>tab</comment>
        <translation>Aktoren</translation>
    </message>
    <message>
        <location line="+92"/>
        <source>Stroke and limits (all six actuators)</source>
        <translation>Hub und Grenzwerte (alle sechs Aktoren)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Shortest length</source>
        <translation>Kleinste Länge</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Longest length</source>
        <translation>Größte Länge</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max speed</source>
        <translation>Max. Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max acceleration</source>
        <translation>Max. Beschleunigung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max jerk</source>
        <translation>Max. Ruck</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Derive limits from the drive</source>
        <translation>Grenzwerte aus dem Antrieb ableiten</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>DC motor (paper, Equation 17) and ball screw</source>
        <translation>Gleichstrommotor (Veröffentlichung, Gleichung 17) und Kugelgewindetrieb</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Armature resistance R_a</source>
        <translation>Ankerwiderstand R_a</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Armature inductance L_a</source>
        <translation>Ankerinduktivität L_a</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Viscous friction B_m</source>
        <translation>Viskose Reibung B_m</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Rotor inertia J_m</source>
        <translation>Trägheitsmoment des Rotors J_m</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Torque constant K_t</source>
        <translation>Drehmomentkonstante K_t</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Back-EMF constant K_v</source>
        <translation>Gegen-EMK-Konstante K_v</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Screw lead r_bs</source>
        <translation>Steigung des Gewindetriebs r_bs</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Supply voltage</source>
        <translation>Versorgungsspannung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Dry friction</source>
        <translation>Coulomb-Reibung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Load torque</source>
        <translation>Lastmoment</translation>
    </message>
    <message>
        <location line="-132"/>
        <source>Control</source>
        <comment>tab: controller and sensor</comment>
        <translation>Regelung</translation>
    </message>
    <message>
        <location line="+140"/>
        <source>Cascade PI per actuator</source>
        <translation>PI-Kaskadenregelung je Aktor</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Control period</source>
        <translation>Regeltakt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Plant steps per period</source>
        <translation>Streckenschritte je Regeltakt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length loop Kp</source>
        <translation>Längenregler Kp</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Length loop Ki</source>
        <translation>Längenregler Ki</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rate loop Kp</source>
        <translation>Geschwindigkeitsregler Kp</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rate loop Ki</source>
        <translation>Geschwindigkeitsregler Ki</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Feed forward the planned rate</source>
        <translation>Geplante Geschwindigkeit vorsteuern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Feed forward the drive&apos;s model voltage</source>
        <translation>Modellspannung des Antriebs vorsteuern</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Following-error limit</source>
        <translation>Schleppfehlergrenze</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tune the gains for this drive</source>
        <translation>Regler auslegen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cascade design: the fastest loops with a gain margin of 2, damping 0.5 and at most 10 % overshoot</source>
        <translation>Kaskadenentwurf: die schnellsten Regelkreise mit Amplitudenreserve 2, Dämpfung 0,5 und höchstens 10 % Überschwingen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Linear potentiometer</source>
        <translation>Linearpotentiometer</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Offset</source>
        <comment>sensor zero offset</comment>
        <translation>Sensor-Offset</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Gain error</source>
        <translation>Verstärkungsfehler</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Noise (std. dev.)</source>
        <translation>Rauschen (Standardabw.)</translation>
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
        <translation>ADU-Auflösung</translation>
    </message>
    <message>
        <location line="-176"/>
        <source>Checks</source>
        <comment>tab: validation and planning limits</comment>
        <translation>Prüfungen</translation>
    </message>
    <message>
        <location line="+284"/>
        <source>Validation and planning</source>
        <translation>Prüfung und Bahnplanung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Base joint limit</source>
        <translation>Grenzwinkel Basisgelenk</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Platform joint limit</source>
        <translation>Grenzwinkel Plattformgelenk</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Maximum feed</source>
        <translation>Maximalvorschub</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Default G64 tolerance</source>
        <translation>Standardtoleranz für G64</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Leg diameter</source>
        <translation>Beindurchmesser</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Minimum leg gap</source>
        <translation>Mindestabstand zwischen Beinen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max condition number</source>
        <translation>Max. Konditionszahl</translation>
    </message>
    <message>
        <location line="-295"/>
        <source>Load…</source>
        <translation>Laden…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save As…</source>
        <translation>Speichern unter…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Problems:</source>
        <translation>Probleme:</translation>
    </message>
    <message>
        <location line="+276"/>
        <source>Rapid rate</source>
        <translation>Eilganggeschwindigkeit</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>The file gives per-actuator limits; the values here replace them for all six.</source>
        <translation>Die Datei enthält Grenzwerte je Aktor; die Werte hier ersetzen sie für alle sechs.</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>None: the machine is consistent.</source>
        <translation>Keine: Die Maschine ist konsistent.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The machine cannot be used as it is:

%1</source>
        <translation>Die Maschine kann so nicht verwendet werden:

%1</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+8"/>
        <source>Load machine file</source>
        <translation>Maschinendatei laden</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>Machine files (*.json);;All files (*)</source>
        <translation>Maschinendateien (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 cannot be used:

%2</source>
        <translation>%1 kann nicht verwendet werden:

%2</translation>
    </message>
    <message>
        <location line="+13"/>
        <location line="+5"/>
        <location line="+5"/>
        <source>Save machine file</source>
        <translation>Maschinendatei speichern</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>Fix the machine first:

%1</source>
        <translation>Korrigieren Sie zuerst die Maschine:

%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Machine files (*.json)</source>
        <translation>Maschinendateien (*.json)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Saving failed; nothing was overwritten:

%1</source>
        <translation>Speichern fehlgeschlagen; nichts wurde überschrieben:

%1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>80 % of the no-load speed (%1 mm/s), half the voltage headroom for acceleration, full acceleration in 50 ms.</source>
        <translation>80 % der Leerlaufgeschwindigkeit (%1 mm/s), die halbe Spannungsreserve für die Beschleunigung, volle Beschleunigung in 50 ms.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Tune</source>
        <comment>message box title: tuning the gains</comment>
        <translation>Reglerauslegung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fix the machine first.</source>
        <translation>Korrigieren Sie zuerst die Maschine.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::MachineState</name>
    <message>
        <location filename="../ui/format.cpp" line="+69"/>
        <source>STOPPED</source>
        <comment>the program was ended by Stop</comment>
        <translation>GESTOPPT</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 (paused)</source>
        <comment>machine state while the simulation is paused</comment>
        <translation>%1 (pausiert)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>IDLE</source>
        <translation>BEREIT</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>RUNNING</source>
        <translation>LÄUFT</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>STEPPING</source>
        <comment>single block: running to the end of the block</comment>
        <translation>EINZELSATZ</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>FEED HOLD</source>
        <comment>feed hold: decelerating along the path</comment>
        <translation>VORSCHUBHALT</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>HELD</source>
        <comment>stopped on the path by feed hold, M0 or single block</comment>
        <translation>ANGEHALTEN</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>STOPPING</source>
        <translation>STOPPT</translation>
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
        <translation>BEENDET</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::MachineView3D</name>
    <message>
        <location filename="../ui/view3d/gl_probe.cpp" line="+26"/>
        <source>3D view unavailable: disabled by HEXAMILL_NO_3D=1</source>
        <translation>3D-Ansicht nicht verfügbar: durch HEXAMILL_NO_3D=1 abgeschaltet</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>3D view unavailable: no OpenGL context (running offscreen)</source>
        <translation>3D-Ansicht nicht verfügbar: kein OpenGL-Kontext (Offscreen-Betrieb)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>3D view unavailable: cannot create an OpenGL context</source>
        <translation>3D-Ansicht nicht verfügbar: Es kann kein OpenGL-Kontext erzeugt werden</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>3D view unavailable: the OpenGL context cannot be made current</source>
        <translation>3D-Ansicht nicht verfügbar: Der OpenGL-Kontext kann nicht aktiviert werden</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>3D view unavailable: no GUI application</source>
        <translation>3D-Ansicht nicht verfügbar: keine GUI-Anwendung</translation>
    </message>
    <message>
        <location filename="../ui/view3d/machine_view3d.cpp" line="+221"/>
        <source>Software OpenGL (%1): the tool path is drawn simplified and one pixel thin; while the view moves, coarser and without the workspace.</source>
        <translation>Software-OpenGL (%1): Die Werkzeugbahn wird vereinfacht und ein Pixel dünn gezeichnet; während sich die Ansicht bewegt, gröber und ohne Arbeitsraum.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="+766"/>
        <source>The budget needs a valid program.</source>
        <translation>Das Budget braucht ein gültiges Programm.</translation>
    </message>
    <message>
        <location filename="../ui/main_window_layout.cpp" line="+101"/>
        <source>Accuracy budget</source>
        <comment>dock title</comment>
        <translation>Genauigkeitsbudget</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>Program</source>
        <comment>dock title: the program editor</comment>
        <translation>Programm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Validation</source>
        <comment>dock title: the diagnostics of the program</comment>
        <translation>Prüfung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Read-out</source>
        <comment>dock title: digital read-out (DRO)</comment>
        <translation>Positionsanzeige</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Charts</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel</source>
        <comment>stop the validation in progress</comment>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+101"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;New</source>
        <comment>new program</comment>
        <translation>&amp;Neu</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Open…</source>
        <translation>&amp;Öffnen…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export Chart as &amp;PNG…</source>
        <translation>Diagramm als &amp;PNG exportieren…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export Run as &amp;CSV…</source>
        <translation>Lauf als &amp;CSV exportieren…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cu&amp;t</source>
        <translation>&amp;Ausschneiden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Copy</source>
        <translation>&amp;Kopieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Paste</source>
        <translation>&amp;Einfügen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Go to Line…</source>
        <translation>&amp;Gehe zu Zeile…</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>&amp;Program</source>
        <comment>menu</comment>
        <translation>&amp;Programm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Validate</source>
        <translation>&amp;Prüfen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Strict Rate Check</source>
        <translation>&amp;Strenge Geschwindigkeitsprüfung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The paper&apos;s rule: a feed the actuators cannot give is an error, not a slow-down</source>
        <translation>Die Regel der Veröffentlichung: Ein Vorschub, den die Aktoren nicht leisten können, ist ein Fehler und keine Verlangsamung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Place on the Machine…</source>
        <translation>Auf der Maschine p&amp;latzieren…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Find the work offset that puts every point in reach with the largest margin</source>
        <translation>Die Nullpunktverschiebung suchen, bei der jeder Punkt mit der größten Hubreserve erreichbar ist</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Run from &amp;Line…</source>
        <translation>Satz&amp;vorlauf…</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>&amp;Machine</source>
        <translation>&amp;Maschine</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Machine Setti&amp;ngs…</source>
        <translation>Maschinene&amp;instellungen…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tool T&amp;able…</source>
        <translation>&amp;Werkzeugtabelle…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Load Machine File…</source>
        <translation>Maschinendatei &amp;laden…</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Iso</source>
        <comment>isometric view of the machine</comment>
        <translation>&amp;Isometrisch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Top</source>
        <comment>view from above</comment>
        <translation>&amp;Draufsicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Front</source>
        <comment>view from the operator&apos;s side</comment>
        <translation>&amp;Vorderansicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Side</source>
        <comment>view from the right</comment>
        <translation>&amp;Seitenansicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Zoom to P&amp;rogram</source>
        <translation>Auf &amp;Programm zoomen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Zoom to &amp;Machine</source>
        <translation>Auf &amp;Maschine zoomen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show &amp;Workspace</source>
        <translation>&amp;Arbeitsraum anzeigen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show Program &amp;Envelope</source>
        <translation>Programm-&amp;Hüllquader anzeigen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Preferences…</source>
        <translation>&amp;Einstellungen…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;About HexaMill</source>
        <translation>Über &amp;HexaMill</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Main</source>
        <comment>name of the main toolbar</comment>
        <translation>Hauptwerkzeugleiste</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Machine</source>
        <comment>toolbar label of the machine selector</comment>
        <translation>Maschine</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="-214"/>
        <location filename="../ui/main_window_layout.cpp" line="+25"/>
        <source>Machine</source>
        <translation>Maschine</translation>
    </message>
    <message>
        <location filename="../ui/main_window_layout.cpp" line="+1"/>
        <source>%1 cannot be used:

%2</source>
        <translation>%1 kann nicht verwendet werden:

%2</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="-459"/>
        <source>Line %1</source>
        <comment>status bar: the program line executing</comment>
        <translation>Zeile %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Line %1 (%2:%3)</source>
        <comment>status bar: the program line executing, a call; then the subroutine file and its line executing</comment>
        <translation>Zeile %1 (%2:%3)</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Subroutine file</source>
        <translation>Unterprogrammdatei</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1:%2 (a subroutine file, shown read-only)</source>
        <translation>%1:%2 (eine Unterprogrammdatei, schreibgeschützt gezeigt)</translation>
    </message>
    <message>
        <location line="+170"/>
        <location line="+79"/>
        <source>Validating %1…</source>
        <translation>%1 wird geprüft…</translation>
    </message>
    <message>
        <location filename="../ui/main_window_files.cpp" line="+47"/>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 has unsaved changes. Save them?</source>
        <translation>%1 hat ungespeicherte Änderungen. Speichern?</translation>
    </message>
    <message>
        <location line="+42"/>
        <location line="+15"/>
        <location line="+48"/>
        <location line="+172"/>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
    <message>
        <location line="-234"/>
        <source>A program is running. Stop it before opening another.</source>
        <translation>Ein Programm läuft. Stoppen Sie es, bevor Sie ein anderes öffnen.</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Long program: syntax colouring is off</source>
        <translation>Langes Programm: Syntaxhervorhebung ist aus</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Reading %1…</source>
        <translation>%1 wird gelesen…</translation>
    </message>
    <message numerus="yes">
        <location line="+35"/>
        <source>%1: %Ln lines, shown read-only (programs over %2 MB are not edited here, so that opening them stays instant).</source>
        <translation>
            <numerusform>%1: %Ln Zeile, schreibgeschützt angezeigt (Programme über %2 MB werden hier nicht bearbeitet, damit sie sich sofort öffnen).</numerusform>
            <numerusform>%1: %Ln Zeilen, schreibgeschützt angezeigt (Programme über %2 MB werden hier nicht bearbeitet, damit sie sich sofort öffnen).</numerusform>
        </translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Open G-code program</source>
        <translation>G-Code-Programm öffnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>G-code programs (*.nc *.ngc *.gcode *.tap *.cnc);;All files (*)</source>
        <translation>G-Code-Programme (*.nc *.ngc *.gcode *.tap *.cnc);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+16"/>
        <source>Save</source>
        <translation>Speichern</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Save program as</source>
        <translation>Programm speichern unter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>G-code programs (*.nc *.ngc *.gcode)</source>
        <translation>G-Code-Programme (*.nc *.ngc *.gcode)</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Built-in: %1</source>
        <translation>Eingebaut: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Load machine file…</source>
        <translation>Maschinendatei laden…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Quit</source>
        <translation>Beenden</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>A program is running. Stop it and quit?</source>
        <translation>Ein Programm läuft. Stoppen und beenden?</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>HexaMill opens G-code programs (.nc, .ngc, .gcode, .tap, .cnc); %1 is not one.</source>
        <translation>HexaMill öffnet G-Code-Programme (.nc, .ngc, .gcode, .tap, .cnc); %1 ist keines.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="+34"/>
        <source>Validated in %1 s</source>
        <translation>Geprüft in %1 s</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>no program is loaded</source>
        <translation>kein Programm geladen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the program is being validated</source>
        <translation>das Programm wird geprüft</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the program was edited; it is validated again after a pause</source>
        <translation>das Programm wurde bearbeitet; es wird nach einer kurzen Pause erneut geprüft</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the program is not valid on this machine (%1:%2: %3)</source>
        <comment>%1 = a subroutine file, %2 its line</comment>
        <translation>das Programm ist auf dieser Maschine ungültig (%1:%2: %3)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the program is not valid on this machine (line %1: %2)</source>
        <translation>das Programm ist auf dieser Maschine ungültig (Zeile %1: %2)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the program is not valid on this machine</source>
        <translation>das Programm ist auf dieser Maschine ungültig</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the simulation is still running the previous program</source>
        <translation>die Simulation führt noch das vorige Programm aus</translation>
    </message>
    <message>
        <location line="+16"/>
        <location filename="../ui/main_window_linuxcnc.cpp" line="+319"/>
        <source>LinuxCNC&apos;s configuration does not match the machine file</source>
        <translation>Die Konfiguration von LinuxCNC passt nicht zur Maschinendatei</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../ui/main_window_linuxcnc.cpp" line="+2"/>
        <source>LinuxCNC is not homed: press Home all first</source>
        <translation>LinuxCNC ist nicht referenziert: zuerst „Alle referenzieren“ drücken</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>&lt;span style=&apos;color:#2a8a3a&apos;&gt;valid&lt;/span&gt; · cycle %1</source>
        <translation>&lt;span style=&apos;color:#2a8a3a&apos;&gt;gültig&lt;/span&gt; · Zykluszeit %1</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>&lt;span style=&apos;color:#c03030&apos;&gt;%n error(s)&lt;/span&gt;</source>
        <translation>
            <numerusform>&lt;span style=&apos;color:#c03030&apos;&gt;%n Fehler&lt;/span&gt;</numerusform>
            <numerusform>&lt;span style=&apos;color:#c03030&apos;&gt;%n Fehler&lt;/span&gt;</numerusform>
        </translation>
    </message>
    <message>
        <location line="+40"/>
        <source>The machine cannot change while a program runs.</source>
        <translation>Die Maschine kann nicht gewechselt werden, während ein Programm läuft.</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Cycle Start is disabled: %1</source>
        <translation>NC-Start ist gesperrt: %1</translation>
    </message>
    <message>
        <location line="+62"/>
        <source>stopped at line %1 after %2, not finished</source>
        <comment>status bar: a program ended by Stop</comment>
        <translation>in Zeile %1 nach %2 gestoppt, nicht beendet</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 / %2 left</source>
        <comment>status bar: elapsed / remaining time</comment>
        <translation>%1 / noch %2</translation>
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
Zum Quittieren Reset drücken.</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+14"/>
        <location line="+13"/>
        <source>Run from line</source>
        <translation>Satzvorlauf</translation>
    </message>
    <message>
        <location line="-27"/>
        <source>Start at line:</source>
        <translation>Start ab Zeile:</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+13"/>
        <source>Starting at line %1 is not possible:

%2</source>
        <translation>Ein Start ab Zeile %1 ist nicht möglich:

%2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Running from line %1 (approach from home first)</source>
        <translation>Start ab Zeile %1 (zuerst Anfahrt aus der Grundstellung)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Searching for a placement…</source>
        <translation>Platzierung wird gesucht…</translation>
    </message>
    <message>
        <location line="+48"/>
        <location filename="../ui/main_window_offsets.cpp" line="+131"/>
        <source>Place program</source>
        <translation>Programm platzieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1

Lines out of reach: %2</source>
        <translation>%1

Nicht erreichbare Zeilen: %2</translation>
    </message>
    <message>
        <location line="+19"/>
        <location line="+8"/>
        <source>Load machine file</source>
        <translation>Maschinendatei laden</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>Machine files (*.json);;All files (*)</source>
        <translation>Maschinendateien (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 cannot be used; the machine in use stays:

%2</source>
        <translation>%1 kann nicht verwendet werden; die aktuelle Maschine bleibt:

%2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Tool table</source>
        <translation>Werkzeugtabelle</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Go to line</source>
        <translation>Gehe zu Zeile</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Line:</source>
        <translation>Zeile:</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Export run as CSV</source>
        <translation>Lauf als CSV exportieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Export chart as PNG</source>
        <translation>Diagramm als PNG exportieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Could not write %1</source>
        <translation>%1 konnte nicht geschrieben werden</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>About HexaMill</source>
        <translation>Über HexaMill</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;h3&gt;HexaMill %1&lt;/h3&gt;&lt;p&gt;CNC HMI and simulator for a five-axis milling machine on a 6-UPS Stewart platform.&lt;/p&gt;&lt;p&gt;G-code → interpolation → modified inverse kinematics → feeds planned within every actuator&apos;s limits → cascade PI on six DC-motor ball-screw drives.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;HexaMill %1&lt;/h3&gt;&lt;p&gt;CNC-Bedienoberfläche und Simulator für eine Fünfachs-Fräsmaschine auf einer 6-UPS-Stewart-Plattform.&lt;/p&gt;&lt;p&gt;G-Code → Interpolation → modifizierte inverse Kinematik → Vorschübe innerhalb der Grenzen jedes Aktors geplant → PI-Kaskadenregelung an sechs Kugelgewindeantrieben mit Gleichstrommotor.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/main_window_manual.cpp" line="+72"/>
        <source>MDI and jog</source>
        <comment>dock title: manual data input, jogging</comment>
        <translation>MDI und Tippbetrieb</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Active codes</source>
        <comment>dock title: the modal G-codes in effect</comment>
        <translation>Aktive Codes</translation>
    </message>
    <message>
        <location line="+67"/>
        <location filename="../ui/main_window_linuxcnc_manual.cpp" line="+165"/>
        <location line="+18"/>
        <source>Jog: %1</source>
        <translation>Tippen: %1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Home all: %1</source>
        <translation>Referenzieren: %1</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>The machine is in alarm: press Reset first.</source>
        <translation>Die Maschine ist im Alarmzustand: Drücken Sie zuerst Reset.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Not while the machine moves or a program is held.</source>
        <translation>Nicht während die Maschine fährt oder ein Programm angehalten ist.</translation>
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
        <translation>Tippbetrieb</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Homing</source>
        <translation>Referenzfahrt</translation>
    </message>
    <message>
        <location filename="../ui/main_window_session.cpp" line="+34"/>
        <source>The program is too large to autosave: save it yourself (Ctrl+S).</source>
        <translation>Das Programm ist zu groß für die automatische Sicherung: Bitte speichern Sie es selbst (Strg+S).</translation>
    </message>
    <message>
        <location line="+66"/>
        <location line="+8"/>
        <source>Recover Unsaved Changes</source>
        <translation>Ungespeicherte Änderungen wiederherstellen</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>%1

The file was kept as %2.</source>
        <translation>%1

Die Datei wurde als %2 aufbewahrt.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>HexaMill did not close properly. Unsaved changes to %1 were autosaved at %2.

Recover them? They open as unsaved changes; the file on disk stays as it is until you save.</source>
        <translation>HexaMill wurde nicht ordnungsgemäß beendet. Ungespeicherte Änderungen an %1 wurden um %2 automatisch gesichert.

Möchten Sie sie wiederherstellen? Sie werden als ungespeicherte Änderungen geöffnet; die Datei auf der Festplatte bleibt unverändert, bis Sie speichern.</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Recovered unsaved changes to %1</source>
        <translation>Ungespeicherte Änderungen an %1 wiederhergestellt</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>&amp;User Guide</source>
        <translation>&amp;Benutzerhandbuch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Supported &amp;G-codes</source>
        <translation>Unterstützte &amp;G-Codes</translation>
    </message>
    <message>
        <location filename="../ui/main_window_layout.cpp" line="-123"/>
        <source>Work O&amp;ffsets…</source>
        <translation>&amp;Nullpunktverschiebungen…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>G54 ... G59.3 and G92: edit, touch off</source>
        <translation>G54 ... G59.3 und G92: bearbeiten, Werkstück antasten</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="-386"/>
        <source>the machine is not homed: press Home all first</source>
        <translation>die Maschine ist nicht referenziert: bitte zuerst „Alle referenzieren“</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>The work offset the program is validated and run with (Machine ▸ Work Offsets…)</source>
        <translation>Die Nullpunktverschiebung, mit der das Programm geprüft und ausgeführt wird (Maschine ▸ Nullpunktverschiebungen…)</translation>
    </message>
    <message>
        <location filename="../ui/main_window_offsets.cpp" line="-61"/>
        <source>G54 is the placement stored with %1 (Place on the Machine); it applies while that program is open, and an edit of G54 is stored with it.</source>
        <translation>G54 ist die mit %1 gespeicherte Platzierung (Auf der Maschine platzieren); sie gilt, solange dieses Programm geöffnet ist, und eine Änderung von G54 wird mit ihm gespeichert.</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>G54 is the placement stored with %1: %2</source>
        <translation>G54 ist die mit %1 gespeicherte Platzierung: %2</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>The program is not saved: the offset is used, not stored.</source>
        <translation>Das Programm ist nicht gespeichert: die Nullpunktverschiebung wird verwendet, aber nicht gespeichert.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>It is stored with %1 and comes back when you open it again; other programs keep the machine&apos;s G54.</source>
        <translation>Sie wird mit %1 gespeichert und ist beim erneuten Öffnen wieder da; andere Programme behalten das G54 der Maschine.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Validated there from where the machine stands: smallest stroke margin %1 mm (actuator %2, line %3).</source>
        <translation>Dort geprüft, ausgehend von der aktuellen Maschinenposition: kleinste Hubreserve %1 mm (Aktor %2, Zeile %3).</translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>Validated there from where the machine stands, the program is not valid: %n error(s); the validation panel lists them after Yes.</source>
        <translation>
            <numerusform>Dort geprüft, ausgehend von der aktuellen Maschinenposition, ist das Programm nicht gültig: %n Fehler; die Prüfung listet ihn nach „Ja“ auf.</numerusform>
            <numerusform>Dort geprüft, ausgehend von der aktuellen Maschinenposition, ist das Programm nicht gültig: %n Fehler; die Prüfung listet sie nach „Ja“ auf.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Work offset found: %1
%2

Use it as G54 for this program? %3</source>
        <comment>%1 = the G10 line, %2 = its validation, %3 = where it is stored</comment>
        <translation>Nullpunktverschiebung gefunden: %1
%2

Als G54 für dieses Programm verwenden? %3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Placement not used: the work offsets are unchanged.</source>
        <translation>Platzierung nicht verwendet: die Nullpunktverschiebungen bleiben unverändert.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&lt;b style=&apos;color:#c03030&apos;&gt;NOT HOMED&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#c03030&apos;&gt;NICHT REFERENZIERT&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Programs and MDI moves are refused until the machine is homed (Home all); jogging works.</source>
        <translation>Programme und MDI-Bewegungen werden abgelehnt, bis die Maschine referenziert ist (Alle referenzieren); Tippen ist möglich.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Refused: the machine is not homed. Press Home all first.</source>
        <translation>Abgelehnt: die Maschine ist nicht referenziert. Bitte zuerst „Alle referenzieren“.</translation>
    </message>
    <message>
        <location filename="../ui/main_window_linuxcnc.cpp" line="-244"/>
        <source>Run programs on a real machine: LinuxCNC moves, HexaMill validates</source>
        <translation>Programme auf einer echten Maschine ausführen: LinuxCNC bewegt, HexaMill prüft</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Connect to Linux&amp;CNC…</source>
        <translation>Mit Linux&amp;CNC verbinden…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>LinuxCNC: Estop Reset and &amp;Machine On</source>
        <translation>LinuxCNC: Not-Aus quittieren und &amp;Maschine ein</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>LinuxCNC: Chec&amp;k the Configuration Again</source>
        <translation>LinuxCNC: &amp;Konfiguration erneut prüfen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Compare LinuxCNC&apos;s joints with the machine file again (after a refusal), without reconnecting</source>
        <translation>Die Gelenke von LinuxCNC erneut mit der Maschinendatei vergleichen (nach einer Ablehnung), ohne neu zu verbinden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Disconnect from LinuxCNC</source>
        <translation>Verbindung zu LinuxCNC &amp;beenden</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>LinuxCNC finished the program</source>
        <translation>LinuxCNC hat das Programm beendet</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>The passwords were not stored in the keyring: %1</source>
        <translation>Die Passwörter wurden nicht im Schlüsselbund gespeichert: %1</translation>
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
        <translation>Vor dem Verbinden mit LinuxCNC die Simulation stoppen.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>the built-in machine</source>
        <translation>die eingebaute Maschine</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>LinuxCNC&apos;s configuration is checked again once it is homed</source>
        <translation>Die Konfiguration von LinuxCNC wird erneut geprüft, sobald es referenziert ist</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Disconnected from LinuxCNC</source>
        <translation>Von LinuxCNC getrennt</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+56"/>
        <source>LinuxCNC %1: disconnected</source>
        <translation>LinuxCNC %1: getrennt</translation>
    </message>
    <message>
        <location line="-54"/>
        <source>LinuxCNC %1: connecting…</source>
        <translation>LinuxCNC %1: verbinde…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>LinuxCNC %1: configuration does not match, refused</source>
        <translation>LinuxCNC %1: Konfiguration passt nicht, abgelehnt</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>ESTOP</source>
        <translation>NOT-AUS</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>machine off</source>
        <translation>Maschine aus</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>running</source>
        <translation>läuft</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>held</source>
        <comment>LinuxCNC paused: stopped on the path</comment>
        <translation>angehalten</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>idle</source>
        <translation>bereit</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>not homed</source>
        <translation>nicht referenziert</translation>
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
        <translation>LinuxCNC %1 passt zur Maschinendatei: Programme laufen darauf</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>HexaMill refuses to run programs on this LinuxCNC.

%1</source>
        <translation>HexaMill verweigert Programmläufe auf diesem LinuxCNC.

%1</translation>
    </message>
    <message>
        <location line="+80"/>
        <source>LinuxCNC error: %1</source>
        <translation>LinuxCNC-Fehler: %1</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>LinuxCNC stands elsewhere than where the program was validated from; it is validated again from there once LinuxCNC stands still</source>
        <translation>LinuxCNC steht woanders als dort, von wo das Programm geprüft wurde; es wird von dort erneut geprüft, sobald LinuxCNC stillsteht</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>save the program first: LinuxCNC reads it from its file</source>
        <translation>zuerst das Programm speichern: LinuxCNC liest es aus seiner Datei</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+20"/>
        <source>HexaMill refuses to send the program to LinuxCNC: %1</source>
        <translation>HexaMill verweigert das Senden des Programms an LinuxCNC: %1</translation>
    </message>
    <message>
        <location line="-6"/>
        <location filename="../ui/main_window_linuxcnc_manual.cpp" line="-45"/>
        <source>LinuxCNC&apos;s offsets could not be read</source>
        <translation>die Nullpunkte von LinuxCNC konnten nicht gelesen werden</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the program was validated again meanwhile: press Cycle Start again</source>
        <translation>das Programm wurde inzwischen erneut geprüft: drücken Sie NC-Start noch einmal</translation>
    </message>
    <message>
        <location filename="../ui/main_window_layout.cpp" line="-25"/>
        <source>S&amp;tock…</source>
        <translation>Roh&amp;teil…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The raw part: from the program&apos;s (STOCK …) comment, its extents, or your numbers</source>
        <translation>Das Rohteil: aus dem Kommentar (STOCK …) des Programms, aus seinen Ausmaßen oder aus Ihren Maßen</translation>
    </message>
    <message>
        <location line="+97"/>
        <source>Show Stoc&amp;k</source>
        <translation>Roh&amp;teil anzeigen</translation>
    </message>
    <message>
        <location filename="../ui/main_window_stock.cpp" line="+41"/>
        <source>Stock set for this program (not saved: not stored).</source>
        <translation>Rohteil für dieses Programm gesetzt (nicht gespeichertes Programm: nicht hinterlegt).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stock stored with %1.</source>
        <translation>Rohteil mit %1 gespeichert.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stock from the program.</source>
        <translation>Rohteil aus dem Programm.</translation>
    </message>
    <message>
        <location filename="../ui/main_window_linuxcnc_manual.cpp" line="-60"/>
        <source>The simulation&apos;s: not available while connected to LinuxCNC, which runs the program whole</source>
        <translation>Gehört zur Simulation: nicht verfügbar, solange LinuxCNC verbunden ist, das das Programm als Ganzes ausführt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Not while connected to LinuxCNC: a continuous jog could not be stopped for sure when the link drops; LinuxCNC jogs by increments</source>
        <translation>Nicht, solange LinuxCNC verbunden ist: eine Dauer-Tippbewegung ließe sich bei einem Verbindungsabbruch nicht sicher stoppen; LinuxCNC tippt in Schritten</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Select %1 on a line of its own first: LinuxCNC&apos;s offsets of a system are compared only while it is active.</source>
        <translation>Wählen Sie zuerst %1 in einer eigenen Zeile: die Nullpunkte eines Systems in LinuxCNC werden nur verglichen, solange es aktiv ist.</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Not sent to LinuxCNC: %1</source>
        <translation>Nicht an LinuxCNC gesendet: %1</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Running on LinuxCNC: %1</source>
        <translation>Läuft auf LinuxCNC: %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>LinuxCNC jogs by increments only: choose a step.</source>
        <translation>LinuxCNC tippt nur in Schritten: bitte eine Schrittweite wählen.</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Done on LinuxCNC: %1</source>
        <translation>Auf LinuxCNC erledigt: %1</translation>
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
        <translation>MDI auf LinuxCNC: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Jog %1.</source>
        <translation>Tippen %1.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::ManualControl</name>
    <message>
        <location filename="../ui/manual_control.cpp" line="+55"/>
        <source>the stroke maximum of actuator %1</source>
        <translation>dem oberen Hubende von Aktor %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the stroke minimum of actuator %1</source>
        <translation>dem unteren Hubende von Aktor %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the base joint angle limit of actuator %1</source>
        <translation>der Winkelgrenze des Basisgelenks von Aktor %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the platform joint angle limit of actuator %1</source>
        <translation>der Winkelgrenze des Plattformgelenks von Aktor %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the singularity margin</source>
        <translation>der Singularitätsreserve</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the minimum gap between two legs</source>
        <translation>dem Mindestabstand zweier Beine</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no limit</source>
        <translation>keiner Grenze</translation>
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
        <translation>Diese Tippbewegung gibt es nicht.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The machine is at %1: it cannot move further this way.</source>
        <translation>Die Maschine steht an %1: in diese Richtung geht es nicht weiter.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>stopped short of %1</source>
        <translation>vor %1 angehalten</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Jog</source>
        <translation>Tippen</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Home</source>
        <translation>Referenzfahrt</translation>
    </message>
    <message>
        <location line="+14"/>
        <location line="+24"/>
        <source>The machine is busy.</source>
        <translation>Die Maschine ist beschäftigt.</translation>
    </message>
    <message>
        <location line="-22"/>
        <source>The machine is in alarm: press Reset first.</source>
        <translation>Die Maschine ist im Alarmzustand: Drücken Sie zuerst Reset.</translation>
    </message>
    <message>
        <location line="+106"/>
        <source>Alarm: %1</source>
        <translation>Alarm: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Homed.</source>
        <translation>Referenziert.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Jog %1.</source>
        <translation>Tippen %1.</translation>
    </message>
    <message>
        <location line="-300"/>
        <source>The machine is not homed: press Home all first.</source>
        <translation>Die Maschine ist nicht referenziert: bitte zuerst „Alle referenzieren“.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::MdiPanel</name>
    <message>
        <location filename="../ui/mdi_panel.cpp" line="+60"/>
        <source>Send</source>
        <comment>MDI: run the command</comment>
        <translation>Ausführen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>MDI: a G-code line, e.g. G0 X10 Y20</source>
        <comment>placeholder</comment>
        <translation>MDI: eine G-Code-Zeile, z. B. G0 X10 Y20</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Manual data input: Enter runs the line from where the machine is, after it is validated; Up and Down browse the history.</source>
        <translation>Handeingabe (MDI): Eingabe führt die Zeile von der aktuellen Position aus, nachdem sie geprüft ist; Pfeil auf/ab blättern im Verlauf.</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Column %1: %2</source>
        <comment>MDI error</comment>
        <translation>Spalte %1: %2</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::ModalStateBar</name>
    <message>
        <location filename="../ui/modal_state_bar.cpp" line="+114"/>
        <source>in/min</source>
        <translation>in/min</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>mm/min</source>
        <translation>mm/min</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>F rapid</source>
        <comment>the move executing is a rapid (G0)</comment>
        <translation>F Eilgang</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>F %1 (inverse time)</source>
        <translation>F %1 (inverse Zeit)</translation>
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
        <translation>Ist %1 %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>S %1 M3 (clockwise)</source>
        <translation>S %1 M3 (rechts)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>S %1 M4 (counter-clockwise)</source>
        <translation>S %1 M4 (links)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>S %1 M5 (off)</source>
        <translation>S %1 M5 (aus)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Tool T%1</source>
        <translation>Werkzeug T%1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>No tool</source>
        <comment>in the spindle</comment>
        <translation>Kein Werkzeug</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Line %1 of %2</source>
        <translation>Zeile %1 von %2</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::PasswordStore</name>
    <message>
        <location filename="../ui/password_store.cpp" line="+64"/>
        <source>HexaMill was built without a keyring (QtKeychain)</source>
        <translation>HexaMill wurde ohne Schlüsselbund (QtKeychain) gebaut</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::PreferencesDialog</name>
    <message>
        <location filename="../ui/settings/preferences_dialog.cpp" line="+63"/>
        <source>Preferences</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>System</source>
        <comment>language: follow the system&apos;s locale</comment>
        <translation>System</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>System (%1)</source>
        <comment>language: follow the system&apos;s locale; %1 = its language</comment>
        <translation>System (%1)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Millimetres</source>
        <translation>Millimeter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Inches</source>
        <translation>Zoll</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The language changes as soon as you press OK. Diagnostic and alarm messages stay in English.</source>
        <translation>Die Sprache wechselt, sobald Sie OK drücken. Diagnose- und Alarmmeldungen bleiben englisch.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Read-out units</source>
        <translation>Einheit der Positionsanzeige</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Chart and read-out updates</source>
        <translation>Aktualisierung von Diagrammen und Anzeige</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Subroutine folders</source>
        <translation>Unterprogramm-Ordner</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Where &lt;tt&gt;o&amp;lt;name&amp;gt; call&lt;/tt&gt; looks for &lt;tt&gt;name.ngc&lt;/tt&gt; when the program does not define the subroutine itself: the program&apos;s own folder first, then these folders from the top (drag to reorder).</source>
        <translation>Wo &lt;tt&gt;o&amp;lt;name&amp;gt; call&lt;/tt&gt; nach &lt;tt&gt;name.ngc&lt;/tt&gt; sucht, wenn das Programm das Unterprogramm nicht selbst definiert: zuerst im Ordner des Programms, dann in diesen Ordnern von oben nach unten (zum Umordnen ziehen).</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Add…</source>
        <comment>add a subroutine folder</comment>
        <translation>Hinzufügen…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove</source>
        <comment>remove the selected subroutine folder</comment>
        <translation>Entfernen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Subroutine folder</source>
        <translation>Unterprogramm-Ordner</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>This folder does not exist (now): it is searched all the same</source>
        <translation>Dieser Ordner existiert (derzeit) nicht: er wird trotzdem durchsucht</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::ProgramDocument</name>
    <message>
        <location filename="../ui/program_document.cpp" line="+34"/>
        <source>untitled.nc</source>
        <comment>file name of a new program; keep the .nc</comment>
        <translation>unbenannt.nc</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Cannot open %1: %2</source>
        <translation>%1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 is %2 MB; HexaMill opens programs up to %3 MB.</source>
        <translation>%1 ist %2 MB groß; HexaMill öffnet Programme bis %3 MB.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Reading %1 failed: %2</source>
        <translation>Lesen von %1 fehlgeschlagen: %2</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 is still being read; save it when it is shown.</source>
        <translation>%1 wird noch gelesen; speichern Sie es, sobald es angezeigt wird.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Saving %1 failed: %2. The file on disk is unchanged and your edits are still here.</source>
        <translation>Speichern von %1 fehlgeschlagen: %2. Die Datei auf dem Datenträger ist unverändert, und Ihre Änderungen sind noch da.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::Prompter</name>
    <message>
        <location filename="../ui/prompter.cpp" line="+15"/>
        <source>&amp;Recover</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Discard</source>
        <translation>&amp;Verwerfen</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::RunControls</name>
    <message>
        <location filename="../ui/run_controls.cpp" line="+58"/>
        <source>Start the program (or resume it)</source>
        <translation>Das Programm starten (oder fortsetzen)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cycle &amp;Start</source>
        <translation>NC-&amp;Start</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Feed &amp;Hold</source>
        <translation>&amp;Vorschubhalt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Decelerate along the path and hold</source>
        <translation>Entlang der Bahn abbremsen und anhalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Resume</source>
        <comment>continue after a feed hold</comment>
        <translation>&amp;Fortsetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Resume after a feed hold or M0</source>
        <translation>Nach Vorschubhalt oder M0 fortsetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Single &amp;Block</source>
        <translation>&amp;Einzelsatz</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Hold at the end of every block</source>
        <translation>Am Ende jedes Satzes anhalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>S&amp;tep</source>
        <comment>run one block</comment>
        <translation>Sch&amp;ritt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Run one block, then hold</source>
        <translation>Einen Satz ausführen, dann anhalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>St&amp;op</source>
        <translation>St&amp;opp</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Decelerate and end the program</source>
        <translation>Abbremsen und das Programm beenden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>R&amp;eset</source>
        <translation>Rese&amp;t</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Clear an alarm or end a held program; the machine stays where it is</source>
        <translation>Alarm quittieren oder ein angehaltenes Programm beenden; die Maschine bleibt, wo sie steht</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Feed</source>
        <comment>toolbar label of the feed override slider</comment>
        <translation>Vorschub</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Feed override, 0-200 % (actuator limits still apply)</source>
        <translation>Vorschub-Override, 0–200 % (die Aktorgrenzen gelten weiterhin)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Speed</source>
        <comment>toolbar label of the simulation speed selector</comment>
        <translation>Tempo</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Simulation speed against real time</source>
        <translation>Simulationstempo gegenüber Echtzeit</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>As fast as possible</source>
        <comment>simulation speed</comment>
        <translation>So schnell wie möglich</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Cycle Start is disabled: %1</source>
        <translation>NC-Start ist gesperrt: %1</translation>
    </message>
    <message>
        <location line="+86"/>
        <source>Alarm: %1 - press Reset</source>
        <translation>Alarm: %1 – Reset drücken</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::RunPanel</name>
    <message>
        <location filename="../ui/run_panel.cpp" line="+118"/>
        <source>STOP</source>
        <comment>the on-screen stop button of the run controls</comment>
        <translation>STOPP</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::SourceViewer</name>
    <message>
        <location filename="../ui/editor/source_viewer.cpp" line="+50"/>
        <source>Cannot read %1: %2</source>
        <translation>%1 kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>%1 (read-only)</source>
        <comment>window title: a subroutine file shown</comment>
        <translation>%1 (schreibgeschützt)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;%1&lt;/b&gt; is a subroutine file that the program calls. It is shown read-only here; to change it, open it in the editor.</source>
        <comment>%1 = the file&apos;s path</comment>
        <translation>&lt;b&gt;%1&lt;/b&gt; ist eine Unterprogrammdatei, die das Programm aufruft. Sie wird hier schreibgeschützt gezeigt; um sie zu ändern, öffnen Sie sie im Editor.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Open in the editor</source>
        <translation>Im Editor öffnen</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::StockDialog</name>
    <message>
        <location filename="../ui/settings/stock_dialog.cpp" line="+28"/>
        <source>Stock</source>
        <translation>Rohteil</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>From the program: its (STOCK …) comment, else the extents of its cutting moves</source>
        <translation>Aus dem Programm: sein Kommentar (STOCK …), sonst die Ausmaße seiner Schnittbewegungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>These dimensions (work coordinates):</source>
        <translation>Diese Maße (Werkstückkoordinaten):</translation>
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
        <translation>Breite (X)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Length (Y)</source>
        <translation>Länge (Y)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Height (Z)</source>
        <translation>Höhe (Z)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Shown now: %1, %2 × %3 × %4 mm.</source>
        <translation>Angezeigt: %1, %2 × %3 × %4 mm.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The program gives no stock (no cutting moves).</source>
        <translation>Das Programm ergibt kein Rohteil (keine Schnittbewegungen).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>It sits %1 mm above the table: clamp it on a fixture that high.</source>
        <translation>Es liegt %1 mm über dem Tisch: auf einer Vorrichtung dieser Höhe spannen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Z min is usually minus the height: CAM programs have Z0 on the top of the stock.</source>
        <translation>Z min ist meist minus die Höhe: CAM-Programme haben Z0 auf der Oberseite des Rohteils.</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>the program&apos;s STOCK comment</source>
        <translation>der STOCK-Kommentar des Programms</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the extents of the cutting moves</source>
        <translation>die Ausmaße der Schnittbewegungen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the operator&apos;s numbers</source>
        <translation>die Maße des Bedieners</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>none</source>
        <translation>keins</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::ToolTableDialog</name>
    <message>
        <location filename="../ui/settings/tool_table.cpp" line="+42"/>
        <source>Cannot read the tool table %1</source>
        <translation>Die Werkzeugtabelle %1 kann nicht gelesen werden</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The tool table %1 is not valid JSON: %2</source>
        <translation>Die Werkzeugtabelle %1 ist kein gültiges JSON: %2</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Cannot save the tool table %1: %2</source>
        <translation>Die Werkzeugtabelle %1 kann nicht gespeichert werden: %2</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+144"/>
        <source>Tool table</source>
        <translation>Werkzeugtabelle</translation>
    </message>
    <message>
        <location line="-142"/>
        <source>Tool</source>
        <comment>table header: tool number</comment>
        <translation>Werkzeug</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Length [mm]</source>
        <translation>Länge [mm]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Diameter [mm]</source>
        <translation>Durchmesser [mm]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Description</source>
        <translation>Beschreibung</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Add tool</source>
        <translation>Werkzeug hinzufügen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove</source>
        <comment>remove the selected tool</comment>
        <translation>Entfernen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Import .tbl…</source>
        <comment>import a LinuxCNC tool table file</comment>
        <translation>Importieren (.tbl)…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Export .tbl…</source>
        <comment>export as a LinuxCNC tool table file</comment>
        <translation>Exportieren (.tbl)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Replace the table with the tools of a LinuxCNC tool table (T, Z as the length, D and the remark; lengths in mm)</source>
        <translation>Die Tabelle durch die Werkzeuge einer LinuxCNC-Werkzeugtabelle ersetzen (T, Z als Länge, D und die Bemerkung; Längen in mm)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save the table as a LinuxCNC tool table (lengths in mm)</source>
        <translation>Die Tabelle als LinuxCNC-Werkzeugtabelle speichern (Längen in mm)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>LinuxCNC tool tables (*.tbl);;All files (*)</source>
        <translation>LinuxCNC-Werkzeugtabellen (*.tbl);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+6"/>
        <location line="+4"/>
        <source>Import tool table</source>
        <translation>Werkzeugtabelle importieren</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>%1 was not imported; the table is unchanged:

%2</source>
        <translation>%1 wurde nicht importiert; die Tabelle bleibt unverändert:

%2</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>%n tool(s) imported from %1, with warnings:

%2</source>
        <translation>
            <numerusform>%n Werkzeug aus %1 importiert, mit Warnungen:

%2</numerusform>
            <numerusform>%n Werkzeuge aus %1 importiert, mit Warnungen:

%2</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+8"/>
        <source>Export tool table</source>
        <translation>Werkzeugtabelle exportieren</translation>
    </message>
    <message numerus="yes">
        <location line="+33"/>
        <source>… and %n more</source>
        <translation>
            <numerusform>… und %n weitere</numerusform>
            <numerusform>… und %n weitere</numerusform>
        </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The file holds no tools.</source>
        <translation>Die Datei enthält keine Werkzeuge.</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>The table is not exported; correct these rows first:

%1</source>
        <translation>Die Tabelle wird nicht exportiert; korrigieren Sie zuerst diese Zeilen:

%1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Cannot write the tool table %1: %2</source>
        <translation>Die Werkzeugtabelle %1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Row %1: the tool number must be 0-99999</source>
        <translation>Zeile %1: Die Werkzeugnummer muss zwischen 0 und 99999 liegen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Row %1: tool %2 is listed twice</source>
        <translation>Zeile %1: Werkzeug %2 ist doppelt aufgeführt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Row %1: the length must be a number within ±1000 mm</source>
        <translation>Zeile %1: Die Länge muss eine Zahl innerhalb von ±1000 mm sein</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Row %1: the diameter must be within 0-1000 mm</source>
        <translation>Zeile %1: Der Durchmesser muss zwischen 0 und 1000 mm liegen</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::WelcomePage</name>
    <message>
        <location filename="../ui/help/welcome_page.cpp" line="+147"/>
        <source>Welcome to HexaMill</source>
        <translation>Willkommen bei HexaMill</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>New Program</source>
        <translation>Neues Programm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open a Program…</source>
        <translation>Programm öffnen…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Examples</source>
        <comment>example programs shipped with HexaMill</comment>
        <translation>Beispiele</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recent Files</source>
        <translation>Zuletzt geöffnete Dateien</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>None yet: the programs you open are listed here.</source>
        <translation>Noch keine: Hier erscheinen die Programme, die Sie öffnen.</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::WorkOffset</name>
    <message>
        <location filename="../ui/format.cpp" line="-51"/>
        <source>Work offset none</source>
        <comment>status bar: no work offset applies</comment>
        <translation>Nullpunktverschiebung: keine</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Work offset %1</source>
        <comment>status bar: %1 = the offset&apos;s axes, X10 Z-5</comment>
        <translation>Nullpunktverschiebung %1</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>Work offset %1 none</source>
        <comment>status bar: %1 = G55, its offset is zero</comment>
        <translation>Nullpunktverschiebung %1: keine</translation>
    </message>
</context>
<context>
    <name>hexamill::ui::WorkOffsetsDialog</name>
    <message>
        <location filename="../ui/settings/work_offsets_dialog.cpp" line="+168"/>
        <source>Work Offsets</source>
        <translation>Nullpunktverschiebungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Where program zero is for each coordinate system, in machine coordinates; G92 is added to the system in use. A program that runs in G55 is validated and run with the G55 row.</source>
        <translation>Wo der Programmnullpunkt jedes Koordinatensystems liegt, in Maschinenkoordinaten; G92 kommt zum aktiven System hinzu. Ein Programm in G55 wird mit der Zeile G55 geprüft und ausgeführt.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Touch off: the current point is</source>
        <comment>followed by: X = 0 in G55</comment>
        <translation>Werkstück antasten: der aktuelle Punkt ist</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>in</source>
        <comment>touch off: ... X = 0 in G55</comment>
        <translation>in</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Touch Off</source>
        <translation>Antasten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sets the offset so that the machine&apos;s current position reads this value</source>
        <translation>Setzt die Nullpunktverschiebung so, dass die aktuelle Maschinenposition diesen Wert zeigt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Use these offsets: the program is validated again with them</source>
        <translation>Diese Nullpunktverschiebungen verwenden: das Programm wird damit erneut geprüft</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Revert</source>
        <comment>work offsets: back to the offsets in use</comment>
        <translation>Verwerfen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Back to the offsets in use</source>
        <translation>Zurück zu den verwendeten Nullpunktverschiebungen</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>Machine position: %1</source>
        <translation>Maschinenposition: %1</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../ui/application.cpp" line="+148"/>
        <source>CNC HMI and simulator for a five-axis hexapod mill</source>
        <translation>CNC-Bedienoberfläche und Simulator für eine Fünfachs-Hexapod-Fräsmaschine</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>G-code program to open</source>
        <translation>Zu öffnendes G-Code-Programm</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Print the translation files in use and the buttons of a standard dialog, then exit</source>
        <translation>Gibt die verwendeten Übersetzungsdateien und die Schaltflächen eines Standarddialogs aus und beendet das Programm</translation>
    </message>
</context>
</TS>
