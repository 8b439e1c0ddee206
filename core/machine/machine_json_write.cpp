#include "hexamill/common/units.h"
#include "hexamill/machine/machine_io.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <unistd.h>

namespace hexamill {

using nlohmann::json;

namespace {

json vec(const Eigen::Vector3d &v)
{
    return json::array({v.x(), v.y(), v.z()});
}

json layoutJson(const JointLayout &layout)
{
    if (layout.explicitPoints) {
        json pts = json::array();
        for (const Eigen::Vector3d &p : layout.points)
            pts.push_back(vec(p));
        return json{{"jointsMm", pts}};
    }
    std::array<double, 6> deg{};
    for (std::size_t i = 0; i < 6; ++i)
        deg[i] = degreesOf(layout.anglesRad[i]);
    return json{{"radiusMm", layout.radiusMm}, {"anglesDeg", deg}, {"zMm", layout.zMm}};
}

json limitsJson(const ActuatorLimits &l)
{
    return json{{"strokeMinMm", l.strokeMinMm},
                {"strokeMaxMm", l.strokeMaxMm},
                {"maxVelocityMmPerS", l.maxVelocityMmPerS},
                {"maxAccelerationMmPerS2", l.maxAccelerationMmPerS2},
                {"maxJerkMmPerS3", l.maxJerkMmPerS3}};
}

bool sameLimits(const ActuatorLimits &a, const ActuatorLimits &b)
{
    return a.strokeMinMm == b.strokeMinMm && a.strokeMaxMm == b.strokeMaxMm
           && a.maxVelocityMmPerS == b.maxVelocityMmPerS
           && a.maxAccelerationMmPerS2 == b.maxAccelerationMmPerS2
           && a.maxJerkMmPerS3 == b.maxJerkMmPerS3;
}

} // namespace

std::string machineToJson(const MachineModel &m)
{
    json root = json::object();
    root["format"] = "hexamill-machine";
    root["version"] = 1;
    root["name"] = m.name;
    if (!m.description.empty())
        root["description"] = m.description;
    root["profile"] = m.profile;
    root["base"] = layoutJson(m.base);
    root["platform"] = layoutJson(m.platform);
    root["machineOffsetMm"] = vec(m.machineOffset);
    root["toolOffsetMm"] = vec(m.toolOffset);
    root["home"]
        = json{{"positionMm", vec(m.home.position)},
               {"anglesDeg", vec(m.home.angles.unaryExpr([](double x) { return radToDeg(x); }))}};
    bool uniform = true;
    for (const ActuatorLimits &a : m.actuators)
        uniform = uniform && sameLimits(a, m.actuators[0]);
    if (uniform) {
        root["actuators"] = limitsJson(m.actuators[0]);
    } else {
        json arr = json::array();
        for (const ActuatorLimits &a : m.actuators)
            arr.push_back(limitsJson(a));
        root["actuators"] = arr;
    }
    const MotorParameters &mo = m.drive.motor;
    root["drive"] = json{{"motor",
                          {{"resistanceOhm", mo.resistanceOhm},
                           {"inductanceH", mo.inductanceH},
                           {"viscousFrictionNmsPerRad", mo.viscousFrictionNmsPerRad},
                           {"inertiaKgM2", mo.inertiaKgM2},
                           {"torqueConstantNmPerA", mo.torqueConstantNmPerA},
                           {"backEmfConstantVsPerRad", mo.backEmfConstantVsPerRad}}},
                         {"screwLeadMmPerRad", m.drive.screwLeadMmPerRad},
                         {"supplyVoltageV", m.drive.supplyVoltageV},
                         {"coulombFrictionNm", m.drive.coulombFrictionNm},
                         {"loadTorqueNm", m.drive.loadTorqueNm},
                         {"staticFrictionNm", m.drive.staticFrictionNm},
                         {"stribeckSpeedRadPerS", m.drive.stribeckSpeedRadPerS},
                         {"screwViscousNmsPerRad", m.drive.screwViscousNmsPerRad},
                         {"backlashMm", m.drive.backlashMm},
                         {"currentLimitA", m.drive.currentLimitA}};
    root["sensor"] = json{{"offsetMm", m.sensor.offsetMm},
                          {"gainError", m.sensor.gainError},
                          {"noiseStdDevMm", m.sensor.noiseStdDevMm},
                          {"adcBits", m.sensor.adcBits},
                          {"seed", m.sensor.seed},
                          {"spanMm", m.sensor.spanMm},
                          {"noiseLsb", m.sensor.noiseLsb},
                          {"antiAliasHz", m.sensor.antiAliasHz},
                          {"rateFilterHz", m.sensor.rateFilterHz}};
    const LoadParameters &l = m.load;
    root["load"] = json{{"massKg", l.massKg},
                        {"centreOfMassMm", vec(l.centreOfMassMm)},
                        {"gravityMPerS2", l.gravityMPerS2},
                        {"cuttingForceN", vec(l.cuttingForceN)},
                        {"specificCuttingForceNPerMm2", l.specificCuttingForceNPerMm2},
                        {"feedPerToothMm", l.feedPerToothMm},
                        {"depthOfCutMm", l.depthOfCutMm},
                        {"widthOfCutMm", l.widthOfCutMm},
                        {"toolDiameterMm", l.toolDiameterMm},
                        {"teeth", l.teeth}};
    const ControllerParameters &c = m.control;
    root["control"] = json{{"controlPeriodS", c.controlPeriodS},
                           {"plantSubsteps", c.plantSubsteps},
                           {"lengthKp", c.lengthKp},
                           {"lengthKi", c.lengthKi},
                           {"rateKp", c.rateKp},
                           {"rateKi", c.rateKi},
                           {"rateFeedForward", c.rateFeedForward},
                           {"voltageFeedForward", c.voltageFeedForward},
                           {"followingErrorLimitMm", c.followingErrorLimitMm},
                           {"backlashCompensationMm", c.backlashCompensationMm}};
    // Degrees as the file gave them (degreesOf), so that a file read and written again is
    // the same text. The home angles keep the plain conversion they were always written with.
    root["jointLimits"] = json{{"baseMaxDeg", degreesOf(m.jointLimits.baseMaxRad)},
                               {"platformMaxDeg", degreesOf(m.jointLimits.platformMaxRad)}};
    const PlannerParameters &p = m.planner;
    root["planner"] = json{
        {"rapidFeedMmPerMin", p.rapidFeedMmPerMin}, {"maxFeedMmPerMin", p.maxFeedMmPerMin},
        {"blendToleranceMm", p.blendToleranceMm},   {"legDiameterMm", p.legDiameterMm},
        {"minLegClearanceMm", p.minLegClearanceMm}, {"maxConditionNumber", p.maxConditionNumber}};
    return root.dump(2) + "\n";
}

std::optional<std::string> saveMachineFile(const std::string &path, const MachineModel &machine)
{
    namespace fs = std::filesystem;
    const std::string text = machineToJson(machine);
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string tmpl = (dir / (target.filename().string() + ".XXXXXX")).string();
    const int fd = ::mkstemp(tmpl.data());
    if (fd < 0)
        return "cannot create a temporary file in " + dir.string() + ": " + std::strerror(errno);
    // mkstemp creates 0600; a machine file is an ordinary document (keep an existing mode).
    struct stat st
    {};
    ::fchmod(fd, ::stat(path.c_str(), &st) == 0 ? (st.st_mode & 07777) : 0644);
    std::size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            const std::string why = std::strerror(errno);
            ::close(fd);
            ::unlink(tmpl.c_str());
            return "cannot write " + tmpl + ": " + why;
        }
        written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        const std::string why = std::strerror(errno);
        ::unlink(tmpl.c_str());
        return "cannot flush " + tmpl + ": " + why;
    }
    if (::rename(tmpl.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        ::unlink(tmpl.c_str());
        return "cannot replace " + path + ": " + why;
    }
    return std::nullopt;
}

} // namespace hexamill
