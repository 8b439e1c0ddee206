<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US" sourcelanguage="en">
<context>
    <name>hexamill::ui::ChartsPanel</name>
    <message numerus="yes">
        <location filename="../ui/charts/chart_toolbar.cpp" line="+111"/>
        <source>%Ln sample(s) · %1 s</source>
        <comment>chart status</comment>
        <translation>
            <numerusform>%Ln sample · %1 s</numerusform>
            <numerusform>%Ln samples · %1 s</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>hexamill::ui::DiagnosticsPanel</name>
    <message numerus="yes">
        <location filename="../ui/diagnostics/diagnostics_panel.cpp" line="+112"/>
        <source>%n note(s)</source>
        <translation>
            <numerusform>%n note</numerusform>
            <numerusform>%n notes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+9"/>
        <source>%1 of %n warning(s) shown</source>
        <comment>%1 listed of %n found</comment>
        <translation>
            <numerusform>%1 of %n warning shown</numerusform>
            <numerusform>%1 of %n warnings shown</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <location line="+26"/>
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n warning</numerusform>
            <numerusform>%n warnings</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="-23"/>
        <source>%1 of %n error(s) shown</source>
        <comment>%1 listed of %n found</comment>
        <translation>
            <numerusform>%1 of %n error shown</numerusform>
            <numerusform>%1 of %n errors shown</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <location line="+21"/>
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n error</numerusform>
            <numerusform>%n errors</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+20"/>
        <source>%n line(s)</source>
        <comment>program lines</comment>
        <translation>
            <numerusform>%n line</numerusform>
            <numerusform>%n lines</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n move(s)</source>
        <comment>motion blocks</comment>
        <translation>
            <numerusform>%n move</numerusform>
            <numerusform>%n moves</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>hexamill::ui::MainWindow</name>
    <message numerus="yes">
        <location filename="../ui/main_window_files.cpp" line="+166"/>
        <source>%1: %Ln lines, shown read-only (programs over %2 MB are not edited here, so that opening them stays instant).</source>
        <translation>
            <numerusform>%1: %Ln line, shown read-only (programs over %2 MB are not edited here, so that opening them stays instant).</numerusform>
            <numerusform>%1: %Ln lines, shown read-only (programs over %2 MB are not edited here, so that opening them stays instant).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/main_window.cpp" line="+513"/>
        <source>&lt;span style=&apos;color:#c03030&apos;&gt;%n error(s)&lt;/span&gt;</source>
        <translation>
            <numerusform>&lt;span style=&apos;color:#c03030&apos;&gt;%n error&lt;/span&gt;</numerusform>
            <numerusform>&lt;span style=&apos;color:#c03030&apos;&gt;%n errors&lt;/span&gt;</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/main_window_offsets.cpp" line="+127"/>
        <source>Validated there from where the machine stands, the program is not valid: %n error(s); the validation panel lists them after Yes.</source>
        <translation>
            <numerusform>Validated there from where the machine stands, the program is not valid: %n error; the validation panel lists it after Yes.</numerusform>
            <numerusform>Validated there from where the machine stands, the program is not valid: %n errors; the validation panel lists them after Yes.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>hexamill::ui::ToolTableDialog</name>
    <message numerus="yes">
        <location filename="../ui/settings/tool_table.cpp" line="+142"/>
        <source>%n tool(s) imported from %1, with warnings:

%2</source>
        <translation>
            <numerusform>%n tool imported from %1, with warnings:

%2</numerusform>
            <numerusform>%n tools imported from %1, with warnings:

%2</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+46"/>
        <source>… and %n more</source>
        <translation>
            <numerusform>… and %n more</numerusform>
            <numerusform>… and %n more</numerusform>
        </translation>
    </message>
</context>
</TS>
