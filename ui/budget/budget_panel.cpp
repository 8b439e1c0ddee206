#include "ui/budget/budget_panel.h"

#include "ui/charts/qcustomplot_include.h"

#include <QCheckBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace hexamill::ui {

namespace {

enum Column { kEffect, kMaxTip, kRmsTip, kMaxLeg, kWorstLine, kColumns };

QTableWidgetItem *numberItem(double value, int decimals)
{
    auto *item = new QTableWidgetItem(QString::number(value, 'f', decimals));
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

/// One series of bars beside the tick of each run (`offset` from it).
void addBars(QCustomPlot *chart, const QString &name, const QColor &colour, double offset,
             QVector<double> keys, const QVector<double> &values)
{
    auto *bars = new QCPBars(chart->xAxis, chart->yAxis);
    bars->setName(name);
    bars->setBrush(colour);
    bars->setWidth(0.35);
    for (double &k : keys)
        k += offset;
    bars->setData(keys, values);
}

} // namespace

BudgetPanel::BudgetPanel(QWidget *parent)
    : QWidget(parent)
{
    m_compute = new QPushButton(this);
    m_realistic = new QCheckBox(this);
    m_status = new QLabel(this);
    connect(m_compute, &QPushButton::clicked, this, &BudgetPanel::computeRequested);
    auto *top = new QHBoxLayout;
    top->addWidget(m_compute);
    top->addWidget(m_realistic);
    top->addWidget(m_status, 1);

    m_table = new QTableWidget(0, kColumns, this);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setTabKeyNavigation(false); // read-only: Tab goes on, the arrows move in it
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    connect(m_table, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
        if (QTableWidgetItem *item = m_table->item(row, kWorstLine))
            emit lineActivated(item->text().toInt());
    });

    m_chart = new QCustomPlot(this);
    m_chart->setMinimumHeight(160);
    m_chart->legend->setVisible(true);

    auto *body = new QHBoxLayout;
    body->addWidget(m_table, 1);
    body->addWidget(m_chart, 1);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addLayout(body, 1);
    retranslate();
}

bool BudgetPanel::useRealisticProfile() const
{
    return m_realistic->isChecked();
}

void BudgetPanel::setProgress(double fraction)
{
    const bool busy = fraction >= 0.0;
    m_compute->setEnabled(!busy && m_unavailable.isEmpty());
    m_status->setText(busy ? tr("Simulating… %1 %").arg(int(fraction * 100.0)) : m_unavailable);
}

void BudgetPanel::setUnavailable(const QString &reason)
{
    m_unavailable = reason;
    m_compute->setEnabled(reason.isEmpty());
    m_status->setText(reason);
}

void BudgetPanel::setBudget(const control::AccuracyBudget &budget)
{
    setProgress(-1.0);
    m_table->setRowCount(int(budget.rows.size()));
    QVector<double> ticks, maxTip, rmsTip;
    QVector<QString> labels;
    for (int r = 0; r < int(budget.rows.size()); ++r) {
        const control::BudgetRow &row = budget.rows[std::size_t(r)];
        m_table->setItem(r, kEffect, new QTableWidgetItem(QString::fromStdString(row.effect)));
        m_table->setItem(r, kMaxTip, numberItem(row.maxTipErrorMm, 4));
        m_table->setItem(r, kRmsTip, numberItem(row.rmsTipErrorMm, 4));
        m_table->setItem(r, kMaxLeg, numberItem(row.maxLegErrorMm, 4));
        m_table->setItem(r, kWorstLine, numberItem(row.worstLine, 0));
        ticks << r + 1;
        maxTip << row.maxTipErrorMm;
        rmsTip << row.rmsTipErrorMm;
        labels << QString::fromStdString(row.effect);
    }
    m_chart->clearPlottables();
    addBars(m_chart, tr("max tool-tip error"), QColor(200, 80, 60), -0.2, ticks, maxTip);
    addBars(m_chart, tr("RMS tool-tip error"), QColor(70, 120, 190), 0.2, ticks, rmsTip);
    QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
    ticker->addTicks(ticks, labels);
    m_chart->xAxis->setTicker(ticker);
    m_chart->xAxis->setTickLabelRotation(30);
    m_chart->xAxis->setRange(0.3, ticks.size() + 0.7);
    m_chart->yAxis->rescale();
    m_chart->yAxis->setRangeLower(0.0);
    m_chart->yAxis->setRangeUpper(std::max(1e-3, m_chart->yAxis->range().upper * 1.1));
    m_chart->replot(QCustomPlot::rpQueuedReplot);
}

void BudgetPanel::retranslate()
{
    m_compute->setText(tr("Compute budget", "run the accuracy budget"));
    m_realistic->setText(tr("Realistic profile", "use the realistic drive profile"));
    m_table->setHorizontalHeaderLabels(
        {tr("Effect", "accuracy budget column"), tr("Max tool-tip error [mm]"),
         tr("RMS tool-tip error [mm]"), tr("Max length error [mm]"), tr("Worst line")});
    m_chart->yAxis->setLabel(tr("tool-tip error [mm]"));
}

void BudgetPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

} // namespace hexamill::ui
