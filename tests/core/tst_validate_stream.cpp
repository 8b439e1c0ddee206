// Streaming validation (issue 17 item 2): validateReport(), planned and checked in bounded
// windows, gives validateProgram()'s report exactly (every field of the JSON and the text
// output, every diagnostic with its line), and planStreaming() gives planTrajectory()'s pieces
// bit for bit: on the examples, the tests' programs, the oracle corpus, generated programs and
// pathological ones, with windows from one segment to the default. Also why the look-ahead's
// windows close where they do (reachableVelocity() is not monotone in its start speed).

#include "bench/program_generator.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/planner.h"
#include "hexamill/motion/scurve.h"
#include "hexamill/validate/validator.h"
#include "testutil.h"

#include <QTest>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <sstream>

using namespace hexamill;

namespace {

std::shared_ptr<const gcode::Program> parseText(const std::string &text,
                                                const std::string &name = "test.nc")
{
    gcode::ParseOptions o = validate::parseOptionsFor(defaultMachine());
    o.fileName = name;
    return std::make_shared<gcode::Program>(gcode::parseProgram(text, o));
}

/// Collects what a streaming plan hands over.
class Collect final : public motion::PlanSink
{
public:
    std::vector<motion::Piece> pieces;
    std::vector<Diagnostic> diagnostics;
    std::size_t boundedCount = 0;

    void bounded(std::size_t first, const motion::Piece *, std::size_t count) override
    {
        QCOMPARE(first, boundedCount);
        boundedCount += count;
    }
    void planned(std::size_t first, const motion::Piece *p, std::size_t count) override
    {
        QCOMPARE(first, pieces.size());
        pieces.insert(pieces.end(), p, p + count);
    }
    void diagnostic(Diagnostic &&d) override { diagnostics.push_back(std::move(d)); }
};

bool samePiece(const motion::Piece &a, const motion::Piece &b)
{
    auto same = [](auto x, auto y) { return std::memcmp(&x, &y, sizeof x) == 0; };
    return same(a.t0, b.t0) && same(a.u0, b.u0) && same(a.u1, b.u1)
           && same(a.profile.v0, b.profile.v0) && same(a.profile.vp, b.profile.vp)
           && same(a.profile.v1, b.profile.v1) && same(a.profile.tCruise, b.profile.tCruise)
           && same(a.profile.amax, b.profile.amax) && same(a.profile.jmax, b.profile.jmax)
           && a.curve == b.curve && a.command == b.command && a.tool == b.tool && a.kind == b.kind
           && a.limit == b.limit && a.actuator == b.actuator && same(a.feedRatio, b.feedRatio)
           && same(a.overrideHeadroom, b.overrideHeadroom);
}

std::string describe(const validate::Report &r)
{
    std::ostringstream s;
    s << validate::reportToJson(r);
    for (const Diagnostic &d : r.diagnostics)
        s << formatDiagnostic(d) << '\n';
    return s.str();
}

/// Whole-trajectory plan and report against the streamed ones, at several window sizes.
/// `windows`: how many windows the default size made.
void compareStreamed(const std::shared_ptr<const gcode::Program> &prog,
                     validate::ValidateOptions options, const std::string &label,
                     std::vector<std::size_t> batches = {0, 1, 2, 3, 7, 64},
                     std::size_t *windowsOut = nullptr)
{
    const MachineModel &m = defaultMachine();
    options.threads = 2;
    const validate::Validation whole = validate::validateProgram(prog, m, options);
    const std::string expected = describe(whole.report);
    motion::PlanOptions po;
    po.paperMode = options.paperMode;
    po.threads = 2;
    const motion::PlanResult plan = motion::planTrajectory(prog, m, po);
    for (const std::size_t batch : batches) {
        validate::ValidateOptions so = options;
        if (batch)
            so.stream.batchSegments = batch;
        validate::StreamReportStats stats;
        const validate::Report streamed = validate::validateReport(prog, m, so, &stats);
        const std::string where = label + " (batch " + std::to_string(batch) + ")";
        if (describe(streamed) != expected) {
            qWarning("%s: whole\n%s\nstreamed\n%s", where.c_str(), expected.c_str(),
                     describe(streamed).c_str());
            QTest::qFail(("report differs: " + where).c_str(), __FILE__, __LINE__);
            return;
        }
        if (stats.fellBack) {
            QTest::qFail(("fell back to the whole plan: " + where).c_str(), __FILE__, __LINE__);
            return;
        }
        if (batch == 0 && windowsOut)
            *windowsOut = stats.plan.windows;
        QVERIFY2(streamed.planned == whole.report.planned, where.c_str());
        // The plan itself, piece by piece.
        Collect sink;
        motion::StreamOptions st = so.stream;
        const motion::StreamResult r = motion::planStreaming(prog, m, po, st, sink);
        QVERIFY2(r.verified, where.c_str());
        const auto &pieces = plan.trajectory->pieces();
        QVERIFY2(sink.pieces.size() == pieces.size(), where.c_str());
        QCOMPARE(sink.boundedCount, pieces.size());
        for (std::size_t i = 0; i < pieces.size(); ++i)
            if (!samePiece(sink.pieces[i], pieces[i])) {
                QTest::qFail((where + ": piece " + std::to_string(i) + " differs").c_str(),
                             __FILE__, __LINE__);
                return;
            }
        QVERIFY2(std::memcmp(&r.duration, &whole.report.summary.cycleTimeS, sizeof(double)) == 0,
                 where.c_str());
        QCOMPARE(sink.diagnostics.size(), plan.diagnostics.size());
    }
    return;
}

std::vector<std::filesystem::path> programsUnder(const std::filesystem::path &dir)
{
    std::vector<std::filesystem::path> out;
    if (!std::filesystem::exists(dir))
        return out;
    for (const auto &e : std::filesystem::recursive_directory_iterator(dir)) {
        const std::string ext = e.path().extension().string();
        if (e.is_regular_file()
            && (ext == ".nc" || ext == ".ngc" || ext == ".gcode" || ext == ".tap"))
            out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

/// A G64 path of `moves` random moves of `minStep`..`maxStep` mm in the workspace, never
/// stopping, with random feeds (some above what the actuators give).
std::string randomPath(std::uint64_t seed, int moves, double minStep, double maxStep,
                       double minFeed, double maxFeed, bool events)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::ostringstream s;
    s.precision(6);
    s << std::fixed << "G21 G90 G64 P0.02\nG0 X0 Y0 Z380 A0 B0\n";
    double x = 0, y = 0, z = 380, a = 0, b = 0, heading = 0;
    for (int i = 0; i < moves; ++i) {
        heading += (u(rng) - 0.5) * 0.8;
        const double step = minStep + (maxStep - minStep) * u(rng);
        x = std::clamp(x + step * std::cos(heading), -55.0, 55.0);
        y = std::clamp(y + step * std::sin(heading), -55.0, 55.0);
        z = std::clamp(z + step * (u(rng) - 0.5) * 0.3, 335.0, 425.0);
        a = std::clamp(a + (u(rng) - 0.5) * 0.2, -7.0, 7.0);
        b = std::clamp(b + (u(rng) - 0.5) * 0.2, -7.0, 7.0);
        const double f = minFeed + (maxFeed - minFeed) * u(rng);
        if (events && i % 97 == 50)
            s << "G4 P0.01\n";
        if (events && i % 131 == 70)
            s << "G43.1 Z" << (i % 2 ? 5.0 : 0.0) << "\n";
        if (events && i % 173 == 90)
            s << "G61\n";
        if (events && i % 173 == 120)
            s << "G64 P0.05\n";
        if (events && i % 211 == 100)
            s << "G0 X" << x << " Y" << y << " Z" << z << "\n";
        else if (events && i % 89 == 30)
            s << "G3 X" << x << " Y" << y << " R" << std::max(step, 2.0) << " F" << f << "\n";
        else
            s << "G1 X" << x << " Y" << y << " Z" << z << " A" << a << " B" << b << " F" << f
              << "\n";
    }
    s << "M2\n";
    return s.str();
}

} // namespace

class TestValidateStream : public QObject
{
    Q_OBJECT

private slots:
    void examplesAndTestPrograms()
    {
        std::vector<std::filesystem::path> files
            = programsUnder(std::filesystem::path(HEXAMILL_SOURCE_DIR) / "resources/examples");
        for (const char *dir : {"tests/data/ngc", "tests/data/gcode"})
            for (const auto &f : programsUnder(std::filesystem::path(HEXAMILL_SOURCE_DIR) / dir))
                files.push_back(f);
        QVERIFY(files.size() > 100);
        for (const auto &f : files) {
            const std::string text = test::readFile(f.string());
            compareStreamed(parseText(text, f.filename().string()), {}, f.string(), {0, 1, 5});
        }
    }

    void oracleCorpus()
    {
        const auto files = programsUnder("/work/shared/corpus");
        if (files.empty())
            QSKIP("no corpus at /work/shared/corpus");
        for (const auto &f : files)
            compareStreamed(parseText(test::readFile(f.string()), f.filename().string()), {},
                            f.string(), {0, 3});
    }

    void generatedPrograms()
    {
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            bench::GeneratorOptions g;
            g.lines = 4000;
            g.seed = seed;
            const auto prog = parseText(bench::generateProgram(g));
            validate::ValidateOptions o;
            std::size_t windows = 0;
            compareStreamed(prog, o, "generated " + std::to_string(seed), {0, 1, 2, 3, 7, 64},
                            &windows);
            QVERIFY(windows >= 1);
            o.stream.batchSegments = 200;
            validate::StreamReportStats stats;
            validate::validateReport(prog, defaultMachine(), o, &stats);
            // Bounded: windows of a few steps, closed on junctions found near their ends.
            QVERIFY2(stats.plan.windows >= 10, std::to_string(stats.plan.windows).c_str());
            QVERIFY2(stats.plan.largestWindow < 2000,
                     std::to_string(stats.plan.largestWindow).c_str());
        }
    }

    void pathologicalPrograms()
    {
        validate::ValidateOptions o;
        // No junction where the plan stops, from start to end.
        compareStreamed(parseText(randomPath(5, 3000, 0.05, 1.5, 300, 3000, false)), o, "no stop");
        // Very short segments: a window's stopping distance is hundreds of pieces.
        compareStreamed(parseText(randomPath(6, 3000, 0.0005, 0.003, 1000, 3000, false)), o,
                        "micro segments");
        // Events, tool offsets (segments starting elsewhere), exact stops, rapids and arcs.
        compareStreamed(parseText(randomPath(7, 3000, 0.05, 2.0, 200, 2500, true)), o, "events");
        // Long arcs and helices (pieces split at 25 mm), long lines, G93.
        compareStreamed(parseText("G21 G90 G64 P0.05\nG0 X40 Y0 Z380\n"
                                  "G3 X40 Y0 I-40 J0 F1200\nG2 X-40 Y0 Z400 I-40 J0 P3 F900\n"
                                  "G1 X50 Y50 Z340 F2000\nG93 G1 X-50 Y-50 F2\nG94\n"
                                  "G2 X-50 Y50 R60 F1500\nG1 X0 Y0 Z380 A5 B-5 F800\nM2\n"),
                        o, "long arcs");
        // Windows ending near a limit: feeds the actuators cannot give (slow-downs), strict
        // mode, and moves out of reach (findings over several windows), capped per code.
        const auto limits = parseText(randomPath(8, 2000, 0.2, 3.0, 2000, 6000, true)
                                      + "G1 Z200 F3000\nG1 X200 F3000\nG1 X0 Z380\nM2\n");
        compareStreamed(limits, o, "limits");
        o.strict = true;
        compareStreamed(limits, o, "limits, strict");
        o.strict = false;
        o.maxDiagnosticsPerCode = 3;
        compareStreamed(limits, o, "limits, 3 per code");
        std::string outOfReach = "G21 G90 G64 P0.05\n";
        for (int i = 0; i < 300; ++i)
            outOfReach += "G1 X" + std::to_string(i % 2 ? 150 : 140) + " Y" + std::to_string(i % 7)
                          + " Z" + std::to_string(200 + i % 5) + " F1500\n";
        compareStreamed(parseText(outOfReach), o, "out of reach, 3 per code");
        o.maxDiagnosticsPerCode = 200;
        o.paperMode = true;
        compareStreamed(parseText(randomPath(9, 1000, 0.05, 1.0, 300, 1500, true)), o, "paper");
    }

    void wrongClosuresAreCaught()
    {
        // Closing every window at its last junction whatever follows is wrong somewhere on the
        // generated program; the next window sees it, and validateReport() starts again on the
        // whole trajectory: still the same report.
        bench::GeneratorOptions g;
        g.lines = 3000;
        const auto prog = parseText(bench::generateProgram(g));
        const MachineModel &m = defaultMachine();
        Collect sink;
        motion::PlanOptions po;
        po.threads = 2;
        motion::StreamOptions st;
        st.batchSegments = 16;
        st.closeAnywhere = true;
        QVERIFY(!motion::planStreaming(prog, m, po, st, sink).verified);
        validate::ValidateOptions o;
        o.threads = 2;
        o.stream = st;
        validate::StreamReportStats stats;
        const validate::Report r = validate::validateReport(prog, m, o, &stats);
        QVERIFY(stats.fellBack);
        QCOMPARE(describe(r), describe(validate::validateProgram(prog, m, o).report));
    }

    void reachIsNotMonotone()
    {
        // Why a window cannot close where the backward passes from end speeds 0 and the bound
        // agree: from a higher start speed, less speed is reachable in the same distance (each
        // piece starts and ends without acceleration), so the true speed need not lie between.
        const double fromRest = motion::reachableVelocity(0.0, 1.0, 1e9, 1.0, 1e9);
        const double fromMoving = motion::reachableVelocity(0.1, 1.0, 1e9, 1.0, 1e9);
        QVERIFY2(fromMoving < fromRest,
                 (std::to_string(fromMoving) + " " + std::to_string(fromRest)).c_str());
    }

    void reachIsAccurate()
    {
        // The bound closures (planner_stream.cpp) assume reachableVelocity() within 1e-6 of the
        // largest speed whose change fits the distance; measured here against bisection on
        // velocityChangeDistance() (which rounds far less).
        std::mt19937_64 rng(17);
        auto logUniform = [&](double lo, double hi) {
            return std::exp(
                std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng));
        };
        double worst = 0.0;
        for (int i = 0; i < 200000; ++i) {
            const double v0 = i % 5 == 0 ? 0.0 : logUniform(1e-4, 1e3);
            const double d = logUniform(1e-5, 1e3), a = logUniform(1e-1, 1e5),
                         j = logUniform(1e0, 1e7), vcap = logUniform(1e-3, 1e4);
            const double r = motion::reachableVelocity(v0, d, a, j, vcap);
            double lo = std::min(v0, vcap), hi = vcap;
            if (motion::velocityChangeDistance(v0, hi, a, j) <= d)
                lo = hi;
            for (int k = 0; k < 200 && hi > lo; ++k) {
                const double mid = 0.5 * (lo + hi);
                if (mid <= lo || mid >= hi)
                    break;
                (motion::velocityChangeDistance(v0, mid, a, j) <= d ? lo : hi) = mid;
            }
            worst = std::max(worst, (lo - r) / std::max(lo, 1e-300));
        }
        QVERIFY2(worst < 1e-9, std::to_string(worst).c_str());
    }
};

QTEST_GUILESS_MAIN(TestValidateStream)
#include "tst_validate_stream.moc"
