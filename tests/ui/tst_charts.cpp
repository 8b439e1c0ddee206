#include "hexamill/machine/machine_model.h"
#include "hexamill/validate/validator.h"
#include "ui/charts/charts_panel.h"
#include "ui/charts/sample_history.h"

#include <QCheckBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QLineEdit>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <numbers>
#include <random>

using hexamill::control::ControlSample;
using hexamill::control::MachineState;
using hexamill::control::Metrics;
using hexamill::ui::ChartQuantity;
using hexamill::ui::ChartsPanel;
using hexamill::ui::SampleHistory;
using Tab = ChartsPanel::Tab;

namespace {

constexpr double kPeriodS = 1e-3; // 1 kHz control rate

/// A plausible run: slow leg motions around 600 mm, µm-level tracking errors, a tip error.
ControlSample makeSample(std::size_t i)
{
    ControlSample s;
    s.time = static_cast<double>(i) * kPeriodS;
    s.plannedTime = s.time;
    s.feedScale = 1.0;
    s.line = static_cast<std::uint32_t>(1 + i / 5000);
    s.state = MachineState::Running;
    const double w = 2.0 * std::numbers::pi * 0.05;
    for (int a = 0; a < 6; ++a) {
        const double phase = a * std::numbers::pi / 3.0;
        const double error = 0.004 * std::sin(2.0 * std::numbers::pi * 0.7 * s.time + phase);
        s.lengthDesired[a] = 600.0 + (60.0 + 8.0 * a) * std::sin(w * s.time + phase);
        s.lengthActual[a] = s.lengthDesired[a] - error;
        s.rateDesired[a] = (60.0 + 8.0 * a) * w * std::cos(w * s.time + phase);
        s.rateActual[a] = s.rateDesired[a] - 0.05 * std::cos(2.0 * std::numbers::pi * s.time);
    }
    s.tipErrorMm = 0.006 + 0.003 * std::sin(2.0 * std::numbers::pi * 0.2 * s.time);
    return s;
}

std::vector<ControlSample> makeSamples(std::size_t first, std::size_t count)
{
    std::vector<ControlSample> out;
    out.reserve(count);
    for (std::size_t i = first; i < first + count; ++i)
        out.push_back(makeSample(i));
    return out;
}

/// Appends `count` samples from `first` in batches of `batch`.
void appendRun(ChartsPanel &panel, std::size_t first, std::size_t count, std::size_t batch)
{
    for (std::size_t i = first; i < first + count; i += batch)
        panel.appendSamples(makeSamples(i, std::min(batch, first + count - i)));
}

std::pair<double, double> valueRange(const QCPGraph *graph)
{
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const QCPGraphData &d : *graph->data()) {
        lo = std::min(lo, d.value);
        hi = std::max(hi, d.value);
    }
    return {lo, hi};
}

double threadCpuMs()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

void wheel(QCustomPlot *plot, Qt::KeyboardModifiers modifiers, int steps)
{
    const QPointF pos = plot->axisRect()->rect().center();
    QWheelEvent event(pos, plot->mapToGlobal(pos), QPoint(), QPoint(0, 120 * steps), Qt::NoButton,
                      modifiers, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(plot, &event);
}

} // namespace

class TestCharts : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void historyMinMaxMatchesBruteForce();
    void historyDecimationIsBounded();
    void appendKeepsEverySample();
    void decimationKeepsSpikes();
    void fullResolutionWhenZoomedIn();
    void followScrolls();
    void valueAxisZoomKeepsFollowing();
    void clearEmpties();
    void metricsTable();
    void tabLeavesTheMetricsTable();
    void exportPng();
    void exportCsv();
    void exportCsvFailsOnUnwritablePath();
    void actuatorSelection();
    void onlyVisibleTabIsUpdated();
    void oneHourKeepsUp();
    void realRunEndToEnd();
};

void TestCharts::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
}

void TestCharts::historyMinMaxMatchesBruteForce()
{
    // A random walk with NaN gaps: every range's min/max from the pyramid equals brute force.
    SampleHistory history;
    std::mt19937_64 rng(20240611);
    std::normal_distribution<double> step(0.0, 1.0);
    std::vector<ControlSample> batch;
    double walk = 0.0;
    const std::size_t n = 300'001;
    for (std::size_t i = 0; i < n; ++i) {
        ControlSample s = makeSample(i);
        walk += step(rng);
        s.lengthActual[3] = 600.0 + walk;
        s.lengthDesired[3] = s.lengthActual[3] + 0.001 * step(rng);
        s.tipErrorMm = (i % 9973 == 5) ? std::numeric_limits<double>::quiet_NaN() : std::abs(walk);
        batch.push_back(s);
        if (batch.size() == 777 || i + 1 == n) {
            history.append(batch.data(), batch.size());
            batch.clear();
        }
    }
    QCOMPARE(history.size(), n);
    const std::array<int, 3> channels = {SampleHistory::channel(ChartQuantity::LengthDesired, 3),
                                         SampleHistory::channel(ChartQuantity::LengthActual, 3),
                                         SampleHistory::channel(ChartQuantity::TipError)};
    std::uniform_int_distribution<std::size_t> index(0, n);
    for (int trial = 0; trial < 400; ++trial) {
        std::size_t a = index(rng), b = index(rng);
        if (trial % 4 == 0)
            b = n; // ranges that end in the incomplete tail of every level
        if (a > b)
            std::swap(a, b);
        for (int ch : channels) {
            float lo = std::numeric_limits<float>::infinity(), hi = -lo;
            for (std::size_t i = a; i < b; ++i) {
                const float v = history.value(ch, i);
                if (v < lo)
                    lo = v;
                if (v > hi)
                    hi = v;
            }
            const hexamill::ui::MinMax mm = history.minMax(ch, a, b);
            QCOMPARE(mm.min, lo);
            QCOMPARE(mm.max, hi);
        }
    }
}

void TestCharts::historyDecimationIsBounded()
{
    SampleHistory history;
    const std::vector<ControlSample> samples = makeSamples(0, 100'000);
    history.append(samples.data(), samples.size());
    std::vector<hexamill::ui::HistoryPoint> points;
    const int ch = SampleHistory::channel(ChartQuantity::RateActual, 1);
    for (int buckets : {1, 7, 300, 1000, 49'999, 50'000, 200'000}) {
        history.decimate(ch, 0.0, 100.0, buckets, points);
        QVERIFY2(points.size() <= 2 * static_cast<std::size_t>(buckets) + 4,
                 qPrintable(QString::number(points.size())));
        QVERIFY(std::is_sorted(points.begin(), points.end(),
                               [](const auto &l, const auto &r) { return l.time < r.time; }));
    }
    // Few enough samples: all of them, exactly.
    history.decimate(ch, 10.0, 10.5, 1000, points);
    QCOMPARE(points.size(), std::size_t(501 + 2));
    QCOMPARE(points[1].time, samples[10'000].time);
    QCOMPARE(points[1].value, double(float(samples[10'000].rateActual[1])));
}

void TestCharts::appendKeepsEverySample()
{
    ChartsPanel panel;
    std::size_t total = 0;
    std::mt19937 rng(7);
    std::uniform_int_distribution<std::size_t> size(1, 5000);
    while (total < 250'000) {
        const std::size_t n = size(rng);
        panel.appendSamples(makeSamples(total, n));
        total += n;
        QCOMPARE(panel.sampleCount(), total);
    }
    panel.appendSamples({});
    QCOMPARE(panel.sampleCount(), total);
    panel.plot(Tab::Lengths)->replot();
    QVERIFY(!panel.graph(Tab::Lengths, 0)->data()->isEmpty());
    QVERIFY(!panel.graph(Tab::Lengths, 0, true)->data()->isEmpty());
}

void TestCharts::decimationKeepsSpikes()
{
    ChartsPanel panel;
    panel.resize(1400, 500);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.setCurrentTab(Tab::LengthError);
    const std::size_t n = 200'000;
    for (std::size_t i = 0; i < n; i += 3300) {
        std::vector<ControlSample> batch = makeSamples(i, std::min<std::size_t>(3300, n - i));
        for (ControlSample &s : batch) {
            const auto k = static_cast<std::size_t>(std::llround(s.time / kPeriodS));
            if (k == 123'457)
                s.lengthActual[2] = s.lengthDesired[2] - 0.5; // one-sample spike
            if (k == 54'321)
                s.lengthActual[2] = s.lengthDesired[2] + 0.3;
        }
        panel.appendSamples(batch);
    }
    panel.fitAll();
    QCustomPlot *plot = panel.plot(Tab::LengthError);
    plot->replot();
    plot->replot(); // the second with the final layout
    const QCPGraph *graph = panel.graph(Tab::LengthError, 2);
    const int width = plot->axisRect()->width();
    QVERIFY(width > 500);
    QVERIFY2(graph->data()->size() <= 2 * width + 4,
             qPrintable(QString::number(graph->data()->size())));
    QVERIFY(graph->data()->size() > width / 2); // min/max buckets, not every n-th sample
    const auto [lo, hi] = valueRange(graph);
    QCOMPARE(hi, double(float(0.5)));
    QCOMPARE(lo, double(float(-0.3)));
    // The other actuators keep their normal amplitude; the value axis shows the spikes.
    const auto [lo0, hi0] = valueRange(panel.graph(Tab::LengthError, 0));
    QVERIFY(hi0 < 0.0041 && lo0 > -0.0041);
    QVERIFY(plot->yAxis->range().contains(0.5) && plot->yAxis->range().contains(-0.3));
}

void TestCharts::fullResolutionWhenZoomedIn()
{
    ChartsPanel panel;
    panel.resize(1400, 500);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    appendRun(panel, 0, 200'000, 3300);
    QCustomPlot *plot = panel.plot(Tab::Lengths);
    plot->xAxis->setRange(100.0, 101.0); // as a zoom by the operator would
    QVERIFY(!panel.isFollowing());
    plot->replot();
    const QCPGraph *graph = panel.graph(Tab::Lengths, 4);
    // Every sample in [100, 101] s plus one either side, at the full 1 kHz.
    QCOMPARE(graph->data()->size(), 1001 + 2);
    auto it = graph->data()->constBegin();
    QCOMPARE(it->key, 99.999);
    ++it;
    QCOMPARE(it->key, 100.0);
    QCOMPARE(it->value, double(float(makeSample(100'000).lengthActual[4])));
    // The desired graph is actual + error, within float resolution of a 600 mm length.
    const QCPGraph *desired = panel.graph(Tab::Lengths, 4, true);
    QVERIFY(
        std::abs((desired->data()->constBegin() + 1)->value - makeSample(100'000).lengthDesired[4])
        < 1e-4);
}

void TestCharts::followScrolls()
{
    ChartsPanel panel;
    panel.resize(1200, 400);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QCustomPlot *plot = panel.plot(Tab::Lengths);
    auto *follow = panel.findChild<QToolButton *>(QStringLiteral("followButton"));
    QVERIFY(follow);
    QVERIFY(panel.isFollowing());
    QVERIFY(follow->isChecked());
    QCOMPARE(panel.timeWindowS(), 10.0);

    appendRun(panel, 0, 20'000, 33);
    QCOMPARE(plot->xAxis->range().upper, 19.999);
    QCOMPARE(plot->xAxis->range().size(), 10.0);
    appendRun(panel, 20'000, 5'000, 33);
    QCOMPARE(plot->xAxis->range().upper, 24.999);

    // Less than a window of data: it starts at the left edge.
    panel.clear();
    appendRun(panel, 0, 3'000, 33);
    QCOMPARE(plot->xAxis->range().lower, 0.0);
    QCOMPARE(plot->xAxis->range().upper, 10.0);
    appendRun(panel, 3'000, 22'000, 330);

    // The operator pans the time axis (with the mouse: no Ctrl): following stops.
    plot->replot();
    wheel(plot, Qt::NoModifier, 1);
    QVERIFY(!panel.isFollowing());
    QVERIFY(!follow->isChecked());
    const QCPRange zoomed = plot->xAxis->range();
    QVERIFY(zoomed.size() < 10.0);
    appendRun(panel, 25'000, 5'000, 33);
    QCOMPARE(plot->xAxis->range(), zoomed);

    // "Follow" goes back to the newest samples.
    follow->click();
    QVERIFY(panel.isFollowing());
    QCOMPARE(plot->xAxis->range().upper, 29.999);
    panel.setTimeWindowS(2.5);
    QCOMPARE(plot->xAxis->range().size(), 2.5);
    QCOMPARE(plot->xAxis->range().upper, 29.999);

    // "Fit all" shows the whole run; the other tabs show the same time range.
    panel.fitAll();
    QVERIFY(!panel.isFollowing());
    QCOMPARE(plot->xAxis->range().lower, 0.0);
    QCOMPARE(plot->xAxis->range().upper, 29.999);
    panel.setCurrentTab(Tab::Rates);
    QCOMPARE(panel.plot(Tab::Rates)->xAxis->range(), plot->xAxis->range());
}

void TestCharts::valueAxisZoomKeepsFollowing()
{
    ChartsPanel panel;
    panel.resize(1200, 400);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    appendRun(panel, 0, 15'000, 500);
    QCustomPlot *plot = panel.plot(Tab::Lengths);
    plot->replot();
    const QCPRange time = plot->xAxis->range();
    const QCPRange value = plot->yAxis->range();
    wheel(plot, Qt::ControlModifier, 2);
    QVERIFY(panel.isFollowing());
    QCOMPARE(plot->xAxis->range(), time);
    QVERIFY(plot->yAxis->range().size() < value.size());
    // The operator's value range stays while the time axis scrolls on.
    const QCPRange chosen = plot->yAxis->range();
    appendRun(panel, 15'000, 1'000, 33);
    plot->replot();
    QCOMPARE(plot->yAxis->range(), chosen);
    QCOMPARE(plot->xAxis->range().upper, 15.999);
}

void TestCharts::clearEmpties()
{
    ChartsPanel panel;
    appendRun(panel, 0, 50'000, 3300);
    panel.setMetrics(Metrics{});
    QCOMPARE(panel.sampleCount(), std::size_t(50'000));
    panel.fitAll();
    const std::size_t used = panel.historyBytes();
    panel.clear();
    QCOMPARE(panel.sampleCount(), std::size_t(0));
    QVERIFY(panel.historyBytes() < used / 100);
    QVERIFY(panel.isFollowing());
    panel.plot(Tab::Lengths)->replot();
    for (int a = 0; a < 6; ++a) {
        QVERIFY(panel.graph(Tab::Lengths, a)->data()->isEmpty());
        QVERIFY(panel.graph(Tab::Lengths, a, true)->data()->isEmpty());
    }
    auto *table = panel.findChild<QTableWidget *>(QStringLiteral("actuatorMetrics"));
    QVERIFY(table);
    QVERIFY(!table->item(0, 0)->data(Qt::UserRole).isValid());
    // A new run starts at its own time.
    appendRun(panel, 0, 1'000, 33);
    QCOMPARE(panel.sampleCount(), std::size_t(1'000));
}

void TestCharts::tabLeavesTheMetricsTable()
{
    // Issue 16: "Tab is trapped in the metrics table" (it went from cell to cell).
    QWidget window;
    auto *layout = new QVBoxLayout(&window);
    auto *panel = new ChartsPanel(&window);
    auto *after = new QLineEdit(&window);
    layout->addWidget(panel);
    layout->addWidget(after);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QList<QTableWidget *> tables = panel->findChildren<QTableWidget *>();
    QVERIFY(!tables.isEmpty());
    for (QTableWidget *table : tables) {
        window.activateWindow();
        table->setFocus(Qt::TabFocusReason);
        QTRY_VERIFY(table->hasFocus());
        table->setCurrentCell(0, 0);
        QTest::keyClick(table, Qt::Key_Tab);
        QVERIFY2(!table->hasFocus(), qPrintable(table->objectName()));
    }
}

void TestCharts::metricsTable()
{
    Metrics m;
    for (int a = 0; a < 6; ++a) {
        auto &l = m.legs[static_cast<std::size_t>(a)];
        l.meanErrorMm = -0.001 * (a + 1);
        l.meanAbsErrorMm = 0.002 * (a + 1);
        l.rmsErrorMm = 0.003 * (a + 1);
        l.maxAbsErrorMm = 0.004 * (a + 1);
        l.meanRateErrorMmPerS = 0.05 * (a + 1);
        l.meanAbsRateErrorMmPerS = 0.06 * (a + 1);
        l.maxAbsRateErrorMmPerS = 0.07 * (a + 1);
    }
    m.overall = {0.0123, 0.0234, 0.0345, 0.0456, 0.5, 0.567, 0.678};
    m.maxTipErrorMm = 0.01234;
    m.meanTipErrorMm = 0.00567;
    m.cycleTimeS = 123.456;
    m.maxVoltageV = 23.9;
    m.samples = 123456;
    m.maxFkIterations = 4;

    ChartsPanel panel;
    QCOMPARE(panel.currentTab(), Tab::Lengths);
    panel.setMetrics(m, true);
    QCOMPARE(panel.currentTab(), Tab::Metrics);
    auto *table = panel.findChild<QTableWidget *>(QStringLiteral("actuatorMetrics"));
    auto *run = panel.findChild<QTableWidget *>(QStringLiteral("runMetrics"));
    QVERIFY(table && run);
    QCOMPARE(table->rowCount(), 7);
    QCOMPARE(table->columnCount(), 6);
    const QLocale locale;
    for (int row = 0; row < 7; ++row) {
        const auto &l = row < 6 ? m.legs[static_cast<std::size_t>(row)] : m.overall;
        const std::array<double, 6> expected
            = {l.meanErrorMm,   l.meanAbsErrorMm,         l.rmsErrorMm,
               l.maxAbsErrorMm, l.meanAbsRateErrorMmPerS, l.maxAbsRateErrorMmPerS};
        for (int column = 0; column < 6; ++column) {
            const QTableWidgetItem *item = table->item(row, column);
            QCOMPARE(item->data(Qt::UserRole).toDouble(),
                     expected[static_cast<std::size_t>(column)]);
            QCOMPARE(item->text(),
                     locale.toString(expected[static_cast<std::size_t>(column)], 'f', 5));
        }
    }
    QCOMPARE(table->item(0, 0)->text(), locale.toString(-0.001, 'f', 5)); // signed, as the paper
    QCOMPARE(run->item(0, 0)->data(Qt::UserRole).toDouble(), 0.01234);
    QCOMPARE(run->item(1, 0)->data(Qt::UserRole).toDouble(), 0.00567);
    QCOMPARE(run->item(2, 0)->data(Qt::UserRole).toDouble(), 123.456);
    QCOMPARE(run->item(2, 0)->text(), locale.toString(123.456, 'f', 3));
    QCOMPARE(run->item(3, 0)->data(Qt::UserRole).toDouble(), 23.9);
    QCOMPARE(run->item(4, 0)->data(Qt::UserRole).toULongLong(), 123456ull);
    QCOMPARE(run->item(5, 0)->data(Qt::UserRole).toInt(), 4);
    panel.setMetrics(m, false);
    QCOMPARE(panel.currentTab(), Tab::Metrics);
}

void TestCharts::exportPng()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    ChartsPanel panel; // never shown: export works offscreen, from the data
    appendRun(panel, 0, 30'000, 3300);
    const QString path = dir.filePath(QStringLiteral("lengths.png"));
    QVERIFY(panel.exportPng(path, 1600, 900));
    const QImage image(path);
    QCOMPARE(image.size(), QSize(1600, 900));
    // Actuator 1's colour (#1f77b4) and 4's (#d62728) are drawn: antialiased one-pixel lines
    // blend with the white background, so compare hues of saturated pixels.
    const auto hueDistance = [](int a, int b) {
        const int d = std::abs(a - b) % 360;
        return std::min(d, 360 - d);
    };
    const int blueHue = QColor(0x1f, 0x77, 0xb4).hue(), redHue = QColor(0xd6, 0x27, 0x28).hue();
    int blue = 0, red = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (c.saturation() < 80)
                continue;
            blue += hueDistance(c.hue(), blueHue) < 4;
            red += hueDistance(c.hue(), redHue) < 4;
        }
    }
    QVERIFY2(blue > 200 && red > 200, qPrintable(QStringLiteral("%1 %2").arg(blue).arg(red)));

    panel.setCurrentTab(Tab::TipError);
    QVERIFY(panel.exportPng(dir.filePath(QStringLiteral("tip.png")), 800, 400));
    QCOMPARE(QImage(dir.filePath(QStringLiteral("tip.png"))).size(), QSize(800, 400));
    panel.setMetrics(Metrics{}, true);
    QVERIFY(panel.exportPng(dir.filePath(QStringLiteral("metrics.png"))));
    QVERIFY(!QImage(dir.filePath(QStringLiteral("metrics.png"))).isNull());
}

void TestCharts::exportCsv()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    ChartsPanel panel;
    const std::size_t n = 12'345;
    appendRun(panel, 0, n, 33);
    const QString path = dir.filePath(QStringLiteral("run.csv"));
    QVERIFY(panel.exportCsv(path));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = file.readAll().split('\n');
    QCOMPARE(lines.size(), qsizetype(n + 2)); // header, n rows, and the empty piece after '\n'
    QVERIFY(lines.last().isEmpty());
    QByteArray header = "t_s,line,state";
    for (int a = 1; a <= 6; ++a)
        header += QStringLiteral(",l%1_des_mm,l%1_act_mm,l%1_err_mm,r%1_des_mmps,r%1_act_mmps")
                      .arg(a)
                      .toLatin1();
    header += ",tip_err_mm";
    QCOMPARE(lines[0], header);
    for (std::size_t i : {std::size_t(0), std::size_t(4321), n - 1}) {
        const QList<QByteArray> fields = lines[qsizetype(i + 1)].split(',');
        QCOMPARE(fields.size(), qsizetype(3 + 6 * 5 + 1));
        const ControlSample s = makeSample(i);
        QCOMPARE(fields[0].toDouble(), s.time);
        QCOMPARE(fields[1].toUInt(), s.line);
        QCOMPARE(fields[2], QByteArray("running"));
        for (int a = 0; a < 6; ++a) {
            const qsizetype f = 3 + 5 * a;
            QVERIFY(std::abs(fields[f].toDouble() - s.lengthDesired[a]) < 1e-4);
            QCOMPARE(fields[f + 1].toFloat(), float(s.lengthActual[a]));
            QCOMPARE(fields[f + 2].toFloat(), float(s.lengthDesired[a] - s.lengthActual[a]));
            QCOMPARE(fields[f + 3].toFloat(), float(s.rateDesired[a]));
            QCOMPARE(fields[f + 4].toFloat(), float(s.rateActual[a]));
        }
        QCOMPARE(fields.last().toFloat(), float(s.tipErrorMm));
    }
}

void TestCharts::exportCsvFailsOnUnwritablePath()
{
    ChartsPanel panel;
    appendRun(panel, 0, 100, 33);
    QVERIFY(!panel.exportCsv(QStringLiteral("/nonexistent-dir/run.csv")));
    // A directory as the target: nothing is written, the directory stays.
    QTemporaryDir dir;
    QVERIFY(!panel.exportCsv(dir.path()));
    QVERIFY(QFileInfo(dir.path()).isDir());
}

void TestCharts::actuatorSelection()
{
    ChartsPanel panel;
    panel.resize(1200, 400);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    appendRun(panel, 0, 20'000, 3300);
    QCustomPlot *plot = panel.plot(Tab::Lengths);
    plot->replot();
    QCOMPARE(plot->legend->itemCount(), 6 + 2); // six actuators, "desired" and "actual" keys
    panel.setActuatorVisible(2, false);
    QVERIFY(!panel.isActuatorVisible(2));
    auto *check3 = panel.findChild<QCheckBox *>(QStringLiteral("actuatorCheck3"));
    QVERIFY(check3 && !check3->isChecked());
    for (Tab tab : {Tab::Lengths, Tab::LengthError, Tab::Rates}) {
        QVERIFY(!panel.graph(tab, 2)->visible());
        QVERIFY(panel.graph(tab, 1)->visible());
        QVERIFY(!panel.plot(tab)->legend->hasItemWithPlottable(panel.graph(tab, 2)));
    }
    QVERIFY(!panel.graph(Tab::Lengths, 2, true)->visible());
    QVERIFY(panel.graph(Tab::TipError, 0)->visible());
    QCOMPARE(plot->legend->itemCount(), 5 + 2);
    plot->replot();
    QVERIFY(panel.graph(Tab::Lengths, 2)->data()->isEmpty());
    QVERIFY(!panel.graph(Tab::Lengths, 3)->data()->isEmpty());

    // The check box does the same, and brings the data back.
    check3->click();
    QVERIFY(panel.isActuatorVisible(2));
    QVERIFY(panel.graph(Tab::Lengths, 2)->visible());
    QVERIFY(panel.graph(Tab::Rates, 2, true)->visible());
    plot->replot();
    QVERIFY(!panel.graph(Tab::Lengths, 2)->data()->isEmpty());
    QCOMPARE(plot->legend->itemCount(), 6 + 2);
    // The legend stays in actuator order.
    auto *item = qobject_cast<QCPPlottableLegendItem *>(plot->legend->item(2));
    QVERIFY(item && item->plottable() == panel.graph(Tab::Lengths, 2));
    // Same colour for an actuator on every tab; desired dashed, actual solid.
    for (Tab tab : {Tab::LengthError, Tab::Rates})
        QCOMPARE(panel.graph(tab, 4)->pen().color(), panel.graph(Tab::Lengths, 4)->pen().color());
    QCOMPARE(panel.graph(Tab::Lengths, 4)->pen().style(), Qt::SolidLine);
    QCOMPARE(panel.graph(Tab::Lengths, 4, true)->pen().style(), Qt::CustomDashLine);
}

void TestCharts::onlyVisibleTabIsUpdated()
{
    ChartsPanel panel;
    panel.resize(1200, 400);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    int lengthReplots = 0, rateReplots = 0;
    connect(panel.plot(Tab::Lengths), &QCustomPlot::afterReplot, this, [&] { ++lengthReplots; });
    connect(panel.plot(Tab::Rates), &QCustomPlot::afterReplot, this, [&] { ++rateReplots; });
    // 60 batches a second for half a second: redrawn through the queued, frame-limited replot.
    for (int frame = 0; frame < 30; ++frame) {
        appendRun(panel, std::size_t(frame) * 100, 100, 100);
        QTest::qWait(16); // the data rate under test (a frame at 60 Hz), not a wait for a state
    }
    QTRY_VERIFY(!panel.graph(Tab::Lengths, 0)->data()->isEmpty());
    QVERIFY(lengthReplots > 0);
    QVERIFY2(lengthReplots <= 30 * 16 / 33 + 3, qPrintable(QString::number(lengthReplots)));
    QCOMPARE(rateReplots, 0);
    QVERIFY(panel.graph(Tab::Rates, 0)->data()->isEmpty());
    panel.setCurrentTab(Tab::Rates);
    QTRY_VERIFY(!panel.graph(Tab::Rates, 0)->data()->isEmpty());
    QCOMPARE(panel.plot(Tab::Rates)->xAxis->range(), panel.plot(Tab::Lengths)->xAxis->range());
    // Nothing new in view: no redraw once the queued replots are done (none for 100 ms).
    QSignalSpy rateSpy(panel.plot(Tab::Rates), &QCustomPlot::afterReplot);
    const auto settle = [&rateSpy] {
        while (rateSpy.wait(100)) {}
    };
    settle();
    const int settled = rateReplots;
    panel.fitAll();
    QVERIFY(rateSpy.wait(5000)); // the fit redraws
    settle();                    // and then stops redrawing
    QVERIFY(rateReplots > settled);
}

void TestCharts::oneHourKeepsUp()
{
    // An hour at 1 kHz, as the GUI gets it at ×100 simulation speed: a 33 ms frame brings 3300
    // samples; then frames at ×1 (33 samples) on top of the full hour.
    ChartsPanel panel;
    panel.resize(1600, 450); // a bottom dock
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QCustomPlot *plot = panel.plot(Tab::Lengths);

    const std::size_t hour = 3'600'000;
    double worstMs = 0.0, worstCpuMs = 0.0, worstAppendMs = 0.0, totalMs = 0.0;
    int frames = 0;
    QElapsedTimer timer, appendTimer;
    auto frame = [&](std::size_t first, std::size_t count) {
        const std::vector<ControlSample> batch = makeSamples(first, count);
        const double cpu0 = threadCpuMs();
        timer.start();
        appendTimer.start();
        panel.appendSamples(batch);
        worstAppendMs = std::max(worstAppendMs, appendTimer.nsecsElapsed() * 1e-6);
        plot->replot();
        const double ms = timer.nsecsElapsed() * 1e-6;
        worstMs = std::max(worstMs, ms);
        worstCpuMs = std::max(worstCpuMs, threadCpuMs() - cpu0);
        totalMs += ms;
        ++frames;
    };
    for (std::size_t i = 0; i < hour; i += 3300)
        frame(i, std::min<std::size_t>(3300, hour - i));
    const double fastWorst = worstMs;
    for (std::size_t i = hour; i < hour + 300 * 33; i += 33)
        frame(i, 33);
    QCOMPARE(panel.sampleCount(), hour + 300 * 33);

    // Whole hour on screen, then a zoom to full resolution in the middle of it.
    // (Thread CPU time from here on: the panel's own work, whatever else the machine runs.)
    double cpu = threadCpuMs();
    panel.fitAll();
    plot->replot();
    const double fitMs = threadCpuMs() - cpu;
    QVERIFY(panel.graph(Tab::Lengths, 0)->data()->size() <= 2 * plot->axisRect()->width() + 4);
    cpu = threadCpuMs();
    plot->xAxis->setRange(1800.0, 1801.0);
    plot->replot();
    const double zoomMs = threadCpuMs() - cpu;
    QCOMPARE(panel.graph(Tab::Lengths, 0)->data()->size(), 1003);
    cpu = threadCpuMs();
    panel.setCurrentTab(Tab::TipError);
    panel.fitAll();
    panel.plot(Tab::TipError)->replot();
    const double tabMs = threadCpuMs() - cpu;

    const double bytes = static_cast<double>(panel.historyBytes());
    const double perSample = bytes / static_cast<double>(panel.sampleCount());
    qInfo("frames: %d, worst append+replot %.2f ms (x100 frames %.2f ms), mean %.2f ms, worst "
          "append alone %.2f ms, worst thread CPU %.2f ms",
          frames, worstMs, fastWorst, totalMs / frames, worstAppendMs, worstCpuMs);
    qInfo("thread CPU: fit all over the hour %.2f ms, zoom to 1 s %.2f ms, switch tab + fit "
          "%.2f ms",
          fitMs, zoomMs, tabMs);
    qInfo("history: %.1f MB for %llu samples = %.1f bytes/sample, %.0f MB per hour at 1 kHz",
          bytes / 1e6, static_cast<unsigned long long>(panel.sampleCount()), perSample,
          perSample * 3.6e6 / 1e6);

    // A complexity check, not a benchmark: the panel's own work per frame (its thread's CPU
    // time, not the wall clock, which other jobs on a shared machine stretch) stays bounded
    // however long the run: a frame that touched every sample of the hour would take seconds.
    // Typical is ~15 ms; the bound leaves room for the page faults of a history vector growing
    // while another test competes for memory (107 ms seen in CI with -j2). tests/bench and
    // scripts/bench measure the wall-clock figures.
    const double boundMs = 250.0;
    QVERIFY2(
        worstCpuMs < boundMs,
        qPrintable(QStringLiteral("thread CPU %1 ms (wall %2 ms)").arg(worstCpuMs).arg(worstMs)));
    QVERIFY(fitMs < boundMs && zoomMs < boundMs);
    QVERIFY(tabMs < 2 * boundMs); // a tab's first show lays it out and draws it twice
    QVERIFY(perSample < 120.0);
}

void TestCharts::realRunEndToEnd()
{
    // The paper's square on the paper's controller, through the real simulation, batched as
    // the GUI gets it. With HEXAMILL_CHARTS_SCREENSHOT=<file.png> it also saves screenshots of
    // the tabs (<file>.png is the lengths tab, <file>-<tab>.png the others).
    const hexamill::MachineModel &machine = hexamill::defaultMachine();
    hexamill::validate::ValidateOptions vo;
    vo.paperMode = true;
    const std::string file = HEXAMILL_SOURCE_DIR "/resources/examples/paper-square-reachable.nc";
    const auto [trajectory, report] = hexamill::validate::validateFile(
        file, machine, hexamill::validate::parseOptionsFor(machine), vo);
    if (!report.valid() || !trajectory)
        QSKIP("the example program does not validate (G-code front end under work?)");
    hexamill::control::SimulationOptions so;
    so.paperMode = true;
    so.holdAtProgramStops = false;
    hexamill::control::MachineSimulation sim(machine, trajectory, so);
    sim.start();

    const QByteArray shot = qgetenv("HEXAMILL_CHARTS_SCREENSHOT");
    const QString base = QString::fromLocal8Bit(shot).chopped(4);

    ChartsPanel panel;
    panel.resize(1400, 520);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.setCurrentTab(Tab::LengthError);
    std::vector<ControlSample> batch(33);
    std::size_t steps = 0;
    while (sim.state() != MachineState::Finished && sim.state() != MachineState::Alarm) {
        for (ControlSample &s : batch)
            sim.step(&s);
        steps += batch.size();
        panel.appendSamples(batch);
        QCoreApplication::processEvents(); // the queued, frame-limited replot
        if (!shot.isEmpty() && steps == 33 * 1000) {
            panel.plot(Tab::LengthError)->replot();
            QVERIFY(panel.grab().save(base + QStringLiteral("-follow.png")));
        }
    }
    QCOMPARE(sim.state(), MachineState::Finished);
    QCOMPARE(panel.sampleCount(), steps);
    const Metrics metrics = sim.metrics();
    panel.setMetrics(metrics);
    auto *table = panel.findChild<QTableWidget *>(QStringLiteral("actuatorMetrics"));
    QCOMPARE(table->item(2, 0)->data(Qt::UserRole).toDouble(), metrics.legs[2].meanErrorMm);
    QCOMPARE(table->item(6, 3)->data(Qt::UserRole).toDouble(), metrics.overall.maxAbsErrorMm);

    // The chart's largest error is the metrics' (the pyramid drops no peak).
    panel.setCurrentTab(Tab::LengthError);
    panel.fitAll();
    panel.plot(Tab::LengthError)->replot();
    double maxAbs = 0.0;
    for (int a = 0; a < 6; ++a) {
        const auto [lo, hi] = valueRange(panel.graph(Tab::LengthError, a));
        maxAbs = std::max({maxAbs, std::abs(lo), std::abs(hi)});
    }
    QVERIFY(std::abs(maxAbs - metrics.overall.maxAbsErrorMm) < 1e-6);

    if (shot.isEmpty())
        return;
    const std::array<std::pair<Tab, const char *>, 5> tabs = {{{Tab::Lengths, ""},
                                                               {Tab::LengthError, "-error"},
                                                               {Tab::Rates, "-rates"},
                                                               {Tab::TipError, "-tip"},
                                                               {Tab::Metrics, "-metrics"}}};
    for (const auto &[tab, suffix] : tabs) {
        panel.setCurrentTab(tab);
        panel.fitAll();
        if (QCustomPlot *plot = panel.plot(tab))
            plot->replot();
        QCoreApplication::processEvents();
        const QString path = base + QString::fromLatin1(suffix) + QStringLiteral(".png");
        QVERIFY(panel.grab().save(path));
        qInfo("screenshot: %s", qPrintable(path));
    }
}

QTEST_MAIN(TestCharts)
#include "tst_charts.moc"
