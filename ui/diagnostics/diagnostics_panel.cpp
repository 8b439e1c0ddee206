#include "ui/diagnostics/diagnostics_panel.h"

#include "hexamill/common/units.h"
#include "ui/diagnostics/diagnostics_model.h"
#include "ui/format.h"

#include <QCoreApplication>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace hexamill::ui {

DiagnosticsPanel::DiagnosticsPanel(QWidget *parent)
    : QWidget(parent)
{
    m_model = new DiagnosticsModel(this);
    m_filter = new DiagnosticsFilter(this);
    m_filter->setSourceModel(m_model);
    m_filter->setSortRole(Qt::DisplayRole);

    m_summary = new QLabel(this);
    m_summary->setWordWrap(true);
    m_summary->setTextFormat(Qt::RichText);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto *bar = new QHBoxLayout;
    for (int s = 2; s >= 0; --s) {
        auto *b = new QToolButton(this);
        b->setCheckable(true);
        b->setChecked(true);
        b->setToolButtonStyle(Qt::ToolButtonTextOnly);
        connect(b, &QToolButton::toggled, this,
                [this, s](bool on) { m_filter->setSeverityVisible(Severity(s), on); });
        bar->addWidget(b);
        m_buttons[s] = b;
    }
    m_search = new QLineEdit(this);
    m_search->setClearButtonEnabled(true);
    connect(m_search, &QLineEdit::textChanged, m_filter, &DiagnosticsFilter::setText);
    bar->addWidget(m_search, 1);

    m_view = new QTableView(this);
    m_view->setModel(m_filter);
    m_view->setSortingEnabled(true);
    m_view->sortByColumn(DiagnosticsModel::LineColumn, Qt::AscendingOrder);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->setTabKeyNavigation(false); // read-only: Tab goes on, the arrows move in it
    m_view->setWordWrap(false);
    m_view->verticalHeader()->hide();
    m_view->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
    m_view->horizontalHeader()->setStretchLastSection(true);
    m_view->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    m_view->setColumnWidth(DiagnosticsModel::SeverityColumn, 90);
    m_view->setColumnWidth(DiagnosticsModel::LineColumn, 60);
    m_view->setColumnWidth(DiagnosticsModel::ColumnColumn, 45);
    m_view->setColumnWidth(DiagnosticsModel::CodeColumn, 150);
    auto activate = [this](const QModelIndex &index) {
        const QModelIndex src = m_filter->mapToSource(index);
        const Diagnostic &d = m_model->diagnostic(src.row());
        if (m_model->isOtherFile(d))
            emit fileLineActivated(QString::fromStdString(d.file), int(d.line),
                                   int(std::max(1u, d.column)));
        else if (d.line > 0)
            emit lineActivated(int(d.line), int(std::max(1u, d.column)));
    };
    connect(m_view, &QTableView::doubleClicked, this, activate);
    connect(m_view, &QTableView::activated, this, activate);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_summary);
    layout->addLayout(bar);
    layout->addWidget(m_view, 1);
    retranslate();
}

void DiagnosticsPanel::retranslate()
{
    static const char *const tips[3]
        = {QT_TR_NOOP("Show or hide notes"), QT_TR_NOOP("Show or hide warnings"),
           QT_TR_NOOP("Show or hide errors")};
    for (int s = 0; s < 3; ++s)
        m_buttons[s]->setToolTip(tr(tips[s]));
    m_search->setPlaceholderText(tr("Filter by code or message"));
    m_model->retranslate();
    updateCounts();
    if (!m_busy)
        showSummary();
}

void DiagnosticsPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

void DiagnosticsPanel::updateCounts()
{
    m_buttons[int(Severity::Note)]->setText(
        tr("%n note(s)", nullptr, m_model->count(Severity::Note)));
    // The validator lists at most so many of each kind; the summary counts them all. When the
    // list is shorter, the buttons say so: "200 of 886 errors shown", not "200 errors".
    const int warnings = m_model->count(Severity::Warning);
    const int errors = m_model->count(Severity::Error);
    const int allWarnings = m_shown ? int(m_shown->warnings) : warnings;
    const int allErrors = m_shown ? int(m_shown->errors) : errors;
    m_buttons[int(Severity::Warning)]->setText(
        warnings < allWarnings
            ? tr("%1 of %n warning(s) shown", "%1 listed of %n found", allWarnings).arg(warnings)
            : tr("%n warning(s)", nullptr, warnings));
    m_buttons[int(Severity::Error)]->setText(
        errors < allErrors
            ? tr("%1 of %n error(s) shown", "%1 listed of %n found", allErrors).arg(errors)
            : tr("%n error(s)", nullptr, errors));
}

void DiagnosticsPanel::showSummary()
{
    // The work offset it was validated with is part of the verdict: valid at this offset.
    m_summary->setText(
        m_shown ? QStringLiteral("%1<br>%2%3")
                      .arg(summaryHtml(*m_shown, m_planned),
                           workOffsetText(m_workOffset, m_workSystem, m_workG92).toHtmlEscaped(),
                           hintsHtml())
                : tr("No program loaded."));
}

QString DiagnosticsPanel::summaryHtml(const validate::Report &r)
{
    return summaryHtml(r.summary, r.planned);
}

QString DiagnosticsPanel::summaryHtml(const validate::Summary &s, bool planned)
{
    const QString errors = tr("%n error(s)", nullptr, int(s.errors));
    const QString warnings = tr("%n warning(s)", nullptr, int(s.warnings));
    QString html;
    if (s.valid)
        html = s.warnings == 0
                   ? tr("<b style='color:#2a8a3a'>Valid</b> on this machine")
                   : tr("<b style='color:#2a8a3a'>Valid</b> on this machine, %1", "%1 = warnings")
                         .arg(warnings);
    else
        html = s.warnings == 0
                   ? tr("<b style='color:#c03030'>Not valid</b>: %1", "%1 = errors").arg(errors)
                   : tr("<b style='color:#c03030'>Not valid</b>: %1, %2",
                        "%1 = errors, %2 = warnings")
                         .arg(errors, warnings);
    if (!planned)
        return html;
    html += QStringLiteral("<br>");
    html += tr("Cycle time <b>%1</b>, path %2 mm, %3, %4", "%3 = lines, %4 = moves")
                .arg(formatDuration(s.cycleTimeS))
                .arg(s.pathLengthMm, 0, 'f', 1)
                .arg(tr("%n line(s)", "program lines", int(s.lines)),
                     tr("%n move(s)", "motion blocks", int(s.motions)));
    html += QStringLiteral("<br>");
    html += tr("The tool tip moves within X %1…%2  Y %3…%4  Z %5…%6 mm")
                .arg(s.envelopeMin.x(), 0, 'f', 1)
                .arg(s.envelopeMax.x(), 0, 'f', 1)
                .arg(s.envelopeMin.y(), 0, 'f', 1)
                .arg(s.envelopeMax.y(), 0, 'f', 1)
                .arg(s.envelopeMin.z(), 0, 'f', 1)
                .arg(s.envelopeMax.z(), 0, 'f', 1);
    html += legTableHtml(s) + marginsHtml(s) + bindingLimitsHtml(s);
    return html;
}

QString DiagnosticsPanel::legTableHtml(const validate::Summary &s)
{
    // One column per actuator: six short columns read at a glance, and never wrap mid-range.
    QString header = QStringLiteral("<th align='left'>%1</th>").arg(tr("Actuator").toHtmlEscaped());
    QString shortest = QStringLiteral("<td>%1</td>").arg(tr("shortest [mm]").toHtmlEscaped());
    QString longest = QStringLiteral("<td>%1</td>").arg(tr("longest [mm]").toHtmlEscaped());
    for (int i = 0; i < 6; ++i) {
        header += QStringLiteral("<th align='right'>%1</th>").arg(i + 1);
        shortest += QStringLiteral("<td align='right'>%1</td>").arg(s.legs[i].minMm, 0, 'f', 1);
        longest += QStringLiteral("<td align='right'>%1</td>").arg(s.legs[i].maxMm, 0, 'f', 1);
    }
    return QStringLiteral("<table cellspacing='0' cellpadding='2'><tr>%1</tr><tr>%2</tr>"
                          "<tr>%3</tr></table>")
        .arg(header, shortest, longest);
}

QString DiagnosticsPanel::marginsHtml(const validate::Summary &s)
{
    // What each margin means, said in full: no "condition" or "leg gap".
    QStringList lines;
    lines << tr("Smallest stroke margin: %1 mm (actuator %2, line %3)")
                 .arg(s.worstStrokeMarginMm, 0, 'f', 2)
                 .arg(s.worstStrokeLeg + 1)
                 .arg(s.worstStrokeLine);
    lines << tr("Smallest joint angle margin: %1°").arg(radToDeg(s.worstJointMarginRad), 0, 'f', 1);
    lines << tr("Stiffness: condition number up to %1 (1 is ideal; the larger, the closer the "
                "platform comes to a pose where it goes soft)")
                 .arg(s.maxConditionNumber, 0, 'f', 1);
    lines << tr("Closest two legs come to each other: %1 mm (surface to surface)")
                 .arg(s.minLegClearanceMm, 0, 'f', 1);
    // No <br> first: it follows the leg table, a block of its own.
    for (QString &line : lines)
        line = line.toHtmlEscaped();
    return lines.join(QStringLiteral("<br>"));
}

QString DiagnosticsPanel::hintsHtml() const
{
    if (m_firstOfKind.empty())
        return {};
    QString html = QStringLiteral("<br><b>%1</b>").arg(tr("What to do:").toHtmlEscaped());
    for (const Diagnostic &d : m_firstOfKind)
        html += QStringLiteral("<br>• ") + DiagnosticsModel::hint(d).toHtmlEscaped();
    return html;
}

QString DiagnosticsPanel::bindingLimitsHtml(const validate::Summary &s)
{
    // In the order of the reports (JSON, CLI), whatever the language.
    const auto uses = validate::bindingLimitsInReportOrder(s);
    double total = 0;
    for (const auto &[key, use] : uses)
        total += use.seconds;
    if (!(total > 0))
        return {};
    QStringList parts;
    for (const auto &[key, use] : uses)
        if (use.seconds / total >= 0.005)
            parts << QStringLiteral("%1 %2 %")
                         .arg(limitText(key))
                         .arg(100.0 * use.seconds / total, 0, 'f', 0);
    return QStringLiteral("<br>") + tr("Speed bound by: %1").arg(parts.join(QStringLiteral(", ")));
}

QString DiagnosticsPanel::limitText(const motion::LimitKey &key)
{
    using motion::LimitKind;
    // The context "hexamill::ui::Limit" and the texts of the translations as they were; written
    // out in full, so that lupdate finds them.
    const int leg = key.actuator + 1;
    switch (key.kind) {
    case LimitKind::Feed: // the G-code word F stays F in every language
        return QString::fromStdString(motion::limitName(key));
    case LimitKind::Rapid:
        return QCoreApplication::translate("hexamill::ui::Limit", "rapid rate",
                                           "speed bound by: G0");
    case LimitKind::MaxFeed:
        return QCoreApplication::translate("hexamill::ui::Limit", "maximum feed",
                                           "speed bound by: the machine's maximum feed");
    case LimitKind::Unlimited:
        return QCoreApplication::translate("hexamill::ui::Limit", "F (actuator limits ignored)",
                                           "speed bound by: the programmed feed, strict mode off");
    case LimitKind::None:
        return QCoreApplication::translate("hexamill::ui::Limit", "none",
                                           "speed bound by: nothing");
    case LimitKind::ActuatorSpeed:
        return QCoreApplication::translate("hexamill::ui::Limit", "actuator %1 speed",
                                           "speed bound by: an actuator's velocity limit")
            .arg(leg);
    case LimitKind::ActuatorAcceleration:
        return QCoreApplication::translate("hexamill::ui::Limit", "actuator %1 acceleration",
                                           "speed bound by: an actuator's acceleration limit")
            .arg(leg);
    case LimitKind::ActuatorJerk:
        return QCoreApplication::translate("hexamill::ui::Limit", "actuator %1 jerk",
                                           "speed bound by: an actuator's jerk limit")
            .arg(leg);
    }
    return QString::fromStdString(motion::limitName(key));
}

void DiagnosticsPanel::setReport(const validate::Report &report, const gcode::Position &workOffset,
                                 int system, bool g92)
{
    m_workOffset = workOffset;
    m_workSystem = system;
    m_workG92 = g92;
    m_model->setDiagnostics(report.diagnostics,
                            report.program ? report.program->fileName : std::string());
    m_model->appendDiagnostics(m_machineMessages);
    // "file.ngc:12" for the lines of subroutine files: wider than a line number.
    const bool otherFiles
        = std::any_of(report.diagnostics.begin(), report.diagnostics.end(),
                      [this](const Diagnostic &d) { return m_model->isOtherFile(d); });
    if (otherFiles)
        m_view->resizeColumnToContents(DiagnosticsModel::LineColumn);
    m_firstOfKind = firstOfEachKind(report.diagnostics);
    // The message column as wide as its longest message (scrolls sideways), never cut off.
    m_view->resizeColumnToContents(DiagnosticsModel::MessageColumn);
    m_shown = report.summary;
    m_planned = report.planned;
    m_busy = false;
    showSummary();
    updateCounts();
}

void DiagnosticsPanel::addMachineMessage(Severity severity, const QString &text, int line)
{
    Diagnostic d;
    d.line = std::uint32_t(std::max(0, line));
    d.column = line > 0 ? 1 : 0;
    d.severity = severity;
    d.code = severity == Severity::Error ? "linuxcnc.error" : "linuxcnc.message";
    d.message = text.toStdString();
    constexpr std::size_t kMaxMachineMessages = 200;
    if (m_machineMessages.size() == kMaxMachineMessages) {
        // Drop the oldest: the model is rebuilt from the report's rows and the kept ones.
        m_machineMessages.erase(m_machineMessages.begin());
        m_model->removeCodePrefix("linuxcnc.");
        m_model->appendDiagnostics(m_machineMessages);
    }
    m_machineMessages.push_back(d);
    m_model->appendDiagnostics({d});
    updateCounts();
}

void DiagnosticsPanel::clearMachineMessages()
{
    if (m_machineMessages.empty())
        return;
    m_machineMessages.clear();
    m_model->removeCodePrefix("linuxcnc.");
    updateCounts();
}

void DiagnosticsPanel::setBusy(const QString &what)
{
    m_busy = true;
    m_summary->setText(what);
}

std::vector<Diagnostic> DiagnosticsPanel::firstOfEachKind(const std::vector<Diagnostic> &all)
{
    // Errors before warnings; within a severity, the order of the report (by line).
    constexpr std::size_t kMaxHints = 6;
    std::vector<Diagnostic> kinds;
    for (const Severity severity : {Severity::Error, Severity::Warning})
        for (const Diagnostic &d : all) {
            if (d.severity != severity || kinds.size() == kMaxHints)
                continue;
            const bool seen = std::any_of(kinds.begin(), kinds.end(),
                                          [&d](const Diagnostic &k) { return k.code == d.code; });
            if (!seen && !DiagnosticsModel::hint(d).isEmpty())
                kinds.push_back(d);
        }
    return kinds;
}

void DiagnosticsPanel::clear()
{
    m_firstOfKind.clear();
    m_model->setDiagnostics({});
    m_model->appendDiagnostics(m_machineMessages);
    m_shown.reset();
    m_busy = false;
    showSummary();
    updateCounts();
}

QString DiagnosticsPanel::summaryText() const
{
    return m_summary->text();
}

} // namespace hexamill::ui
