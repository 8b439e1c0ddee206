#include "common/error.h"
#include "hexamill/common/units.h"
#include "hexamill/machine/machine_io.h"
#include "machine/field_reader.h"

#include <cctype>
#include <cmath>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

// Reading a machine file: JSON syntax, then every field by name with its type and range, then
// the model's own consistency (checkMachineModel). The kinematic checks of the home pose are
// kinematics/machine_check.cpp's.

namespace hexamill {

using machine_json::FieldReader;
using nlohmann::json;

namespace {

constexpr double kMaxCoordinateMm = 1e5;

void readLayout(FieldReader &r, const json &root, const std::string &key, JointLayout &layout)
{
    const json *v = r.member(root, "", key, true);
    if (!v || !r.object(*v, key))
        return;
    if (v->contains("jointsMm")) {
        r.checkKeys(*v, key, {"jointsMm"});
        const json &pts = (*v)["jointsMm"];
        const std::string path = key + ".jointsMm";
        if (!pts.is_array() || pts.size() != 6) {
            r.error(path, "expected an array of 6 points [x, y, z]");
            return;
        }
        JointLayout tmp;
        tmp.explicitPoints = true;
        bool ok = true;
        for (std::size_t i = 0; i < 6; ++i) {
            std::array<double, 3> p{};
            ok = r.numbers(pts[i], path + "[" + std::to_string(i) + "]", p, -kMaxCoordinateMm,
                           kMaxCoordinateMm)
                 && ok;
            tmp.points[i] = {p[0], p[1], p[2]};
        }
        if (ok)
            layout = tmp;
        return;
    }
    r.checkKeys(*v, key, {"radiusMm", "anglesDeg", "zMm"});
    JointLayout tmp;
    tmp.explicitPoints = false;
    r.number(*v, key, "radiusMm", tmp.radiusMm, true, 0.0, kMaxCoordinateMm, true);
    std::array<double, 6> deg{};
    if (const json *angles = r.member(*v, key, "anglesDeg", true);
        angles && r.numbers(*angles, key + ".anglesDeg", deg, -360.0, 360.0))
        for (std::size_t i = 0; i < 6; ++i)
            tmp.anglesRad[i] = degToRad(deg[i]);
    r.number(*v, key, "zMm", tmp.zMm, false, -kMaxCoordinateMm, kMaxCoordinateMm);
    layout = tmp;
}

void readLimits(FieldReader &r, const json &v, const std::string &path, ActuatorLimits &limits,
                bool &hasDynamics)
{
    if (!r.object(v, path))
        return;
    r.checkKeys(v, path,
                {"strokeMinMm", "strokeMaxMm", "maxVelocityMmPerS", "maxAccelerationMmPerS2",
                 "maxJerkMmPerS3"});
    r.number(v, path, "strokeMinMm", limits.strokeMinMm, true, 0.0, kMaxCoordinateMm, true);
    r.number(v, path, "strokeMaxMm", limits.strokeMaxMm, true, 0.0, kMaxCoordinateMm, true);
    const int given = int(v.contains("maxVelocityMmPerS"))
                      + int(v.contains("maxAccelerationMmPerS2"))
                      + int(v.contains("maxJerkMmPerS3"));
    if (given != 0 && given != 3)
        r.error(path, "give all three of maxVelocityMmPerS, maxAccelerationMmPerS2 and "
                      "maxJerkMmPerS3, or none (then they are derived from the drive)");
    hasDynamics = given == 3;
    r.number(v, path, "maxVelocityMmPerS", limits.maxVelocityMmPerS, false, 0.0, 1e6, true);
    r.number(v, path, "maxAccelerationMmPerS2", limits.maxAccelerationMmPerS2, false, 0.0, 1e9,
             true);
    r.number(v, path, "maxJerkMmPerS3", limits.maxJerkMmPerS3, false, 0.0, 1e12, true);
}

void lineColumnOf(std::string_view text, std::size_t byte, std::uint32_t &line,
                  std::uint32_t &column)
{
    line = 1;
    column = 1;
    const std::size_t end = std::min(byte, text.size());
    for (std::size_t i = 0; i < end; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
}

/// nlohmann's exception text without its "[json.exception.parse_error.101] parse error at
/// line 1, column 2: " prefix.
std::string jsonMessage(const char *what)
{
    std::string s(what);
    if (const std::size_t bracket = s.find("] ");
        s.rfind("[json.exception.", 0) == 0 && bracket != std::string::npos)
        s.erase(0, bracket + 2);
    if (s.rfind("parse error", 0) == 0)
        if (const std::size_t colon = s.find(": "); colon != std::string::npos)
            s.erase(0, colon + 2);
    return s;
}

/// Parser callback that finds keys given twice in one object (JSON allows it, nlohmann keeps
/// the last one: almost always an editing mistake that silently loses a value). Memory grows
/// with the nesting depth only: a path is spelled out when a duplicate is found.
class KeyTracker
{
public:
    explicit KeyTracker(std::vector<std::string> &duplicates)
        : m_duplicates(duplicates)
    {}

    bool operator()(int /*depth*/, json::parse_event_t event, json &parsed)
    {
        switch (event) {
        case json::parse_event_t::object_start:
        case json::parse_event_t::array_start:
            m_frames.push_back({event == json::parse_event_t::array_start, 0, std::string(), {}});
            break;
        case json::parse_event_t::key:
            if (!m_frames.empty() && parsed.is_string()) {
                Frame &f = m_frames.back();
                f.key = parsed.get<std::string>();
                if (!f.keys.insert(f.key).second && m_duplicates.size() < 100)
                    m_duplicates.push_back(printableText(path(), 200));
            }
            break;
        case json::parse_event_t::object_end:
        case json::parse_event_t::array_end:
            if (!m_frames.empty())
                m_frames.pop_back();
            if (!m_frames.empty() && m_frames.back().array)
                ++m_frames.back().index;
            break;
        case json::parse_event_t::value:
            if (!m_frames.empty() && m_frames.back().array)
                ++m_frames.back().index;
            break;
        }
        return true;
    }

private:
    struct Frame
    {
        bool array = false;
        std::size_t index = 0;
        std::string key;
        std::set<std::string> keys;
    };

    /// "a.b[2].c" for the innermost key (deep paths are cut: only a message needs them).
    std::string path() const
    {
        std::string out;
        for (const Frame &f : m_frames) {
            if (out.size() > 400)
                return out + "...";
            if (f.array)
                out += "[" + std::to_string(f.index) + "]";
            else
                out += (out.empty() ? "" : ".") + f.key;
        }
        return out;
    }

    std::vector<std::string> &m_duplicates;
    std::vector<Frame> m_frames;
};

/// A JSON syntax error, at its line and column.
Diagnostic parseErrorDiagnostic(std::string_view text, const std::string &fileName,
                                const json::parse_error &e)
{
    Diagnostic d{fileName, 0, 0, Severity::Error, "machine.syntax", ""};
    const std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
    lineColumnOf(text, at, d.line, d.column);
    d.message = "not valid JSON: " + printableText(jsonMessage(e.what()), 300);
    // NaN and Infinity are what a program that writes doubles blindly produces.
    std::size_t start = std::min(at, text.size());
    while (start > 0
           && (std::isalpha(static_cast<unsigned char>(text[start - 1])) || text[start - 1] == '-'
               || text[start - 1] == '+'))
        --start;
    const std::string_view token = text.substr(start, 4);
    if (!token.empty()) {
        std::string lower;
        for (char c : token)
            lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (lower.rfind("nan", 0) == 0 || lower.rfind("inf", 0) == 0 || lower.rfind("-inf", 0) == 0
            || lower.rfind("+inf", 0) == 0 || lower.rfind("-nan", 0) == 0)
            d.message += " (NaN and Infinity are not JSON numbers: give a finite number)";
    }
    return d;
}

/// "number overflow parsing '1e999'": the number is found in the text for its line and column.
Diagnostic overflowDiagnostic(std::string_view text, const std::string &fileName,
                              const json::out_of_range &e)
{
    Diagnostic d{fileName, 0, 0, Severity::Error, "machine.syntax", ""};
    const std::string what = jsonMessage(e.what());
    const std::size_t open = what.find('\'');
    const std::size_t close = open == std::string::npos ? open : what.find('\'', open + 1);
    if (close != std::string::npos && close > open + 1) {
        const std::size_t at = text.find(what.substr(open + 1, close - open - 1));
        if (at != std::string_view::npos)
            lineColumnOf(text, at, d.line, d.column);
    }
    d.message = "not valid JSON: " + printableText(what, 300)
                + " (the number is beyond the range of a double)";
    return d;
}

/// Parses the JSON syntax of `text` into `root`; on failure records one "machine.syntax"
/// diagnostic (with the line and column when nlohmann knows the byte) and returns false.
bool parseJsonText(std::string_view text, const std::string &fileName, json &root,
                   std::vector<std::string> &duplicateKeys, std::vector<Diagnostic> &out)
{
    try {
        KeyTracker keys(duplicateKeys);
        root = json::parse(text.begin(), text.end(), std::ref(keys));
        return true;
    } catch (const json::parse_error &e) {
        out.push_back(parseErrorDiagnostic(text, fileName, e));
    } catch (const json::out_of_range &e) {
        out.push_back(overflowDiagnostic(text, fileName, e));
    } catch (const json::exception &e) {
        out.push_back({fileName, 0, 0, Severity::Error, "machine.syntax",
                       "not valid JSON: " + printableText(jsonMessage(e.what()), 300)});
    }
    return false;
}

/// "format", "version", "name" and "description" at the top level.
void readHeader(FieldReader &r, const json &root, MachineModel &m)
{
    r.checkKeys(root, "",
                {"format", "version", "name", "description", "base", "platform", "machineOffsetMm",
                 "toolOffsetMm", "home", "actuators", "drive", "sensor", "load", "control",
                 "jointLimits", "planner", "profile"});
    std::string format;
    r.string(root, "", "format", format, true);
    if (!format.empty() && format != "hexamill-machine")
        r.error("format", "expected \"hexamill-machine\", got \"" + format + "\"");
    int version = 1;
    r.integer(root, "", "version", version, true, 1, 1);
    r.string(root, "", "name", m.name, false);
    r.string(root, "", "description", m.description, false);
    // The profile first: the fields the file gives override its values.
    std::string profileName = "ideal";
    r.string(root, "", "profile", profileName, false);
    FidelityProfile profile = FidelityProfile::Ideal;
    if (!parseFidelityProfile(profileName, profile))
        r.error("profile", "expected \"ideal\" or \"realistic\", got \"" + profileName + "\"");
    applyFidelityProfile(m, profile);
}

void readHome(FieldReader &r, const json &root, Pose &home)
{
    const json *v = r.member(root, "", "home", false);
    if (!v || !r.object(*v, "home"))
        return;
    r.checkKeys(*v, "home", {"positionMm", "anglesDeg"});
    r.vector3(*v, "home", "positionMm", home.position, true, kMaxCoordinateMm);
    Eigen::Vector3d deg = Eigen::Vector3d::Zero();
    r.vector3(*v, "home", "anglesDeg", deg, false, 90.0);
    home.angles = deg.unaryExpr([](double x) { return degToRad(x); });
}

void readMotor(FieldReader &r, const json &drive, MotorParameters &mo)
{
    const json *motor = r.member(drive, "drive", "motor", true);
    if (!motor || !r.object(*motor, "drive.motor"))
        return;
    const std::string p = "drive.motor";
    r.checkKeys(*motor, p,
                {"resistanceOhm", "inductanceH", "viscousFrictionNmsPerRad", "inertiaKgM2",
                 "torqueConstantNmPerA", "backEmfConstantVsPerRad"});
    r.number(*motor, p, "resistanceOhm", mo.resistanceOhm, true, 0.0, 1e4, true);
    r.number(*motor, p, "inductanceH", mo.inductanceH, true, 0.0, 10.0, true);
    r.number(*motor, p, "viscousFrictionNmsPerRad", mo.viscousFrictionNmsPerRad, true, 0.0, 1e3);
    r.number(*motor, p, "inertiaKgM2", mo.inertiaKgM2, true, 0.0, 1e3, true);
    r.number(*motor, p, "torqueConstantNmPerA", mo.torqueConstantNmPerA, true, 0.0, 1e3, true);
    r.number(*motor, p, "backEmfConstantVsPerRad", mo.backEmfConstantVsPerRad, true, 0.0, 1e3,
             true);
}

void readDrive(FieldReader &r, const json &root, DriveParameters &d)
{
    const json *drive = r.member(root, "", "drive", true);
    if (!drive || !r.object(*drive, "drive"))
        return;
    r.checkKeys(*drive, "drive",
                {"motor", "screwLeadMmPerRad", "supplyVoltageV", "coulombFrictionNm",
                 "loadTorqueNm", "staticFrictionNm", "stribeckSpeedRadPerS",
                 "screwViscousNmsPerRad", "backlashMm", "currentLimitA"});
    readMotor(r, *drive, d.motor);
    r.number(*drive, "drive", "screwLeadMmPerRad", d.screwLeadMmPerRad, true, 0.0, 1e3, true);
    r.number(*drive, "drive", "supplyVoltageV", d.supplyVoltageV, true, 0.0, 1e4, true);
    r.number(*drive, "drive", "coulombFrictionNm", d.coulombFrictionNm, false, 0.0, 1e3);
    r.number(*drive, "drive", "loadTorqueNm", d.loadTorqueNm, false, -1e3, 1e3);
    r.number(*drive, "drive", "staticFrictionNm", d.staticFrictionNm, false, 0.0, 1e3);
    r.number(*drive, "drive", "stribeckSpeedRadPerS", d.stribeckSpeedRadPerS, false, 0.0, 1e4,
             true);
    r.number(*drive, "drive", "screwViscousNmsPerRad", d.screwViscousNmsPerRad, false, 0.0, 1e3);
    r.number(*drive, "drive", "backlashMm", d.backlashMm, false, 0.0, 10.0);
    r.number(*drive, "drive", "currentLimitA", d.currentLimitA, false, 0.0, 1e4);
}

/// One object for all six actuators or an array of six; the dynamics a leg does not give are
/// derived from the drive (read first).
void readActuators(FieldReader &r, const json &root, const DriveParameters &drive,
                   std::array<ActuatorLimits, 6> &actuators)
{
    const json *act = r.member(root, "", "actuators", true);
    if (!act)
        return;
    std::array<bool, 6> hasDynamics{};
    if (act->is_array()) {
        if (act->size() != 6) {
            r.error("actuators", "expected one object for all six actuators or an array of "
                                 "six, got an array of "
                                     + std::to_string(act->size()));
        } else {
            for (std::size_t i = 0; i < 6; ++i)
                readLimits(r, (*act)[i], "actuators[" + std::to_string(i) + "]", actuators[i],
                           hasDynamics[i]);
        }
    } else {
        readLimits(r, *act, "actuators", actuators[0], hasDynamics[0]);
        actuators.fill(actuators[0]);
        hasDynamics.fill(hasDynamics[0]);
    }
    for (std::size_t i = 0; i < 6; ++i) {
        if (!hasDynamics[i]) {
            const ActuatorLimits derived
                = deriveActuatorLimits(drive, actuators[i].strokeMinMm, actuators[i].strokeMaxMm);
            actuators[i] = derived;
        }
    }
}

void readSensor(FieldReader &r, const json &root, SensorParameters &p)
{
    const json *s = r.member(root, "", "sensor", false);
    if (!s || !r.object(*s, "sensor"))
        return;
    r.checkKeys(*s, "sensor",
                {"offsetMm", "gainError", "noiseStdDevMm", "adcBits", "seed", "spanMm", "noiseLsb",
                 "antiAliasHz", "rateFilterHz"});
    r.number(*s, "sensor", "offsetMm", p.offsetMm, false, -1e3, 1e3);
    r.number(*s, "sensor", "gainError", p.gainError, false, -0.5, 0.5);
    r.number(*s, "sensor", "noiseStdDevMm", p.noiseStdDevMm, false, 0.0, 100.0);
    r.integer(*s, "sensor", "adcBits", p.adcBits, false, 0, 32);
    r.unsignedInteger(*s, "sensor", "seed", p.seed);
    r.number(*s, "sensor", "spanMm", p.spanMm, false, 0.0, kMaxCoordinateMm);
    r.number(*s, "sensor", "noiseLsb", p.noiseLsb, false, 0.0, 1e6);
    r.number(*s, "sensor", "antiAliasHz", p.antiAliasHz, false, 0.0, 1e7);
    r.number(*s, "sensor", "rateFilterHz", p.rateFilterHz, false, 0.0, 1e7);
}

void readCutting(FieldReader &r, const json &l, LoadParameters &p)
{
    const std::string k = "load";
    r.vector3(l, k, "cuttingForceN", p.cuttingForceN, false, 1e6);
    r.number(l, k, "specificCuttingForceNPerMm2", p.specificCuttingForceNPerMm2, false, 0.0, 1e5);
    r.number(l, k, "feedPerToothMm", p.feedPerToothMm, false, 0.0, 100.0);
    r.number(l, k, "depthOfCutMm", p.depthOfCutMm, false, 0.0, 1e3);
    r.number(l, k, "widthOfCutMm", p.widthOfCutMm, false, 0.0, 1e3);
    r.number(l, k, "toolDiameterMm", p.toolDiameterMm, false, 0.0, 1e3, true);
    r.integer(l, k, "teeth", p.teeth, false, 1, 100);
}

void readLoad(FieldReader &r, const json &root, LoadParameters &p)
{
    const json *l = r.member(root, "", "load", false);
    if (!l || !r.object(*l, "load"))
        return;
    r.checkKeys(*l, "load",
                {"massKg", "centreOfMassMm", "gravityMPerS2", "cuttingForceN",
                 "specificCuttingForceNPerMm2", "feedPerToothMm", "depthOfCutMm", "widthOfCutMm",
                 "toolDiameterMm", "teeth"});
    r.number(*l, "load", "massKg", p.massKg, false, 0.0, 1e5);
    r.vector3(*l, "load", "centreOfMassMm", p.centreOfMassMm, false, kMaxCoordinateMm);
    r.number(*l, "load", "gravityMPerS2", p.gravityMPerS2, false, 0.0, 100.0);
    readCutting(r, *l, p);
}

void readControl(FieldReader &r, const json &root, ControllerParameters &k)
{
    const json *c = r.member(root, "", "control", false);
    if (!c || !r.object(*c, "control"))
        return;
    const std::string p = "control";
    r.checkKeys(*c, p,
                {"controlPeriodS", "plantSubsteps", "lengthKp", "lengthKi", "rateKp", "rateKi",
                 "rateFeedForward", "voltageFeedForward", "followingErrorLimitMm",
                 "backlashCompensationMm"});
    r.number(*c, p, "controlPeriodS", k.controlPeriodS, false, 1e-5, 0.1);
    r.integer(*c, p, "plantSubsteps", k.plantSubsteps, false, 1, 1000);
    r.number(*c, p, "lengthKp", k.lengthKp, false, 0.0, 1e6);
    r.number(*c, p, "lengthKi", k.lengthKi, false, 0.0, 1e9);
    r.number(*c, p, "rateKp", k.rateKp, false, 0.0, 1e6);
    r.number(*c, p, "rateKi", k.rateKi, false, 0.0, 1e9);
    r.boolean(*c, p, "rateFeedForward", k.rateFeedForward);
    r.boolean(*c, p, "voltageFeedForward", k.voltageFeedForward);
    r.number(*c, p, "followingErrorLimitMm", k.followingErrorLimitMm, false, 0.0, 1e4, true);
    r.number(*c, p, "backlashCompensationMm", k.backlashCompensationMm, false, 0.0, 10.0);
}

void readJointLimits(FieldReader &r, const json &root, JointLimits &limits)
{
    const json *j = r.member(root, "", "jointLimits", false);
    if (!j || !r.object(*j, "jointLimits"))
        return;
    r.checkKeys(*j, "jointLimits", {"baseMaxDeg", "platformMaxDeg"});
    double baseDeg = degreesOf(limits.baseMaxRad), platformDeg = degreesOf(limits.platformMaxRad);
    r.number(*j, "jointLimits", "baseMaxDeg", baseDeg, false, 0.0, 180.0, true);
    r.number(*j, "jointLimits", "platformMaxDeg", platformDeg, false, 0.0, 180.0, true);
    limits.baseMaxRad = degToRad(baseDeg);
    limits.platformMaxRad = degToRad(platformDeg);
}

void readPlanner(FieldReader &r, const json &root, PlannerParameters &k)
{
    const json *pl = r.member(root, "", "planner", false);
    if (!pl || !r.object(*pl, "planner"))
        return;
    const std::string p = "planner";
    r.checkKeys(*pl, p,
                {"rapidFeedMmPerMin", "maxFeedMmPerMin", "blendToleranceMm", "legDiameterMm",
                 "minLegClearanceMm", "maxConditionNumber"});
    r.number(*pl, p, "rapidFeedMmPerMin", k.rapidFeedMmPerMin, false, 0.0, 1e6, true);
    r.number(*pl, p, "maxFeedMmPerMin", k.maxFeedMmPerMin, false, 0.0, 1e6, true);
    r.number(*pl, p, "blendToleranceMm", k.blendToleranceMm, false, 0.0, 100.0);
    r.number(*pl, p, "legDiameterMm", k.legDiameterMm, false, 0.0, 1e3);
    r.number(*pl, p, "minLegClearanceMm", k.minLegClearanceMm, false, 0.0, 1e3);
    r.number(*pl, p, "maxConditionNumber", k.maxConditionNumber, false, 1.0, 1e12, true);
}

} // namespace

std::string MachineLoadResult::errorText() const
{
    std::string out;
    for (const Diagnostic &d : diagnostics) {
        if (d.severity != Severity::Error)
            continue;
        out += formatDiagnostic(d);
        out += '\n';
    }
    return out;
}

MachineLoadResult readMachineJson(std::string_view text, const std::string &fileName)
{
    MachineLoadResult result;
    json root;
    std::vector<std::string> duplicateKeys;
    if (!parseJsonText(text, fileName, root, duplicateKeys, result.diagnostics))
        return result;

    FieldReader r(fileName, result.diagnostics);
    for (const std::string &path : duplicateKeys)
        r.warning(path, "the key appears more than once in its object; the last one is used");
    if (!root.is_object()) {
        r.error("(top level)", "expected an object, got " + FieldReader::typeName(root));
        return result;
    }
    MachineModel m;
    readHeader(r, root, m);
    readLayout(r, root, "base", m.base);
    readLayout(r, root, "platform", m.platform);
    r.vector3(root, "", "machineOffsetMm", m.machineOffset, true, kMaxCoordinateMm);
    r.vector3(root, "", "toolOffsetMm", m.toolOffset, true, kMaxCoordinateMm);
    readHome(r, root, m.home);
    readDrive(r, root, m.drive); // first: missing actuator dynamics are derived from it
    readActuators(r, root, m.drive, m.actuators);
    readSensor(r, root, m.sensor);
    readLoad(r, root, m.load);
    readControl(r, root, m.control);
    readJointLimits(r, root, m.jointLimits);
    readPlanner(r, root, m.planner);
    if (countDiagnostics(result.diagnostics).errors > 0)
        return result;

    m.update();
    std::vector<Diagnostic> checks = checkMachineModel(m, fileName);
    const bool bad = countDiagnostics(checks).errors > 0;
    result.diagnostics.insert(result.diagnostics.end(), checks.begin(), checks.end());
    if (!bad)
        result.machine = std::move(m);
    return result;
}

MachineLoadResult readMachineFile(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        MachineLoadResult result;
        result.diagnostics.push_back(
            {path, 0, 0, Severity::Error, "machine.io", "cannot open the machine file"});
        return result;
    }
    constexpr std::streamsize kMaxSize = 16 << 20;
    std::string text;
    text.resize(static_cast<std::size_t>(kMaxSize) + 1);
    in.read(text.data(), kMaxSize + 1);
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (static_cast<std::streamsize>(text.size()) > kMaxSize) {
        MachineLoadResult result;
        result.diagnostics.push_back(
            {path, 0, 0, Severity::Error, "machine.io", "the machine file is larger than 16 MB"});
        return result;
    }
    return readMachineJson(text, path);
}

const MachineModel &defaultMachine()
{
    // The built-in file is fixed at build time: its home pose is checked by tst_machine
    // (checkMachine(defaultMachine()) is empty), so reading it needs no kinematics.
    static const MachineModel machine = [] {
        MachineLoadResult loaded = readMachineJson(defaultMachineJson(), "paper.json");
        if (!loaded.ok())
            throw Error("the built-in machine file is invalid:\n" + loaded.errorText());
        return std::move(*loaded.machine);
    }();
    return machine;
}

} // namespace hexamill
