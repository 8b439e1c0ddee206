#include "ui/budget/budget_controller.h"

#include "ui/background_task.h"

namespace hexamill::ui {

BudgetController::BudgetController(QObject *parent)
    : QObject(parent)
{
    forwardWatcher(m_watcher, this);
}

BudgetController::~BudgetController()
{
    cancel();
    m_watcher.waitForFinished();
}

void BudgetController::start(const MachineModel &machine,
                             const std::shared_ptr<const motion::Trajectory> &trajectory)
{
    cancel();
    m_watcher.setFuture(runInBackground<control::AccuracyBudget>(
        [machine, trajectory](const std::function<bool(double)> &progress) {
            control::SimulationOptions options;
            options.holdAtProgramStops = false;
            options.followingErrorLimitMm = 0.0; // every run to its end, as the CLI does
            bool stopped = false;
            auto budget = std::make_shared<control::AccuracyBudget>(control::accuracyBudget(
                machine, trajectory, options, [&](double f) { return !(stopped = !progress(f)); }));
            return stopped ? nullptr : budget;
        }));
}

void BudgetController::cancel()
{
    cancelWatched(m_watcher);
}

bool BudgetController::running() const
{
    return m_watcher.isRunning();
}

void BudgetController::waitForFinished()
{
    m_watcher.waitForFinished();
}

} // namespace hexamill::ui
