// Cutter radius compensation: the plane geometry (offsets, corners, crossings) and the
// Interpreter's state machine that holds each move back until the next one tells its corner.
// The behaviour is LinuxCNC 2.9's, learnt from `rs274 -g` (see cutter_comp.h).

#include "gcode/cutter_comp.h"

#include "gcode/interpreter.h"
#include "gcode/interpreter_internal.h"

#include <algorithm>

namespace hexamill::gcode {

namespace comp {

namespace {

constexpr double kTwoPi = 2.0 * kPi;
/// Below this a length [mm] or a cross product of unit vectors is zero.
constexpr double kCompEpsilon = 1e-9;

} // namespace

Vec2 unit(Vec2 a)
{
    const double n = norm(a);
    return n > 0.0 ? Vec2{a.x / n, a.y / n} : Vec2{};
}

Vec2 Element::startTangent() const
{
    if (!arc)
        return unit(end - start);
    const Vec2 r = unit(start - centre);
    return ccw ? leftOf(r) : Vec2{r.y, -r.x};
}

Vec2 Element::endTangent() const
{
    if (!arc)
        return unit(end - start);
    const Vec2 r = unit(end - centre);
    return ccw ? leftOf(r) : Vec2{r.y, -r.x};
}

bool offsetElement(const Element &e, int side, double radius, Element &out)
{
    out = e;
    if (!e.arc) {
        const Vec2 n = (side * radius) * leftOf(unit(e.end - e.start));
        out.start = e.start + n;
        out.end = e.end + n;
        return true;
    }
    // The left of a counterclockwise arc is its centre's side.
    const double grown = e.radius - (e.ccw ? side : -side) * radius;
    if (!(grown > kCompEpsilon))
        return false;
    out.radius = grown;
    out.start = e.centre + (grown / e.radius) * (e.start - e.centre);
    out.end = e.centre + (grown / e.radius) * (e.end - e.centre);
    return true;
}

Corner classifyCorner(Vec2 before, Vec2 after, int side)
{
    const double turn = std::atan2(cross(before, after), dot(before, after));
    // Turning towards the tool's side is an inside corner (any turn at all); a reversal is
    // an outside one.
    if (side * turn > kCompEpsilon && std::abs(turn) < kPi - kCompEpsilon)
        return Corner::Inside;
    if (std::abs(turn) >= kMinCornerArcTurn)
        return Corner::Outside;
    return Corner::Tangent;
}

namespace {

int crossLineCircle(Vec2 p, Vec2 dir, Vec2 centre, double radius, Vec2 out[2])
{
    // p + t dir on the circle: t^2 + 2 b t + c = 0 with dir a unit vector.
    const Vec2 d = p - centre;
    const double b = dot(d, dir);
    const double c = dot(d, d) - radius * radius;
    double disc = b * b - c;
    if (disc < -kCompEpsilon * std::max(1.0, radius * radius))
        return 0;
    disc = std::sqrt(std::max(0.0, disc));
    out[0] = p + (-b - disc) * dir;
    out[1] = p + (-b + disc) * dir;
    return disc > 0.0 ? 2 : 1;
}

int crossCircles(Vec2 c0, double r0, Vec2 c1, double r1, Vec2 out[2])
{
    const Vec2 d = c1 - c0;
    const double dist = norm(d);
    if (dist < kCompEpsilon || dist > r0 + r1 + kCompEpsilon
        || dist < std::abs(r0 - r1) - kCompEpsilon)
        return 0;
    const double along = (dist * dist + r0 * r0 - r1 * r1) / (2.0 * dist);
    const double h = std::sqrt(std::max(0.0, r0 * r0 - along * along));
    const Vec2 u = (1.0 / dist) * d;
    const Vec2 m = c0 + along * u;
    out[0] = m + h * leftOf(u);
    out[1] = m - h * leftOf(u);
    return h > 0.0 ? 2 : 1;
}

} // namespace

int intersect(const Element &a, const Element &b, Vec2 out[2])
{
    if (!a.arc && !b.arc) {
        const Vec2 da = unit(a.end - a.start), db = unit(b.end - b.start);
        const double den = cross(da, db);
        if (std::abs(den) < kCompEpsilon)
            return 0;
        const double t = cross(b.start - a.start, db) / den;
        out[0] = a.start + t * da;
        return 1;
    }
    if (!a.arc)
        return crossLineCircle(a.start, unit(a.end - a.start), b.centre, b.radius, out);
    if (!b.arc)
        return crossLineCircle(b.start, unit(b.end - b.start), a.centre, a.radius, out);
    return crossCircles(a.centre, a.radius, b.centre, b.radius, out);
}

double sweep(Vec2 centre, Vec2 from, Vec2 to, bool ccw)
{
    const Vec2 f = from - centre, t = to - centre;
    double angle = std::atan2(cross(f, t), dot(f, t)); // (-pi, pi], counterclockwise
    if (!ccw)
        angle = -angle;
    if (angle < 0.0)
        angle += kTwoPi;
    return angle >= kTwoPi ? 0.0 : angle;
}

namespace {

/// How far back along `a` from `aEnd` the point `p` is (a length for a line, an angle for an
/// arc); slightly forward counts as zero.
double backAlong(const Element &a, Vec2 aEnd, Vec2 p)
{
    if (!a.arc)
        return dot(aEnd - p, unit(a.end - a.start));
    double back = sweep(a.centre, p, aEnd, a.ccw);
    if (back > kTwoPi - 1e-9)
        back = 0.0;
    return back;
}

} // namespace

bool insideCornerPoint(const Element &a, const Element &b, Vec2 &point)
{
    Vec2 crossings[2];
    const int n = intersect(a, b, crossings);
    if (n == 0)
        return false;
    point = crossings[0];
    if (n == 2) {
        const double b0 = backAlong(a, a.end, crossings[0]);
        const double b1 = backAlong(a, a.end, crossings[1]);
        // The nearest one behind the end; for a line ahead of it only when both are.
        const bool pick1 = (b0 < -kCompEpsilon) != (b1 < -kCompEpsilon)
                               ? b1 >= -kCompEpsilon
                               : std::abs(b1) < std::abs(b0);
        if (pick1)
            point = crossings[1];
    }
    return true;
}

bool entryArcCentre(Vec2 start, Vec2 end, Vec2 programmedCentre, Vec2 &centre, double &radius)
{
    // centre = end + t u with |centre - start| = t: |end - start|^2 + 2 t (end - start).u = 0.
    const Vec2 u = unit(programmedCentre - end);
    const Vec2 d = end - start;
    const double den = 2.0 * dot(d, u);
    if (std::abs(den) < kCompEpsilon)
        return false;
    const double t = -dot(d, d) / den;
    if (!(t > kCompEpsilon))
        return false;
    centre = end + t * u;
    radius = t;
    return true;
}

bool reversed(const Element &offsetMove, Vec2 programmedDirection, double programmedSweep)
{
    if (!offsetMove.arc)
        return dot(offsetMove.end - offsetMove.start, programmedDirection) < -kCompEpsilon;
    if (programmedSweep <= 0.0)
        return false;
    const double now = sweep(offsetMove.centre, offsetMove.start, offsetMove.end, offsetMove.ccw);
    return now > programmedSweep + 1e-9;
}

} // namespace comp

} // namespace hexamill::gcode

// ---------------------------------------------------------------------------------------------
// The Interpreter's side: G40/G41/G42, the codes refused while compensation is on, the moves.

namespace hexamill::gcode {

using namespace interp;
using comp::Element;
using comp::Vec2;

namespace {

constexpr const char *kGougeMessage
    = "Cutter compensation would gouge the part here: with this tool radius the corners of the "
      "move before this one leave it running backwards (LinuxCNC: \"Straight feed in concave "
      "corner cannot be reached by the tool without gouging\"). Use a smaller tool or a "
      "longer move.";

// The plane's coordinates: (X, Y) in G17; (Z, X) in G18, the order LinuxCNC's canon gives the
// XZ plane, in which its normal is +Y and G2 is clockwise, as in G17 seen from +Z.
Vec2 planeOf(const Position &p, Plane plane)
{
    return plane == Plane::ZX ? Vec2{p[2], p[0]} : Vec2{p[0], p[1]};
}

void setPlane(Position &p, Vec2 v, Plane plane)
{
    if (plane == Plane::ZX)
        p[2] = v.x, p[0] = v.y;
    else
        p[0] = v.x, p[1] = v.y;
}

Vec2 centreInPlane(const ArcData &arc, Plane plane)
{
    return plane == Plane::ZX ? Vec2{arc.centre.z(), arc.centre.x()}
                              : Vec2{arc.centre.x(), arc.centre.y()};
}

/// An arc centre at `c` in the plane, at `normal` along the plane's normal (Z or Y).
Eigen::Vector3d centreAt(Vec2 c, double normal, Plane plane)
{
    return plane == Plane::ZX ? Eigen::Vector3d{c.y, normal, c.x}
                              : Eigen::Vector3d{c.x, c.y, normal};
}

/// Keeps the move as programmed (Program::programmedPath).
void recordProgrammed(Program &program, std::uint32_t line, int motion, const Position &start,
                      const Position &end, const ArcData &arc)
{
    ProgrammedMove &move = program.programmedPath.emplace_back();
    move.start = start;
    move.end = end;
    if (motion == 20 || motion == 30)
        move.centre = arc.centre;
    move.line = line;
    move.motion = motion == 0    ? MotionKind::Rapid
                  : motion == 10 ? MotionKind::Linear
                  : motion == 20 ? MotionKind::ArcCW
                                 : MotionKind::ArcCCW;
}

} // namespace

bool Interpreter::compAllows(const Block &b, const Decoded &d)
{
    if (!m_comp.active())
        return true;
    // LinuxCNC refuses, while compensation is on, what would move the frame or the tool under
    // the held-back move.
    const auto refuse = [&](const Slot &slot, const char *what) {
        m_sink.error(code::kCutterComp, b.line, b.column(slot.offset),
                     cat("Cannot ", what, " while cutter radius compensation is on (",
                         gName(m_comp.code), "); turn it off with G40 first."));
        return false;
    };
    const Slot &tool = d.m(MGroup::Tool);
    if (tool.action() == Action::ToolChange)
        return refuse(tool, "change tools (M6)");
    const Slot &plane = d.g(Group::Plane);
    if (plane.code >= 0
        && (plane.action() != Action::Plane || m_otherPlane
            || static_cast<Plane>(plane.info->param) != m_plane)) {
        // The refused line still selects its plane (what the program meant), where the
        // offsets of the plane before mean nothing: no path until G40.
        compLose();
        return refuse(plane, cat("change the plane (", gName(plane.code), ")").c_str());
    }
    const Slot &nonModal = d.g(Group::NonModal);
    switch (nonModal.action()) {
    case Action::Home:
        return refuse(nonModal, cat("use ", gName(nonModal.code)).c_str());
    case Action::MachineCoords:
        return refuse(nonModal, "use machine coordinates (G53)");
    case Action::SetCoordSystem:
        return refuse(nonModal, "change a coordinate system (G10)");
    case Action::LocalOffset:
    case Action::AxisOffset:
    case Action::ResetAxisOffset:
    case Action::SuspendAxisOffset:
    case Action::RestoreAxisOffset:
        return refuse(nonModal,
                      cat("change the axis offsets (", gName(nonModal.code), ")").c_str());
    default:
        break;
    }
    const Slot &system = d.g(Group::CoordSystem);
    if (system.code >= 0)
        return refuse(system,
                      cat("change the coordinate system (", gName(system.code), ")").c_str());
    const Slot &length = d.g(Group::ToolLength);
    if (length.code >= 0)
        return refuse(length,
                      cat("change the tool length offset (", gName(length.code), ")").c_str());
    return compAllowsMotion(b, d);
}

bool Interpreter::compAllowsMotion(const Block &b, const Decoded &d)
{
    // LinuxCNC refuses canned cycles, splines and probing with compensation on. (They are
    // named by their codes, whichever Action runs them; the modal motion counts for a line of
    // axis words only.)
    const Slot &slot = d.g(Group::Motion);
    const bool axesOnly = slot.code < 0 && (b.words & kAxisWords) && !d.axesOwned();
    const int motion = slot.code >= 0 ? slot.code : axesOnly ? m_motion : -1;
    const char *what = motion >= 730 && motion <= 890 && motion != 800 ? "run a canned cycle"
                       : motion >= 50 && motion <= 53                  ? "run a spline"
                       : motion >= 382 && motion <= 385                ? "probe"
                                                                       : nullptr;
    if (!what)
        return true;
    m_sink.error(code::kCutterComp, b.line,
                 slot.code >= 0 ? b.column(slot.offset) : b.column(firstAxisOffset(b)),
                 cat("Cannot ", what, " (", gName(motion),
                     ") while cutter radius compensation is on (", gName(m_comp.code),
                     "); turn it off with G40 first."));
    return false;
}

void Interpreter::compOff()
{
    m_comp.exiting = m_comp.active() && m_comp.entered && !m_comp.lost;
    m_comp.side = 0;
    m_comp.code = 400;
    m_comp.entered = false;
    m_comp.lost = false;
    m_comp.pending = false;
}

void Interpreter::compCodes(const Block &b, const Decoded &d)
{
    const Slot &slot = d.g(Group::CutterComp);
    if (slot.action() != Action::CompensationOn)
        return; // G40 ran with the modal codes
    compTurnOn(b, slot.code, b.column(slot.offset), true);
}

void Interpreter::compTurnOn(const Block &b, int code, std::uint32_t column, bool lineWords)
{
    // lineWords false: M72 restoring G41/G42, which LinuxCNC runs as a bare "G41" ("G42"):
    // the radius of the tool in the spindle, whatever D the line has.
    const bool dynamic = code % 10 != 0;
    const std::string name = gName(code);
    if (m_comp.active()) {
        m_sink.error(code::kCutterComp, b.line, column,
                     cat("Cannot turn cutter radius compensation on (", name, ") while it is on (",
                         gName(m_comp.code), "); turn it off with G40 first."));
        compLose();
        return;
    }
    if (m_otherPlane || m_plane == Plane::YZ) {
        m_sink.error(code::kCutterComp, b.line, column,
                     cat("Cutter radius compensation (", name,
                         ") works only in the XY plane (G17) or the XZ plane (G18), as in "
                         "LinuxCNC."));
        compLose();
        return;
    }
    if (m_plane == Plane::ZX && rotated()) {
        // HexaMill offsets in machine coordinates: a rotation about Z keeps the XY plane but
        // tilts the program's XZ plane against the machine's.
        m_sink.error(code::kUnsupported, b.line, column,
                     cat("unsupported: cutter radius compensation in the XZ plane (G18, ", name,
                         ") in a coordinate system rotated with G10 L2 R"));
        compLose();
        return;
    }
    double diameter = 0.0;
    const bool hasD = lineWords && b.has('D');
    if (dynamic) {
        if (!hasD) {
            m_sink.error(code::kMissingWord, b.line, column,
                         cat(name, " needs a D word with the tool diameter."));
            compLose();
            return;
        }
        if (lineWords && b.has('L') && m_plane != Plane::ZX) {
            m_sink.error(code::kCutterComp, b.line, b.columnOf('L'),
                         cat(name, " takes an L word (lathe tool orientation) only in the XZ "
                                   "plane (G18)."));
            compLose();
            return;
        }
        if (lineWords && b.has('L') && b.get('L') != 0 && b.get('L') != 9) {
            // rs274 -g: orientations 1 ... 8 move the controlled point of a lathe tool.
            m_sink.error(code::kUnsupported, b.line, b.columnOf('L'),
                         cat("unsupported: lathe tool orientation L", formatNumber(b.get('L'), 0),
                             " (", name, "); HexaMill's tools are end mills (L0 or L9)"));
            compLose();
            return;
        }
        diameter = b.get('D') * m_unit;
    } else {
        int tool = m_currentTool;
        if (hasD) {
            const double v = b.get('D');
            if (v < 0 || !isWhole(v)) {
                m_sink.error(code::kNumberRange, b.line, b.columnOf('D'),
                             cat(name, " D", formatNumber(v, 6),
                                 ": D is a tool number, a whole number of at least 0."));
                compLose();
                return;
            }
            if (v != 0)
                tool = static_cast<int>(v);
        }
        if (tool != 0) {
            const auto it = m_options.tools.find(tool);
            if (it == m_options.tools.end()) {
                m_sink.error(code::kCutterComp, b.line, hasD ? b.columnOf('D') : column,
                             cat("Tool ", std::to_string(tool), " is not in the tool table, so ")
                                 + "its diameter for cutter radius compensation is not known.");
                compLose();
                return;
            }
            diameter = it->second.diameterMm;
        }
    }
    // LinuxCNC: a negative diameter puts the tool on the other side.
    const int side = code / 10 == 41 ? comp::kLeft : comp::kRight;
    m_comp.side = diameter < 0 ? -side : side;
    m_comp.radius = std::abs(diameter) / 2.0;
    m_comp.code = code;
    m_comp.entered = false;
    m_comp.exiting = false;
    m_comp.lost = false;
    m_comp.pending = false;
}

void Interpreter::compLose()
{
    if (!m_comp.active())
        m_comp.side = comp::kLeft, m_comp.code = 410;
    m_comp.lost = true;
    m_comp.pending = false;
}

void Interpreter::compMove(const Block &b, int motion, const Position &end, std::uint32_t column,
                           double value, std::uint8_t flags, const ArcData &arc)
{
    const bool isArc = motion == 20 || motion == 30;
    const Vec2 p0 = planeOf(m_position, m_plane), p1 = planeOf(end, m_plane);
    const bool inPlane = isArc || p0.x != p1.x || p0.y != p1.y;
    if (!m_comp.active()) { // the move after G40 (any move: a Z move also goes to the
                            // programmed point)
        m_comp.exiting = false;
        if (isArc) {
            m_sink.error(code::kCutterComp, b.line, column,
                         "The move after turning cutter radius compensation off (G40) must be "
                         "straight, not an arc: it leaves the offset path for the programmed "
                         "point.");
            return;
        }
        emitMotion(b.line, column, motion, end, value, flags, &arc);
        return;
    }
    if (m_comp.lost)
        return;
    if (!inPlane && !m_comp.entered) {
        // LinuxCNC takes it for the entry move, of length 0 in the plane.
        m_sink.error(code::kCutterComp, b.line, column,
                     cat("The first move after turning cutter radius compensation on must move "
                         "in the ",
                         m_plane == Plane::ZX ? "XZ" : "XY",
                         " plane, further than the tool radius (the entry move); this one moves "
                         "only along other axes."));
        compLose();
        return;
    }
    if (!inPlane) {
        // Z (or A B C) only: at the offset point so far; moved with it by an inside corner.
        Position out = end;
        if (m_comp.pending)
            setPlane(out, m_comp.end, m_plane);
        emitMotion(b.line, column, motion, out, value, flags, &arc);
        recordProgrammed(m_program, b.line, motion, m_position, end, arc);
        return;
    }
    Element programmed;
    programmed.arc = isArc;
    programmed.start = p0;
    programmed.end = p1;
    if (isArc) {
        programmed.centre = centreInPlane(arc, m_plane);
        programmed.radius = comp::norm(p0 - programmed.centre);
        programmed.ccw = motion == 30;
    }
    Element offset;
    if (!comp::offsetElement(programmed, m_comp.side, m_comp.radius, offset)) {
        m_sink.error(code::kCutterComp, b.line, column,
                     cat("The tool radius (", formatNumber(m_comp.radius / m_unit), " ", unitName(),
                         ") is not less than the radius of this arc (",
                         formatNumber(programmed.radius / m_unit))
                         + " " + unitName() + "), on the side the tool runs.");
        compLose();
        return;
    }
    if (!m_comp.entered)
        compEntry(b, motion, end, column, value, flags, arc, programmed, offset);
    else
        compCorner(b, motion, end, column, value, flags, arc, programmed, offset);
    if (!m_comp.lost)
        recordProgrammed(m_program, b.line, motion, m_position, end, arc);
}

void Interpreter::compEntry(const Block &b, int motion, const Position &end, std::uint32_t column,
                            double value, std::uint8_t flags, const ArcData &arc,
                            const comp::Element &programmed, const comp::Element &offset)
{
    Position out = end;
    ArcData entryArc = arc;
    Element carrier = offset;
    if (!programmed.arc) {
        const double length = comp::norm(programmed.end - programmed.start);
        if (!(length > m_comp.radius)) {
            m_sink.error(code::kCutterComp, b.line, column,
                         cat("The cutter compensation entry move (", formatNumber(length / m_unit),
                             " ", unitName(), ") is not longer than the tool radius (",
                             formatNumber(m_comp.radius / m_unit))
                             + " " + unitName() + ").");
            compLose();
            return;
        }
    } else {
        // The arc starts where the tool is and ends on the offset arc, leaving it along it.
        Vec2 centre;
        double radius = 0.0;
        if (!comp::entryArcCentre(programmed.start, offset.end, programmed.centre, centre,
                                  radius)) {
            m_sink.error(code::kCutterComp, b.line, column,
                         "No cutter compensation entry arc reaches the offset path from here; "
                         "enter with a straight move.");
            compLose();
            return;
        }
        entryArc.centre
            = centreAt(centre, m_plane == Plane::ZX ? arc.centre.y() : arc.centre.z(), m_plane);
        carrier.centre = centre;
        carrier.radius = radius;
    }
    setPlane(out, offset.end, m_plane);
    m_comp.pendingIndex = m_program.commands.size();
    emitMotion(b.line, column, motion, out, value, flags, &entryArc);
    m_comp.entered = true;
    m_comp.pending = true;
    m_comp.start = programmed.start;
    m_comp.end = offset.end;
    carrier.start = programmed.arc ? programmed.start : offset.start;
    m_comp.carrier = carrier;
    m_comp.direction = programmed.endTangent();
    m_comp.sweep = programmed.arc && arc.extraTurns == 0
                       ? comp::sweep(carrier.centre, programmed.start, offset.end, carrier.ccw)
                       : 0.0;
}

void Interpreter::compCorner(const Block &b, int motion, const Position &end, std::uint32_t column,
                             double value, std::uint8_t flags, const ArcData &arc,
                             const comp::Element &programmed, const comp::Element &offset)
{
    const Vec2 after = programmed.startTangent();
    comp::Corner corner = comp::classifyCorner(m_comp.direction, after, m_comp.side);
    Element cut = m_comp.carrier;
    cut.end = m_comp.end;
    Vec2 point;
    // A path that doubles back on an arc: LinuxCNC cuts the corner where the offsets cross
    // (two lines never do, and get the arc around).
    if (corner == comp::Corner::Outside && (cut.arc || offset.arc)
        && std::abs(comp::cross(m_comp.direction, after)) < 1e-9
        && comp::dot(m_comp.direction, after) < 0.0 && comp::insideCornerPoint(cut, offset, point))
        corner = comp::Corner::Inside;
    if (corner == comp::Corner::Outside && comp::norm(offset.start - m_comp.end) < 1e-9)
        corner = comp::Corner::Tangent; // a tool of radius 0: no arc around the corner
    Vec2 start = m_comp.end;
    if (corner == comp::Corner::Inside) {
        if (!comp::insideCornerPoint(cut, offset, point)) {
            m_sink.error(code::kCutterComp, b.line, column, kGougeMessage);
            compLose();
            return;
        }
        m_comp.end = point;
        start = point;
    } else if (corner == comp::Corner::Outside) {
        start = offset.start;
    }
    Element held = m_comp.carrier;
    held.start = m_comp.start;
    held.end = m_comp.end;
    if (comp::reversed(held, m_comp.direction, m_comp.sweep)) {
        m_sink.error(code::kCutterComp, b.line, column, kGougeMessage);
        compLose();
        return;
    }
    // The held-back move (and the Z moves after it) end where the corner says.
    auto &commands = m_program.commands;
    for (std::size_t i = m_comp.pendingIndex; i < commands.size(); ++i) {
        if (commands[i].isMotion())
            setPlane(commands[i].end, m_comp.end, m_plane);
    }
    Position here = commands.empty() ? m_program.start : commands.back().end;
    for (std::size_t i = commands.size(); i-- > m_comp.pendingIndex;) {
        if (commands[i].isMotion()) {
            here = commands[i].end;
            break;
        }
    }
    if (corner == comp::Corner::Outside) {
        // Around the programmed corner at the tool radius (a rapid goes straight).
        Position to = here;
        setPlane(to, start, m_plane);
        ArcData around;
        around.centre = centreAt(programmed.start, here[m_plane == Plane::ZX ? 1 : 2], m_plane);
        const int kind = motion == 0 ? 0 : m_comp.side == comp::kLeft ? 20 : 30;
        emitMotion(b.line, column, kind, to, value, flags, &around);
    }
    Position out = end;
    setPlane(out, offset.end, m_plane);
    m_comp.pendingIndex = commands.size();
    emitMotion(b.line, column, motion, out, value, flags, &arc);
    m_comp.start = start;
    m_comp.end = offset.end;
    m_comp.carrier = offset;
    m_comp.direction = programmed.endTangent();
    m_comp.sweep = programmed.arc && arc.extraTurns == 0
                       ? comp::sweep(offset.centre, offset.start, offset.end, offset.ccw)
                       : 0.0;
}

} // namespace hexamill::gcode

namespace hexamill::gcode {

Command &Interpreter::placeMessage()
{
    // LinuxCNC shows a message at once, before the move it still holds back (unless a run of
    // another source file began after that move: the runs index the commands).
    auto &commands = m_program.commands;
    const std::size_t at = m_comp.pendingIndex;
    if (!m_program.runs.empty() && m_program.runs.back().firstCommand > at)
        return commands.back();
    std::rotate(commands.begin() + static_cast<std::ptrdiff_t>(at), commands.end() - 1,
                commands.end());
    if (m_options.recordFrames)
        std::rotate(m_program.frames.begin() + static_cast<std::ptrdiff_t>(at),
                    m_program.frames.end() - 1, m_program.frames.end());
    ++m_comp.pendingIndex;
    return commands[at];
}

} // namespace hexamill::gcode
