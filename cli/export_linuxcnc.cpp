#include "cli/export_linuxcnc.h"

#include "hexamill/common/format.h"
#include "hexamill/common/units.h"
#include "hexamill/kinematics/inverse_kinematics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hexamill::cli {

namespace {

// Six decimals (1 nm, 1 µdeg) everywhere; a value that rounds to zero is written "0.000000",
// never "-0.000000", so the text does not depend on the sign of a rounding error.
std::string lcncNumber(double value)
{
    if (std::abs(value) < 5e-7)
        value = 0.0;
    return formatNumber(value, 6);
}

// The limits that the export derives once from the machine and writes into several sections.
struct LcncLimits
{
    LegVector homeLegsMm;
    double legSpeedMmPerS = 0.0;  // slowest actuator
    double legAccelMmPerS2 = 0.0; // weakest actuator
    double angularSpeedDegPerS = 0.0;
    double angularAccelDegPerS2 = 0.0;
    Eigen::Vector3d linearMinMm;
    Eigen::Vector3d linearMaxMm;
};

LcncLimits lcncLimits(const MachineModel &m)
{
    LcncLimits l;
    l.homeLegsMm = inverseKinematics(m, m.home);
    l.legSpeedMmPerS = m.actuators[0].maxVelocityMmPerS;
    l.legAccelMmPerS2 = m.actuators[0].maxAccelerationMmPerS2;
    double strokeMaxMm = 0.0;
    for (const ActuatorLimits &a : m.actuators) {
        l.legSpeedMmPerS = std::min(l.legSpeedMmPerS, a.maxVelocityMmPerS);
        l.legAccelMmPerS2 = std::min(l.legAccelMmPerS2, a.maxAccelerationMmPerS2);
        strokeMaxMm = std::max(strokeMaxMm, a.strokeMaxMm);
    }
    // A rotation rate ω moves leg i by at most |T_i + C|·|ω|, so the farthest platform joint
    // from the tool tip bounds the angular axes; a translation moves each leg by at most |v|.
    double baseReachMm = 0.0;
    double platformReachMm = 0.0;
    for (int i = 0; i < kLegCount; ++i) {
        baseReachMm = std::max(baseReachMm, m.baseJoints[i].norm());
        platformReachMm = std::max(platformReachMm, (m.platformJoints[i] + m.toolOffset).norm());
    }
    l.angularSpeedDegPerS = radToDeg(l.legSpeedMmPerS / platformReachMm);
    l.angularAccelDegPerS2 = radToDeg(l.legAccelMmPerS2 / platformReachMm);
    // The tool tip can be no farther from M than a base joint, the longest leg and the
    // farthest platform joint; the real bound is the joint limits, which LinuxCNC checks
    // through the inverse kinematics.
    const double reachMm = std::ceil(baseReachMm + strokeMaxMm + platformReachMm);
    l.linearMinMm = m.machineOffset.array() - reachMm;
    l.linearMaxMm = m.machineOffset.array() + reachMm;
    return l;
}

void writeIniHeader(std::ostream &o, const MachineModel &m, const LinuxCncExportOptions &opt)
{
    o << kLinuxCncExportMarker << " of " << opt.machineSource << "\n"
      << "# Machine: " << m.name << "\n"
      << "# Regenerate with `hexamill export-linuxcnc` instead of editing; put your own HAL in\n"
      << "# a file of your own (see hexamill_sim.hal for where real drives go).\n"
      << "\n[EMC]\nVERSION = 1.1\nMACHINE = HexaMill " << m.name << "\nDEBUG = 0\n"
      << "\n[DISPLAY]\n"
      << "# linuxcncrsh: LinuxCNC's text protocol on TCP (man linuxcncrsh), what HexaMill talks.\n"
      << "# Default passwords: connect EMC, enable EMCTOO (add -w PW -e PW to change them).\n"
      << "DISPLAY = linuxcncrsh -p " << opt.linuxcncrshPort << "\n"
      << "POSITION_OFFSET = RELATIVE\nPOSITION_FEEDBACK = ACTUAL\nCYCLE_TIME = 0.100\n"
      << "\n[TASK]\nTASK = milltask\nCYCLE_TIME = 0.010\n"
      << "\n[RS274NGC]\nPARAMETER_FILE = hexamill.var\n"
      << "RS274NGC_STARTUP_CODE = G21 G17 G90 G94 G40 G49\n"
      << "\n[EMCMOT]\nEMCMOT = motmod\nCOMM_TIMEOUT = 1.0\n"
      << "SERVO_PERIOD = " << std::lround(m.control.controlPeriodS * 1e9) << "\n"
      << "\n[HAL]\nHALFILE = hexamill.hal\n"
      << "# The simulated drives; replace by the HAL of your drives (see that file).\n"
      << "HALFILE = hexamill_sim.hal\n"
      << "\n[EMCIO]\nEMCIO = io\nCYCLE_TIME = 0.100\nTOOL_TABLE = hexamill.tbl\n";
}

void writeIniTraj(std::ostream &o, const MachineModel &m, const LcncLimits &l)
{
    const Pose &h = m.home;
    o << "\n[KINS]\n"
      << "# genhexkins: base joints B_i + M, platform joints T_i + C (hexamill.hal), so that\n"
      << "# LinuxCNC's X Y Z is HexaMill's tool tip and A B C its angles, R = Rz(C) Ry(B) Rx(A).\n"
      << "KINEMATICS = genhexkins\nJOINTS = 6\n"
      << "\n[TRAJ]\nCOORDINATES = X Y Z A B C\nLINEAR_UNITS = mm\nANGULAR_UNITS = degree\n"
      << "HOME = " << lcncNumber(h.position.x()) << ' ' << lcncNumber(h.position.y()) << ' '
      << lcncNumber(h.position.z()) << ' ' << lcncNumber(radToDeg(h.angles.x())) << ' '
      << lcncNumber(radToDeg(h.angles.y())) << ' ' << lcncNumber(radToDeg(h.angles.z())) << "\n"
      << "# A translation at v moves no leg faster than v: the slowest actuator's limits.\n"
      << "MAX_LINEAR_VELOCITY = " << lcncNumber(l.legSpeedMmPerS) << "\n"
      << "DEFAULT_LINEAR_VELOCITY = " << lcncNumber(l.legSpeedMmPerS) << "\n"
      << "MAX_LINEAR_ACCELERATION = " << lcncNumber(l.legAccelMmPerS2) << "\n"
      << "DEFAULT_LINEAR_ACCELERATION = " << lcncNumber(l.legAccelMmPerS2) << "\n"
      << "MAX_ANGULAR_VELOCITY = " << lcncNumber(l.angularSpeedDegPerS) << "\n"
      << "DEFAULT_ANGULAR_VELOCITY = " << lcncNumber(l.angularSpeedDegPerS) << "\n"
      << "NO_FORCE_HOMING = 0\n";
}

void writeIniJoints(std::ostream &o, const MachineModel &m, const LcncLimits &l)
{
    for (int i = 0; i < kLegCount; ++i) {
        const ActuatorLimits &a = m.actuators[i];
        // No home switch: homing declares the current position to be the home leg length
        // (HOME_SEARCH_VEL = 0), as LinuxCNC's hexapod sim does.
        o << "\n[JOINT_" << i << "]\n# leg " << i + 1 << "\nTYPE = LINEAR\n"
          << "MIN_LIMIT = " << lcncNumber(a.strokeMinMm) << "\n"
          << "MAX_LIMIT = " << lcncNumber(a.strokeMaxMm) << "\n"
          << "MAX_VELOCITY = " << lcncNumber(a.maxVelocityMmPerS) << "\n"
          << "MAX_ACCELERATION = " << lcncNumber(a.maxAccelerationMmPerS2) << "\n"
          << "FERROR = " << lcncNumber(m.control.followingErrorLimitMm) << "\n"
          << "MIN_FERROR = " << lcncNumber(m.control.followingErrorLimitMm / 2.0) << "\n"
          << "HOME = " << lcncNumber(l.homeLegsMm[i]) << "\n"
          << "HOME_OFFSET = " << lcncNumber(l.homeLegsMm[i]) << "\n"
          << "HOME_SEARCH_VEL = 0\nHOME_LATCH_VEL = 0\nHOME_SEQUENCE = 0\n";
    }
}

void writeIniAxes(std::ostream &o, const LcncLimits &l)
{
    const char *linear[] = {"X", "Y", "Z"};
    for (int k = 0; k < 3; ++k)
        o << "\n[AXIS_" << linear[k] << "]\n"
          << "MIN_LIMIT = " << lcncNumber(l.linearMinMm[k]) << "\n"
          << "MAX_LIMIT = " << lcncNumber(l.linearMaxMm[k]) << "\n"
          << "MAX_VELOCITY = " << lcncNumber(l.legSpeedMmPerS) << "\n"
          << "MAX_ACCELERATION = " << lcncNumber(l.legAccelMmPerS2) << "\n";
    // Tilts beyond ±90° turn the platform over; the joint limits stop it long before.
    const char *angular[] = {"A", "B", "C"};
    const double limitDeg[] = {90.0, 90.0, 180.0};
    for (int k = 0; k < 3; ++k)
        o << "\n[AXIS_" << angular[k] << "]\n"
          << "MIN_LIMIT = " << lcncNumber(-limitDeg[k]) << "\n"
          << "MAX_LIMIT = " << lcncNumber(limitDeg[k]) << "\n"
          << "MAX_VELOCITY = " << lcncNumber(l.angularSpeedDegPerS) << "\n"
          << "MAX_ACCELERATION = " << lcncNumber(l.angularAccelDegPerS2) << "\n";
}

std::string lcncIni(const MachineModel &m, const LinuxCncExportOptions &opt, const LcncLimits &l)
{
    std::ostringstream o;
    writeIniHeader(o, m, opt);
    writeIniTraj(o, m, l);
    writeIniJoints(o, m, l);
    writeIniAxes(o, l);
    return o.str();
}

void writeJointPins(std::ostream &o, const char *body, const std::array<Eigen::Vector3d, 6> &p)
{
    const char *coords[] = {"x", "y", "z"};
    for (int i = 0; i < kLegCount; ++i)
        for (int k = 0; k < 3; ++k)
            o << "setp genhexkins." << body << '.' << i << '.' << coords[k] << ' '
              << lcncNumber(p[i][k]) << "\n";
}

std::string lcncHal(const MachineModel &m, const LinuxCncExportOptions &opt)
{
    std::array<Eigen::Vector3d, 6> base;
    std::array<Eigen::Vector3d, 6> platform;
    for (int i = 0; i < kLegCount; ++i) {
        base[i] = m.baseJoints[i] + m.machineOffset;
        platform[i] = m.platformJoints[i] + m.toolOffset;
    }
    std::ostringstream o;
    o << "# HexaMill export-linuxcnc of " << opt.machineSource << ": motion and kinematics.\n"
      << "\nloadrt [KINS]KINEMATICS\n"
      << "loadrt [EMCMOT]EMCMOT servo_period_nsec=[EMCMOT]SERVO_PERIOD num_joints=[KINS]JOINTS\n"
      << "addf motion-command-handler servo-thread\naddf motion-controller servo-thread\n"
      << "\n# HexaMill's leg i is L_i = R (T_i + C) + P - (B_i + M) (ARCHITECTURE.md section 2),\n"
      << "# genhexkins' strut i is R a_i + P - b_i: so b_i = B_i + M (machine frame) and\n"
      << "# a_i = T_i + C (platform frame, from the tool tip), and P is the tool tip. Joint i is\n"
      << "# HexaMill's leg i+1. tool-offset and spindle-offset stay 0: C already holds the tool.\n";
    writeJointPins(o, "base", base);
    writeJointPins(o, "platform", platform);
    o << "\n# No E-stop chain and no tool changer: loop them back.\n"
      << "net estop-loop iocontrol.0.user-enable-out => iocontrol.0.emc-enable-in\n"
      << "net tool-prep-loop iocontrol.0.tool-prepare => iocontrol.0.tool-prepared\n"
      << "net tool-change-loop iocontrol.0.tool-change => iocontrol.0.tool-changed\n";
    return o.str();
}

std::string lcncSimHal(const LinuxCncExportOptions &opt)
{
    std::ostringstream o;
    o << "# HexaMill export-linuxcnc of " << opt.machineSource << ": simulated drives.\n"
      << "# Each leg follows its command at once (feedback = command), as LinuxCNC's sim\n"
      << "# configurations do, so that the configuration runs without hardware.\n";
    for (int i = 0; i < kLegCount; ++i)
        o << "net leg" << i + 1 << "-pos joint." << i << ".motor-pos-cmd => joint." << i
          << ".motor-pos-fb\n";
    o << "\n# --- Real drives go here, instead of the lines above. ---------------------------\n"
      << "# Per leg i (joint N = i-1): a PID closes the loop on the leg length you measure\n"
      << "# (encoder, potentiometer through an ADC) and drives the amplifier. For joint 0:\n"
      << "#\n"
      << "#   loadrt pid names=pid.0,pid.1,pid.2,pid.3,pid.4,pid.5\n"
      << "#   addf pid.0.do-pid-calcs servo-thread          (and pid.1 ... pid.5)\n"
      << "#   setp pid.0.Pgain 50    setp pid.0.Igain 0    setp pid.0.Dgain 0\n"
      << "#   setp pid.0.FF1 1       setp pid.0.maxoutput 0  (tune on the machine)\n"
      << "#   net leg1-cmd    joint.0.motor-pos-cmd => pid.0.command\n"
      << "#   net leg1-fb     <your feedback, e.g. hm2_7i96s.0.encoder.00.position>\n"
      << "#   net leg1-fb     => pid.0.feedback joint.0.motor-pos-fb\n"
      << "#   net leg1-out    pid.0.output => <your amplifier, e.g. hm2_7i96s.0.pwmgen.00.value>\n"
      << "#   net leg1-enable joint.0.amp-enable-out => pid.0.enable <amplifier enable>\n"
      << "#\n"
      << "# The feedback must read the joint-to-joint length in mm (scale your encoder so),\n"
      << "# HOME of [JOINT_N] in hexamill.ini is the length at the home pose; with a home\n"
      << "# switch set HOME_SEARCH_VEL, HOME_LATCH_VEL and HOME_OFFSET (LinuxCNC manual,\n"
      << "# Homing Configuration). Chain your E-stop into iocontrol.0.emc-enable-in instead of\n"
      << "# the estop-loop net of hexamill.hal.\n";
    return o.str();
}

} // namespace

std::vector<ExportedFile> linuxCncConfig(const MachineModel &machine,
                                         const LinuxCncExportOptions &options)
{
    const LcncLimits limits = lcncLimits(machine);
    return {
        {"hexamill.ini", lcncIni(machine, options, limits)},
        {"hexamill.hal", lcncHal(machine, options)},
        {"hexamill_sim.hal", lcncSimHal(options)},
        // One tool of length 0: HexaMill's tool offset C already holds the tool. A G43 here
        // would shift Z without the tilt (genhexkins.tool-offset is not connected).
        {"hexamill.tbl", "T1 P1 Z0 D0 ;the machine file's tool (its length is in C)\n"},
    };
}

} // namespace hexamill::cli
