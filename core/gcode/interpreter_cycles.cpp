// Canned cycles (G73 G74 G81 ... G89, LinuxCNC 2.9 semantics; docs/ARCHITECTURE.md, the
// interpreter): a cycle line is expanded here into ordinary rapids, feeds, dwells and spindle
// commands with the line and column of the cycle, so that the planner, the validator and the 3D
// view see nothing new. The arithmetic is LinuxCNC's, in program coordinates along the plane's
// axes (so that peck counts and retract heights agree with rs274 to the last digit), and each
// point is converted to machine coordinates when it is emitted.

#include "gcode/interpreter.h"
#include "gcode/interpreter_internal.h"

#include <algorithm>

namespace hexamill::gcode {

using namespace interp;

namespace {

/// LinuxCNC's G73/G83 rapid stop above the last peck: 0.010 in (0.254 mm).
constexpr double kPeckClearanceInch = 0.010;
/// More pecks than this on one line (all its L repeats) is a Q that cannot be meant: the line
/// would make millions of moves (and could exhaust the memory).
constexpr std::uint64_t kMaxPecks = 100000;
/// More holes than this on one line: LinuxCNC takes any int, but each hole is three or more
/// commands here (72 bytes each), so the bound keeps one line under ~30 MB. The benchmark's
/// 10^5 holes take 100 lines of L1000; 10^5 on one line also runs.
constexpr int kMaxRepeats = 100000;

bool cycleNeedsDwell(int motion)
{
    return motion == 820 || motion == 860 || motion == 890;
}

bool cycleNeedsPeck(int motion)
{
    return motion == 730 || motion == 830;
}

} // namespace

/// What one cycle line drills: the plane's two axes (k0, k1) and the drilling axis (kn), all
/// lengths in program units along them, and where the emitted commands come from.
struct Interpreter::CycleSetup
{
    std::size_t k0 = 0, k1 = 1, kn = 2;
    char drillLetter = 'Z';
    const char *planeName = "XY plane (G17)";
    Position offset{};         ///< work offset + G92 [machine mm, deg]
    double a0 = 0, a1 = 0;     ///< the hole position (absolute) or the start (incremental)
    double inc0 = 0, inc1 = 0; ///< the step per repeat (incremental), else 0
    double oldLevel = 0;       ///< LinuxCNC's "old_cc": the level the series started from
    double r = 0;              ///< the R plane
    double bottom = 0;         ///< the bottom of the hole
    double middle = 0;         ///< G87: the top of the back bore (K)
    double i = 0, j = 0;       ///< G87: the offset the bar slips through the hole at
    double dwell = 0;          ///< P [s]
    double peck = 0;           ///< Q
    int repeats = 1;           ///< L
    bool emit = true;          ///< false: where the machine is is unknown, nothing is emitted
    bool rotated = false;      ///< the coordinate system is rotated (G10 L2 R)
    std::uint32_t line = 0, column = 0;
};

void Interpreter::cannedCycle(const Block &b, const Decoded &d, int motion, std::uint32_t column)
{
    CycleSetup s;
    s.line = b.line;
    s.column = column;
    if (!cycleChecks(b, d, motion, column) || !cycleWords(b, motion, column, s)) {
        // As after a refused motion: what the cycle would have left behind is not known.
        m_motion = kUnknownMotion;
        m_unknownAxes = static_cast<std::uint8_t>(m_unknownAxes | 0x07);
        return;
    }
    s.emit = ((m_unknownAxes | m_unknownOffsets) & 0x07) == 0;
    cycleRun(motion, s);
    m_motion = motion;
}

bool Interpreter::cycleChecks(const Block &b, const Decoded &d, int motion, std::uint32_t column)
{
    const std::string name = gName(motion);
    const Slot &nonModal = d.g(Group::NonModal);
    if (nonModal.action() == Action::MachineCoords) {
        m_sink.error(code::kModalConflict, b.line, b.column(nonModal.offset),
                     "G53 (machine coordinates) works only with G0 or G1, not with canned "
                     "cycles.");
        return false;
    }
    if (m_otherPlane) {
        m_sink.error(code::kUnsupported, b.line, column,
                     "unsupported: canned cycles in the UV, UW and VW planes (G17.1, G18.1, "
                     "G19.1)");
        return false;
    }
    for (char l : {'A', 'B', 'C'}) {
        if (b.has(l)) {
            m_sink.error(code::kModalConflict, b.line, b.columnOf(l),
                         cat("A canned cycle (", name, ") cannot move the rotary axis ", l)
                             + "; move it on a line of its own first.");
            return false;
        }
    }
    if (m_inverseTime) {
        m_sink.error(code::kModalConflict, b.line, column,
                     cat(name, " cannot run in inverse time mode (G93); select G94 first."));
        return false;
    }
    if (m_comp.active()) {
        m_sink.error(code::kModalConflict, b.line, column,
                     cat(name, " cannot run with cutter radius compensation on; cancel it with "
                               "G40 first."));
        return false;
    }
    if (!(m_feedMmPerMin > 0.0)) {
        if (!m_feedUnknown)
            m_sink.error(code::kMissingFeed, b.line, column,
                         name + " needs a feed rate above 0 (an F word) for its feed moves.");
        return false;
    }
    return cycleSpindleChecks(b, motion, column);
}

bool Interpreter::cycleSpindleChecks(const Block &b, int motion, std::uint32_t column)
{
    const std::string name = gName(motion);
    const bool needsTurning = motion == 740 || motion == 840 || motion == 860 || motion == 870;
    if (needsTurning && m_spindle == 5) {
        m_sink.error(code::kModalConflict, b.line, column,
                     cat(name, " needs the spindle turning (M3 or M4) before the cycle starts."));
        return false;
    }
    if (motion == 840 && m_spindle == 4) {
        m_sink.error(code::kModalConflict, b.line, column,
                     "G84 (right-hand tapping) needs the spindle turning clockwise (M3).");
        return false;
    }
    if (motion == 740 && m_spindle == 3) {
        m_sink.error(code::kModalConflict, b.line, column,
                     "G74 (left-hand tapping) needs the spindle turning counterclockwise (M4).");
        return false;
    }
    return true;
}

bool Interpreter::cycleWords(const Block &b, int motion, std::uint32_t column, CycleSetup &s)
{
    const std::string name = gName(motion);
    // LinuxCNC: R, the depth, P and Q may be left out only while the same cycle repeats.
    const bool repeat = m_motion == motion;
    if (m_plane == Plane::ZX) {
        s.k0 = 2, s.k1 = 0, s.kn = 1, s.drillLetter = 'Y', s.planeName = "ZX plane (G18)";
    } else if (m_plane == Plane::YZ) {
        s.k0 = 1, s.k1 = 2, s.kn = 0, s.drillLetter = 'X', s.planeName = "YZ plane (G19)";
    }
    if (!b.has('R') && !repeat) {
        m_sink.error(code::kMissingWord, b.line, column,
                     cat(name, " needs an R word: the clearance plane the hole starts from."));
        return false;
    }
    if (!b.has(s.drillLetter) && !repeat) {
        m_sink.error(code::kMissingAxis, b.line, column,
                     cat(name, " needs a ", std::string(1, s.drillLetter), " word in the ")
                         + s.planeName + ": the bottom of the hole.");
        return false;
    }
    if (b.has('L') && b.get('L') == 0) {
        m_sink.error(code::kNumberRange, b.line, b.columnOf('L'),
                     "L0 repeats the cycle zero times; leave L out or give at least L1.");
        return false;
    }
    if (b.has('L') && b.get('L') > kMaxRepeats) {
        m_sink.error(code::kNumberRange, b.line, b.columnOf('L'),
                     cat("L", formatNumber(b.get('L'), 0), " repeats the cycle more than ",
                         std::to_string(kMaxRepeats),
                         " times on one line (HexaMill's bound, not LinuxCNC's); split it into "
                         "several lines."));
        return false;
    }
    if (!cycleDwellAndPeck(b, motion, column, repeat, s))
        return false;
    if (motion == 870 && !cycleBackBore(b, column, repeat))
        return false;
    cycleGeometry(b, s);
    if (s.r < s.bottom) {
        m_sink.error(code::kNumberRange, b.line, b.has('R') ? b.columnOf('R') : column,
                     cat("The R plane of ", name, " is below the bottom of the hole (")
                         + s.drillLetter + "): R must be at or above it.");
        return false;
    }
    if (cycleNeedsPeck(motion)) {
        const double pecks = (s.r - s.bottom) / s.peck * double(s.repeats);
        if (!(pecks <= double(kMaxPecks))) {
            m_sink.error(code::kNumberRange, b.line, b.has('Q') ? b.columnOf('Q') : column,
                         cat("Q", formatNumber(s.peck, 6), " would make ", formatNumber(pecks, 0),
                             " pecks on this line (at most ")
                             + std::to_string(kMaxPecks) + "); give a bigger Q.");
            return false;
        }
    }
    return true;
}

bool Interpreter::cycleDwellAndPeck(const Block &b, int motion, std::uint32_t column, bool repeat,
                                    CycleSetup &s)
{
    const std::string name = gName(motion);
    if (cycleNeedsDwell(motion) && !b.has('P') && !repeat) {
        m_sink.error(code::kMissingWord, b.line, column,
                     cat(name, " needs a P word: the dwell at the bottom in seconds."));
        return false;
    }
    if (b.has('P') && b.get('P') < 0) {
        m_sink.error(code::kNumberRange, b.line, b.columnOf('P'),
                     "The dwell time P of a canned cycle cannot be negative.");
        return false;
    }
    if (cycleNeedsPeck(motion)) {
        if (!b.has('Q') && !repeat) {
            m_sink.error(code::kMissingWord, b.line, column,
                         cat(name, " needs a Q word: the depth of each peck."));
            return false;
        }
        const double q = b.has('Q') ? b.get('Q') : m_cycleQ;
        if (!(q > 0)) {
            m_sink.error(code::kNumberRange, b.line, b.has('Q') ? b.columnOf('Q') : column,
                         cat("The peck depth Q of ", name, " must be greater than 0."));
            return false;
        }
        m_cycleQ = q;
        s.peck = q;
    }
    // One P for every cycle that dwells, kept from line to line (G84 and G74 too, 0 until set).
    if (b.has('P'))
        m_cycleP = b.get('P');
    s.dwell = m_cycleP;
    return true;
}

bool Interpreter::cycleBackBore(const Block &b, std::uint32_t column, bool repeat)
{
    // I J K may be left out while G87 repeats: then the last ones hold.
    for (char l : {'I', 'J', 'K'}) {
        if (!b.has(l) && !repeat) {
            m_sink.error(
                code::kMissingWord, b.line, column,
                cat("G87 (back boring) needs I, J and K on its first line; ", std::string(1, l))
                    + " is missing.");
            return false;
        }
    }
    for (std::size_t k = 0; k < 3; ++k)
        if (b.has(static_cast<char>('I' + k)))
            m_cycleIJK[k] = b.get(static_cast<char>('I' + k));
    return true;
}

void Interpreter::cycleGeometry(const Block &b, CycleSetup &s)
{
    const Position &work = m_workOffsets[static_cast<std::size_t>(m_coordSystem)];
    for (std::size_t k = 0; k < 6; ++k)
        s.offset[k] = work[k] + m_g92[k];
    s.rotated = rotated();
    const auto program = [&](std::size_t k) { return cycleAt(s, k); };
    const char l0 = kAxisLetters[s.k0], l1 = kAxisLetters[s.k1];
    const double r = b.has('R') ? b.get('R') : m_cycleR;
    const double depth = b.has(s.drillLetter) ? b.get(s.drillLetter) : m_cycleZ;
    m_cycleR = r;
    m_cycleZ = depth;
    // The level the series of cycles started from ("old Z" of G98): the drilling axis where
    // the first of contiguous cycle lines began (LinuxCNC 2.9 keeps it until a motion that is
    // not a cycle, even across G28).
    if (gCode(m_motion < 0 ? 800 : m_motion).action != Action::CannedCycle)
        m_cycleLevel = program(s.kn);
    s.oldLevel = m_cycleLevel;
    s.a0 = program(s.k0);
    s.a1 = program(s.k1);
    if (m_incremental) {
        s.inc0 = b.has(l0) ? b.get(l0) : 0.0;
        s.inc1 = b.has(l1) ? b.get(l1) : 0.0;
        s.r = r + s.oldLevel;
        s.bottom = s.r + depth;
        s.middle = s.bottom + m_cycleIJK[2];
    } else {
        if (b.has(l0))
            s.a0 = b.get(l0);
        if (b.has(l1))
            s.a1 = b.get(l1);
        s.r = r;
        s.bottom = depth;
        s.middle = m_cycleIJK[2];
    }
    s.i = m_cycleIJK[0];
    s.j = m_cycleIJK[1];
    s.repeats = b.has('L') ? static_cast<int>(b.get('L')) : 1;
}

void Interpreter::cycleRun(int motion, CycleSetup &s)
{
    // Below the R plane: first straight up to it where the tool is.
    const double here0 = cycleAt(s, s.k0);
    const double here1 = cycleAt(s, s.k1);
    double here = cycleAt(s, s.kn);
    double old = s.oldLevel;
    if (old < s.r) {
        cycleMove(s, true, here0, here1, s.r);
        old = here = s.r;
    }
    const double clear = m_retractToR ? s.r : old;
    // rs274 moves over the first hole at the higher of where the tool is and the retract
    // level (a diagonal rapid when G98 raises it), over the others at the retract level.
    double level = std::max(here, clear);
    for (int repeat = 0; repeat < s.repeats; ++repeat) {
        if (repeat > 0 && m_polarStep.on && !polarStep(s.a0, s.a1, m_polarStep, s.inc0, s.inc1)) {
            // rs274 drills the repeats before and stops here.
            m_sink.error(code::kModalConflict, s.line, m_polarStep.column,
                         cat("Repeat ", std::to_string(repeat + 1),
                             " of this cycle starts at the XY zero, where incremental polar "
                             "coordinates (G91 @, ^) have no angle to add to."));
            return;
        }
        s.a0 += s.inc0;
        s.a1 += s.inc1;
        cycleMove(s, true, s.a0, s.a1, level);
        if (level != s.r)
            cycleMove(s, true, s.a0, s.a1, s.r);
        cycleHole(motion, s, clear);
        level = clear;
    }
}

void Interpreter::cycleHole(int motion, const CycleSetup &s, double clear)
{
    const double x = s.a0, y = s.a1;
    const double delta = m_inch ? kPeckClearanceInch : kPeckClearanceInch * kMmPerInch;
    switch (motion) {
    case 730: // chip breaking: a short rapid back after each peck
    case 830: // deep hole: back out to R after each peck
        for (double depth = s.r - s.peck; depth > s.bottom; depth -= s.peck) {
            cycleMove(s, false, x, y, depth);
            if (motion == 830)
                cycleMove(s, true, x, y, s.r);
            cycleMove(s, true, x, y, depth + delta);
        }
        cycleMove(s, false, x, y, s.bottom);
        cycleMove(s, true, x, y, clear);
        break;
    case 740:
    case 840: // tapping: in, reverse the spindle, dwell, out at the feed, restore the spindle
        cycleMove(s, false, x, y, s.bottom);
        cycleSpindle(s, 5);
        cycleSpindle(s, motion == 840 ? 4 : 3);
        cycleDwell(s);
        cycleMove(s, false, x, y, clear);
        cycleSpindle(s, 5);
        cycleSpindle(s, motion == 840 ? 3 : 4);
        break;
    case 850: // boring: out at the feed to R
        cycleMove(s, false, x, y, s.bottom);
        cycleMove(s, false, x, y, s.r);
        cycleMove(s, true, x, y, clear);
        break;
    case 860: // boring, spindle stopped for the rapid out
        cycleMove(s, false, x, y, s.bottom);
        cycleDwell(s);
        cycleSpindle(s, 5);
        cycleMove(s, true, x, y, clear);
        cycleSpindle(s, m_spindle);
        break;
    case 870:
        cycleBackBoreHole(s, clear);
        break;
    case 890: // boring with dwell, out at the feed
        cycleMove(s, false, x, y, s.bottom);
        cycleDwell(s);
        cycleMove(s, false, x, y, clear);
        break;
    default: // 810 drilling, 820 with a dwell at the bottom
        cycleMove(s, false, x, y, s.bottom);
        if (motion == 820)
            cycleDwell(s);
        cycleMove(s, true, x, y, clear);
        break;
    }
}

void Interpreter::cycleBackBoreHole(const CycleSetup &s, double clear)
{
    // The stopped (oriented) bar goes down through the hole beside its axis, centres, and bores
    // upwards from the bottom to K; then out the same way.
    const double x = s.a0, y = s.a1, ox = s.a0 + s.i, oy = s.a1 + s.j;
    const double here = cycleAt(s, s.kn);
    cycleMove(s, true, ox, oy, here);
    cycleSpindle(s, 5);
    cycleMove(s, true, ox, oy, s.bottom);
    cycleMove(s, true, x, y, s.bottom);
    cycleSpindle(s, m_spindle);
    cycleMove(s, false, x, y, s.middle);
    cycleMove(s, false, x, y, s.bottom);
    cycleSpindle(s, 5);
    cycleMove(s, true, ox, oy, s.bottom);
    cycleMove(s, true, ox, oy, clear);
    cycleMove(s, true, x, y, clear);
    cycleSpindle(s, m_spindle);
}

double Interpreter::cycleAt(const CycleSetup &s, std::size_t k) const
{
    // In a rotated system the program's X and Y are turned back from the machine's.
    if (s.rotated) [[unlikely]]
        return programOf(m_position)[k] / m_unit;
    return (m_position[k] - s.offset[k]) / m_unit;
}

void Interpreter::cycleMove(const CycleSetup &s, bool rapid, double a0, double a1, double level)
{
    if (s.rotated) [[unlikely]] {
        Position p = programOf(m_position);
        p[s.k0] = a0 * m_unit;
        p[s.k1] = a1 * m_unit;
        p[s.kn] = level * m_unit;
        m_position = machineOf(p);
    } else {
        m_position[s.k0] = a0 * m_unit + s.offset[s.k0];
        m_position[s.k1] = a1 * m_unit + s.offset[s.k1];
        m_position[s.kn] = level * m_unit + s.offset[s.kn];
    }
    if (!s.emit)
        return;
    Command &c = emit(CommandKind::Motion, s.line, s.column);
    c.motion = rapid ? MotionKind::Rapid : MotionKind::Linear;
    c.value = rapid ? 0.0 : m_feedMmPerMin;
}

void Interpreter::cycleDwell(const CycleSetup &s)
{
    if (s.emit)
        emit(CommandKind::Dwell, s.line, s.column).value = s.dwell;
}

void Interpreter::cycleSpindle(const CycleSetup &s, int how)
{
    // The spindle state itself is left as it was: every cycle restores it before it ends.
    if (!s.emit)
        return;
    Command &c = emit(CommandKind::Spindle, s.line, s.column);
    c.aux = static_cast<std::uint32_t>(how);
    c.value = m_spindleRpm;
}

} // namespace hexamill::gcode
