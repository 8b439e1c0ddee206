// Moves and arcs: the end point of a line's axis words, the feed rate it moves at, and the
// centre of an arc (centre format I J K or radius format R, with LinuxCNC's tolerances).

#include "gcode/interpreter.h"
#include "gcode/interpreter_internal.h"

#include <algorithm>
#include <cmath>

namespace hexamill::gcode {

using namespace interp;

namespace {

// LinuxCNC's arc tolerances (interp_internal.hh): the centre-format radius difference may be
// that of end points rounded to 0.01 mm (0.001 in), and an R-format chord may exceed 2R by the
// minimum radius tolerance.
constexpr double kRadiusToleranceMm = 0.00005 * kMmPerInch;
constexpr double kCentreToleranceMm = 2.0 * 0.01 * 1.41421356237309504880;
constexpr double kCentreToleranceInch = 2.0 * 0.001 * 1.41421356237309504880;
constexpr double kSpiralRelativeTolerance = 0.001;
constexpr double kTiny = 1e-12;

} // namespace

/// An arc's plane: its two axes (a right-handed pair with the normal), their centre words, and
/// the start and end point in them.
struct Interpreter::ArcFrame
{
    const char *name = "G2"; ///< or "G3"
    int a0 = 0, a1 = 1, normal = 2;
    char c0 = 'I', c1 = 'J', wrong = 'K';
    const char *planeName = "XY plane (G17)";
    std::size_t k0 = 0, k1 = 1;
    double s0 = 0.0, s1 = 0.0, e0 = 0.0, e1 = 0.0;
};

Position Interpreter::target(const Block &b, bool machineCoords) const
{
    if (!machineCoords && rotated()) [[unlikely]]
        return rotatedTarget(b);
    Position e = m_position;
    const Position &work = m_workOffsets[static_cast<std::size_t>(m_coordSystem)];
    for (int i = 0; i < 6; ++i) {
        const char letter = kAxisLetters[i];
        if (!b.has(letter))
            continue;
        const auto k = static_cast<std::size_t>(i);
        const double v = b.get(letter) * (i < 3 ? m_unit : 1.0);
        if (machineCoords)
            e[k] = v;
        else if (m_incremental)
            e[k] = m_position[k] + v;
        else
            e[k] = v + work[k] + m_g92[k];
    }
    return e;
}

void Interpreter::move(const Block &b, int motion, bool machineCoords, std::uint32_t column)
{
    const Position end = target(b, machineCoords);
    const bool rapid = motion == 0;
    double value = 0.0;
    bool ok = true;
    // Where the move starts or ends may be unknown after an unreadable line: then it is
    // neither checked nor emitted (that line has its error already).
    const std::uint8_t present = axisBits(b.words);
    std::uint8_t unknownAfter = m_unknownAxes;
    if (machineCoords)
        unknownAfter = static_cast<std::uint8_t>(unknownAfter & ~present);
    else if (!m_incremental)
        unknownAfter
            = static_cast<std::uint8_t>((unknownAfter & ~present) | (m_unknownOffsets & present));
    const bool known = (m_unknownAxes | unknownAfter) == 0;
    m_unknownAxes = unknownAfter;
    if (!known) {
        if (m_comp.active())
            compLose();
        m_position = end;
        return;
    }
    if (!rapid)
        ok = feedOf(b, motion, end, column, value);
    ArcData arcData;
    const bool isArc = motion == 20 || motion == 30;
    if (isArc && ok)
        ok = arc(b, motion == 20, end, column, arcData);
    if (ok) {
        const auto flags = static_cast<std::uint8_t>((m_inverseTime && !rapid ? kInverseTime : 0)
                                                     | (machineCoords ? kMachineCoords : 0));
        if (m_comp.active() || m_comp.exiting) [[unlikely]]
            compMove(b, motion, end, column, value, flags, arcData);
        else
            emitMotion(b.line, column, motion, end, value, flags, isArc ? &arcData : nullptr);
    } else if (m_comp.active()) {
        compLose(); // the corner with the next move is not known either
    }
    // Even after an error the machine is taken to the programmed end point, so that the
    // following lines are checked from where the programmer meant to be.
    m_position = end;
}

Command &Interpreter::emitMotion(std::uint32_t line, std::uint32_t column, int motion,
                                 const Position &end, double value, std::uint8_t flags,
                                 const ArcData *arc)
{
    Command &c = emit(CommandKind::Motion, line, column);
    c.end = end;
    c.value = motion == 0 ? 0.0 : value;
    c.motion = motion == 0    ? MotionKind::Rapid
               : motion == 10 ? MotionKind::Linear
               : motion == 20 ? MotionKind::ArcCW
                              : MotionKind::ArcCCW;
    c.flags = motion == 0 ? static_cast<std::uint8_t>(flags & ~kInverseTime) : flags;
    if (arc && (motion == 20 || motion == 30)) {
        c.aux = static_cast<std::uint32_t>(m_program.arcs.size());
        growGently(m_program.arcs);
        m_program.arcs.push_back(*arc);
    }
    return c;
}

bool Interpreter::feedOf(const Block &b, int motion, const Position &end, std::uint32_t column,
                         double &value)
{
    bool ok = true;
    if (m_inverseTime) {
        if (!b.has('F')) {
            m_sink.error(code::kMissingFeed, b.line, column,
                         "In inverse time mode (G93) every G1, G2 and G3 line needs its own F "
                         "word.");
            ok = false;
        } else if (b.get('F') <= 0) {
            m_sink.error(code::kMissingFeed, b.line, b.columnOf('F'),
                         "An inverse time feed (G93) must be greater than 0.");
            ok = false;
        }
        value = m_feedWord;
        return ok;
    }
    if (m_feedMmPerMin <= 0 && m_feedUnknown) {
        ok = false; // the F word was unreadable: reported there
    } else if (m_feedMmPerMin <= 0) {
        m_sink.error(code::kMissingFeed, b.line, column,
                     m_feedClearedByG94 ? gName(motion)
                                              + " needs a new F word: leaving inverse time "
                                                "mode (G94 after G93) cleared the feed rate."
                     : m_feedWord == 0.0 && !b.has('F')
                         ? gName(motion)
                               + " needs a feed rate, and no F word has been "
                                 "given yet."
                         : gName(motion) + " cannot move with a feed rate of 0.");
        ok = false;
    }
    const bool linearMotion
        = end[0] != m_position[0] || end[1] != m_position[1] || end[2] != m_position[2];
    const bool rotaryMotion
        = end[3] != m_position[3] || end[4] != m_position[4] || end[5] != m_position[5];
    // A rotary-only move reads F in deg/min, unscaled by G20 (as LinuxCNC does).
    value = !linearMotion && rotaryMotion ? m_feedWord : m_feedMmPerMin;
    return ok;
}

bool Interpreter::arc(const Block &b, bool clockwise, const Position &end, std::uint32_t column,
                      ArcData &out)
{
    ArcFrame f;
    f.name = clockwise ? "G2" : "G3";
    const std::string name = f.name;
    if (m_otherPlane) {
        m_sink.error(code::kUnsupported, b.line, column,
                     "unsupported: arcs in the UV, UW and VW planes (G17.1, G18.1, G19.1)");
        return false;
    }
    const bool hasR = b.has('R');
    const bool hasCentre = (b.words & kCentreWords) != 0;
    if (!(b.words & gCode(clockwise ? 20 : 30).needs)) {
        m_sink.error(code::kArcMissingIjkR, b.line, column,
                     name + " needs either a radius (R) or a centre (I, J, K).");
        return false;
    }
    if (hasR && hasCentre) {
        m_sink.error(code::kArcBadFormat, b.line, b.columnOf('R'),
                     name + " cannot have both a radius (R) and a centre (I, J, K).");
        return false;
    }
    if (m_plane == Plane::ZX) {
        f.a0 = 2, f.a1 = 0, f.normal = 1, f.c0 = 'K', f.c1 = 'I', f.wrong = 'J';
        f.planeName = "ZX plane (G18)";
    } else if (m_plane == Plane::YZ) {
        f.a0 = 1, f.a1 = 2, f.normal = 0, f.c0 = 'J', f.c1 = 'K', f.wrong = 'I';
        f.planeName = "YZ plane (G19)";
    }
    if (m_plane != Plane::XY && rotated()) {
        m_sink.error(code::kUnsupported, b.line, column,
                     "unsupported: arcs in the ZX and YZ planes (G18, G19) in a coordinate "
                     "system rotated with G10 L2 R (their plane would be tilted)");
        return false;
    }
    f.k0 = static_cast<std::size_t>(f.a0), f.k1 = static_cast<std::size_t>(f.a1);
    f.s0 = m_position[f.k0], f.s1 = m_position[f.k1];
    f.e0 = end[f.k0], f.e1 = end[f.k1];

    if (b.has('P')) {
        const double p = b.get('P');
        if (p < 1 || !isWhole(p)) {
            m_sink.error(code::kNumberRange, b.line, b.columnOf('P'),
                         "The number of turns P of an arc must be a whole number of at least 1.");
            return false;
        }
        out.extraTurns = static_cast<std::uint32_t>(p) - 1;
    }

    double centre0 = 0.0, centre1 = 0.0;
    const bool ok = hasCentre ? centreFromIjk(b, f, column, centre0, centre1)
                              : centreFromRadius(b, f, clockwise, column, centre0, centre1);
    if (!ok)
        return false;
    Eigen::Vector3d centre;
    centre[f.a0] = centre0;
    centre[f.a1] = centre1;
    centre[f.normal] = m_position[static_cast<std::size_t>(f.normal)];
    out.centre = centre;
    return true;
}

bool Interpreter::centreFromIjk(const Block &b, const ArcFrame &f, std::uint32_t column,
                                double &centre0, double &centre1)
{
    const char *u = unitName();
    const double unit = m_unit;
    if (b.has(f.wrong)) {
        m_sink.error(code::kArcBadFormat, b.line, b.columnOf(f.wrong),
                     std::string(1, f.wrong) + " is not a centre word in the " + f.planeName
                         + "; use " + f.c0 + " and " + f.c1 + ".");
        return false;
    }
    if (m_arcAbsolute) {
        for (char l : {f.c0, f.c1}) {
            if (!b.has(l)) {
                m_sink.error(code::kArcMissingIjkR, b.line, column,
                             std::string(f.name) + " needs both " + f.c0 + " and " + f.c1
                                 + " in absolute centre mode (G90.1); " + l + " is missing.");
                return false;
            }
        }
        const Position &work = m_workOffsets[static_cast<std::size_t>(m_coordSystem)];
        centre0 = b.get(f.c0) * unit + work[f.k0] + m_g92[f.k0];
        centre1 = b.get(f.c1) * unit + work[f.k1] + m_g92[f.k1];
        if (rotated()) { // (only XY arcs get here)
            Position p = programOf(m_position);
            p[0] = b.get('I') * unit;
            p[1] = b.get('J') * unit;
            const Position m = machineOf(p);
            centre0 = m[0], centre1 = m[1];
        }
    } else {
        double d0 = b.has(f.c0) ? b.get(f.c0) * unit : 0.0;
        double d1 = b.has(f.c1) ? b.get(f.c1) * unit : 0.0;
        if (rotated())
            rotateOffset(d0, d1);
        centre0 = f.s0 + d0;
        centre1 = f.s1 + d1;
    }
    const double r1 = std::hypot(centre0 - f.s0, centre1 - f.s1);
    const double r2 = std::hypot(centre0 - f.e0, centre1 - f.e1);
    if (r1 < kRadiusToleranceMm || r2 < kRadiusToleranceMm) {
        m_sink.error(code::kArcZeroRadius, b.line, column,
                     cat("The arc has zero radius: its centre is on its ",
                         r1 < kRadiusToleranceMm ? "start" : "end", " point."));
        return false;
    }
    // LinuxCNC: a difference beyond the absolute tolerance is an error only when it is
    // also beyond 0.1 % of the radius (big arcs), and always beyond 100 times it.
    const double absTolerance = m_inch ? kCentreToleranceInch * kMmPerInch : kCentreToleranceMm;
    const double absError = std::abs(r1 - r2);
    const double relError = absError / std::max(r1, r2);
    if (absError > 100.0 * absTolerance
        || (absError > absTolerance && relError > kSpiralRelativeTolerance)) {
        m_sink.error(code::kArcRadiusMismatch, b.line, column,
                     cat("The end point is not on the arc's circle: the radius is ",
                         formatNumber(r1 / unit), " ", u, " at the start and ",
                         formatNumber(r2 / unit), " ", u, " at the end (difference ",
                         formatNumber(absError / unit, 6), " ", u, "; allowed ",
                         formatNumber(absTolerance / unit, 6), " ", u)
                         + " or 0.1 % of the radius).");
        return false;
    }
    return true;
}

bool Interpreter::centreFromRadius(const Block &b, const ArcFrame &f, bool clockwise,
                                   std::uint32_t column, double &centre0, double &centre1)
{
    const char *u = unitName();
    const double unit = m_unit;
    const double s0 = f.s0, s1 = f.s1, e0 = f.e0, e1 = f.e1;
    const char l0 = kAxisLetters[f.a0], l1 = kAxisLetters[f.a1];
    if (!b.has(l0) && !b.has(l1)) {
        m_sink.error(code::kMissingAxis, b.line, column,
                     std::string(f.name) + " with a radius (R) needs an end point: " + l0 + " or "
                         + l1 + " (a full circle needs I, J or K).");
        return false;
    }
    const double radius = b.get('R') * unit;
    const double absRadius = std::abs(radius);
    if (absRadius < kRadiusToleranceMm) {
        m_sink.error(code::kArcZeroRadius, b.line, b.columnOf('R'),
                     cat("The arc radius R", formatNumber(b.get('R'), 6), " is zero."));
        return false;
    }
    if (e0 == s0 && e1 == s1) {
        m_sink.error(code::kArcImpossibleRadius, b.line, column,
                     "The arc ends where it starts, so a radius (R) cannot place its centre; "
                     "program a full circle with I, J or K.");
        return false;
    }
    const double mid0 = (s0 + e0) / 2.0, mid1 = (s1 + e1) / 2.0;
    double halfChord = std::hypot(e0 - mid0, e1 - mid1);
    if (halfChord - absRadius > kRadiusToleranceMm) {
        m_sink.error(code::kArcImpossibleRadius, b.line, b.columnOf('R'),
                     cat("The radius R", formatNumber(b.get('R'), 6), " is too small: the end ")
                         + "point is " + formatNumber(2.0 * halfChord / unit) + " " + u
                         + " away, more than twice the radius.");
        return false;
    }
    if (halfChord / absRadius > 1.0 - kTiny)
        halfChord = absRadius; // a semicircle, give or take rounding
    // The centre is right of the chord for a clockwise arc shorter than a half circle
    // (R > 0), left of it for counterclockwise; a negative R takes the long way round.
    const double direction = std::atan2(e1 - s1, e0 - s0);
    const double theta
        = (clockwise == (radius > 0)) ? direction - kPi / 2.0 : direction + kPi / 2.0;
    const double offset = absRadius * std::cos(std::asin(halfChord / absRadius));
    centre0 = mid0 + offset * std::cos(theta);
    centre1 = mid1 + offset * std::sin(theta);
    return true;
}

} // namespace hexamill::gcode
