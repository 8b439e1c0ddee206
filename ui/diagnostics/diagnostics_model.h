#pragma once

#include "hexamill/common/diagnostic.h"

#include <QAbstractTableModel>
#include <QSortFilterProxyModel>

#include <string>
#include <vector>

namespace hexamill::ui {

/// The diagnostics of the current program as a table: severity, line, column, code, message.
/// A diagnostic from another file than the program's own (a subroutine file) shows that
/// file's name with its line ("fs_rect.ngc:12"; FileRole gives the path) and sorts after
/// those of the program.
class DiagnosticsModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column {
        SeverityColumn,
        LineColumn,
        ColumnColumn,
        CodeColumn,
        MessageColumn,
        ColumnCount
    };
    enum Role {
        SeverityRole = Qt::UserRole + 1,
        LineRole,
        ColumnRole,
        FileRole ///< the path of another file than the program's, else empty
    };

    explicit DiagnosticsModel(QObject *parent = nullptr);

    /// `mainFile`: the program's own file as the diagnostics name it (Program::fileName).
    void setDiagnostics(std::vector<Diagnostic> diagnostics, const std::string &mainFile = {});
    /// Adds diagnostics after the others (the machine's messages: LinuxCNC's errors).
    void appendDiagnostics(const std::vector<Diagnostic> &diagnostics);
    /// Removes the diagnostics whose code starts with `prefix`.
    void removeCodePrefix(const std::string &prefix);
    /// Whether a diagnostic is from another file than the program's own.
    bool isOtherFile(const Diagnostic &d) const;
    const Diagnostic &diagnostic(int row) const { return m_items[std::size_t(row)]; }
    int count(Severity severity) const;
    /// What to do about a diagnostic, in a machinist's words, keyed on its stable code: out of
    /// reach -> Place on the Machine or a work offset; too fast -> the line and the actuator
    /// that limits it. Empty for notes. Shown in the message's tooltip and the panel's summary.
    static QString hint(const Diagnostic &d);
    /// Tells the views that the headers and severity names are in another language now.
    void retranslate();

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    std::vector<Diagnostic> m_items;
    std::string m_mainFile;
    int m_counts[3] = {0, 0, 0};
};

/// Filters by severity and by text (in code or message); sorts numerically by line/column.
class DiagnosticsFilter : public QSortFilterProxyModel
{
    Q_OBJECT

public:
    explicit DiagnosticsFilter(QObject *parent = nullptr);
    void setSeverityVisible(Severity severity, bool visible);
    bool severityVisible(Severity severity) const { return m_visible[int(severity)]; }
    void setText(const QString &text);

protected:
    bool filterAcceptsRow(int row, const QModelIndex &parent) const override;
    bool lessThan(const QModelIndex &left, const QModelIndex &right) const override;

private:
    bool m_visible[3] = {true, true, true};
    QString m_text;
};

} // namespace hexamill::ui
