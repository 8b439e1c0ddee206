// Frames the program changes: the tool table (G10 L1, L10, L11), the additional tool length
// offset (G43.2) and the XY rotation of a coordinate system (G10 L2 R), with LinuxCNC 2.9's
// rules (measured with rs274 -g). HexaMill's tool offset is the length along the tool axis (Z)
// only, as in its tool table file: other axes are refused unless they are zero.
//
// Rotation: machine = origin + R(rotation) * (program + G52/G92 offset) in X and Y (the offset
// is applied before the rotation, as the manual says). Moves, arc centres, G28/G30 intermediate
// points, G92, G10 L20 and the position parameters all go through it.

#include "gcode/interpreter.h"
#include "gcode/interpreter_internal.h"

#include <cmath>

namespace hexamill::gcode {

using namespace interp;

namespace {

/// The first axis word other than Z that G10 L1/L10/L11 or G43.2 cannot apply: for L1 a
/// non-zero one (a zero offset changes nothing), for L10/L11 any (they compute a value).
char frameOtherAxis(const Block &b, bool anyValue)
{
    for (char l : {'X', 'Y', 'A', 'B', 'C'})
        if (b.has(l) && (anyValue || b.get(l) != 0.0))
            return l;
    return 0;
}

} // namespace

void Interpreter::setToolEntry(const Block &b, int l, std::uint32_t column)
{
    const std::string name = cat("G10 L", std::to_string(l));
    if (l == 0) {
        // G10 L0 reloads the tool table file. LinuxCNC's G10 L1 has rewritten that file, so
        // the reloaded table is the one the program made: nothing changes here.
        if (m_currentTool != 0)
            m_sink.error(code::kToolTable, b.line, column,
                         cat("G10 L0 reloads the tool table only with no tool in the spindle; "
                             "tool ",
                             std::to_string(m_currentTool), " is loaded (unload it with T0 M6)."));
        return;
    }
    if (m_comp.active()) {
        m_sink.error(code::kModalConflict, b.line, column,
                     name
                         + " cannot change the tool table while cutter radius compensation is "
                           "on (G41/G42); turn it off with G40 first.");
        return;
    }
    if (!b.has('P')) {
        m_sink.error(code::kMissingWord, b.line, column,
                     name + " needs a P word with the number of the tool to change.");
        return;
    }
    const double p = b.get('P');
    if (p < 1 || !isWhole(p)) {
        m_sink.error(code::kNumberRange, b.line, b.columnOf('P'),
                     cat(name, " P", formatNumber(p, 6))
                         + ": the tool number must be a whole number of at least 1.");
        return;
    }
    const int tool = static_cast<int>(p);
    const auto it = m_tools.find(tool);
    if (it == m_tools.end()) {
        m_sink.error(code::kToolTable, b.line, b.columnOf('P'),
                     cat("Tool ", std::to_string(tool), " is not in the tool table: ", name)
                         + " changes only tools the table has (LinuxCNC refuses it too).");
        return;
    }
    if (const char other = frameOtherAxis(b, l != 1)) {
        m_sink.error(code::kUnsupported, b.line, b.columnOf(other),
                     cat("unsupported: tool offsets other than the length along Z (", name, " ",
                         std::string(1, other), ")"));
        return;
    }
    for (char lathe : {'I', 'J', 'Q'})
        if (b.has(lathe))
            m_sink.warning(code::kIgnored, b.line, b.columnOf(lathe),
                           cat(std::string(1, lathe), formatNumber(b.get(lathe), 6))
                               + " (a lathe tool's angle or orientation) was ignored: HexaMill's "
                                 "tools have a length and a diameter only.");
    ToolEntry &entry = it->second;
    if (b.has('Z')) {
        const double z = b.get('Z') * m_unit;
        if (l == 1) {
            entry.lengthMm = z;
        } else {
            // The length that makes the current point read Z after G43 with this tool: the
            // spindle's point is the tool tip plus the length in effect, seen from the current
            // frame (L10) or from G59.3 without G52/G92 (L11).
            const double origin
                = l == 10 ? m_workOffsets[static_cast<std::size_t>(m_coordSystem)][2] + m_g92[2]
                          : m_workOffsets[8][2];
            entry.lengthMm = m_position[2] + m_toolLengthMm - origin - z;
        }
    }
    if (b.has('R'))
        entry.diameterMm = 2.0 * b.get('R') * m_unit;
}

void Interpreter::addToolLength(const Block &b, std::uint32_t column)
{
    const bool hasAxis = (b.words & kAxisWords) != 0;
    if (hasAxis && b.has('H')) {
        m_sink.error(code::kModalConflict, b.line, b.columnOf('H'),
                     "G43.2 takes either H (add that tool's length) or axis words, not both.");
        return;
    }
    if (hasAxis) {
        // The manual of 2.9 describes axis words here, its interpreter refuses them (it looks
        // up tool -1): a program with them would not run on the machine.
        m_sink.error(code::kUnsupported, b.line, b.column(firstAxisOffset(b)),
                     "unsupported: G43.2 with axis words (LinuxCNC 2.9 refuses them too); add a "
                     "tool's length with G43.2 H, or set the whole length with G43.1 Z");
        return;
    }
    if (!b.has('H')) {
        m_sink.error(code::kMissingWord, b.line, column,
                     "G43.2 needs an H word with the tool whose length is added.");
        return;
    }
    // H0 adds the length of the tool in the spindle (rs274 -g), as for G43.
    const int h = static_cast<int>(b.get('H'));
    const int tool = h != 0 ? h : m_currentTool;
    emitToolOffset(m_currentTool, m_toolLengthMm + toolLength(tool, b.line, b.columnOf('H')),
                   b.line, column);
}

namespace {

/// (x, y) turned by `deg` counter-clockwise about Z.
void turnXY(double deg, double &x, double &y)
{
    const double r = deg * kPi / 180.0;
    const double c = std::cos(r), s = std::sin(r);
    const double nx = c * x - s * y;
    y = s * x + c * y;
    x = nx;
}

} // namespace

Position Interpreter::framePoint(const Position &machine, int system) const
{
    const auto sys = static_cast<std::size_t>(system);
    const Position &origin = m_workOffsets[sys];
    Position p;
    for (std::size_t k = 0; k < 6; ++k)
        p[k] = machine[k] - origin[k];
    if (m_rotationDeg[sys] != 0.0)
        turnXY(-m_rotationDeg[sys], p[0], p[1]);
    return p;
}

Position Interpreter::programOf(const Position &machine) const
{
    Position p = framePoint(machine, m_coordSystem);
    for (std::size_t k = 0; k < 6; ++k)
        p[k] -= m_g92[k];
    return p;
}

Position Interpreter::machineOf(const Position &program) const
{
    const auto sys = static_cast<std::size_t>(m_coordSystem);
    Position m;
    for (std::size_t k = 0; k < 6; ++k)
        m[k] = program[k] + m_g92[k];
    if (m_rotationDeg[sys] != 0.0)
        turnXY(m_rotationDeg[sys], m[0], m[1]);
    for (std::size_t k = 0; k < 6; ++k)
        m[k] += m_workOffsets[sys][k];
    return m;
}

Position Interpreter::rotatedTarget(const Block &b) const
{
    // The words are program coordinates of the rotated frame (G91: steps along its axes).
    Position p = programOf(m_position);
    for (int i = 0; i < 6; ++i) {
        const char letter = kAxisLetters[i];
        if (!b.has(letter))
            continue;
        const auto k = static_cast<std::size_t>(i);
        const double v = b.get(letter) * (i < 3 ? m_unit : 1.0);
        p[k] = m_incremental ? p[k] + v : v;
    }
    return machineOf(p);
}

void Interpreter::rotateOffset(double &dx, double &dy) const
{
    turnXY(m_rotationDeg[static_cast<std::size_t>(m_coordSystem)], dx, dy);
}

void Interpreter::setOriginRotated(const Block &b, std::size_t system)
{
    // G10 L20 in a rotated system: the origin that makes the current point read the given X
    // and Y (an axis not given keeps its reading), with the rotation in between.
    const int sys = static_cast<int>(system);
    Position p = framePoint(m_position, sys);
    double x = b.has('X') ? b.get('X') * m_unit + m_g92[0] : p[0];
    double y = b.has('Y') ? b.get('Y') * m_unit + m_g92[1] : p[1];
    turnXY(m_rotationDeg[system], x, y);
    m_workOffsets[system][0] = m_position[0] - x;
    m_workOffsets[system][1] = m_position[1] - y;
    if (m_unknownAxes & 0x03)
        m_unknownOffsets |= 0x03;
}

void Interpreter::polarToXY(Block &b)
{
    // "@r ^a": X and Y at distance r and angle a (degrees, CCW from +X) from the program's XY
    // zero; a word not given keeps the current one. In G91 both add to the current distance
    // and angle (LinuxCNC's manual, "Polar Coordinates"; errors measured with rs274 -g).
    const bool hasR = b.polar & 1u, hasA = b.polar & 2u;
    const std::uint32_t offset = hasR ? b.polarOffset[0] : b.polarOffset[1];
    const auto refuse = [&](std::string_view why) {
        m_sink.error(code::kModalConflict, b.line, b.column(offset), std::string(why));
        b.error = true;
    };
    if (b.has('X') || b.has('Y')) {
        refuse("Polar coordinates (@, ^) and X or Y words cannot be on the same line.");
        return;
    }
    if (m_plane != Plane::XY || m_otherPlane) {
        // (The plane in force before the line counts: LinuxCNC checks it first.)
        refuse("Polar coordinates (@, ^) work only in the XY plane (G17), and it must be "
               "selected before this line.");
        return;
    }
    if (m_unknownAxes & 0x03)
        return; // where the tool is, and so the current distance and angle, is not known
    // This runs before the line's modal codes: its own G90/G91, G20/G21 and G54 ... count.
    bool incremental = m_incremental;
    double unit = m_unit;
    int system = m_coordSystem;
    bool repeatedCycle = false;
    for (std::size_t i = 0; i < b.gCount; ++i) {
        const CodeInfo *info = findCode('G', b.g[i]);
        if (!info)
            continue;
        if (info->action == Action::Distance)
            incremental = info->param != 0;
        else if (info->action == Action::Units)
            unit = info->param ? kMmPerInch : 1.0;
        else if (info->action == Action::CoordSystem)
            system = info->param;
        else if (info->action == Action::CannedCycle)
            repeatedCycle = true;
    }
    const CodeInfo *modalMotion = m_motion > 0 ? findCode('G', m_motion) : nullptr;
    if (modalMotion && modalMotion->action == Action::CannedCycle)
        repeatedCycle = true;
    Position here = framePoint(m_position, system);
    for (std::size_t k = 0; k < 2; ++k)
        here[k] -= m_g92[k];
    const double x0 = here[0] / unit, y0 = here[1] / unit;
    double x = 0.0, y = 0.0;
    if (incremental) {
        const PolarStep step{repeatedCycle && b.has('L'), static_cast<std::uint8_t>(b.polar),
                             b.polarValue[0], b.polarValue[1], b.column(offset)};
        if (!polarStep(x0, y0, step, x, y)) {
            refuse("Incremental polar coordinates (G91 @, ^) need a start away from the XY zero: "
                   "at the zero the current angle is not defined.");
            return;
        }
        // LinuxCNC turns every further repeat of the cycle by the step too (a bolt circle):
        // cycleRun applies it again from where each repeat starts.
        m_polarStep = step;
    } else {
        if (!hasA && x0 == 0.0 && y0 == 0.0) {
            refuse("At the XY zero a polar move needs an angle (^): the current one is not "
                   "defined.");
            return;
        }
        const double r = hasR ? b.polarValue[0] : std::hypot(x0, y0);
        const double rad
            = (hasA ? b.polarValue[1] : std::atan2(y0, x0) * 180.0 / kPi) * kPi / 180.0;
        x = r * std::cos(rad);
        y = r * std::sin(rad);
    }
    b.words |= Block::bit('X') | Block::bit('Y');
    b.value['X' - 'A'] = x;
    b.value['Y' - 'A'] = y;
    b.offset['X' - 'A'] = offset;
    b.offset['Y' - 'A'] = offset;
}

bool Interpreter::polarStep(double x0, double y0, const PolarStep &p, double &dx, double &dy)
{
    // In G91 "@" adds to the current distance from the XY zero and "^" to the current angle.
    if (x0 == 0.0 && y0 == 0.0)
        return false;
    const double r = std::hypot(x0, y0) + ((p.words & 1u) ? p.radius : 0.0);
    const double a = std::atan2(y0, x0) * 180.0 / kPi + ((p.words & 2u) ? p.angle : 0.0);
    const double rad = a * kPi / 180.0;
    dx = r * std::cos(rad) - x0;
    dy = r * std::sin(rad) - y0;
    return true;
}

} // namespace hexamill::gcode
