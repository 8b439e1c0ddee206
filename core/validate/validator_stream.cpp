// validateReport(): validateProgram()'s report from a plan made in windows
// (motion::planStreaming()). The report is built from the same parts as validateProgram()'s
// (report_parts.h), fed piece by piece in order; what the whole path does on the whole list
// (sorting the findings by command, the diagnostics by line, capping each code) is done here
// on what is still open, with the same result.

#include "hexamill/validate/validator.h"
#include "validate/codes.h"
#include "validate/report_parts.h"
#include "validate/worker_checks.h"

#include <algorithm>
#include <limits>
#include <map>
#include <memory>
#include <thread>
#include <tuple>

namespace hexamill::validate {

namespace {

using detail::CommandFinding;
using detail::CommandLines;

/// Where a diagnostic stands in validateProgram()'s list before it is sorted by line: the
/// program's, then the planner's, then the findings', then the slow-downs', each in order.
enum class Source : std::uint64_t { Program = 0, Planner = 1, Finding = 2, Slowdown = 3 };

std::uint64_t orderOf(Source source, std::uint64_t index)
{
    return (std::uint64_t(source) << 60) | index;
}

/// The diagnostics a report lists, kept as they come: per code the `maxPerCode` first by
/// (line, column, order), which is what validateProgram() keeps after its stable sort by
/// (line, column); every diagnostic is counted.
class CappedDiagnostics
{
public:
    explicit CappedDiagnostics(std::size_t maxPerCode)
        : m_max(maxPerCode)
    {}

    void add(Diagnostic &&d, std::uint64_t order)
    {
        if (d.severity == Severity::Error)
            ++m_errors;
        else if (d.severity == Severity::Warning)
            ++m_warnings;
        Code &code = m_codes[d.code];
        ++code.count;
        if (m_max == 0)
            return;
        Entry e{d.line, d.column, order, std::move(d)};
        if (code.heap.size() < m_max) {
            code.heap.push_back(std::move(e));
            std::push_heap(code.heap.begin(), code.heap.end(), before);
        } else if (before(e, code.heap.front())) {
            std::pop_heap(code.heap.begin(), code.heap.end(), before);
            code.heap.back() = std::move(e);
            std::push_heap(code.heap.begin(), code.heap.end(), before);
        }
    }

    /// finishDiagnostics() of validator.cpp on what was kept.
    void finish(const std::string &fileName, Summary &s, std::vector<Diagnostic> &out)
    {
        s.errors = m_errors;
        s.warnings = m_warnings;
        std::vector<Entry> all;
        for (auto &[name, code] : m_codes)
            for (Entry &e : code.heap)
                all.push_back(std::move(e));
        std::sort(all.begin(), all.end(), before);
        out.clear();
        out.reserve(all.size() + m_codes.size());
        for (Entry &e : all)
            out.push_back(std::move(e.d));
        for (const auto &[name, code] : m_codes)
            if (code.count > m_max)
                out.push_back({fileName, 0, 0, Severity::Note, codes::kTruncated,
                               std::to_string(code.count - m_max) + " more '" + name
                                   + "' diagnostics not listed"});
    }

private:
    struct Entry
    {
        std::uint32_t line = 0, column = 0;
        std::uint64_t order = 0;
        Diagnostic d;
    };
    static bool before(const Entry &a, const Entry &b)
    {
        return std::tie(a.line, a.column, a.order) < std::tie(b.line, b.column, b.order);
    }
    struct Code
    {
        std::size_t count = 0;
        std::vector<Entry> heap; ///< max-heap by before(): the last kept on top
    };
    std::size_t m_max;
    std::size_t m_errors = 0, m_warnings = 0;
    std::map<std::string, Code> m_codes;
};

/// The report, built from the pieces as the streaming plan hands them over.
class ReportSink final : public motion::PlanSink
{
public:
    ReportSink(const gcode::Program &program, const MachineModel &machine,
               const ValidateOptions &options, const CheckContext &context)
        : m_lines{program}
        , m_machine(machine)
        , m_context(context)
        , m_diags(options.maxDiagnosticsPerCode)
        , m_slowdowns(m_lines, options.strict)
    {
        for (std::size_t i = 0; i < program.diagnostics.size(); ++i)
            m_diags.add(Diagnostic(program.diagnostics[i]), orderOf(Source::Program, i));
    }

    motion::PieceChecker &checker(unsigned worker)
    {
        if (m_workers.size() <= worker)
            m_workers.resize(worker + 1);
        if (!m_workers[worker])
            m_workers[worker] = std::make_unique<WorkerChecks>(m_context);
        return *m_workers[worker];
    }

    void bounded(std::size_t first, const motion::Piece *pieces, std::size_t count) override
    {
        // The workers' chunks of this step in order, merged as validateProgram() merges them,
        // then emptied for the next step.
        for (const auto &worker : m_workers) {
            if (!worker)
                continue;
            Partial &part = worker->partial();
            for (const Finding &f : part.findings)
                m_pending.push_back({pieces[f.piece - first].command, f});
            part.findings.clear();
            m_total.merge(part);
            part = Partial{};
        }
        // The commands of the pieces the extremes name (the pieces themselves go).
        std::map<std::uint32_t, std::uint32_t> named;
        auto name = [&](std::uint32_t piece) {
            if (piece >= first && piece < first + count)
                named[piece] = pieces[piece - first].command;
            else if (const auto it = m_commandOf.find(piece); it != m_commandOf.end())
                named[piece] = it->second;
        };
        for (const std::uint32_t piece : m_total.legMarginPiece)
            name(piece);
        name(m_total.minCosBasePiece);
        name(m_total.minCosPlatformPiece);
        name(m_total.maxConditionPiece);
        name(m_total.minClearancePiece);
        m_commandOf.swap(named);
        // Every command before the last piece's has all its pieces checked (a command's
        // pieces are consecutive, and commands come in order).
        if (count > 0)
            emitFindings(pieces[count - 1].command);
    }

    void planned(std::size_t, const motion::Piece *pieces, std::size_t count) override
    {
        for (std::size_t p = 0; p < count; ++p) {
            detail::addBindingLimit(pieces[p], m_limits);
            m_slowdowns.add(pieces[p], m_scratch);
        }
        takeScratch(Source::Slowdown, m_slowSeq);
    }

    void diagnostic(Diagnostic &&d) override
    {
        m_diags.add(std::move(d), orderOf(Source::Planner, m_plannerSeq++));
    }

    void finish(const motion::StreamResult &plan, const gcode::Program &prog, Report &report)
    {
        emitFindings(std::numeric_limits<std::uint32_t>::max());
        m_pending.shrink_to_fit();
        m_slowdowns.finish(m_scratch);
        takeScratch(Source::Slowdown, m_slowSeq);
        Summary &s = report.summary;
        s.bindingLimits = std::move(m_limits);
        s.slowedSeconds = m_slowdowns.slowedSeconds;
        m_diags.finish(prog.fileName, s, report.diagnostics);
        s.valid = s.errors == 0 && !prog.cancelled;
        s.cycleTimeS = plan.duration;
        s.pathLengthMm = plan.pathLengthMm;
        s.lines = prog.lineCount;
        s.motions = prog.motionCount();
        const auto programLine = [&](std::uint32_t piece) {
            const auto it = m_commandOf.find(piece);
            return it != m_commandOf.end() ? m_lines.programLine(it->second) : 0u;
        };
        detail::summarizeExtremes(m_total, plan.startPose, plan.startGeometry, programLine,
                                  m_machine, s);
        detail::summarizeMargins(m_total, plan.startPose, plan.startGeometry, programLine,
                                 m_context, s);
    }

private:
    /// The findings of the commands before `before`, as diagnostics.
    void emitFindings(std::uint32_t before)
    {
        if (m_pending.empty())
            return;
        const auto open
            = std::stable_partition(m_pending.begin(), m_pending.end(),
                                    [&](const CommandFinding &f) { return f.command < before; });
        if (open == m_pending.begin())
            return;
        std::vector<CommandFinding> done(m_pending.begin(), open);
        m_pending.erase(m_pending.begin(), open);
        detail::findingsToDiagnostics(done, m_lines, m_machine, m_scratch);
        takeScratch(Source::Finding, m_findingSeq);
    }

    void takeScratch(Source source, std::uint64_t &seq)
    {
        for (Diagnostic &d : m_scratch)
            m_diags.add(std::move(d), orderOf(source, seq++));
        m_scratch.clear();
    }

    CommandLines m_lines;
    const MachineModel &m_machine;
    const CheckContext &m_context;
    std::vector<std::unique_ptr<WorkerChecks>> m_workers;
    Partial m_total;
    std::map<std::uint32_t, std::uint32_t> m_commandOf; ///< piece -> command, for m_total's
    std::vector<CommandFinding> m_pending;              ///< of commands still being checked
    CappedDiagnostics m_diags;
    detail::SlowdownRuns m_slowdowns;
    std::map<motion::LimitKey, LimitUse> m_limits;
    std::vector<Diagnostic> m_scratch;
    std::uint64_t m_plannerSeq = 0, m_findingSeq = 0, m_slowSeq = 0;
};

} // namespace

Report validateReport(std::shared_ptr<const gcode::Program> program, const MachineModel &machine,
                      const ValidateOptions &options, StreamReportStats *stats)
{
    Report report;
    report.program = program;
    const gcode::Program &prog = *program;
    const CheckContext context = detail::checkContext(prog, machine, options);
    ReportSink sink(prog, machine, options, context);
    motion::PlanOptions plan;
    plan.paperMode = options.paperMode;
    plan.threads
        = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
    plan.progress = [&](double f) { return !options.progress || options.progress(f); };
    plan.checkerFor
        = [&](unsigned worker) -> motion::PieceChecker & { return sink.checker(worker); };
    const motion::StreamResult planned
        = motion::planStreaming(program, machine, plan, options.stream, sink);
    if (stats)
        stats->plan = planned.stats;
    if (planned.cancelled) {
        report.cancelled = true;
        return report;
    }
    if (!planned.verified) {
        // A window's closing speed was not confirmed by the next (the reach bound was wrong):
        // what was reported is not the plan. Start again on the whole trajectory.
        if (stats)
            stats->fellBack = true;
        Validation whole = validateProgram(program, machine, options);
        std::vector<float>().swap(whole.report.pieceStrokeMargin);
        return std::move(whole.report);
    }
    report.planned = true;
    sink.finish(planned, prog, report);
    return report;
}

Report validateFileReport(const std::string &path, const MachineModel &machine,
                          const gcode::ParseOptions &parseOptions, const ValidateOptions &options,
                          StreamReportStats *stats)
{
    gcode::ParseOptions po = parseOptions;
    if (po.fileName.empty())
        po.fileName = path;
    auto program = std::make_shared<gcode::Program>(gcode::parseFile(path, po));
    return validateReport(std::move(program), machine, options, stats);
}

} // namespace hexamill::validate
