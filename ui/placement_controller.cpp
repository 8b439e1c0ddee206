#include "ui/placement_controller.h"

#include "hexamill/validate/validator.h"
#include "ui/background_task.h"

namespace hexamill::ui {

PlacementController::PlacementController(QObject *parent)
    : QObject(parent)
{
    forwardWatcher(m_watcher, this);
}

PlacementController::~PlacementController()
{
    cancel();
    m_watcher.waitForFinished();
}

std::shared_ptr<validate::Placement> PlacementController::run(
    const QByteArray &text, const MachineModel &machine, const gcode::ToolTable &tools,
    const std::function<bool(double)> &progress, const ProgramSource &source)
{
    gcode::ParseOptions po = validate::parseOptionsFor(machine);
    po.tools = tools;
    po.fileName = source.fileName;
    po.subroutinePath = source.subroutinePath;
    // The parse is a fifth of the work, the search the rest (it reports no progress itself).
    po.progress = [&](double f) { return progress(0.2 * f); };
    const gcode::Program base
        = gcode::parseProgram(std::string_view(text.constData(), std::size_t(text.size())), po);
    if (base.cancelled || !progress(0.2))
        return nullptr;
    // A program that does not parse (a subroutine file not found, say) is not placed: its
    // commands stop at the error, and the rest would be placed without what follows.
    for (const Diagnostic &d : base.diagnostics)
        if (d.severity == Severity::Error) {
            auto refused = std::make_shared<validate::Placement>();
            refused->obstacle = "the program has errors; the first: " + formatDiagnostic(d);
            return refused;
        }
    auto placement = std::make_shared<validate::Placement>(validate::placeProgram(base, machine));
    progress(1.0);
    return placement;
}

void PlacementController::start(const QByteArray &text, const MachineModel &machine,
                                const gcode::ToolTable &tools, const ProgramSource &source)
{
    cancel();
    m_watcher.setFuture(runInBackground<validate::Placement>(
        [text, machine, tools, source](const std::function<bool(double)> &progress) {
            return run(text, machine, tools, progress, source);
        }));
}

void PlacementController::cancel()
{
    cancelWatched(m_watcher);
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
