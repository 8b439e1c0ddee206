#pragma once

// Internals of ChartsPanel shared by its source files (chartspanel.cpp: the panel and the
// redraw logic; chart_toolbar.cpp, chart_plot_tab.cpp, chart_metrics.cpp: the parts it is built
// from). Not for use outside ui/charts.

#include "ui/charts/charts_panel.h"
#include "ui/charts/qcustomplot_include.h"
#include "ui/charts/sample_history.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <array>
#include <vector>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QTabWidget;
class QTableWidget;
class QToolButton;
class QVBoxLayout;

namespace hexamill::ui {

// Named, not anonymous: ChartsPanel::Private holds these, and in a unity build a class with
// members of anonymous-namespace types outside the main file is -Wsubobject-linkage.
namespace chartspanel_detail {

inline constexpr int kActuators = SampleHistory::kActuators;
inline constexpr int kPlotTabs = 4;

/// One colour per actuator, the same on every tab (Tableau 10: distinct, and readable on white).
QColor actuatorColor(int actuator);
QColor tipColor();
/// A small square of `color` (check boxes, table headers).
QIcon swatch(const QColor &color);
QPen solidPen(const QColor &color);
QPen dashedPen(const QColor &color);

/// A graph of a plot and the history channel it shows.
struct Series
{
    QCPGraph *graph = nullptr;
    int channel = 0;
    int actuator = -1; ///< 0-based, -1 for the tool-tip error
    bool desired = false;
};

/// A plot tab and what its graph data was last built for (so it is rebuilt only when needed).
struct PlotTab
{
    QCustomPlot *plot = nullptr;
    QCPTextElement *title = nullptr;
    std::vector<Series> series;
    std::vector<QCPGraph *> legendKeys; ///< legend-only graphs ("desired", "actual"), no data
    bool valueAuto = true;              ///< the value axis fits the visible data
    bool built = false;
    QCPRange builtRange;
    std::size_t builtSize = 0;
    bool builtReachesEnd = false; ///< new samples may change the built points
    int builtWidth = 0;
    unsigned builtMask = 0;
};

} // namespace chartspanel_detail

using namespace chartspanel_detail;

class ChartsPanel::Private : public QObject
{
public:
    explicit Private(ChartsPanel *panel);

    // The toolbar (chart_toolbar.cpp).
    void buildToolbar(QVBoxLayout *layout);
    void retranslateToolbar();
    // The plot tabs (chart_plot_tab.cpp).
    PlotTab makePlotTab(const QString &objectName, bool zeroLine);
    /// Pens, fonts and grid of both axes, and a box around the data.
    void styleAxes(QCustomPlot *plot, const QFont &font, bool zeroLine);
    /// The legend to the right of the data, top-aligned.
    void placeLegend(QCustomPlot *plot, const QFont &font);
    /// Redraws, the operator's zoom and pan, and mouse modifiers.
    void connectPlot(QCustomPlot *plot);
    void addSeries(PlotTab &tab, ChartQuantity desired, ChartQuantity actual);
    void retranslatePlots();
    // The metrics page (chart_metrics.cpp).
    QWidget *buildMetricsPage();
    void clearMetrics();
    void retranslateMetrics();
    /// Sets every text in the current language (and at construction).
    void retranslate();

    PlotTab *currentPlotTab();
    QCPRange followRange() const;
    void setTimeRange(PlotTab &tab, const QCPRange &range);
    void applyTimeRange(PlotTab &tab);
    void prepare(PlotTab &tab);
    void rebuild(PlotTab &tab, int pixelWidth, bool force);
    void fitValueAxis(PlotTab &tab, double lo, double hi);
    int pixelWidth(const PlotTab &tab) const;
    void requestReplot(bool throttled);
    void updateLegend(PlotTab &tab);
    void updateStatus();
    void updateFollowButton();
    void exportPngInteractive();
    void exportCsvInteractive();

    bool eventFilter(QObject *watched, QEvent *event) override;

    ChartsPanel *q;
    SampleHistory history;
    std::array<PlotTab, kPlotTabs> tabs;
    QTabWidget *tabWidget = nullptr;
    std::array<QCheckBox *, kActuators> checks{};
    QDoubleSpinBox *windowSpin = nullptr;
    QToolButton *followButton = nullptr;
    QLabel *status = nullptr;
    QLabel *actuatorsLabel = nullptr, *windowLabel = nullptr, *metricsNote = nullptr;
    QToolButton *fitButton = nullptr, *pngButton = nullptr, *csvButton = nullptr;
    QWidget *metricsPage = nullptr;
    QTableWidget *actuatorTable = nullptr;
    QTableWidget *summaryTable = nullptr;
    bool runComplete = true; ///< the metrics shown are of a run that ended by itself

    unsigned visibleMask = (1u << kActuators) - 1;
    bool following = true;
    double windowS = 10.0;
    QCPRange view{0.0, 10.0}; ///< time range shown when not following [s]
    int guard = 0;            ///< > 0 while the panel itself sets axis ranges
    QElapsedTimer sinceReplot;
    QTimer frameTimer;
    std::vector<HistoryPoint> points; ///< scratch for decimate()
    QString lastError;
};

} // namespace hexamill::ui
