// 3D view: building the merged path geometry (rapid and feed vertex arrays, piece and line
// maps) of the generated 1,000,000-line five-axis program, as the view does when a program is
// loaded. Budget: 1 s on two cores (Release). Also a click's picking over the whole path and
// the per-sample executed-distance lookup.
//
// Setup (not timed): generate, parse and plan the program (tests/bench/program_generator.h),
// stroke margins from the validator.
// Counters: pieces, rapid/feed vertices, geometry MB, and the process's peak RSS. The display
// level of detail: its index, one level, the error bound and the vertices it draws.

#include "hexamill/gcode/parser.h"
#include "hexamill/motion/planner.h"
#include "hexamill/validate/validator.h"
#include "program_generator.h"
#include "ui/view3d/path_geometry.h"
#include "ui/view3d/path_lod.h"

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>
#include <chrono>
#include <cstdio>
#include <sys/resource.h>
#include <unistd.h>

using namespace hexamill;

namespace {

constexpr std::size_t kLines = 1000000;

struct Fixture
{
    std::shared_ptr<const motion::Trajectory> trajectory;
    std::vector<float> margins;
    double setupSeconds = 0.0;
};

const Fixture &fixture()
{
    static const Fixture f = [] {
        const auto start = std::chrono::steady_clock::now();
        Fixture out;
        bench::GeneratorOptions generator;
        generator.lines = kLines;
        generator.seed = 1;
        const std::string text = bench::generateProgram(generator);
        auto program = std::make_shared<gcode::Program>(
            gcode::parseProgram(text, validate::parseOptionsFor(defaultMachine())));
        validate::ValidateOptions options;
        options.maxDiagnosticsPerCode = 10;
        validate::Validation validation
            = validate::validateProgram(program, defaultMachine(), options);
        out.trajectory = validation.trajectory;
        out.margins = std::move(validation.report.pieceStrokeMargin);
        out.setupSeconds
            = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return out;
    }();
    return f;
}

double peakRssMb()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_maxrss) / 1024.0; // kB on Linux
}

/// Resident set size now [MB].
double rssMb()
{
    long pages = 0, resident = 0;
    if (FILE *f = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2)
            resident = 0;
        std::fclose(f);
    }
    return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

double geometryMb(const ui::PathGeometry &g)
{
    const double bytes
        = double(g.rapids.data.capacity() + g.feeds.data.capacity()) * sizeof(float)
          + double(g.pieces.capacity()) * sizeof(ui::PieceVertices)
          + double(g.pieceLine.capacity() + g.rapidRuns.capacity() + g.feedRuns.capacity())
                * sizeof(std::uint32_t);
    return bytes / (1024.0 * 1024.0);
}

void BM_BuildPathGeometry(benchmark::State &state)
{
    const Fixture &f = fixture();
    if (!f.trajectory) {
        state.SkipWithError("the benchmark program could not be planned");
        return;
    }
    ui::PathGeometryOptions options;
    options.threads = unsigned(state.range(0));
    std::size_t rapids = 0, feeds = 0;
    double mb = 0.0, rssGrowth = 0.0;
    double rssBefore = rssMb();
    for (auto _ : state) {
        ui::PathGeometry g = ui::buildPathGeometry(*f.trajectory, f.margins, options);
        benchmark::DoNotOptimize(g.feeds.data.data());
        state.PauseTiming(); // freeing it is not part of building it
        rapids = g.rapids.vertexCount();
        feeds = g.feeds.vertexCount();
        mb = geometryMb(g);
        rssGrowth = std::max(rssGrowth, rssMb() - rssBefore);
        {
            const ui::PathGeometry freed = std::move(g);
        }
        rssBefore = rssMb();
        state.ResumeTiming();
    }
    state.counters["pieces"] = double(f.trajectory->pieces().size());
    state.counters["lines"] = double(f.trajectory->program().lineCount);
    state.counters["rapid_vertices"] = double(rapids);
    state.counters["feed_vertices"] = double(feeds);
    state.counters["geometry_MB"] = mb;
    state.counters["build_rss_MB"] = rssGrowth;  // resident memory the built geometry adds
    state.counters["peak_rss_MB"] = peakRssMb(); // the whole process, program and plan included
    state.counters["setup_s"] = f.setupSeconds;
}
BENCHMARK(BM_BuildPathGeometry)
    ->Arg(0) // all cores (the view's setting)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

/// Looking at the whole program from the front, above (400 mm back, 250 mm up, 35° vertical
/// field of view, a 1280 × 800 viewport): the view of the picking and level-of-detail runs.
struct BenchCamera
{
    Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
    Eigen::Matrix4f projection = Eigen::Matrix4f::Zero();
    static constexpr float kFovDeg = 35.0f, kNear = 10.0f, kFar = 5000.0f;
    static constexpr double kWidth = 1280.0, kHeight = 800.0;
    Eigen::Matrix4f viewProjection() const { return projection * view; }
};

BenchCamera benchCamera(const ui::PathGeometry &g)
{
    BenchCamera c;
    const Eigen::Vector3f centre = 0.5f * (g.boundsMin + g.boundsMax);
    const Eigen::Vector3f eye = centre + Eigen::Vector3f(0.0f, -400.0f, 250.0f);
    const Eigen::Vector3f f0 = (centre - eye).normalized();
    const Eigen::Vector3f r = f0.cross(Eigen::Vector3f::UnitZ()).normalized();
    const Eigen::Vector3f u = r.cross(f0);
    c.view.block<1, 3>(0, 0) = r.transpose();
    c.view.block<1, 3>(1, 0) = u.transpose();
    c.view.block<1, 3>(2, 0) = -f0.transpose();
    c.view(0, 3) = -r.dot(eye);
    c.view(1, 3) = -u.dot(eye);
    c.view(2, 3) = f0.dot(eye);
    const float n = BenchCamera::kNear, fa = BenchCamera::kFar;
    const float t = std::tan(0.5f * BenchCamera::kFovDeg * float(M_PI) / 180.0f);
    c.projection(0, 0) = 1.0f / (t * float(BenchCamera::kWidth / BenchCamera::kHeight));
    c.projection(1, 1) = 1.0f / t;
    c.projection(2, 2) = -(fa + n) / (fa - n);
    c.projection(2, 3) = -2.0f * fa * n / (fa - n);
    c.projection(3, 2) = -1.0f;
    return c;
}

void BM_PickPath(benchmark::State &state)
{
    const Fixture &f = fixture();
    if (!f.trajectory) {
        state.SkipWithError("the benchmark program could not be planned");
        return;
    }
    const ui::PathGeometry g = ui::buildPathGeometry(*f.trajectory, f.margins);
    const Eigen::Matrix4f vp = benchCamera(g).viewProjection();
    std::size_t hits = 0;
    for (auto _ : state) {
        const ui::PathPick pick = ui::pickPath(g, vp, 1280, 800, 640, 400);
        hits += pick.hit;
        benchmark::DoNotOptimize(pick.line);
    }
    state.counters["vertices"] = double(g.rapids.vertexCount() + g.feeds.vertexCount());
    state.counters["hit_rate"]
        = double(hits) / double(std::max<std::int64_t>(1, state.iterations()));
}
BENCHMARK(BM_PickPath)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The display level of detail of the whole path (ui/view3d/path_lod.h): building the index
/// (once per program, off the GUI thread), then one level for the bench camera (each time the
/// view changes enough). Counters: the vertices drawn against the full path, the tolerance the
/// level keeps [mm] and in pixels at the nearest depth of the path, whether the cap raised it,
/// and the largest deviation measured on the result (not timed: a brute-force check).
void BM_PathLodIndex(benchmark::State &state)
{
    const Fixture &f = fixture();
    if (!f.trajectory) {
        state.SkipWithError("the benchmark program could not be planned");
        return;
    }
    const ui::PathGeometry g = ui::buildPathGeometry(*f.trajectory, f.margins);
    for (auto _ : state) {
        const ui::PathLodIndex feeds = ui::buildPathLodIndex(g.feeds);
        const ui::PathLodIndex rapids = ui::buildPathLodIndex(g.rapids);
        benchmark::DoNotOptimize(feeds.keep.data());
        benchmark::DoNotOptimize(rapids.keep.data());
    }
    state.counters["vertices"] = double(g.rapids.vertexCount() + g.feeds.vertexCount());
}
BENCHMARK(BM_PathLodIndex)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void BM_PathLodLevel(benchmark::State &state)
{
    const Fixture &f = fixture();
    if (!f.trajectory) {
        state.SkipWithError("the benchmark program could not be planned");
        return;
    }
    const ui::PathGeometry g = ui::buildPathGeometry(*f.trajectory, f.margins);
    const ui::PathLodIndex feeds = ui::buildPathLodIndex(g.feeds);
    const ui::PathLodIndex rapids = ui::buildPathLodIndex(g.rapids);
    const BenchCamera camera = benchCamera(g);
    const double pixelMm
        = ui::pixelFootprintMm(camera.view, g.boundsMin, g.boundsMax, BenchCamera::kFovDeg,
                               BenchCamera::kHeight, BenchCamera::kNear);
    ui::PathLevel level;
    for (auto _ : state) {
        level = ui::buildPathLevel(g, rapids, feeds, pixelMm, ui::kLodDefaultMaxVertices);
        benchmark::DoNotOptimize(level.feeds.buffer.data.data());
    }
    const double measured = std::max(ui::simplificationError(g.feeds, level.feeds, 4),
                                     ui::simplificationError(g.rapids, level.rapids, 4));
    state.counters["vertices_full"] = double(g.rapids.vertexCount() + g.feeds.vertexCount());
    state.counters["vertices_drawn"] = double(level.vertexCount());
    state.counters["vertex_cap"] = double(ui::kLodDefaultMaxVertices);
    state.counters["pixel_mm"] = pixelMm;
    state.counters["tolerance_mm"] = level.toleranceMm;
    state.counters["error_bound_px"] = level.toleranceMm / pixelMm;
    state.counters["measured_error_mm"] = measured;
    state.counters["measured_error_px"] = measured / pixelMm;
    state.counters["capped"] = level.capped ? 1.0 : 0.0;
}
BENCHMARK(BM_PathLodLevel)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ExecutedDistance(benchmark::State &state)
{
    // What each setSample() costs: the executed distance at the sample's planned time,
    // advancing 1/60 s per call.
    const Fixture &f = fixture();
    if (!f.trajectory) {
        state.SkipWithError("the benchmark program could not be planned");
        return;
    }
    const ui::PathGeometry g = ui::buildPathGeometry(*f.trajectory, f.margins);
    const double duration = f.trajectory->duration();
    double t = 0.0;
    std::size_t hint = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(g.distanceAt(*f.trajectory, t, &hint));
        t += 1.0 / 60.0;
        if (t > duration) {
            t = 0.0;
            hint = 0;
        }
    }
}
BENCHMARK(BM_ExecutedDistance);

} // namespace

BENCHMARK_MAIN();
