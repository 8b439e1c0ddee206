#include "ui/placement_controller.h"

#include "hexamill/validate/validator.h"

#include <QPromise>
#include <QtConcurrent/QtConcurrent>

namespace hexamill::ui {

PlacementController::PlacementController(QObject *parent)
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

PlacementController::~PlacementController()
{
    cancel();
    m_watcher.waitForFinished();
}

std::shared_ptr<validate::Placement> PlacementController::run(
    const QByteArray &text, const MachineModel &machine, const gcode::ToolTable &tools,
    const std::function<bool(double)> &progress)
{
    gcode::ParseOptions po = validate::parseOptionsFor(machine);
    po.tools = tools;
    // The parse is a fifth of the work, the search the rest (it reports no progress itself).
    po.progress = [&](double f) { return progress(0.2 * f); };
    const gcode::Program base
        = gcode::parseProgram(std::string_view(text.constData(), std::size_t(text.size())), po);
    if (base.cancelled || !progress(0.2))
        return nullptr;
    auto placement = std::make_shared<validate::Placement>(validate::placeProgram(base, machine));
    progress(1.0);
    return placement;
}

void PlacementController::start(const QByteArray &text, const MachineModel &machine,
                                const gcode::ToolTable &tools)
{
    cancel();
    QFuture<std::shared_ptr<validate::Placement>> future = QtConcurrent::run(
        [text, machine, tools](QPromise<std::shared_ptr<validate::Placement>> &promise) {
            promise.setProgressRange(0, 1000);
            auto result = run(text, machine, tools, [&promise](double f) {
                promise.setProgressValue(int(std::clamp(f, 0.0, 1.0) * 1000.0));
                return !promise.isCanceled();
            });
            if (result)
                promise.addResult(std::move(result));
        });
    m_watcher.setFuture(future);
}

void PlacementController::cancel()
{
    if (m_watcher.isRunning())
        m_watcher.cancel();
}

bool PlacementController::running() const
{
    return m_watcher.isRunning();
}

void PlacementController::waitForFinished()
{
    m_watcher.waitForFinished();
}

} // namespace hexamill::ui
