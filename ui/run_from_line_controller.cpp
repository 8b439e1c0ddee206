#include "ui/run_from_line_controller.h"

#include "hexamill/motion/run_from_line.h"
#include "ui/background_task.h"

namespace hexamill::ui {

RunFromLineController::RunFromLineController(QObject *parent)
    : QObject(parent)
{
    forwardWatcher(m_watcher, this);
}

RunFromLineController::~RunFromLineController()
{
    cancel();
    m_watcher.waitForFinished();
}

std::shared_ptr<RunFromLineResult> RunFromLineController::run(
    const gcode::Program &program, std::uint32_t line, const MachineModel &machine,
    const std::function<bool(double)> &progress)
{
    auto result = std::make_shared<RunFromLineResult>();
    result->line = line;
    const motion::RunFromLine r = motion::programFromLine(program, line);
    if (!r.program) {
        result->error = r.error;
        return result;
    }
    if (!progress(0.05))
        return nullptr;
    validate::ValidateOptions vo;
    vo.progress = [&](double f) { return progress(0.05 + 0.95 * f); };
    validate::Validation validation
        = validate::validateProgram(std::make_shared<gcode::Program>(*r.program), machine, vo);
    if (validation.report.cancelled)
        return nullptr;
    result->trajectory = std::move(validation.trajectory);
    result->report = std::move(validation.report);
    progress(1.0);
    return result;
}

void RunFromLineController::start(std::shared_ptr<const gcode::Program> program, std::uint32_t line,
                                  const MachineModel &machine)
{
    cancel();
    m_watcher.setFuture(runInBackground<RunFromLineResult>(
        [program = std::move(program), line, machine](const std::function<bool(double)> &progress) {
            return run(*program, line, machine, progress);
        }));
}

void RunFromLineController::cancel()
{
    cancelWatched(m_watcher);
}

bool RunFromLineController::running() const
{
    return m_watcher.isRunning();
}

void RunFromLineController::waitForFinished()
{
    m_watcher.waitForFinished();
}

} // namespace hexamill::ui
