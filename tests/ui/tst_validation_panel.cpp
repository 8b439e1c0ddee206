// The validation panel in a machinist's words: real validations of an out-of-reach and a
// too-fast program show a "what to do" hint (Place on the Machine / the line and the actuator),
// the margins in plain words, the leg ranges as a table, and the full message in the table.

#include "hexamill/gcode/parser.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/validate/validator.h"
#include "ui/diagnostics/diagnostics_model.h"
#include "ui/diagnostics/diagnostics_panel.h"

#include <QHeaderView>
#include <QRegularExpression>
#include <QTableView>
#include <QTest>

#include <memory>

using namespace hexamill;
using namespace hexamill::ui;

namespace {

validate::Report validateText(const std::string &text, bool strict = false)
{
    gcode::ParseOptions o = validate::parseOptionsFor(defaultMachine(), {});
    o.fileName = "test.nc";
    auto program = std::make_shared<gcode::Program>(gcode::parseProgram(text, o));
    validate::ValidateOptions options;
    options.strict = strict;
    options.threads = 2;
    return validate::validateProgram(program, defaultMachine(), options).report;
}

/// The row of the first diagnostic with `code`, -1 if none.
int rowOf(const DiagnosticsModel &model, const std::string &code)
{
    for (int row = 0; row < model.rowCount(); ++row)
        if (model.diagnostic(row).code == code)
            return row;
    return -1;
}

} // namespace

class TestValidationPanel : public QObject
{
    Q_OBJECT

private slots:
    void outOfReachSuggestsPlace();
    void tooFastNamesLineAndActuator();
    void summaryInPlainWords();
    void validProgramHasNoHints();
};

void TestValidationPanel::outOfReachSuggestsPlace()
{
    // Z200 is beyond the default machine's stroke maximum on line 3 (tests/core/tst_validate).
    const validate::Report report = validateText("G0 X0 Y0 Z400\nG1 X10 F300\nG1 Z200 F300\nM2\n");
    QVERIFY(!report.valid());
    DiagnosticsPanel panel;
    panel.setReport(report);
    const QString summary = panel.summaryText();
    QVERIFY2(summary.contains(QStringLiteral("What to do:")), qPrintable(summary));
    QVERIFY2(summary.contains(QStringLiteral("Line 3 is out of reach")), qPrintable(summary));
    QVERIFY2(summary.contains(QStringLiteral("Place on the Machine")), qPrintable(summary));
    QVERIFY2(summary.contains(QStringLiteral("Work Offset")), qPrintable(summary));

    // The row's tooltip has the full message and the same hint.
    const int row = rowOf(*panel.model(), "stroke.max");
    QVERIFY(row >= 0);
    const QString tip = panel.model()
                            ->index(row, DiagnosticsModel::MessageColumn)
                            .data(Qt::ToolTipRole)
                            .toString();
    QVERIFY2(tip.startsWith(QString::fromStdString(panel.model()->diagnostic(row).message)),
             qPrintable(tip));
    QVERIFY2(tip.contains(QStringLiteral("Place on the Machine")), qPrintable(tip));

    // The message column is wide enough for the whole message.
    QTableView *view = panel.view();
    const int needed = view->fontMetrics().horizontalAdvance(
        QString::fromStdString(panel.model()->diagnostic(row).message));
    QVERIFY2(view->columnWidth(DiagnosticsModel::MessageColumn) >= needed,
             qPrintable(QStringLiteral("%1 < %2")
                            .arg(view->columnWidth(DiagnosticsModel::MessageColumn))
                            .arg(needed)));
}

void TestValidationPanel::tooFastNamesLineAndActuator()
{
    // F30000 on line 3 asks an actuator for more than it has: an error in strict mode.
    const validate::Report report
        = validateText("G0 X0 Y0 Z400\nG1 X10 F300\nG1 X150 F30000\nM2\n", true);
    QVERIFY(!report.valid());
    DiagnosticsPanel panel;
    panel.setReport(report);
    const int row = rowOf(*panel.model(), "rate.strict");
    QVERIFY(row >= 0);
    const Diagnostic &d = panel.model()->diagnostic(row);
    const QString hint = DiagnosticsModel::hint(d);
    // The actuator the core's message names is the one the hint names.
    const auto at = d.message.find("actuator ");
    QVERIFY(at != std::string::npos);
    const QString actuator = QString::fromStdString(d.message.substr(at + 9, 1));
    QVERIFY2(hint.startsWith(QStringLiteral("Line 3 is too fast for actuator %1.").arg(actuator)),
             qPrintable(hint));
    QVERIFY2(hint.contains(QStringLiteral("Strict Rate Check")), qPrintable(hint));
    QVERIFY2(panel.summaryText().contains(hint.toHtmlEscaped()), qPrintable(panel.summaryText()));

    // Without strict mode the planner slows the move down: a warning, with its own hint.
    DiagnosticsPanel relaxed;
    relaxed.setReport(validateText("G0 X0 Y0 Z400\nG1 X10 F300\nG1 X150 F30000\nM2\n"));
    const int slowed = rowOf(*relaxed.model(), "feed.limited");
    QVERIFY(slowed >= 0);
    QVERIFY2(relaxed.summaryText().contains(QStringLiteral("Line 3 runs slower than programmed")),
             qPrintable(relaxed.summaryText()));
}

void TestValidationPanel::summaryInPlainWords()
{
    DiagnosticsPanel panel;
    panel.setReport(validateText("G0 X0 Y0 Z400\nG1 X10 F300\nG1 Y10\nM2\n"));
    const QString summary = panel.summaryText();
    // No jargon: what each margin is, with its unit.
    QVERIFY2(!summary.contains(QStringLiteral("leg gap")), qPrintable(summary));
    // The old "condition 3.4": a bare number after the word.
    QVERIFY2(!summary.contains(QRegularExpression(QStringLiteral("condition [0-9]"))),
             qPrintable(summary));
    QVERIFY2(summary.contains(QStringLiteral("Stiffness: condition number up to ")),
             qPrintable(summary));
    QVERIFY2(summary.contains(QStringLiteral("Smallest stroke margin: ")), qPrintable(summary));
    QVERIFY2(summary.contains(QStringLiteral("mm (surface to surface)")), qPrintable(summary));
    // The leg ranges: a table, one column per actuator, with both rows.
    QVERIFY2(summary.contains(QStringLiteral("<table")), qPrintable(summary));
    QCOMPARE(summary.count(QStringLiteral("<th align='right'>")), 6);
    QVERIFY(summary.contains(QStringLiteral("shortest [mm]")));
    QVERIFY(summary.contains(QStringLiteral("longest [mm]")));
}

void TestValidationPanel::validProgramHasNoHints()
{
    DiagnosticsPanel panel;
    panel.setReport(validateText("G0 X0 Y0 Z400\nG1 X10 F300\nM2\n"));
    QVERIFY2(!panel.summaryText().contains(QStringLiteral("What to do:")),
             qPrintable(panel.summaryText()));
    panel.clear();
    QVERIFY(!panel.summaryText().contains(QStringLiteral("What to do:")));
}

QTEST_MAIN(TestValidationPanel)
#include "tst_validation_panel.moc"
