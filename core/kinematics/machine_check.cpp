#include "hexamill/kinematics/machine_check.h"

#include "hexamill/kinematics/inverse_kinematics.h"
#include "kinematics/jacobian.h"

#include <cmath>
#include <sstream>

namespace hexamill {

namespace {

/// Adds the home-pose checks to a machine that was read and passed checkMachineModel(): the
/// diagnostics go after the reader's, and a failing home pose leaves no machine.
MachineLoadResult withHomePoseChecked(MachineLoadResult result, const std::string &fileName)
{
    if (!result.ok())
        return result;
    const std::vector<Diagnostic> checks = checkHomePose(*result.machine, fileName);
    result.diagnostics.insert(result.diagnostics.end(), checks.begin(), checks.end());
    if (countDiagnostics(checks).errors > 0)
        result.machine.reset();
    return result;
}

} // namespace

std::vector<Diagnostic> checkHomePose(const MachineModel &m, const std::string &fileName)
{
    std::vector<Diagnostic> out;
    const LegVector home = inverseKinematics(m, m.home);
    for (int i = 0; i < kLegCount; ++i) {
        const ActuatorLimits &a = m.actuators[i];
        if (home[i] < a.strokeMinMm || home[i] > a.strokeMaxMm) {
            std::ostringstream msg;
            msg << "home pose needs actuator " << i + 1 << " at " << home[i]
                << " mm, outside its stroke [" << a.strokeMinMm << ", " << a.strokeMaxMm << "]";
            out.push_back({fileName, 0, 0, Severity::Error, "machine.home", msg.str()});
        }
    }
    const double cond = conditionNumber(m, m.home);
    if (!std::isfinite(cond) || cond > 1e8)
        out.push_back({fileName, 0, 0, Severity::Error, "machine.geometry",
                       "the Jacobian at the home pose is singular: the legs cannot hold the "
                       "platform (geometry degenerate)"});
    return out;
}

std::vector<Diagnostic> checkMachine(const MachineModel &machine, const std::string &fileName)
{
    std::vector<Diagnostic> out = checkMachineModel(machine, fileName);
    if (!out.empty())
        return out;
    return checkHomePose(machine, fileName);
}

MachineLoadResult parseMachineJson(std::string_view text, const std::string &fileName)
{
    return withHomePoseChecked(readMachineJson(text, fileName), fileName);
}

MachineLoadResult loadMachineFile(const std::string &path)
{
    return withHomePoseChecked(readMachineFile(path), path);
}

} // namespace hexamill
