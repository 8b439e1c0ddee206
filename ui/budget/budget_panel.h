#pragma once

#include "hexamill/control/budget.h"

#include <QWidget>

class QCheckBox;
class QCustomPlot;
class QLabel;
class QPushButton;
class QTableWidget;

namespace hexamill::ui {

/// The accuracy budget of the open program: a table (max and RMS tool-tip error, max leg
/// error and the worst line of every run: ideal, everything on, each effect alone) and a bar
/// chart of the same. It asks for a computation and shows what it is given; the work runs in
/// a BudgetController.
class BudgetPanel : public QWidget
{
    Q_OBJECT

public:
    explicit BudgetPanel(QWidget *parent = nullptr);

    /// Shows a budget (and enables Compute again).
    void setBudget(const control::AccuracyBudget &budget);
    /// A computation runs (`fraction` done) or not (< 0).
    void setProgress(double fraction);
    /// Why no budget can be computed now (empty: it can).
    void setUnavailable(const QString &reason);
    /// Whether the realistic profile replaces the machine's own drive fields.
    bool useRealisticProfile() const;

    QTableWidget *table() const { return m_table; }
    QCustomPlot *chart() const { return m_chart; }

signals:
    void computeRequested();
    /// A table row's worst line was double-clicked.
    void lineActivated(int line);

private:
    void retranslate();
    void changeEvent(QEvent *event) override;

    QPushButton *m_compute = nullptr;
    QCheckBox *m_realistic = nullptr;
    QLabel *m_status = nullptr;
    QTableWidget *m_table = nullptr;
    QCustomPlot *m_chart = nullptr;
    QString m_unavailable;
};

} // namespace hexamill::ui
