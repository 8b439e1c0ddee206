// ChartsPanel's plot tabs: one QCustomPlot per quantity, styled as an instrument, with its
// graphs (one per actuator, solid actual and dashed set points) and texts.

#include "ui/charts/charts_panel_private.h"

#include <QPainter>
#include <QTabWidget>

#include <algorithm>

namespace hexamill::ui {

namespace chartspanel_detail {

QColor actuatorColor(int actuator)
{
    static const std::array<QColor, kActuators> colors
        = {QColor(0x1f, 0x77, 0xb4), QColor(0xff, 0x7f, 0x0e), QColor(0x2c, 0xa0, 0x2c),
           QColor(0xd6, 0x27, 0x28), QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b)};
    return colors[static_cast<std::size_t>(actuator)];
}

QColor tipColor()
{
    return QColor(0x00, 0x6d, 0x77);
}

QIcon swatch(const QColor &color)
{
    QPixmap pixmap(12, 12);
    pixmap.fill(Qt::transparent);
    QPainter painter(&pixmap);
    painter.setPen(color.darker(140));
    painter.setBrush(color);
    painter.drawRect(0, 0, 11, 11);
    return QIcon(pixmap);
}

// One-pixel pens: the raster engine draws them with its fast antialiased line stroker; wider
// pens go through the generic path stroker (joins, caps), ten times slower for these curves.
QPen solidPen(const QColor &color)
{
    return QPen(color, 1.0);
}

QPen dashedPen(const QColor &color)
{
    QPen pen(color, 1.0);
    pen.setDashPattern({6.0, 4.0});
    return pen;
}

} // namespace chartspanel_detail

PlotTab ChartsPanel::Private::makePlotTab(const QString &objectName, bool zeroLine)
{
    PlotTab tab;
    auto *plot = new QCustomPlot;
    tab.plot = plot;
    plot->setObjectName(objectName);
    plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    plot->axisRect()->setRangeDrag(Qt::Horizontal);
    plot->axisRect()->setRangeZoom(Qt::Horizontal);
    plot->setNoAntialiasingOnDrag(true);
    plot->setBackground(Qt::white);

    const QFont font = q->font();
    QFont titleFont = font;
    titleFont.setBold(true);

    styleAxes(plot, font, zeroLine);
    plot->plotLayout()->insertRow(0);
    tab.title = new QCPTextElement(plot, QString(), titleFont);
    tab.title->setTextColor(QColor(0x20, 0x20, 0x20));
    plot->plotLayout()->addElement(0, 0, tab.title);

    placeLegend(plot, font);
    connectPlot(plot);
    plot->installEventFilter(this);
    return tab;
}

void ChartsPanel::Private::styleAxes(QCustomPlot *plot, const QFont &font, bool zeroLine)
{
    QFont tickFont = font;
    tickFont.setPointSizeF(std::max(7.0, font.pointSizeF() * 0.9));
    const QPen axisPen(QColor(0x40, 0x40, 0x40), 1);
    const QPen gridPen(QColor(0xdc, 0xdc, 0xdc), 1, Qt::SolidLine);
    for (QCPAxis *axis : {plot->xAxis, plot->yAxis}) {
        axis->setBasePen(axisPen);
        axis->setTickPen(axisPen);
        axis->setSubTickPen(axisPen);
        axis->setTickLabelFont(tickFont);
        axis->setLabelFont(font);
        axis->setTickLabelColor(QColor(0x30, 0x30, 0x30));
        axis->setLabelColor(QColor(0x20, 0x20, 0x20));
        axis->grid()->setPen(gridPen);
        axis->grid()->setZeroLinePen(gridPen);
    }
    if (zeroLine)
        plot->yAxis->grid()->setZeroLinePen(QPen(QColor(0x70, 0x70, 0x70), 1));
    // A box around the data, as on an instrument.
    plot->xAxis2->setVisible(true);
    plot->yAxis2->setVisible(true);
    plot->xAxis2->setTicks(false);
    plot->yAxis2->setTicks(false);
    plot->xAxis2->setTickLabels(false);
    plot->yAxis2->setTickLabels(false);
    plot->xAxis2->setBasePen(axisPen);
    plot->yAxis2->setBasePen(axisPen);
}

void ChartsPanel::Private::placeLegend(QCustomPlot *plot, const QFont &font)
{
    // Legend to the right of the data, top-aligned, so it never hides a curve.
    plot->legend->setVisible(true);
    plot->legend->setFont(font);
    plot->legend->setBorderPen(QPen(QColor(0xb0, 0xb0, 0xb0)));
    plot->legend->setBrush(Qt::white);
    plot->legend->setRowSpacing(0);
    auto *legendColumn = new QCPLayoutGrid;
    plot->axisRect()->insetLayout()->take(plot->legend);
    plot->plotLayout()->addElement(1, 1, legendColumn);
    legendColumn->addElement(0, 0, plot->legend);
    legendColumn->addElement(1, 0, new QCPLayoutElement(plot));
    legendColumn->setRowStretchFactor(0, 0.001);
    legendColumn->setMargins(QMargins(0, 0, 6, 0));
    plot->plotLayout()->setColumnStretchFactor(1, 0.001);
    plot->plotLayout()->setColumnSpacing(4);
}

void ChartsPanel::Private::connectPlot(QCustomPlot *plot)
{
    connect(plot, &QCustomPlot::beforeReplot, this, [this, plot] {
        for (PlotTab &t : tabs)
            if (t.plot == plot)
                prepare(t);
    });
    connect(plot, &QCustomPlot::afterReplot, this, [this] { sinceReplot.start(); });
    connect(plot->xAxis, qOverload<const QCPRange &>(&QCPAxis::rangeChanged), this,
            [this](const QCPRange &range) {
                if (guard > 0)
                    return;
                // The operator zoomed or panned the time axis: stop following.
                view = range;
                if (following) {
                    following = false;
                    updateFollowButton();
                }
            });
    connect(plot->yAxis, qOverload<const QCPRange &>(&QCPAxis::rangeChanged), this,
            [this, plot](const QCPRange &) {
                if (guard > 0)
                    return;
                for (PlotTab &t : tabs)
                    if (t.plot == plot)
                        t.valueAuto = false;
            });
    // Ctrl, or the pointer over the value axis, moves the value axis instead of the time axis.
    connect(plot, &QCustomPlot::mouseWheel, this, [plot](QWheelEvent *event) {
        const bool value = (event->modifiers() & Qt::ControlModifier)
                           || event->position().x() < plot->axisRect()->left();
        plot->axisRect()->setRangeZoom(value ? Qt::Vertical : Qt::Horizontal);
    });
    connect(plot, &QCustomPlot::mousePress, this, [plot](QMouseEvent *event) {
        const bool value = (event->modifiers() & Qt::ControlModifier)
                           || event->position().x() < plot->axisRect()->left();
        plot->axisRect()->setRangeDrag(value ? Qt::Vertical : Qt::Horizontal);
    });
    connect(plot, &QCustomPlot::mouseDoubleClick, q, &ChartsPanel::fitAll);
}

void ChartsPanel::Private::addSeries(PlotTab &tab, ChartQuantity desired, ChartQuantity actual)
{
    QCustomPlot *plot = tab.plot;
    if (actual == ChartQuantity::TipError) {
        QCPGraph *graph = plot->addGraph();
        graph->setPen(solidPen(tipColor()));
        tab.series.push_back(Series{graph, SampleHistory::channel(actual), -1, false});
        return;
    }
    // Actual (solid) first, so the dashed set points are drawn over them.
    for (int a = 0; a < kActuators; ++a) {
        QCPGraph *graph = plot->addGraph();
        graph->setPen(solidPen(actuatorColor(a)));
        tab.series.push_back(Series{graph, SampleHistory::channel(actual, a), a, false});
    }
    if (desired == actual)
        return;
    for (int a = 0; a < kActuators; ++a) {
        QCPGraph *graph = plot->addGraph();
        graph->setPen(dashedPen(actuatorColor(a)));
        tab.series.push_back(Series{graph, SampleHistory::channel(desired, a), a, true});
    }
    // Legend keys for the line styles; they hold no data.
    QCPGraph *desiredKey = plot->addGraph();
    desiredKey->setPen(dashedPen(QColor(0x50, 0x50, 0x50)));
    QCPGraph *actualKey = plot->addGraph();
    actualKey->setPen(solidPen(QColor(0x50, 0x50, 0x50)));
    tab.legendKeys = {desiredKey, actualKey};
}

void ChartsPanel::Private::retranslatePlots()
{
    const std::array<QString, kPlotTabs> tabNames
        = {ChartsPanel::tr("Lengths"), ChartsPanel::tr("Length error"), ChartsPanel::tr("Rates"),
           ChartsPanel::tr("Tool-tip error")};
    const std::array<QString, kPlotTabs> titles
        = {ChartsPanel::tr("Actuator lengths: desired (dashed) and actual (solid)"),
           ChartsPanel::tr("Actuator length error (desired − actual)"),
           ChartsPanel::tr("Actuator rates: desired (dashed) and actual (solid)"),
           ChartsPanel::tr("Tool-tip error |actual − desired| (forward kinematics)")};
    const std::array<QString, kPlotTabs> valueLabels
        = {ChartsPanel::tr("Length [mm]"), ChartsPanel::tr("Length error [mm]"),
           ChartsPanel::tr("Rate [mm/s]"), ChartsPanel::tr("Tool-tip error [mm]")};
    for (std::size_t i = 0; i < kPlotTabs; ++i) {
        PlotTab &tab = tabs[i];
        tabWidget->setTabText(static_cast<int>(i), tabNames[i]);
        tab.plot->setWhatsThis(status->toolTip());
        tab.title->setText(titles[i]);
        tab.plot->xAxis->setLabel(ChartsPanel::tr("Time [s]"));
        tab.plot->yAxis->setLabel(valueLabels[i]);
        for (const Series &series : tab.series)
            series.graph->setName(
                series.actuator < 0 ? ChartsPanel::tr("Tool-tip error")
                : series.desired ? ChartsPanel::tr("Actuator %1 desired").arg(series.actuator + 1)
                                 : ChartsPanel::tr("Actuator %1").arg(series.actuator + 1));
        if (tab.legendKeys.size() == 2) {
            tab.legendKeys[0]->setName(ChartsPanel::tr("Desired", "legend: the dashed set points"));
            tab.legendKeys[1]->setName(
                ChartsPanel::tr("Actual", "legend: the solid measured lines"));
        }
    }
    tabWidget->setTabText(kPlotTabs, ChartsPanel::tr("Metrics"));
}

} // namespace hexamill::ui
