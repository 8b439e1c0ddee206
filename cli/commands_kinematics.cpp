#include "cli/args.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "hexamill/common/format.h"
#include "hexamill/common/units.h"
#include "hexamill/kinematics/forward_kinematics.h"
#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/kinematics/machine_check.h"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace hexamill::cli {

std::optional<MachineModel> machineFromArgs(const Args &args, std::ostream &err)
{
    const auto *file = args.values("--machine");
    if (!file)
        return defaultMachine();
    MachineLoadResult loaded = loadMachineFile(file->front());
    for (const Diagnostic &d : loaded.diagnostics)
        err << formatDiagnostic(d) << '\n';
    if (!loaded.ok())
        return std::nullopt;
    return std::move(*loaded.machine);
}

bool parseNumbers(const std::vector<std::string> &tokens, double *out, std::size_t count,
                  const char *command, const char *what, std::ostream &err)
{
    if (tokens.size() != count) {
        err << "hexamill " << command << ": expected " << count << ' ' << what << ", got "
            << tokens.size() << " (see hexamill --help)\n";
        return false;
    }
    for (std::size_t i = 0; i < count; ++i) {
        const auto value = parseNumber(tokens[i]);
        if (!value) {
            err << "hexamill " << command << ": " << what << ": bad number '" << tokens[i] << "'\n";
            return false;
        }
        out[i] = *value;
    }
    return true;
}

ExitCode runIk(const std::vector<std::string> &tokens, std::ostream &out, std::ostream &err)
{
    std::string error;
    const auto args = parseArgs(tokens, {{"--machine", 1, 1}}, error);
    if (!args) {
        err << "hexamill ik: " << error << '\n';
        return ExitCode::Usage;
    }
    double v[6];
    if (!parseNumbers(args->positional, v, 6, "ik", "pose values X Y Z A B C", err))
        return ExitCode::Usage;
    const auto machine = machineFromArgs(*args, err);
    if (!machine)
        return ExitCode::Usage;

    const Pose pose{{v[0], v[1], v[2]}, {degToRad(v[3]), degToRad(v[4]), degToRad(v[5])}};
    const LegVector lengths = inverseKinematics(*machine, pose);
    for (int i = 0; i < kLegCount; ++i)
        out << (i ? " " : "") << formatNumber(lengths[i], 6);
    out << '\n';

    ExitCode code = ExitCode::Ok;
    for (int i = 0; i < kLegCount; ++i) {
        const ActuatorLimits &a = machine->actuators[i];
        if (lengths[i] < a.strokeMinMm || lengths[i] > a.strokeMaxMm) {
            err << "hexamill ik: actuator " << i + 1 << " needs " << formatNumber(lengths[i], 3)
                << " mm, outside its stroke [" << formatNumber(a.strokeMinMm, 3) << ", "
                << formatNumber(a.strokeMaxMm, 3) << "] mm\n";
            code = ExitCode::Failure;
        }
    }
    return code;
}

ExitCode runFk(const std::vector<std::string> &tokens, std::ostream &out, std::ostream &err)
{
    std::string error;
    const auto args = parseArgs(tokens, {{"--machine", 1, 1}, {"--guess", 6, 6}}, error);
    if (!args) {
        err << "hexamill fk: " << error << '\n';
        return ExitCode::Usage;
    }
    double l[6];
    if (!parseNumbers(args->positional, l, 6, "fk", "leg lengths L1 ... L6", err))
        return ExitCode::Usage;
    const auto machine = machineFromArgs(*args, err);
    if (!machine)
        return ExitCode::Usage;

    Pose guess = machine->home;
    if (const auto *g = args->values("--guess")) {
        double v[6];
        if (!parseNumbers(*g, v, 6, "fk", "--guess X Y Z A B C", err))
            return ExitCode::Usage;
        guess = Pose{{v[0], v[1], v[2]}, {degToRad(v[3]), degToRad(v[4]), degToRad(v[5])}};
    }
    LegVector lengths;
    lengths << l[0], l[1], l[2], l[3], l[4], l[5];
    const FkResult fk = forwardKinematics(*machine, lengths, guess);
    if (!fk.ok()) {
        err << "hexamill fk: no solution: " << fkStatusName(fk.status) << " after " << fk.iterations
            << " iterations (residual " << fk.residualMm
            << " mm); try --guess near the expected pose\n";
        return ExitCode::Failure;
    }
    const Pose &p = fk.pose;
    out << formatNumber(p.position.x(), 6) << ' ' << formatNumber(p.position.y(), 6) << ' '
        << formatNumber(p.position.z(), 6) << ' ' << formatNumber(radToDeg(p.angles.x()), 6) << ' '
        << formatNumber(radToDeg(p.angles.y()), 6) << ' ' << formatNumber(radToDeg(p.angles.z()), 6)
        << '\n';
    return ExitCode::Ok;
}

} // namespace hexamill::cli
