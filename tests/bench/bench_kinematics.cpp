// IK (scalar and batched) and FK (warm and cold start) on the default machine, against a plain
// reference implementation measured in the same run.

#include "hexamill/kinematics/forward_kinematics.h"
#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/machine/machine_model.h"
#include "kinematics/ik_batch.h"
#include "testutil.h"

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>
#include <random>
#include <vector>

using namespace hexamill;

namespace {

std::vector<Pose> poses(std::size_t n, unsigned seed = 1)
{
    std::mt19937_64 rng(seed);
    std::vector<Pose> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        out.push_back(test::randomReachablePose(rng, defaultMachine(), 15.0));
    return out;
}

/// The baseline: IK written the obvious way (Eigen angle-axis products, std::sin/cos).
LegVector referenceIk(const LegGeometry &g, const Pose &p)
{
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(p.angles.z(), Eigen::Vector3d::UnitZ())
                               * Eigen::AngleAxisd(p.angles.y(), Eigen::Vector3d::UnitY())
                               * Eigen::AngleAxisd(p.angles.x(), Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    LegVector l;
    for (int i = 0; i < 6; ++i)
        l[i] = (r * g.platform[i] + p.position - g.base[i]).norm();
    return l;
}

void BM_IkReference(benchmark::State &state)
{
    const LegGeometry g = legGeometry(defaultMachine());
    const std::vector<Pose> ps = poses(1024);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(referenceIk(g, ps[i]));
        i = (i + 1) & 1023;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_IkReference);

void BM_IkScalar(benchmark::State &state)
{
    const LegGeometry g = legGeometry(defaultMachine());
    const std::vector<Pose> ps = poses(1024);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(inverseKinematics(g, ps[i]));
        i = (i + 1) & 1023;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_IkScalar);

void BM_IkBatched(benchmark::State &state)
{
    const LegGeometry g = legGeometry(defaultMachine());
    const std::size_t n = std::size_t(state.range(0));
    const std::vector<Pose> ps = poses(n);
    PoseBatch batch(n);
    for (std::size_t k = 0; k < n; ++k)
        batch.set(k, ps[k]);
    LegBatch out(n);
    for (auto _ : state) {
        inverseKinematicsBatch(g, batch, out);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(n));
    state.counters["isa"] = double(ikBatchIsaLevel());
}
BENCHMARK(BM_IkBatched)->Arg(4096);

void BM_FkWarm(benchmark::State &state)
{
    // Tracking: the guess is the pose 1 ms earlier along a 25 mm/s, 6 °/s motion.
    const LegGeometry g = legGeometry(defaultMachine());
    const std::vector<Pose> ps = poses(1024, 2);
    std::vector<LegVector> ls;
    std::vector<Pose> guesses;
    for (const Pose &p : ps) {
        ls.push_back(inverseKinematics(g, p));
        Pose q = p;
        q.position += Eigen::Vector3d(0.02, -0.01, 0.01);
        q.angles += Eigen::Vector3d(1e-4, -1e-4, 5e-5);
        guesses.push_back(q);
    }
    std::size_t i = 0;
    std::int64_t iterations = 0, failures = 0;
    for (auto _ : state) {
        const FkResult r = forwardKinematics(g, ls[i], guesses[i]);
        iterations += r.iterations;
        failures += !r.ok();
        benchmark::DoNotOptimize(r);
        i = (i + 1) & 1023;
    }
    state.counters["iterations"] = double(iterations) / double(state.iterations());
    state.counters["failures"] = double(failures);
}
BENCHMARK(BM_FkWarm);

void BM_FkCold(benchmark::State &state)
{
    // From home to anywhere in the workspace (±130 mm, ±15°), to 1e-9 mm.
    const MachineModel &m = defaultMachine();
    const LegGeometry g = legGeometry(m);
    const std::vector<Pose> ps = poses(1024, 3);
    std::vector<LegVector> ls;
    for (const Pose &p : ps)
        ls.push_back(inverseKinematics(g, p));
    FkOptions o;
    o.toleranceMm = 1e-9;
    std::size_t i = 0;
    std::int64_t iterations = 0, failures = 0;
    for (auto _ : state) {
        const FkResult r = forwardKinematics(g, ls[i], m.home, o);
        iterations += r.iterations;
        failures += !r.ok();
        benchmark::DoNotOptimize(r);
        i = (i + 1) & 1023;
    }
    state.counters["iterations"] = double(iterations) / double(state.iterations());
    state.counters["failures"] = double(failures);
}
BENCHMARK(BM_FkCold);

} // namespace

BENCHMARK_MAIN();
