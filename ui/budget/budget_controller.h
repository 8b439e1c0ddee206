#pragma once

#include "hexamill/control/budget.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/trajectory.h"

#include <QFutureWatcher>
#include <QObject>

#include <memory>

namespace hexamill::ui {

/// Runs the accuracy budget (control::accuracyBudget) of a planned program in the background,
/// like PlacementController: progress per simulation run, cancel between runs, the result by
/// signal in the GUI thread. A new request cancels the one in flight.
class BudgetController : public QObject
{
    Q_OBJECT

public:
    explicit BudgetController(QObject *parent = nullptr);
    ~BudgetController() override;

    /// Starts the budget of `trajectory` on `machine` (copied).
    void start(const MachineModel &machine,
               const std::shared_ptr<const motion::Trajectory> &trajectory);
    void cancel();
    bool running() const;
    /// Blocks until the current budget (if any) ends - for tests and shutdown.
    void waitForFinished();

signals:
    void progress(double fraction);
    void finished(std::shared_ptr<const hexamill::control::AccuracyBudget> budget);
    void cancelled();

private:
    QFutureWatcher<std::shared_ptr<control::AccuracyBudget>> m_watcher;
};

} // namespace hexamill::ui
