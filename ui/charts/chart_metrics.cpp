// ChartsPanel's metrics page: per actuator and over all of them, the errors of a run as the
// paper reports them, and the run's summary (tool-tip error, cycle time, voltage, samples).

#include "ui/charts/charts_panel_private.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QTableWidget>
#include <QVBoxLayout>

namespace hexamill::ui {

QWidget *ChartsPanel::Private::buildMetricsPage()
{
    auto *page = new QWidget;
    page->setObjectName(QStringLiteral("metricsPage"));
    auto *layout = new QVBoxLayout(page);
    layout->setContentsMargins(6, 6, 6, 6);

    actuatorTable = new QTableWidget(kActuators + 1, 6, page);
    actuatorTable->setObjectName(QStringLiteral("actuatorMetrics"));
    for (int c = 0; c < actuatorTable->columnCount(); ++c)
        actuatorTable->setHorizontalHeaderItem(c, new QTableWidgetItem);
    for (int a = 0; a < kActuators; ++a)
        actuatorTable->setVerticalHeaderItem(a, new QTableWidgetItem(swatch(actuatorColor(a)), {}));
    actuatorTable->setVerticalHeaderItem(kActuators, new QTableWidgetItem);

    summaryTable = new QTableWidget(6, 1, page);
    summaryTable->setObjectName(QStringLiteral("runMetrics"));
    summaryTable->setHorizontalHeaderItem(0, new QTableWidgetItem);
    for (int r = 0; r < summaryTable->rowCount(); ++r)
        summaryTable->setVerticalHeaderItem(r, new QTableWidgetItem);

    for (QTableWidget *table : {actuatorTable, summaryTable}) {
        table->setEditTriggers(QAbstractItemView::NoEditTriggers);
        // Read-only: Tab goes on to the next control (it was trapped in the table, moving from
        // cell to cell); the arrows still move between cells.
        table->setTabKeyNavigation(false);
        table->setSelectionMode(QAbstractItemView::ContiguousSelection);
        table->setAlternatingRowColors(true);
        table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
        table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
        table->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
        table->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
        table->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    }
    summaryTable->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    summaryTable->horizontalHeader()->resizeSection(0, 110);
    layout->addWidget(actuatorTable);
    metricsNote = new QLabel(page);
    metricsNote->setWordWrap(true);
    layout->addWidget(metricsNote);
    auto *lower = new QHBoxLayout;
    lower->addWidget(summaryTable);
    lower->addStretch(1);
    layout->addLayout(lower);
    layout->addStretch(1);
    clearMetrics();
    return page;
}

void ChartsPanel::Private::clearMetrics()
{
    for (QTableWidget *table : {actuatorTable, summaryTable}) {
        for (int r = 0; r < table->rowCount(); ++r) {
            for (int c = 0; c < table->columnCount(); ++c) {
                auto *item
                    = new QTableWidgetItem(ChartsPanel::tr("—", "metrics table: no value yet"));
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
                table->setItem(r, c, item);
            }
        }
    }
}

void ChartsPanel::Private::retranslateMetrics()
{
    const QStringList columns = {
        ChartsPanel::tr("Mean error\n[mm]"),          ChartsPanel::tr("Mean |error|\n[mm]"),
        ChartsPanel::tr("RMS error\n[mm]"),           ChartsPanel::tr("Max |error|\n[mm]"),
        ChartsPanel::tr("Mean |rate error|\n[mm/s]"), ChartsPanel::tr("Max |rate error|\n[mm/s]")};
    for (int c = 0; c < columns.size(); ++c)
        actuatorTable->horizontalHeaderItem(c)->setText(columns[c]);
    actuatorTable->horizontalHeaderItem(0)->setToolTip(
        ChartsPanel::tr("Mean of desired − actual length, signed: the figure the paper reports"));
    for (int a = 0; a < kActuators; ++a)
        actuatorTable->verticalHeaderItem(a)->setText(ChartsPanel::tr("Actuator %1").arg(a + 1));
    actuatorTable->verticalHeaderItem(kActuators)->setText(ChartsPanel::tr("All actuators"));
    summaryTable->horizontalHeaderItem(0)->setText(ChartsPanel::tr("Value"));
    const QStringList rows
        = {ChartsPanel::tr("Max tool-tip error [mm]"),
           ChartsPanel::tr("Mean tool-tip error [mm]"),
           runComplete ? ChartsPanel::tr("Cycle time [s]")
                       : ChartsPanel::tr("Time until stopped [s]",
                                         "metrics of a run ended by Stop or an alarm"),
           ChartsPanel::tr("Max voltage [V]"),
           ChartsPanel::tr("Control samples"),
           ChartsPanel::tr("Max FK iterations")};
    for (int r = 0; r < rows.size(); ++r)
        summaryTable->verticalHeaderItem(r)->setText(rows[r]);
    metricsNote->setText(
        ChartsPanel::tr("Length error = desired − actual. The mean error is signed, as the paper "
                        "reports it; the other columns are magnitudes."));
    // Cells without a value yet.
    for (QTableWidget *table : {actuatorTable, summaryTable})
        for (int r = 0; r < table->rowCount(); ++r)
            for (int c = 0; c < table->columnCount(); ++c)
                if (QTableWidgetItem *item = table->item(r, c);
                    item && !item->data(Qt::UserRole).isValid())
                    item->setText(ChartsPanel::tr("—", "metrics table: no value yet"));
}

void ChartsPanel::setMetrics(const control::Metrics &metrics, bool show, bool complete)
{
    if (d->runComplete != complete) {
        d->runComplete = complete;
        d->retranslateMetrics();
    }
    const QLocale locale;
    auto setCell = [&locale](QTableWidget *table, int row, int column, double value, int decimals) {
        auto *item = new QTableWidgetItem(locale.toString(value, 'f', decimals));
        item->setData(Qt::UserRole, value);
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table->setItem(row, column, item);
    };
    for (int row = 0; row <= kActuators; ++row) {
        const control::ActuatorMetrics &m
            = row < kActuators ? metrics.legs[static_cast<std::size_t>(row)] : metrics.overall;
        const std::array<double, 6> values
            = {m.meanErrorMm,   m.meanAbsErrorMm,         m.rmsErrorMm,
               m.maxAbsErrorMm, m.meanAbsRateErrorMmPerS, m.maxAbsRateErrorMmPerS};
        for (int column = 0; column < 6; ++column)
            setCell(d->actuatorTable, row, column, values[static_cast<std::size_t>(column)], 5);
    }
    setCell(d->summaryTable, 0, 0, metrics.maxTipErrorMm, 5);
    setCell(d->summaryTable, 1, 0, metrics.meanTipErrorMm, 5);
    setCell(d->summaryTable, 2, 0, metrics.cycleTimeS, 3);
    setCell(d->summaryTable, 3, 0, metrics.maxVoltageV, 2);
    auto *samples = new QTableWidgetItem(locale.toString(static_cast<qulonglong>(metrics.samples)));
    samples->setData(Qt::UserRole, static_cast<qulonglong>(metrics.samples));
    samples->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    d->summaryTable->setItem(4, 0, samples);
    auto *iterations = new QTableWidgetItem(locale.toString(metrics.maxFkIterations));
    iterations->setData(Qt::UserRole, metrics.maxFkIterations);
    iterations->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    d->summaryTable->setItem(5, 0, iterations);
    if (show)
        setCurrentTab(Tab::Metrics);
}

} // namespace hexamill::ui
