#pragma once

#include "hexamill/gcode/parser.h"

#include <QDialog>
#include <QString>
#include <QStringList>

class QTableWidget;

namespace hexamill::ui {

/// The tool table (number, length, diameter, description) used by G43 H and M6; stored as JSON
/// beside the machine file (`<machine>.tools.json`), or in the configuration folder for the
/// built-in machine.
QString toolTablePath(const QString &machineFile);
gcode::ToolTable loadToolTable(const QString &path, QString *error = nullptr);
bool saveToolTable(const QString &path, const gcode::ToolTable &tools, QString *error);

/// Edits the tool table; imports and exports LinuxCNC tool table files (`.tbl`, lengths in
/// mm: gcode/tool_table.h).
class ToolTableDialog : public QDialog
{
    Q_OBJECT

public:
    ToolTableDialog(const gcode::ToolTable &tools, QWidget *parent = nullptr);
    gcode::ToolTable tools() const;

    /// Replaces the rows with the tools of a `.tbl` file. A file with errors changes nothing;
    /// `problems` gets every error and warning as `file:line:column: message` lines. False
    /// when nothing was imported.
    bool importTbl(const QString &path, QString *problems);
    /// Writes the rows as a `.tbl` file; false with `error` set when a row is not valid (as
    /// OK would refuse it) or the file cannot be written.
    bool exportTbl(const QString &path, QString *error) const;

public slots:
    void accept() override;

private:
    void addRow(int number, const gcode::ToolEntry &entry);
    /// Why rows cannot be kept (bad numbers, a tool listed twice); empty when all can.
    QStringList rowProblems() const;
    QTableWidget *m_table;
};

} // namespace hexamill::ui
