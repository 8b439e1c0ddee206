#pragma once

#include "hexamill/validate/validator.h"

#include <QWidget>

#include <optional>
#include <vector>

class QLabel;
class QLineEdit;
class QTableView;
class QToolButton;

namespace hexamill::ui {

class DiagnosticsModel;
class DiagnosticsFilter;

/// The validation panel: a summary (valid or not, cycle time, envelope, legs, worst margins,
/// binding limits) above a sortable, filterable table of diagnostics; double-click jumps to
/// the line (fileLineActivated() for a line of a subroutine file).
class DiagnosticsPanel : public QWidget
{
    Q_OBJECT

public:
    explicit DiagnosticsPanel(QWidget *parent = nullptr);

    /// `workOffset`: the offset the program was validated with, named in the summary.
    /// `system` (0 = G54 ... 8 = G59.3) and `g92` name where it comes from.
    void setReport(const validate::Report &report, const gcode::Position &workOffset = {},
                   int system = 0, bool g92 = false);
    void setBusy(const QString &what); ///< shown instead of the summary while analysing
    /// A message from the machine (LinuxCNC's `get error`: an Error, its operator messages: a
    /// Note) at `line` of the program (0: none), code "linuxcnc.error" / "linuxcnc.message".
    /// Kept under the program's diagnostics (also when it is validated again) until
    /// clearMachineMessages(); the last 200 only.
    void addMachineMessage(Severity severity, const QString &text, int line);
    void clearMachineMessages();
    const std::vector<Diagnostic> &machineMessages() const { return m_machineMessages; }
    void clear();

    DiagnosticsModel *model() const { return m_model; }
    DiagnosticsFilter *filter() const { return m_filter; }
    QTableView *view() const { return m_view; }
    QString summaryText() const;

    /// Summary of a report as rich text (also for the status bar tooltip).
    static QString summaryHtml(const validate::Report &report);
    static QString summaryHtml(const validate::Summary &summary, bool planned);
    /// What bounds the speed, in words of the UI's language ("actuator 4 speed"; F stays F).
    static QString limitText(const motion::LimitKey &key);

signals:
    /// A diagnostic of the program's own file was activated.
    void lineActivated(int line, int column);
    /// A diagnostic of another file (a subroutine file the program calls) was activated.
    void fileLineActivated(const QString &file, int line, int column);

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();
    void updateCounts();
    void showSummary();
    /// "Speed bound by: F 60 %, actuator 2 speed 40 %" (empty when nothing moved).
    static QString bindingLimitsHtml(const validate::Summary &summary);
    /// The shortest and longest length of each leg, as a small table.
    static QString legTableHtml(const validate::Summary &summary);
    /// The margins to the machine's limits, one per line, in plain words.
    static QString marginsHtml(const validate::Summary &summary);
    /// "What to do:" and one hint per kind of problem the shown report has.
    QString hintsHtml() const;
    /// The first diagnostic of each code that has a hint, errors first (at most six).
    static std::vector<Diagnostic> firstOfEachKind(const std::vector<Diagnostic> &all);

    /// The summary shown, kept to show it again in another language (none: no program).
    std::optional<validate::Summary> m_shown;
    bool m_planned = false;         ///< the shown report's program was planned
    gcode::Position m_workOffset{}; ///< the shown report's work offset
    int m_workSystem = 0;
    bool m_workG92 = false;
    std::vector<Diagnostic> m_firstOfKind; ///< of the shown report, for the hints
    bool m_busy = false;                   ///< the summary line shows setBusy()'s text

    std::vector<Diagnostic> m_machineMessages;
    DiagnosticsModel *m_model;
    DiagnosticsFilter *m_filter;
    QTableView *m_view;
    QLabel *m_summary;
    QLineEdit *m_search;
    QToolButton *m_buttons[3];
};

} // namespace hexamill::ui
