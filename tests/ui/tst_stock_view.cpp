// The stock in 3D (issue 16 item 10), offscreen: the stock entity is where the work frame
// puts it (world transform of the box and the fixture), the analysis picks the operator's
// numbers, else the STOCK comment, else the extents, and the path lies in the placed stock;
// a bad comment is a warning at its line and column; the operator's numbers are stored with
// the program; the Stock dialog and the View menu's toggle.

#include "hexamill/validate/stock.h"
#include "hexamill/validate/validator.h"
#include "quiet_prompter.h"
#include "ui/analysis.h"
#include "ui/main_window.h"
#include "ui/program_session.h"
#include "ui/run_controls.h"
#include "ui/settings/stock_dialog.h"
#include "ui/view3d/scene_nodes.h"
#include "ui/view3d/stock_entity.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QRadioButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <Qt3DCore/QTransform>
#include <Qt3DRender/QLayer>

using namespace hexamill;
using namespace hexamill::ui;
using validate::StockBox;
using validate::StockFrame;

namespace {

bool closeTo(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double tol = 1e-3)
{
    return (a - b).cwiseAbs().maxCoeff() <= tol;
}

QString text(const Eigen::Vector3d &v)
{
    return QStringLiteral("(%1, %2, %3)").arg(v.x()).arg(v.y()).arg(v.z());
}

/// Where the entity's unit cube (−0.5 … 0.5) lies in the machine frame.
StockBox worldBox(const Qt3DCore::QEntity *entity)
{
    const QMatrix4x4 m = worldMatrix(entity);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (int k = 0; k < 8; ++k) {
        const QVector3D p
            = m.map(QVector3D(k & 1 ? 0.5f : -0.5f, k & 2 ? 0.5f : -0.5f, k & 4 ? 0.5f : -0.5f));
        lo = lo.cwiseMin(toEigen(p));
        hi = hi.cwiseMax(toEigen(p));
    }
    return {lo, hi};
}

/// A 40 × 30 mm pocket 6 mm deep, Z0 on top, with its stock comment on `commentLine`.
QByteArray pocket(const QByteArray &comment = "(STOCK X-5 Y-5 Z-10 W50 L40 H10)")
{
    return "(pocket)\n" + comment
           + "\nG21 G90 G17\nG0 X0 Y0 Z5\nG1 Z-6 F300\nG1 X40\nG1 Y30\nG1 X0\nG1 Y0\n"
             "G0 Z5\nM30\n";
}

AnalysisInput inputFor(const QByteArray &program, const gcode::Position &g54)
{
    AnalysisInput in;
    in.text = program;
    in.fileName = QStringLiteral("pocket.ngc");
    in.machine = defaultMachine();
    in.workOffsets[0] = g54;
    return in;
}

const gcode::Position kPlaced{-20, -15, 360, 0, 0, 0}; ///< a G54 the default machine reaches

} // namespace

class TestStockView : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init() { QSettings().clear(); }

    void boxIsWhereTheWorkFrameSays();
    void rotatedFrameTurnsTheBox();
    void fixtureFromTableToStock();
    void hiddenAndCleared();
    void analysisTakesCommentThenOperatorThenExtents();
    void pathLiesInThePlacedStock();
    void badCommentIsAWarningAtItsColumn();
    void operatorStockIsStoredWithTheProgram();
    void dialogGivesTheNumbers();
    void windowShowsAndTogglesTheStock();
};

void TestStockView::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("HexaMillTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_stock_view"));
}

void TestStockView::boxIsWhereTheWorkFrameSays()
{
    Qt3DCore::QEntity root; // (owns the layer: an entity adopts a parentless component)
    StockEntity &e = *new StockEntity(new Qt3DRender::QLayer(&root), &root);
    QVERIFY(!e.box()->isEnabled());
    const StockBox stock{{-5, -5, -10}, {45, 35, 0}};
    StockFrame frame;
    frame.origin = {-20, -15, 360};
    frame.local = {1, 2, 3}; // G92 on top
    e.setStock(stock, frame);
    QVERIFY(e.hasStock() && e.box()->isEnabled() && e.edges()->isEnabled());
    const StockBox w = worldBox(e.box());
    // machine = origin + local + work
    QVERIFY2(closeTo(w.min, {-24, -18, 353}), qPrintable(text(w.min)));
    QVERIFY2(closeTo(w.max, {26, 22, 363}), qPrintable(text(w.max)));
    // A new work offset moves it (the same stock).
    frame.origin = {0, 0, 300};
    frame.local = {0, 0, 0};
    e.setStock(stock, frame);
    QVERIFY(closeTo(worldBox(e.box()).min, {-5, -5, 290}));
}

void TestStockView::rotatedFrameTurnsTheBox()
{
    Qt3DCore::QEntity root; // (owns the layer: an entity adopts a parentless component)
    StockEntity &e = *new StockEntity(new Qt3DRender::QLayer(&root), &root);
    StockFrame frame;
    frame.origin = {100, 0, 300};
    frame.rotationDeg = 90; // G10 L2 R90
    const StockBox stock{{0, 0, -1}, {20, 10, 0}};
    e.setStock(stock, frame);
    const StockBox w = worldBox(e.box());
    const StockBox expected = validate::machineBounds(stock, frame);
    QVERIFY2(closeTo(w.min, expected.min) && closeTo(w.max, expected.max),
             qPrintable(text(w.min) + text(w.max)));
    QVERIFY(closeTo(w.min, {90, 0, 299}));
}

void TestStockView::fixtureFromTableToStock()
{
    Qt3DCore::QEntity root; // (owns the layer: an entity adopts a parentless component)
    StockEntity &e = *new StockEntity(new Qt3DRender::QLayer(&root), &root);
    StockFrame frame;
    frame.origin = {10, 20, 360};
    e.setStock(StockBox{{0, 0, -20}, {100, 50, 0}}, frame);
    // The stock's bottom is at machine z 340: a fixture from the table top (z 0) up to it.
    QCOMPARE(e.fixtureHeightMm(), 340.0);
    QVERIFY(e.fixture()->isEnabled());
    const StockBox f = worldBox(e.fixture());
    QVERIFY2(std::abs(f.min.z()) < 1e-3 && std::abs(f.max.z() - 340.0) < 1e-3,
             qPrintable(text(f.min) + text(f.max)));
    // Under the stock, narrower than it.
    QVERIFY(f.min.x() > 10.0 && f.max.x() < 110.0 && f.min.y() > 20.0 && f.max.y() < 70.0);
    // The outline lies on the table under the stock.
    const QMatrix4x4 o = worldMatrix(e.outline());
    const Eigen::Vector3d corner = toEigen(o.map(QVector3D(-0.5f, -0.5f, 0.0f)));
    QVERIFY2(closeTo(corner, {10, 20, 1}), qPrintable(text(corner)));
    QVERIFY(e.outline()->isEnabled());

    // Into the table: no fixture, no outline.
    frame.origin = {0, 0, 5};
    e.setStock(StockBox{{0, 0, -20}, {100, 50, 0}}, frame);
    QCOMPARE(e.fixtureHeightMm(), 0.0);
    QVERIFY(!e.fixture()->isEnabled());
    QVERIFY(!e.outline()->isEnabled());
}

void TestStockView::hiddenAndCleared()
{
    Qt3DCore::QEntity root; // (owns the layer: an entity adopts a parentless component)
    StockEntity &e = *new StockEntity(new Qt3DRender::QLayer(&root), &root);
    StockFrame frame;
    frame.origin = {0, 0, 300};
    e.setStock(StockBox{{0, 0, -20}, {100, 50, 0}}, frame);
    e.setShown(false);
    QVERIFY(!e.box()->isEnabled() && !e.fixture()->isEnabled() && !e.edges()->isEnabled());
    e.setShown(true);
    QVERIFY(e.box()->isEnabled() && e.fixture()->isEnabled());
    e.setStock(std::nullopt, frame);
    QVERIFY(!e.hasStock() && !e.box()->isEnabled() && !e.fixture()->isEnabled());
    // A box without volume is no stock.
    e.setStock(StockBox{{0, 0, 0}, {10, 10, 0}}, frame);
    QVERIFY(!e.hasStock());
}

void TestStockView::analysisTakesCommentThenOperatorThenExtents()
{
    const auto noProgress = [](double) { return true; };
    AnalysisInput in = inputFor(pocket(), kPlaced);
    auto r = AnalysisController::run(in, noProgress);
    QVERIFY(r);
    QCOMPARE(r->stockSource, validate::StockSource::Comment);
    QVERIFY(r->stock && closeTo(r->stock->min, {-5, -5, -10})
            && closeTo(r->stock->max, {45, 35, 0}));
    QVERIFY(closeTo(r->stockFrame.origin, {-20, -15, 360}));

    in.operatorStock = StockBox{{-10, -10, -12}, {50, 40, 0}};
    r = AnalysisController::run(in, noProgress);
    QCOMPARE(r->stockSource, validate::StockSource::Operator);
    QVERIFY(closeTo(r->stock->min, {-10, -10, -12}));

    in = inputFor(pocket("(no stock here)"), kPlaced);
    r = AnalysisController::run(in, noProgress);
    QCOMPARE(r->stockSource, validate::StockSource::Extents);
    QVERIFY2(closeTo(r->stock->min, {0, 0, -6}) && closeTo(r->stock->max, {40, 30, 0}),
             qPrintable(text(r->stock->min) + text(r->stock->max)));
    // Placed well: no warning about the stock.
    for (const Diagnostic &d : r->report.diagnostics)
        QVERIFY2(d.code.rfind("stock.", 0) != 0, d.message.c_str());
}

void TestStockView::pathLiesInThePlacedStock()
{
    // After Place (a G54 high above the table) the path runs in the stock box drawn, and the
    // fixture fills the gap to the table: nothing floats.
    auto r = AnalysisController::run(inputFor(pocket(), kPlaced), [](double) { return true; });
    QVERIFY(r && r->stock);
    Qt3DCore::QEntity root; // (owns the layer: an entity adopts a parentless component)
    StockEntity &e = *new StockEntity(new Qt3DRender::QLayer(&root), &root);
    e.setStock(r->stock, r->stockFrame);
    const StockBox w = worldBox(e.box());
    int feeds = 0;
    for (const gcode::Command &c : r->report.program->commands) {
        if (!c.isMotion() || c.motion == gcode::MotionKind::Rapid)
            continue;
        const Eigen::Vector3d p(c.end[0], c.end[1], c.end[2]);
        QVERIFY2((p.array() >= w.min.array() - 1e-3).all()
                     && (p.array() <= w.max.array() + 1e-3).all(),
                 qPrintable(text(p) + QStringLiteral(" outside ") + text(w.min) + text(w.max)));
        ++feeds;
    }
    QCOMPARE(feeds, 5);
    QVERIFY(std::abs(e.fixtureHeightMm() - (360.0 - 10.0)) < 1e-9);
    QVERIFY(std::abs(worldBox(e.fixture()).max.z() - w.min.z()) < 1e-3);
}

void TestStockView::badCommentIsAWarningAtItsColumn()
{
    auto r = AnalysisController::run(inputFor(pocket("(STOCK X0 Y0 Z-1O W40 L30 H10)"), kPlaced),
                                     [](double) { return true; });
    QVERIFY(r);
    const Diagnostic *found = nullptr;
    for (const Diagnostic &d : r->report.diagnostics)
        if (d.code == "stock.syntax")
            found = &d;
    QVERIFY(found);
    QCOMPARE(found->file, std::string("pocket.ngc"));
    QCOMPARE(found->line, 2u);
    QCOMPARE(found->column, 15u);
    QCOMPARE(found->severity, Severity::Warning);
    QVERIFY(r->report.valid());
    QVERIFY(r->report.summary.warnings >= 1);
    // The stock falls back to the extents.
    QCOMPARE(r->stockSource, validate::StockSource::Extents);

    // A stock put into the table is a warning too.
    auto low = AnalysisController::run(inputFor(pocket(), {0, 0, 5, 0, 0, 0}),
                                       [](double) { return true; });
    bool below = false;
    for (const Diagnostic &d : low->report.diagnostics)
        below = below || (d.code == "stock.below-table" && d.line == 2 && d.column == 1);
    QVERIFY(below);
}

void TestStockView::operatorStockIsStoredWithTheProgram()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("part.ngc"));
    {
        ProgramSession s;
        s.setProgram(path);
        QVERIFY(!s.programStock());
        s.setProgramStock(StockBox{{-1, -2, -3}, {4, 5, 0}});
        AnalysisInput in;
        s.fillInput(in);
        QVERIFY(in.operatorStock && closeTo(in.operatorStock->max, {4, 5, 0}));
    }
    ProgramSession again;
    again.setProgram(path);
    QVERIFY(again.programStock());
    QVERIFY(closeTo(again.programStock()->min, {-1, -2, -3}));
    again.setProgram(dir.filePath(QStringLiteral("other.ngc")));
    QVERIFY(!again.programStock());
    // Cleared: from the program again, and forgotten.
    again.setProgram(path);
    again.setProgramStock(std::nullopt);
    QVERIFY(!QSettings().contains(ProgramSession::stockKey(path)));
    // A damaged entry is ignored.
    QSettings().setValue(ProgramSession::stockKey(path), QVariantList{1, 2});
    again.setProgram(path);
    QVERIFY(!again.programStock());
}

void TestStockView::dialogGivesTheNumbers()
{
    const StockBox shown{{0, 0, -6}, {40, 30, 0}};
    StockDialog fromProgram(std::nullopt, shown, validate::StockSource::Extents, 354.0);
    QVERIFY(fromProgram.fromProgramButton()->isChecked());
    QVERIFY(!fromProgram.stock());
    QVERIFY(!fromProgram.field(0)->isEnabled());
    QCOMPARE(fromProgram.field(5)->value(), 6.0); // filled from what is shown

    StockDialog d(StockBox{{-5, -5, -10}, {45, 35, 0}}, shown, validate::StockSource::Operator, 0);
    QVERIFY(d.operatorButton()->isChecked());
    d.field(3)->setValue(80.0);
    const std::optional<StockBox> s = d.stock();
    QVERIFY(s && closeTo(s->min, {-5, -5, -10}) && closeTo(s->max, {75, 35, 0}));
    d.fromProgramButton()->setChecked(true);
    QVERIFY(!d.stock());
}

void TestStockView::windowShowsAndTogglesTheStock()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("pocket.ngc"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(pocket());
    f.close();
    auto *prompter = new hexamill::test::QuietPrompter(QMessageBox::No);
    MainWindow w(nullptr, std::unique_ptr<Prompter>(prompter));
    w.runControls()->setSpeed(0.0);
    QVERIFY(w.findChild<QAction *>(QStringLiteral("showStockAction")));
    QVERIFY(w.openFile(path));
    const auto analysed = [&] {
        return QTest::qWaitFor([&] { return !w.analysis()->running() && w.analysisResult(); },
                               30000);
    };
    QVERIFY(analysed());
    QCOMPARE(w.analysisResult()->stockSource, validate::StockSource::Comment);
    // The operator's numbers: stored with the file, validated again with them.
    const StockBox mine{{-8, -8, -15}, {48, 38, 0}};
    w.setProgramStock(mine);
    QVERIFY(QTest::qWaitFor(
        [&] {
            return !w.analysis()->running() && w.analysisResult()
                   && w.analysisResult()->stockSource == validate::StockSource::Operator;
        },
        30000));
    QVERIFY(QSettings().contains(ProgramSession::stockKey(QFileInfo(path).canonicalFilePath())));
    w.findChild<QAction *>(QStringLiteral("showStockAction"))->setChecked(false); // no crash
}

QTEST_MAIN(TestStockView)
#include "tst_stock_view.moc"
