// G5 (cubic), G5.1 (quadratic) and G5.2 ... G5.3 (NURBS block) splines, read as LinuxCNC 2.9
// reads them (measured with its rs274 and its preview, which differ from its manual in places:
// G5.1 needs both I and J; a G5 without I and J is allowed even first; a control point after
// the G5.2 line needs its P). Each curve becomes arcs and lines within 0.001 mm
// (splines.cpp), recorded as one Program::splines run (docs/ARCHITECTURE.md §4.4).

#include "gcode/interpreter.h"
#include "gcode/interpreter_internal.h"

namespace hexamill::gcode {

using namespace interp;

namespace {

constexpr std::uint32_t kSplineXyWords = Block::bit('X') | Block::bit('Y');
constexpr std::uint32_t kSplineOtherAxes
    = Block::bit('Z') | Block::bit('A') | Block::bit('B') | Block::bit('C');

Eigen::Vector2d splineXyOf(const Position &p)
{
    return {p[0], p[1]};
}

} // namespace

/// One spline line being run.
struct Interpreter::Splines
{
    Interpreter &in;
    const Block &b;
    std::uint32_t column; ///< of the spline code (or the first axis word)

    void cubic();
    void quadratic();
    void nurbsPoint(bool codeOnLine);
    void nurbsClose();

private:
    bool checkLine(const char *name);
    bool knownPosition();
    bool feed(int motion, double &value);
    void addPoint(bool codeOnLine);
    bool emitCurve(const splines::Nurbs &curve, std::uint32_t line, std::uint32_t atColumn,
                   double feedValue, bool inverseTime);
    void error(std::string_view code, std::uint32_t at, const std::string &message)
    {
        in.m_sink.error(code, b.line, at, message);
    }
};

bool Interpreter::splineMotion(const Block &b, int motion, bool codeOnLine, bool machineCoords,
                               std::uint32_t column)
{
    if (motion < 50 || motion > 53) {
        if (m_spline.open)
            dropNurbs(b.line, column, gName(motion));
        return false;
    }
    Splines s{*this, b, column};
    if (machineCoords) {
        m_sink.error(code::kModalConflict, b.line, column,
                     "G53 (machine coordinates) works only with G0 or G1, not with splines.");
        if (motion == 52)
            m_motion = 52;
        return true;
    }
    if (m_spline.open && (motion == 50 || motion == 51)) {
        m_sink.error(code::kSpline, b.line, column,
                     cat(gName(motion), " cannot be used inside a NURBS block (G5.2 at line ",
                         std::to_string(m_spline.openLine), "); close the block with G5.3 first."));
        return true;
    }
    switch (motion) {
    case 50:
        s.cubic();
        break;
    case 51:
        s.quadratic();
        break;
    case 52:
        s.nurbsPoint(codeOnLine);
        break;
    default:
        s.nurbsClose();
        break;
    }
    return true;
}

void Interpreter::dropNurbs(std::uint32_t line, std::uint32_t column, const std::string &why)
{
    m_sink.warning(code::kIgnored, line, column,
                   cat("The NURBS block opened by G5.2 at line ", std::to_string(m_spline.openLine),
                       " was not closed with G5.3 before ", why)
                       + "; its control points were dropped (LinuxCNC drops them too).");
    m_spline.open = false;
    m_spline.points.clear();
    m_spline.weights.clear();
}

// ---------------------------------------------------------------------------------------------
// G5 and G5.1

/// What G5 and G5.1 both refuse: another plane, cutter compensation, axes other than X and Y.
bool Interpreter::Splines::checkLine(const char *name)
{
    if (in.m_otherPlane || in.m_plane != Plane::XY) {
        error(code::kSpline, column,
              cat(name, " splines lie in the XY plane only; select it with G17 first."));
        return false;
    }
    if (in.m_comp.active()) {
        error(code::kSpline, column,
              cat(name, " cannot be used with cutter radius compensation; turn it off with G40 "
                        "first."));
        return false;
    }
    if (b.words & kSplineOtherAxes) {
        for (char l : {'Z', 'A', 'B', 'C'})
            if (b.has(l)) {
                error(code::kSpline, b.columnOf(l),
                      cat(name, " moves X and Y only: a spline cannot move ", std::string(1, l),
                          " (LinuxCNC refuses it too)."));
                break;
            }
        return false;
    }
    if (!(b.words & kSplineXyWords)) {
        error(code::kMissingAxis, column,
              cat(name, " needs an end point: X, Y or both (the curve would end where it "
                        "starts)."));
        return false;
    }
    return true;
}

/// Whether the start and the end are known (after an unreadable line they may not be: then
/// the curve is neither checked nor emitted, as for any move).
bool Interpreter::Splines::knownPosition()
{
    const std::uint8_t present = axisBits(b.words);
    std::uint8_t after = in.m_unknownAxes;
    if (!in.m_incremental)
        after = static_cast<std::uint8_t>((after & ~present) | (in.m_unknownOffsets & present));
    const bool known = (in.m_unknownAxes | after) == 0;
    in.m_unknownAxes = after;
    return known;
}

bool Interpreter::Splines::feed(int motion, double &value)
{
    const std::string name = gName(motion);
    if (in.m_inverseTime) {
        value = in.m_feedWord;
        if (b.has('F') && b.get('F') > 0)
            return true;
        error(code::kMissingFeed, b.has('F') ? b.columnOf('F') : column,
              b.has('F')
                  ? "An inverse time feed (G93) must be greater than 0."
                  : "In inverse time mode (G93) every " + name + " line needs its own F word.");
        return false;
    }
    value = in.m_feedMmPerMin;
    if (value > 0.0)
        return true;
    if (!in.m_feedUnknown) // an unreadable F word was reported where it was
        error(code::kMissingFeed, column,
              in.m_feedClearedByG94
                  ? name
                        + " needs a new F word: leaving inverse time mode (G94 after G93) "
                          "cleared the feed rate."
                  : name + " needs a feed rate, and none is in force.");
    return false;
}

void Interpreter::Splines::cubic()
{
    const bool hasI = b.has('I'), hasJ = b.has('J');
    if (!checkLine("G5"))
        return;
    if (hasI != hasJ) {
        error(code::kMissingWord, b.columnOf(hasI ? 'I' : 'J'),
              "G5 needs both I and J (the first control point, from the start), or neither (the "
              "curve then leaves in the direction the previous G5 ended in).");
        return;
    }
    if (!b.has('P') || !b.has('Q')) {
        error(code::kMissingWord, column,
              "G5 needs both P and Q: the second control point, from the end point.");
        return;
    }
    const Position end = in.target(b, false);
    double value = 0.0;
    const bool known = knownPosition();
    const bool ok = feed(50, value);
    // LinuxCNC keeps P and Q as written; a following G5 without I and J negates them (in the
    // units in force then).
    const double i = hasI ? b.get('I') : -in.m_spline.lastP;
    const double j = hasI ? b.get('J') : -in.m_spline.lastQ;
    in.m_spline.lastP = b.get('P');
    in.m_spline.lastQ = b.get('Q');
    if (ok && known) {
        const Eigen::Vector2d p0 = splineXyOf(in.m_position), p3 = splineXyOf(end);
        const Eigen::Vector2d p1 = p0 + in.m_unit * Eigen::Vector2d(i, j);
        const Eigen::Vector2d p2 = p3 + in.m_unit * Eigen::Vector2d(b.get('P'), b.get('Q'));
        emitCurve(splines::Nurbs::cubic(p0, p1, p2, p3), b.line, column, value, in.m_inverseTime);
    }
    in.m_position = end;
}

void Interpreter::Splines::quadratic()
{
    if (!checkLine("G5.1"))
        return;
    if (!b.has('I') || !b.has('J')) {
        error(code::kMissingWord, column,
              "G5.1 needs both I and J: the control point, from the start (LinuxCNC refuses "
              "one alone).");
        return;
    }
    const Position end = in.target(b, false);
    double value = 0.0;
    const bool known = knownPosition();
    const bool ok = feed(51, value);
    if (ok && known) {
        const Eigen::Vector2d p0 = splineXyOf(in.m_position), p2 = splineXyOf(end);
        const Eigen::Vector2d p1 = p0 + in.m_unit * Eigen::Vector2d(b.get('I'), b.get('J'));
        emitCurve(splines::Nurbs::quadratic(p0, p1, p2), b.line, column, value, in.m_inverseTime);
    }
    in.m_position = end;
}

// ---------------------------------------------------------------------------------------------
// G5.2 ... G5.3

void Interpreter::Splines::nurbsPoint(bool codeOnLine)
{
    splines::SplineState &s = in.m_spline;
    in.m_motion = 52; // the lines up to G5.3 are control points
    if (!s.open) {
        s.open = true;
        s.failed = false;
        s.openLine = b.line;
        s.openColumn = column;
        s.points.assign(1, splineXyOf(in.m_position));
        s.weights.assign(1, 1.0);
        s.order = 3;
        if (in.m_unknownAxes & 0x3)
            s.failed = true; // the start is not known (reported where it got lost)
        if (in.m_comp.active()) {
            error(code::kSpline, column,
                  "G5.2 cannot be used with cutter radius compensation; turn it off with G40 "
                  "first.");
            s.failed = true;
        } else if (in.m_inverseTime) {
            error(code::kUnsupported, column,
                  "unsupported: NURBS (G5.2) in inverse time mode (G93); use G94 for the block.");
            s.failed = true;
        } else if (!(in.m_feedMmPerMin > 0.0) && !in.m_feedUnknown) {
            error(code::kMissingFeed, column,
                  "G5.2 needs a feed rate, and none is in force (LinuxCNC refuses a NURBS at "
                  "feed 0).");
            s.failed = true;
        }
    }
    if (b.has('L')) {
        // LinuxCNC takes the highest order any line of the block gives, at least 3.
        const int order = static_cast<int>(b.get('L'));
        if (order > splines::kMaxOrder) {
            error(code::kNumberRange, b.columnOf('L'),
                  cat("The NURBS order L", std::to_string(order), " is too high: at most ",
                      std::to_string(splines::kMaxOrder), " is supported."));
            s.failed = true;
        }
        s.order = std::max(s.order, std::min(order, splines::kMaxOrder));
    }
    if (b.words & kSplineOtherAxes) {
        for (char l : {'Z', 'A', 'B', 'C'})
            if (b.has(l))
                in.m_sink.warning(code::kIgnored, b.line, b.columnOf(l),
                                  cat(std::string(1, l), formatNumber(b.get(l), 6),
                                      " was ignored: a NURBS block (G5.2) moves X and Y only "
                                      "(LinuxCNC ignores it too)."));
    }
    addPoint(codeOnLine);
}

void Interpreter::Splines::addPoint(bool codeOnLine)
{
    splines::SplineState &s = in.m_spline;
    const bool hasX = b.has('X'), hasY = b.has('Y');
    if (!hasX && !hasY) {
        // "G5.2 P2" before the first point: the weight of the start.
        if (b.has('P') && codeOnLine && s.points.size() == 1 && b.get('P') > 0.0) {
            s.weights[0] = b.get('P');
        } else if (b.has('P')) {
            error(code::kNumberRange, b.columnOf('P'),
                  b.get('P') > 0.0
                      ? "A weight P alone sets the start's weight only on the first G5.2 line."
                      : "The weight P of a NURBS control point must be greater than 0.");
            s.failed = true;
        }
        return;
    }
    if (hasX != hasY) {
        error(code::kMissingAxis, column,
              "A NURBS control point needs both X and Y (LinuxCNC refuses one alone).");
        s.failed = true;
        return;
    }
    if (!b.has('P') && !codeOnLine) {
        error(code::kMissingWord, column,
              "A NURBS control point after the G5.2 line needs its weight P (greater than 0).");
        s.failed = true;
        return;
    }
    // The manual's default weight 1 on the G5.2 line (rs274 uses the unset P there instead).
    const double weight = b.has('P') ? b.get('P') : 1.0;
    if (!(weight > 0.0)) {
        error(code::kNumberRange, b.columnOf('P'),
              cat("The weight P", formatNumber(weight, 6),
                  " of a NURBS control point must be greater than 0."));
        s.failed = true;
        return;
    }
    // G91: from the start of the block (nothing moves until G5.3).
    const Position p = in.target(b, false);
    const std::uint8_t present = axisBits(b.words & kSplineXyWords);
    if (!in.m_incremental && (in.m_unknownOffsets & present))
        s.failed = true;
    s.points.push_back(splineXyOf(p));
    s.weights.push_back(weight);
}

void Interpreter::Splines::nurbsClose()
{
    splines::SplineState &s = in.m_spline;
    in.m_motion = -1; // LinuxCNC: axis words after G5.3 need a new motion code
    if (!s.open) {
        error(code::kSpline, column,
              "G5.3 closes a NURBS block, but no G5.2 has opened one (or a G0, G1, G2 or G3 "
              "inside the block dropped it).");
        return;
    }
    s.open = false;
    const std::size_t count = s.points.size();
    if (!s.failed && count < std::size_t(s.order)) {
        error(code::kSpline, column,
              cat("A NURBS of order L = ", std::to_string(s.order), " needs at least ",
                  std::to_string(s.order), " control points, the start included; this one has ",
                  std::to_string(count), "."));
        s.failed = true;
    }
    if (!s.failed && !(in.m_feedMmPerMin > 0.0))
        s.failed = true; // the feed became unreadable or 0 inside the block (reported there)
    if (!s.failed) {
        const Eigen::Vector2d end = s.points.back();
        if (emitCurve(splines::Nurbs(s.points, s.weights, s.order), s.openLine, s.openColumn,
                      in.m_feedMmPerMin, false)) {
            in.m_position[0] = end.x();
            in.m_position[1] = end.y();
        }
    }
    s.points.clear();
    s.weights.clear();
    if (b.words & kAxisWords)
        error(code::kSpline,
              b.columnOf(b.has('X')   ? 'X'
                         : b.has('Y') ? 'Y'
                                      : 'Z'),
              "G5.3 takes no axis words: put the control points on the lines before it.");
}

// ---------------------------------------------------------------------------------------------
// The arcs

bool Interpreter::Splines::emitCurve(const splines::Nurbs &curve, std::uint32_t line,
                                     std::uint32_t atColumn, double feedValue, bool inverseTime)
{
    const splines::Approximation fit = splines::approximate(curve);
    if (!fit.complete) {
        error(code::kSpline, atColumn,
              cat("The spline cannot be followed within ", formatNumber(splines::kToleranceMm, 6),
                  " mm in fewer than ", std::to_string(splines::pieceLimit(curve)),
                  " arcs; split it into shorter curves."));
        return false;
    }
    double value = feedValue;
    if (inverseTime) {
        // G93: the whole curve takes 1/F minutes, so its arcs move at F times its length.
        double length = 0.0;
        Eigen::Vector2d from = curve.start();
        for (const splines::Piece &piece : fit.pieces) {
            length += splines::pieceLength(from, piece);
            from = piece.end;
        }
        value = feedValue * std::max(length, 1e-9);
    }
    Program &program = in.m_program;
    SplineRun run;
    run.firstCommand = static_cast<std::uint32_t>(program.commands.size());
    run.commandCount = static_cast<std::uint32_t>(fit.pieces.size());
    run.controlPoints = static_cast<std::uint32_t>(curve.points().size());
    run.inverseTime = inverseTime;
    Position pos = in.m_position;
    for (const splines::Piece &piece : fit.pieces) {
        pos[0] = piece.end.x();
        pos[1] = piece.end.y();
        Command &c = in.emit(CommandKind::Motion, line, atColumn);
        c.end = pos;
        c.value = value;
        c.plane = Plane::XY;
        c.motion = piece.turn == 0  ? MotionKind::Linear
                   : piece.turn > 0 ? MotionKind::ArcCCW
                                    : MotionKind::ArcCW;
        if (piece.turn != 0) {
            c.aux = static_cast<std::uint32_t>(program.arcs.size());
            growGently(program.arcs);
            program.arcs.push_back(
                {Eigen::Vector3d(piece.centre.x(), piece.centre.y(), pos[2]), 0});
        }
    }
    program.splines.push_back(run);
    return true;
}

} // namespace hexamill::gcode
