#pragma once

#include "hexamill/control/runner.h"

#include <QObject>
#include <QTimer>

#include <memory>
#include <vector>

class QThread;

namespace hexamill::ui {

/// Runs the core MachineRunner on a member QThread and bridges it to the GUI thread: commands
/// go in through the runner's queue (never blocking the UI), samples come out in batches at
/// 30-60 Hz from a timer in the GUI thread, with the runner's status. No model is touched from
/// the worker thread; the worker touches only core objects.
class SimulationController : public QObject
{
    Q_OBJECT

public:
    explicit SimulationController(QObject *parent = nullptr);
    /// Stops the worker cleanly, also mid-run.
    ~SimulationController() override;

    /// Replaces the simulated machine and program. Refused (false) while a program runs.
    bool load(const MachineModel &machine, std::shared_ptr<const motion::Trajectory> trajectory,
              const control::SimulationOptions &options = {});
    bool unload();
    bool busy() const;

    void cycleStart();
    void feedHold();
    void resume();
    void stepBlock();
    void setSingleBlock(bool on);
    void stop();
    void reset();
    void setFeedOverride(double factor);
    /// Simulated seconds per wall second; 0 = as fast as possible.
    void setSpeed(double factor);
    void setFrozen(bool frozen);

    control::RunnerStatus status() const { return m_status; }
    /// The trajectory loaded last (null: none), to tell where a sample's command comes from.
    const std::shared_ptr<const motion::Trajectory> &trajectory() const { return m_trajectory; }
    /// Batches per second delivered to the GUI (default 30).
    void setBatchRate(int hz);

signals:
    /// A new run starts (load or reset): forget the old samples.
    void runReset();
    /// Samples since the last batch, in time order.
    void samplesReady(const std::vector<hexamill::control::ControlSample> &samples);
    void statusChanged(const hexamill::control::RunnerStatus &status);

private:
    void drain();

    control::MachineRunner m_runner;
    std::shared_ptr<const motion::Trajectory> m_trajectory;
    std::unique_ptr<QThread> m_thread;
    QTimer m_timer;
    control::RunnerStatus m_status;
    std::uint64_t m_generation = ~std::uint64_t(0);
    std::vector<control::RunnerSample> m_buffer;
};

} // namespace hexamill::ui
