// Where the memory of a validation goes (issue 17, item 2): parse + validate the generated
// five-axis program of N lines once, as BM_Validate does, and print as JSON the bytes per
// area (what each structure holds, from its capacity) and the heap's peaks per stage (this
// executable counts every allocation), with the process's peak RSS.
//   bench_memory [lines] [--stream]        (default 10^6)
// With --stream, validateReport() (planned and checked in windows, what `hexamill validate`
// runs) instead of validateProgram(); "reportDigest" is over the report alone in both modes,
// so the two can be compared.

#include "hexamill/gcode/parser.h"
#include "hexamill/validate/validator.h"
#include "program_generator.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <malloc.h>
#include <new>
#include <string>
#include <sys/resource.h>
#include <vector>

namespace {

// The heap in use and its peak since the last reset, counted by the operators below.
std::atomic<std::size_t> g_live{0};
std::atomic<std::size_t> g_peak{0};

void *countedAlloc(std::size_t size)
{
    void *p = std::malloc(size ? size : 1);
    if (!p)
        throw std::bad_alloc();
    const std::size_t live = g_live.fetch_add(malloc_usable_size(p)) + malloc_usable_size(p);
    std::size_t peak = g_peak.load();
    while (live > peak && !g_peak.compare_exchange_weak(peak, live)) {}
    return p;
}

void countedFree(void *p)
{
    if (!p)
        return;
    g_live.fetch_sub(malloc_usable_size(p));
    std::free(p);
}

} // namespace

void *operator new(std::size_t size)
{
    return countedAlloc(size);
}
void *operator new[](std::size_t size)
{
    return countedAlloc(size);
}
void operator delete(void *p) noexcept
{
    countedFree(p);
}
void operator delete[](void *p) noexcept
{
    countedFree(p);
}
void operator delete(void *p, std::size_t) noexcept
{
    countedFree(p);
}
void operator delete[](void *p, std::size_t) noexcept
{
    countedFree(p);
}

using namespace hexamill;

namespace {

/// Heap bytes of a string beyond the object (none within the small-string buffer).
std::size_t heapOf(const std::string &s)
{
    return s.capacity() > 15 ? s.capacity() + 1 : 0;
}

std::size_t heapOf(const std::vector<Diagnostic> &diags)
{
    std::size_t bytes = diags.capacity() * sizeof(Diagnostic);
    for (const Diagnostic &d : diags)
        bytes += heapOf(d.file) + heapOf(d.code) + heapOf(d.message);
    return bytes;
}

template<typename T>
std::size_t bytesOf(const std::vector<T> &v)
{
    return v.capacity() * sizeof(T);
}

struct Row
{
    const char *area;
    std::size_t bytes;
    std::size_t count; ///< elements (0: not a count)
};

/// FNV-1a over the bytes of values: a digest of the plan and the report, so that two builds
/// can show that they plan and report bit for bit the same ("digest" in the output).
class Digest
{
public:
    template<typename T>
    Digest &add(const T &value)
    {
        const auto *bytes = reinterpret_cast<const unsigned char *>(&value);
        for (std::size_t i = 0; i < sizeof(T); ++i)
            m_hash = (m_hash ^ bytes[i]) * 0x100000001B3ull;
        return *this;
    }
    Digest &add(const std::string &s)
    {
        for (const char c : s)
            add(c);
        return *this;
    }
    std::uint64_t value() const { return m_hash; }

private:
    std::uint64_t m_hash = 0xCBF29CE484222325ull;
};

std::uint64_t planDigest(const motion::Trajectory &t, const validate::Report &r)
{
    Digest d;
    for (const motion::Piece &p : t.pieces())
        d.add(p.t0)
            .add(p.u0)
            .add(p.u1)
            .add(p.profile.v0)
            .add(p.profile.vp)
            .add(p.profile.v1)
            .add(p.profile.tCruise)
            .add(p.profile.amax)
            .add(p.profile.jmax)
            .add(p.curve)
            .add(p.command)
            .add(p.tool)
            .add(p.kind)
            .add(p.limit)
            .add(p.actuator)
            .add(p.feedRatio)
            .add(p.overrideHeadroom);
    for (const float m : r.pieceStrokeMargin)
        d.add(m);
    for (const Diagnostic &diag : r.diagnostics)
        d.add(diag.line).add(diag.column).add(diag.code).add(diag.message);
    const validate::Summary &s = r.summary;
    d.add(s.cycleTimeS).add(s.pathLengthMm).add(s.worstStrokeMarginMm).add(s.worstJointMarginRad);
    d.add(s.maxConditionNumber).add(s.minLegClearanceMm).add(s.slowedSeconds).add(s.errors);
    for (const auto &[key, use] : s.bindingLimits)
        d.add(key.kind).add(key.actuator).add(use.pieces).add(use.seconds);
    return d.value();
}

std::uint64_t reportDigest(const validate::Report &r)
{
    Digest d;
    for (const Diagnostic &diag : r.diagnostics)
        d.add(diag.file)
            .add(diag.line)
            .add(diag.column)
            .add(diag.severity)
            .add(diag.code)
            .add(diag.message);
    const validate::Summary &s = r.summary;
    d.add(s.valid).add(s.errors).add(s.warnings).add(s.cycleTimeS).add(s.pathLengthMm);
    d.add(s.lines).add(s.motions);
    for (int i = 0; i < 3; ++i)
        d.add(s.envelopeMin[i]).add(s.envelopeMax[i]).add(s.anglesMinRad[i]).add(s.anglesMaxRad[i]);
    for (const validate::LegSummary &l : s.legs)
        d.add(l.minMm).add(l.maxMm).add(l.marginMm).add(l.marginLine);
    d.add(s.worstStrokeMarginMm).add(s.worstStrokeLeg).add(s.worstStrokeLine);
    d.add(s.worstJointMarginRad).add(s.worstJointLine).add(s.maxConditionNumber);
    d.add(s.maxConditionLine).add(s.minLegClearanceMm).add(s.minLegClearanceLine);
    d.add(s.minLegClearancePair[0]).add(s.minLegClearancePair[1]).add(s.slowedSeconds);
    for (const auto &[key, use] : s.bindingLimits)
        d.add(key.kind).add(key.actuator).add(use.pieces).add(use.seconds);
    return d.value();
}

double peakRssMb()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / 1024.0;
}

void printRows(const std::vector<Row> &rows, double lines)
{
    for (std::size_t i = 0; i < rows.size(); ++i)
        std::printf(
            "    {\"area\": \"%s\", \"bytes\": %zu, \"count\": %zu, \"bytesPerLine\": %.1f}%s\n",
            rows[i].area, rows[i].bytes, rows[i].count, double(rows[i].bytes) / lines,
            i + 1 < rows.size() ? "," : "");
}

} // namespace

int main(int argc, char **argv)
{
    std::size_t lines = 1000000;
    bool stream = false;
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]) == "--stream")
            stream = true;
        else
            lines = std::size_t(std::strtoull(argv[i], nullptr, 10));
    }
    bench::GeneratorOptions go;
    go.lines = lines;
    std::string text = bench::generateProgram(go);
    text.shrink_to_fit();
    const std::size_t textBytes = g_live.load();

    const MachineModel &m = defaultMachine();
    g_peak = g_live.load();
    gcode::ParseOptions po = validate::parseOptionsFor(m);
    auto prog = std::make_shared<gcode::Program>(gcode::parseProgram(text, po));
    const std::size_t afterParse = g_live.load(), parsePeak = g_peak.load();

    // The heap at the planner's stages, from its progress calls (0.2: segments collected, 0.3:
    // blends made, up to 0.8: pieces bounded and checked, 1.0: profiles planned).
    struct Stage
    {
        double fraction;
        std::size_t live, peak;
    };
    std::vector<Stage> stages;
    stages.reserve(4096);
    g_peak = g_live.load();
    validate::ValidateOptions vo;
    vo.threads = 0;
    vo.progress = [&](double f) {
        if (stages.empty() || f >= stages.back().fraction + 0.1 || f == 1.0)
            stages.push_back({f, g_live.load(), g_peak.load()});
        return true;
    };
    if (stream) {
        validate::StreamReportStats stats;
        validate::Report r = validate::validateReport(prog, m, vo, &stats);
        const std::size_t afterValidate = g_live.load(), validatePeak = g_peak.load();
        const double n = double(prog->lineCount);
        const std::vector<Row> rows{
            {"program text (the file's bytes)", textBytes, text.size()},
            {"Program::commands", bytesOf(prog->commands), prog->commands.size()},
            {"Program::arcs", bytesOf(prog->arcs), prog->arcs.size()},
            {"Report::diagnostics", heapOf(r.diagnostics), r.diagnostics.size()},
        };
        std::printf("{\n  \"mode\": \"stream\",\n  \"lines\": %u,\n  \"pieces\": %zu,\n"
                    "  \"areas\": [\n",
                    prog->lineCount, std::size_t(0));
        printRows(rows, n);
        std::printf("  ],\n  \"heap\": {\"text\": %zu, \"afterParse\": %zu, \"parsePeak\": %zu, "
                    "\"afterValidate\": %zu, \"validatePeak\": %zu, \"validatePeakPerLine\": %.1f, "
                    "\"beyondProgramPerLine\": %.1f},\n",
                    textBytes, afterParse, parsePeak, afterValidate, validatePeak,
                    double(validatePeak - textBytes) / n, double(validatePeak - afterParse) / n);
        const motion::StreamStats &ps = stats.plan;
        std::printf(
            "  \"stream\": {\"windows\": %zu, \"largestWindow\": %zu, \"grownWindows\": %zu, "
            "\"oversizedWindows\": %zu, \"exactClosures\": %zu, \"boundClosures\": %zu, "
            "\"fellBack\": %s},\n",
            ps.windows, ps.largestWindow, ps.grownWindows, ps.oversizedWindows, ps.exactClosures,
            ps.boundClosures, stats.fellBack ? "true" : "false");
        std::printf("  \"cycleTimeS\": %.17g,\n  \"reportDigest\": \"%016llx\",\n",
                    r.summary.cycleTimeS, static_cast<unsigned long long>(reportDigest(r)));
        std::printf("  \"peakRssMB\": %.1f\n}\n", peakRssMb());
        return 0;
    }
    validate::Validation v = validate::validateProgram(prog, m, vo);
    const std::size_t afterValidate = g_live.load(), validatePeak = g_peak.load();

    const gcode::Program &p = *prog;
    const motion::Trajectory &t = *v.trajectory;
    std::size_t programOther = bytesOf(p.splines) + bytesOf(p.programmedPath) + bytesOf(p.modal)
                               + bytesOf(p.frames) + bytesOf(p.runs) + bytesOf(p.blocks);
    for (const std::string &s : p.texts)
        programOther += sizeof s + heapOf(s);
    const std::vector<Row> rows{
        {"program text (the file's bytes)", textBytes, text.size()},
        {"Program::commands", bytesOf(p.commands), p.commands.size()},
        {"Program::arcs", bytesOf(p.arcs), p.arcs.size()},
        {"Program::diagnostics", heapOf(p.diagnostics), p.diagnostics.size()},
        {"Program, other", programOther, 0},
        {"Trajectory pieces", bytesOf(t.pieces()), t.pieces().size()},
        {"Trajectory blends", bytesOf(t.blends()), t.blends().size()},
        {"Trajectory segment commands", t.segmentCount() * sizeof(std::uint32_t), t.segmentCount()},
        {"Report::pieceStrokeMargin", bytesOf(v.report.pieceStrokeMargin),
         v.report.pieceStrokeMargin.size()},
        {"Report::diagnostics", heapOf(v.report.diagnostics), v.report.diagnostics.size()},
    };
    const double n = double(p.lineCount);
    std::printf("{\n  \"mode\": \"whole\",\n  \"lines\": %u,\n  \"pieces\": %zu,\n  \"areas\": [\n",
                p.lineCount, t.pieces().size());
    printRows(rows, n);
    std::printf("  ],\n  \"heap\": {\"text\": %zu, \"afterParse\": %zu, \"parsePeak\": %zu, "
                "\"afterValidate\": %zu, \"validatePeak\": %zu, \"validatePeakPerLine\": %.1f},\n",
                textBytes, afterParse, parsePeak, afterValidate, validatePeak,
                double(validatePeak - textBytes) / n);
    std::printf("  \"stages\": [\n");
    for (std::size_t i = 0; i < stages.size(); ++i)
        std::printf("    {\"fraction\": %.3f, \"live\": %zu, \"peakSoFar\": %zu}%s\n",
                    stages[i].fraction, stages[i].live, stages[i].peak,
                    i + 1 < stages.size() ? "," : "");
    std::printf("  ],\n  \"sizeof\": {\"Command\": %zu, \"Piece\": %zu, \"BlendRef\": %zu, "
                "\"Diagnostic\": %zu},\n",
                sizeof(gcode::Command), sizeof(motion::Piece), sizeof(motion::BlendRef),
                sizeof(Diagnostic));
    std::printf("  \"cycleTimeS\": %.17g,\n  \"digest\": \"%016llx\",\n  \"reportDigest\": "
                "\"%016llx\",\n",
                v.report.summary.cycleTimeS,
                static_cast<unsigned long long>(planDigest(t, v.report)),
                static_cast<unsigned long long>(reportDigest(v.report)));
    std::printf("  \"peakRssMB\": %.1f\n}\n", peakRssMb());
    return 0;
}
