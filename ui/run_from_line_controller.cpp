#include "ui/run_from_line_controller.h"

#include "hexamill/motion/run_from_line.h"

#include <QPromise>
#include <QtConcurrent/QtConcurrent>

namespace hexamill::ui {

RunFromLineController::RunFromLineController(QObject *parent)
    : QObject(parent)
{
    connect(&m_watcher, &QFutureWatcherBase::progressValueChanged, this,
            [this](int v) { emit progress(double(v) / 1000.0); });
    connect(&m_watcher, &QFutureWatcherBase::finished, this, [this] {
        if (m_watcher.isCanceled() || m_watcher.future().resultCount() == 0
            || !m_watcher.result()) {
            emit cancelled();
            return;
        }
        emit finished(m_watcher.result());
    });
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
    QFuture<std::shared_ptr<RunFromLineResult>> future
        = QtConcurrent::run([program = std::move(program), line,
                             machine](QPromise<std::shared_ptr<RunFromLineResult>> &promise) {
              promise.setProgressRange(0, 1000);
              auto result = run(*program, line, machine, [&promise](double f) {
                  promise.setProgressValue(int(std::clamp(f, 0.0, 1.0) * 1000.0));
                  return !promise.isCanceled();
              });
              if (result)
                  promise.addResult(std::move(result));
          });
    m_watcher.setFuture(future);
}

void RunFromLineController::cancel()
{
    if (m_watcher.isRunning())
        m_watcher.cancel();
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
