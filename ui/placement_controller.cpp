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

std::shared_ptr<PlacementProposal> PlacementController::propose(
    const QByteArray &text, const AnalysisInput &check, const std::function<bool(double)> &progress,
    const ProgramSource &source)
{
    // The search is most of the work; the validation of one offset the rest.
    const std::shared_ptr<validate::Placement> placement = run(
        text, check.machine, check.tools, [&](double f) { return progress(0.7 * f); }, source);
    if (!placement)
        return nullptr;
    auto proposal = std::make_shared<PlacementProposal>();
    proposal->placement = *placement;
    if (placement->found) {
        AnalysisInput in = check;
        in.text = text;
        in.filePath.clear();
        in.workOffsets[0] = placement->offset; // what Yes applies: G54 of this program
        const std::shared_ptr<AnalysisResult> validated
            = AnalysisController::run(in, [&](double f) { return progress(0.7 + 0.3 * f); });
        if (!validated)
            return nullptr;
        const validate::Summary &s = validated->report.summary;
        proposal->checked = true;
        proposal->valid = validated->report.valid();
        proposal->errors = s.errors;
        proposal->strokeMarginMm = s.worstStrokeMarginMm;
        proposal->strokeLeg = s.worstStrokeLeg;
        proposal->strokeLine = s.worstStrokeLine;
    }
    progress(1.0);
    return proposal;
}

void PlacementController::start(const QByteArray &text, const AnalysisInput &check,
                                const ProgramSource &source)
{
    cancel();
    m_watcher.setFuture(runInBackground<PlacementProposal>(
        [text, check, source](const std::function<bool(double)> &progress) {
            return propose(text, check, progress, source);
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
