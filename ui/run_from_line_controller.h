#pragma once

#include "hexamill/gcode/program.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/trajectory.h"
#include "hexamill/validate/validator.h"

#include <QFutureWatcher>
#include <QObject>

#include <cstdint>
#include <memory>
#include <string>

namespace hexamill::ui {

/// A program resumed at a line and validated, ready to run (or why it is not).
struct RunFromLineResult
{
    std::uint32_t line = 0;  ///< the line asked for
    std::string error;       ///< the program cannot be resumed there (then nothing else is set)
    validate::Report report; ///< the validation of the resumed program (approach included)
    /// The trajectory to run (null: planning failed).
    std::shared_ptr<const motion::Trajectory> trajectory;

    /// The resumed program can run.
    bool runnable() const { return error.empty() && report.valid() && trajectory; }
};

/// Builds the program from a line on (motion::programFromLine: the modal state rebuilt and an
/// approach from home) and validates it on the machine, in the background like
/// AnalysisController: progress and cancel through the future, the result by signal in the
/// GUI thread. A new request cancels the one in flight. Never processEvents().
class RunFromLineController : public QObject
{
    Q_OBJECT

public:
    explicit RunFromLineController(QObject *parent = nullptr);
    ~RunFromLineController() override;

    /// Starts resuming `program` at `line` (1-based) on `machine` (both copied).
    void start(std::shared_ptr<const gcode::Program> program, std::uint32_t line,
               const MachineModel &machine);
    void cancel();
    bool running() const;
    /// Blocks until the current request (if any) ends - for tests and shutdown.
    void waitForFinished();

    /// The work itself, synchronous. `progress` gets 0..1 and returns false to cancel; then
    /// nullptr is returned.
    static std::shared_ptr<RunFromLineResult> run(const gcode::Program &program, std::uint32_t line,
                                                  const MachineModel &machine,
                                                  const std::function<bool(double)> &progress);

signals:
    void progress(double fraction);
    void finished(std::shared_ptr<const hexamill::ui::RunFromLineResult> result);
    void cancelled();

private:
    QFutureWatcher<std::shared_ptr<RunFromLineResult>> m_watcher;
};

} // namespace hexamill::ui
