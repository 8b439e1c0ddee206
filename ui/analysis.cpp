#include "ui/analysis.h"

#include "ui/background_task.h"

#include <QElapsedTimer>
#include <QFile>

#include <algorithm>

#ifdef __linux__
#include <cerrno>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace hexamill::ui {

AnalysisController::AnalysisController(QObject *parent)
    : QObject(parent)
{
    connect(&m_watcher, &QFutureWatcherBase::progressValueChanged, this,
            [this](int v) { emit progress(double(v) / 1000.0); });
    connect(&m_watcher, &QFutureWatcherBase::finished, this, [this] {
        if (m_watcher.isCanceled() || m_watcher.future().resultCount() == 0) {
            emit cancelled();
            return;
        }
        std::shared_ptr<AnalysisResult> r = m_watcher.result();
        if (!r) {
            emit cancelled();
            return;
        }
        if (r->id == m_currentId)
            emit finished(r);
    });
}

AnalysisController::~AnalysisController()
{
    cancel();
    m_watcher.waitForFinished();
}

void lowerBackgroundThreadPriority()
{
#ifdef __linux__
    constexpr int kBackgroundNice = 5;
    const auto tid = id_t(::syscall(SYS_gettid));
    errno = 0;
    const int current = ::getpriority(PRIO_PROCESS, tid);
    if (errno == 0 && current < kBackgroundNice)
        ::setpriority(PRIO_PROCESS, tid, kBackgroundNice); // failure: keeps running as it was
#endif
}

namespace {

/// The modal state of the program's first move (else its end state).
const gcode::ModalState &firstMoveModal(const gcode::Program &program)
{
    for (std::size_t i = 0; i < program.commands.size(); ++i)
        if (program.commands[i].isMotion())
            return program.modalAt(i);
    return program.endModal;
}

/// The work offset of the program's first move (else of its end state) into the result.
void noteWorkOffset(const gcode::Program &program, AnalysisResult &result)
{
    const gcode::ModalState *modal = &firstMoveModal(program);
    for (std::size_t k = 0; k < 6; ++k)
        result.workOffset[k] = modal->workOrigin[k] + modal->localOffset[k];
    result.coordSystem = modal->coordSystem;
    result.g92 = std::any_of(modal->localOffset.begin(), modal->localOffset.end(),
                             [](double v) { return v != 0.0; });
}

/// The STOCK comment of the program's own file: from the editor's text, or the file mapped
/// (a scan at memory speed; large programs are never copied).
validate::StockComment readStockComment(const AnalysisInput &in, double mmPerUnit)
{
    const std::string name = in.fileName.toStdString();
    if (!in.text.isNull())
        return validate::findStockComment(
            std::string_view(in.text.constData(), std::size_t(in.text.size())), name, mmPerUnit);
    QFile file(in.filePath);
    if (!file.open(QIODevice::ReadOnly) || file.size() == 0)
        return {}; // (the parse has reported an unreadable file)
    const uchar *mapped = file.map(0, file.size());
    if (!mapped)
        return {};
    return validate::findStockComment(
        std::string_view(reinterpret_cast<const char *>(mapped), std::size_t(file.size())), name,
        mmPerUnit);
}

/// A warning into the report, in line order, counted in the summary.
void addStockDiagnostic(validate::Report &report, Diagnostic d)
{
    auto at
        = std::upper_bound(report.diagnostics.begin(), report.diagnostics.end(), d.line,
                           [](std::uint32_t line, const Diagnostic &x) { return line < x.line; });
    report.diagnostics.insert(at, std::move(d));
    ++report.summary.warnings;
}

/// Chooses the stock (operator, comment, extents), places it, and warns where it sits badly.
void noteStock(const AnalysisInput &in, const gcode::Program &program, AnalysisResult &result)
{
    const gcode::ModalState &modal = firstMoveModal(program);
    result.stockFrame = validate::stockFrameOf(modal);
    const validate::StockComment comment = readStockComment(in, modal.inch ? 25.4 : 1.0);
    for (const Diagnostic &d : comment.diagnostics)
        addStockDiagnostic(result.report, d);
    std::uint32_t line = 0, column = 0;
    if (in.operatorStock && in.operatorStock->valid()) {
        result.stock = in.operatorStock;
        result.stockSource = validate::StockSource::Operator;
    } else if (comment.box) {
        result.stock = comment.box;
        result.stockSource = validate::StockSource::Comment;
        line = comment.line;
        column = comment.column;
    } else if ((result.stock = validate::stockFromExtents(program, result.stockFrame, in.tools))) {
        result.stockSource = validate::StockSource::Extents;
    }
    if (!result.stock)
        return;
    for (Diagnostic &d : validate::checkStock(*result.stock, result.stockFrame, result.workspace,
                                              program.fileName, line, column))
        addStockDiagnostic(result.report, std::move(d));
}

} // namespace

std::shared_ptr<AnalysisResult> AnalysisController::run(const AnalysisInput &in,
                                                        const std::function<bool(double)> &progress)
{
    QElapsedTimer timer;
    timer.start();
    auto result = std::make_shared<AnalysisResult>();
    gcode::ParseOptions po = validate::parseOptionsFor(in.machine, in.workOffsets[0]);
    po.workOffsets = in.workOffsets;
    po.modal.localOffset = in.g92;
    po.tools = in.tools;
    po.fileName = in.fileName.toStdString();
    po.subroutinePath = in.subroutinePath;
    if (in.start)
        po.start = *in.start;
    po.recordModal = true; // the modal state line follows the executing command
    po.progress = [&](double f) { return progress(0.25 * f); };
    std::shared_ptr<gcode::Program> program;
    if (in.text.isNull())
        program = std::make_shared<gcode::Program>(gcode::parseFile(in.filePath.toStdString(), po));
    else
        program = std::make_shared<gcode::Program>(gcode::parseProgram(
            std::string_view(in.text.constData(), std::size_t(in.text.size())), po));
    if (program->cancelled || !progress(0.25))
        return nullptr;
    noteWorkOffset(*program, *result);
    validate::ValidateOptions vo;
    vo.strict = in.strict;
    vo.progress = [&](double f) { return progress(0.25 + 0.7 * f); };
    validate::Validation validation = validate::validateProgram(program, in.machine, vo);
    if (validation.report.cancelled)
        return nullptr;
    result->trajectory = std::move(validation.trajectory);
    result->report = std::move(validation.report);
    // Workspace at the mid orientation of the program, for the 3D view.
    validate::WorkspaceOptions wo;
    const validate::Summary &s = result->report.summary;
    wo.angles = 0.5 * (s.anglesMinRad + s.anglesMaxRad);
    wo.stepMm = 10.0;
    wo.toolOffset = in.machine.toolOffset;
    result->workspace = validate::computeWorkspace(in.machine, wo);
    noteStock(in, *program, *result);
    progress(1.0);
    result->seconds = double(timer.nsecsElapsed()) * 1e-9;
    return result;
}

quint64 AnalysisController::analyse(const AnalysisInput &input)
{
    cancel();
    const quint64 id = m_nextId++;
    m_currentId = id;
    m_watcher.setFuture(
        runInBackground<AnalysisResult>([input, id](const std::function<bool(double)> &progress) {
            std::shared_ptr<AnalysisResult> result = run(input, progress);
            if (result)
                result->id = id;
            return result;
        }));
    return id;
}

void AnalysisController::cancel()
{
    cancelWatched(m_watcher);
}

bool AnalysisController::running() const
{
    return m_watcher.isRunning();
}

void AnalysisController::waitForFinished()
{
    m_watcher.waitForFinished();
}

} // namespace hexamill::ui
