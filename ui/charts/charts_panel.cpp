#include "ui/charts/charts_panel.h"

#include "ui/charts/charts_panel_private.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QEvent>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QSaveFile>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace hexamill::ui {

namespace {

/// Data-driven redraws are at most this often (≈ 30 fps); interaction redraws at once.
constexpr int kFrameIntervalMs = 33;
/// CSV rows formatted per write.
constexpr std::size_t kCsvRowsPerBlock = 4096;

} // namespace

ChartsPanel::Private::Private(ChartsPanel *panel)
    : q(panel)
{
    auto *layout = new QVBoxLayout(q);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->setSpacing(2);
    buildToolbar(layout);

    tabWidget = new QTabWidget(q);
    tabWidget->setObjectName(QStringLiteral("chartTabs"));
    tabWidget->setDocumentMode(true);
    layout->addWidget(tabWidget, 1);

    tabs[0] = makePlotTab(QStringLiteral("lengthsPlot"), false);
    addSeries(tabs[0], ChartQuantity::LengthDesired, ChartQuantity::LengthActual);
    tabs[1] = makePlotTab(QStringLiteral("lengthErrorPlot"), true);
    addSeries(tabs[1], ChartQuantity::LengthError, ChartQuantity::LengthError);
    tabs[2] = makePlotTab(QStringLiteral("ratesPlot"), true);
    addSeries(tabs[2], ChartQuantity::RateDesired, ChartQuantity::RateActual);
    tabs[3] = makePlotTab(QStringLiteral("tipErrorPlot"), false);
    addSeries(tabs[3], ChartQuantity::TipError, ChartQuantity::TipError);

    for (const PlotTab &tab : tabs)
        tabWidget->addTab(tab.plot, QString());
    metricsPage = buildMetricsPage();
    tabWidget->addTab(metricsPage, QString());
    retranslate();

    for (PlotTab &tab : tabs) {
        updateLegend(tab);
        applyTimeRange(tab);
    }

    frameTimer.setSingleShot(true);
    connect(&frameTimer, &QTimer::timeout, this, [this] {
        if (PlotTab *tab = currentPlotTab())
            tab->plot->replot(QCustomPlot::rpQueuedReplot);
    });
    connect(tabWidget, &QTabWidget::currentChanged, this, [this] {
        if (PlotTab *tab = currentPlotTab()) {
            applyTimeRange(*tab);
            requestReplot(false);
        }
    });
    updateStatus();
    updateFollowButton();
}

void ChartsPanel::Private::retranslate()
{
    retranslateToolbar();
    retranslatePlots();
    retranslateMetrics();
    for (PlotTab &tab : tabs)
        updateLegend(tab);
    requestReplot(false);
}

PlotTab *ChartsPanel::Private::currentPlotTab()
{
    const int index = tabWidget->currentIndex();
    return index >= 0 && index < kPlotTabs ? &tabs[static_cast<std::size_t>(index)] : nullptr;
}

QCPRange ChartsPanel::Private::followRange() const
{
    if (history.empty())
        return QCPRange(0.0, windowS);
    const double lower = std::max(history.firstTime(), history.lastTime() - windowS);
    return QCPRange(lower, lower + windowS);
}

void ChartsPanel::Private::setTimeRange(PlotTab &tab, const QCPRange &range)
{
    ++guard;
    tab.plot->xAxis->setRange(range);
    --guard;
}

void ChartsPanel::Private::applyTimeRange(PlotTab &tab)
{
    setTimeRange(tab, following ? followRange() : view);
}

int ChartsPanel::Private::pixelWidth(const PlotTab &tab) const
{
    const int width = tab.plot->axisRect()->width();
    // Before the first layout the axis rect has no size yet.
    return width >= 50 ? width : std::max(200, tab.plot->width() - 200);
}

void ChartsPanel::Private::prepare(PlotTab &tab)
{
    if (following)
        setTimeRange(tab, followRange());
    rebuild(tab, pixelWidth(tab), false);
}

void ChartsPanel::Private::rebuild(PlotTab &tab, int width, bool force)
{
    const QCPRange range = tab.plot->xAxis->range();
    const bool stale = force || !tab.built || range != tab.builtRange || width != tab.builtWidth
                       || visibleMask != tab.builtMask
                       || (history.size() != tab.builtSize
                           && (tab.builtReachesEnd || history.size() < tab.builtSize));
    if (!stale)
        return;

    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    bool reachesEnd = false;
    for (const Series &series : tab.series) {
        if (series.actuator >= 0 && !(visibleMask & (1u << series.actuator))) {
            series.graph->data()->clear();
            continue;
        }
        const std::size_t reach
            = history.decimate(series.channel, range.lower, range.upper, width, points);
        reachesEnd = reachesEnd || reach >= history.size();
        QVector<QCPGraphData> data(static_cast<qsizetype>(points.size()));
        for (std::size_t k = 0; k < points.size(); ++k) {
            QCPGraphData &d = data[static_cast<qsizetype>(k)];
            d.key = points[k].time;
            d.value = points[k].value;
            if (d.key >= range.lower && d.key <= range.upper) {
                lo = std::min(lo, d.value);
                hi = std::max(hi, d.value);
            }
        }
        series.graph->data()->set(data, true);
    }
    tab.built = true;
    tab.builtRange = range;
    tab.builtWidth = width;
    tab.builtMask = visibleMask;
    tab.builtSize = history.size();
    tab.builtReachesEnd = reachesEnd || history.empty();
    if (tab.valueAuto && lo <= hi)
        fitValueAxis(tab, lo, hi);
}

void ChartsPanel::Private::fitValueAxis(PlotTab &tab, double lo, double hi)
{
    double span = hi - lo;
    if (span < 1e-9 * std::max(1.0, std::abs(hi))) {
        // A constant signal: a small band around it, not a zero-height axis.
        const double pad = std::max(1e-3, std::abs(hi) * 1e-3);
        lo -= pad;
        hi += pad;
        span = hi - lo;
    }
    const QCPRange target(lo - 0.06 * span, hi + 0.06 * span);
    const QCPRange current = tab.plot->yAxis->range();
    // While following, keep the axis still unless the data leaves it or shrinks a lot: a value
    // axis that rescales every frame is hard to read.
    if (following && current.lower <= target.lower && current.upper >= target.upper
        && current.size() <= 1.6 * target.size())
        return;
    ++guard;
    tab.plot->yAxis->setRange(target);
    --guard;
}

void ChartsPanel::Private::requestReplot(bool throttled)
{
    PlotTab *tab = currentPlotTab();
    if (!tab || !tab->plot->isVisible())
        return; // hidden tabs are brought up to date when shown
    if (throttled) {
        if (frameTimer.isActive())
            return;
        const qint64 elapsed = sinceReplot.isValid() ? sinceReplot.elapsed() : kFrameIntervalMs;
        if (elapsed < kFrameIntervalMs) {
            frameTimer.start(static_cast<int>(kFrameIntervalMs - elapsed));
            return;
        }
    }
    tab->plot->replot(QCustomPlot::rpQueuedReplot);
}

void ChartsPanel::Private::updateLegend(PlotTab &tab)
{
    QCPLegend *legend = tab.plot->legend;
    legend->clearItems();
    for (const Series &series : tab.series) {
        const bool visible = series.actuator < 0 || (visibleMask & (1u << series.actuator));
        series.graph->setVisible(visible);
        if (visible && !series.desired)
            series.graph->addToLegend();
    }
    for (QCPGraph *key : tab.legendKeys)
        key->addToLegend();
}

bool ChartsPanel::Private::eventFilter(QObject *watched, QEvent *event)
{
    // A plot shown again (dock reopened) may have missed samples while hidden.
    if (event->type() == QEvent::Show) {
        PlotTab *tab = currentPlotTab();
        if (tab && tab->plot == watched) {
            applyTimeRange(*tab);
            requestReplot(false);
        }
    }
    return QObject::eventFilter(watched, event);
}

// ChartsPanel

ChartsPanel::ChartsPanel(QWidget *parent)
    : QWidget(parent)
    , d(std::make_unique<Private>(this))
{}

ChartsPanel::~ChartsPanel() = default;

void ChartsPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        d->retranslate();
    QWidget::changeEvent(event);
}

void ChartsPanel::clear()
{
    d->history.clear();
    for (PlotTab &tab : d->tabs) {
        for (const Series &series : tab.series)
            series.graph->data()->clear();
        tab.built = false;
        tab.valueAuto = true;
    }
    d->following = true;
    d->view = QCPRange(0.0, d->windowS);
    d->clearMetrics();
    d->updateStatus();
    d->updateFollowButton();
    if (PlotTab *tab = d->currentPlotTab())
        d->applyTimeRange(*tab);
    d->requestReplot(false);
}

void ChartsPanel::appendSamples(const std::vector<control::ControlSample> &samples)
{
    if (samples.empty())
        return;
    d->history.append(samples.data(), samples.size());
    d->updateStatus();
    PlotTab *tab = d->currentPlotTab();
    if (!tab)
        return;
    if (d->following) {
        d->setTimeRange(*tab, d->followRange());
        d->requestReplot(true);
    } else if (!tab->built || tab->builtReachesEnd) {
        d->requestReplot(true); // the new samples are in view
    }
}

std::size_t ChartsPanel::sampleCount() const
{
    return d->history.size();
}

bool ChartsPanel::exportPng(const QString &path, int width, int height)
{
    PlotTab *tab = d->currentPlotTab();
    if (!tab)
        return d->metricsPage->grab().save(path, "PNG");
    // Graph data at the resolution of the image; the screen's is rebuilt at the next replot.
    d->applyTimeRange(*tab);
    d->rebuild(*tab, std::max(200, width - 250), true);
    const bool ok = tab->plot->savePng(path, width, height);
    tab->built = false;
    d->requestReplot(false);
    return ok;
}

bool ChartsPanel::exportCsv(const QString &path)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        d->lastError = file.errorString();
        return false;
    }
    std::string buffer = SampleHistory::csvHeader();
    const std::size_t n = d->history.size();
    auto flush = [&file, &buffer]() {
        const auto size = static_cast<qint64>(buffer.size());
        const bool ok = file.write(buffer.data(), size) == size;
        buffer.clear();
        return ok;
    };
    for (std::size_t begin = 0; begin < n; begin += kCsvRowsPerBlock) {
        d->history.appendCsvRows(buffer, begin, begin + kCsvRowsPerBlock);
        if (!flush()) {
            d->lastError = file.errorString();
            file.cancelWriting();
            return false;
        }
    }
    if (!flush() || !file.commit()) {
        d->lastError = file.errorString();
        return false;
    }
    return true;
}

ChartsPanel::Tab ChartsPanel::currentTab() const
{
    return static_cast<Tab>(d->tabWidget->currentIndex());
}

void ChartsPanel::setCurrentTab(Tab tab)
{
    d->tabWidget->setCurrentIndex(static_cast<int>(tab));
}

bool ChartsPanel::isActuatorVisible(int actuator) const
{
    return actuator >= 0 && actuator < kActuators && (d->visibleMask & (1u << actuator));
}

void ChartsPanel::setActuatorVisible(int actuator, bool visible)
{
    if (actuator < 0 || actuator >= kActuators || isActuatorVisible(actuator) == visible)
        return;
    if (visible)
        d->visibleMask |= 1u << actuator;
    else
        d->visibleMask &= ~(1u << actuator);
    QCheckBox *check = d->checks[static_cast<std::size_t>(actuator)];
    {
        const QSignalBlocker blocker(check);
        check->setChecked(visible);
    }
    for (PlotTab &tab : d->tabs)
        d->updateLegend(tab);
    d->requestReplot(false);
}

bool ChartsPanel::isFollowing() const
{
    return d->following;
}

void ChartsPanel::setFollowing(bool follow)
{
    PlotTab *tab = d->currentPlotTab();
    if (follow) {
        d->following = true;
        for (PlotTab &t : d->tabs)
            t.valueAuto = true;
    } else if (d->following) {
        d->following = false;
        d->view = tab ? tab->plot->xAxis->range() : d->followRange();
    }
    d->updateFollowButton();
    if (tab) {
        d->applyTimeRange(*tab);
        d->requestReplot(false);
    }
}

double ChartsPanel::timeWindowS() const
{
    return d->windowS;
}

void ChartsPanel::setTimeWindowS(double seconds)
{
    seconds = std::clamp(seconds, d->windowSpin->minimum(), d->windowSpin->maximum());
    d->windowS = seconds;
    {
        const QSignalBlocker blocker(d->windowSpin);
        d->windowSpin->setValue(seconds);
    }
    if (PlotTab *tab = d->currentPlotTab(); tab && d->following) {
        d->applyTimeRange(*tab);
        d->requestReplot(false);
    }
}

void ChartsPanel::fitAll()
{
    d->following = false;
    if (d->history.empty()) {
        d->view = QCPRange(0.0, d->windowS);
    } else {
        const double first = d->history.firstTime(), last = d->history.lastTime();
        d->view = last > first ? QCPRange(first, last) : QCPRange(first - 0.5, first + 0.5);
    }
    for (PlotTab &tab : d->tabs)
        tab.valueAuto = true;
    d->updateFollowButton();
    if (PlotTab *tab = d->currentPlotTab()) {
        d->applyTimeRange(*tab);
        d->requestReplot(false);
    }
}

QCustomPlot *ChartsPanel::plot(Tab tab) const
{
    const int index = static_cast<int>(tab);
    return index >= 0 && index < kPlotTabs ? d->tabs[static_cast<std::size_t>(index)].plot
                                           : nullptr;
}

QCPGraph *ChartsPanel::graph(Tab tab, int actuator, bool desired) const
{
    const int index = static_cast<int>(tab);
    if (index < 0 || index >= kPlotTabs)
        return nullptr;
    for (const Series &series : d->tabs[static_cast<std::size_t>(index)].series) {
        if (series.desired == desired && (series.actuator == actuator || series.actuator < 0))
            return series.graph;
    }
    return nullptr;
}

std::size_t ChartsPanel::historyBytes() const
{
    return d->history.memoryBytes();
}

} // namespace hexamill::ui
