// The modal state: what a line's modal codes set, what becomes unknown after a line that could
// not run, the tool length, and the group-0 codes (offsets, coordinate systems, homes).

#include "gcode/interpreter.h"
#include "gcode/interpreter_internal.h"

#include <algorithm>

namespace hexamill::gcode {

using namespace interp;

void Interpreter::applyErrorLine(const Block &b, const Decoded &d)
{
    applyModal(d);
    if (b.has('F'))
        setFeed(b);
    if ((b.unknown & Block::bit('F')) || d.g(Group::FeedMode).action() == Action::FeedPerRev)
        m_feedUnknown = true;
    const Action motion = d.g(Group::Motion).action();
    if (motion == Action::OtherMotion || motion == Action::CannedCycle) {
        // A canned cycle, probe, spline ...: where it leaves the tool tip, and what the next
        // axis words would do, is not known (they move X, Y and Z only).
        m_motion = kUnknownMotion;
        m_unknownAxes = static_cast<std::uint8_t>(m_unknownAxes | 0x07);
    }
    if (d.g(Group::CutterComp).action() == Action::CompensationOn)
        compLose(); // on, on a path not known
    const std::uint8_t axes = axisBits(b.words | b.unknown);
    if (!axes)
        return;
    if (d.axesOwned()) {
        const Action nonModal = d.g(Group::NonModal).action();
        if (nonModal == Action::SetCoordSystem || nonModal == Action::LocalOffset
            || nonModal == Action::AxisOffset)
            m_unknownOffsets |= axes;
        else if (nonModal == Action::Home)
            m_unknownAxes |= axes;
    } else if (motion == Action::Rapid || motion == Action::Linear || motion == Action::ArcCW
               || motion == Action::ArcCCW || motion == Action::Probe || motion == Action::Spline
               || (d.g(Group::Motion).code < 0 && m_motion != -1)) {
        m_unknownAxes |= axes;
    }
}

void Interpreter::applyModal(const Decoded &d)
{
    for (const Slot &slot : d.gSlots) {
        if (!slot.info)
            continue;
        const int param = slot.info->param;
        switch (slot.info->action) {
        case Action::CompensationOff:
            compOff();
            break;
        case Action::CancelMotion:
            m_motion = -1;
            break;
        case Action::Rapid:
        case Action::Linear:
        case Action::ArcCW:
        case Action::ArcCCW:
        case Action::Probe:
            m_motion = slot.code;
            break;
        case Action::Plane:
            m_plane = static_cast<Plane>(param);
            m_otherPlane = false;
            break;
        case Action::OtherPlane:
            m_otherPlane = true;
            break;
        case Action::Units:
            m_inch = param != 0;
            m_unit = m_inch ? kMmPerInch : 1.0;
            break;
        case Action::Distance:
            m_incremental = param != 0;
            break;
        case Action::ArcDistance:
            m_arcAbsolute = param != 0;
            break;
        case Action::InverseTime:
            m_inverseTime = true;
            break;
        case Action::UnitsPerMinute:
            if (m_inverseTime) {
                // LinuxCNC forgets the feed rate when it leaves inverse time mode.
                m_inverseTime = false;
                m_feedMmPerMin = 0.0;
                m_feedWord = 0.0;
                m_unitsFeedMmPerMin = 0.0;
                m_feedClearedByG94 = true;
            }
            break;
        case Action::CoordSystem:
            m_coordSystem = param;
            break;
        case Action::RetractMode:
            m_retractToR = param != 0;
            break;
        default:
            break;
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Tools

double Interpreter::toolLength(int tool, std::uint32_t line, std::uint32_t column)
{
    if (tool == 0)
        return 0.0; // T0: no tool
    const auto it = m_tools.find(tool);
    if (it == m_tools.end()) {
        if (std::find(m_warnedTools.begin(), m_warnedTools.end(), tool) != m_warnedTools.end())
            return 0.0;
        m_warnedTools.push_back(tool);
        m_sink.warning(code::kUnknownTool, line, column,
                       cat("Tool ", std::to_string(tool))
                           + " is not in the tool table; its length is taken as 0 mm.");
        return 0.0;
    }
    return it->second.lengthMm;
}

void Interpreter::emitToolOffset(int tool, double lengthMm, std::uint32_t line,
                                 std::uint32_t column)
{
    m_toolLengthMm = lengthMm; // (before emit(): the command's modal state has it)
    Command &c = emit(CommandKind::ToolOffset, line, column);
    const Eigen::Vector3d offset = m_options.baseToolOffset + Eigen::Vector3d(0.0, 0.0, lengthMm);
    c.end = {offset.x(), offset.y(), offset.z(), 0.0, 0.0, 0.0};
    c.value = lengthMm;
    c.aux = static_cast<std::uint32_t>(tool);
}

void Interpreter::toolLengthCodes(const Block &b, const Decoded &d)
{
    const Slot &slot = d.g(Group::ToolLength);
    const std::uint32_t column = b.column(slot.offset);
    if (slot.action() == Action::ToolLength) {
        // H0 is the tool in the spindle, as no H (LinuxCNC's manual, non-random changer).
        const int h = b.has('H') ? static_cast<int>(b.get('H')) : 0;
        const int tool = h != 0 ? h : m_currentTool;
        m_toolLengthCode = slot.code;
        emitToolOffset(tool, toolLength(tool, b.line, b.has('H') ? b.columnOf('H') : column),
                       b.line, column);
    } else if (slot.action() == Action::ToolLengthGiven) {
        for (char l : {'X', 'Y', 'A', 'B', 'C'}) {
            if (b.has(l)) {
                m_sink.error(code::kUnsupported, b.line, b.columnOf(l),
                             std::string("unsupported: tool offsets other than the length along "
                                         "Z (G43.1 ")
                                 + l + ")");
                return;
            }
        }
        if (!(b.words & slot.info->needs)) {
            m_sink.error(code::kMissingWord, b.line, column,
                         "G43.1 needs a Z word with the tool length.");
            return;
        }
        m_toolLengthCode = slot.code;
        emitToolOffset(m_currentTool, b.get('Z') * m_unit, b.line, column);
    } else if (slot.action() == Action::ToolLengthAdd) {
        addToolLength(b, column);
    } else { // G49
        m_toolLengthCode = slot.code;
        emitToolOffset(m_currentTool, 0.0, b.line, column);
    }
}

// ---------------------------------------------------------------------------------------------
// Group 0: coordinate systems, axis offsets, homes

void Interpreter::nonModalCodes(const Block &b, const Decoded &d)
{
    const Slot &slot = d.g(Group::NonModal);
    const std::uint32_t column = b.column(slot.offset);
    switch (slot.action()) {
    case Action::SetCoordSystem:
        setCoordinateSystem(b, column);
        break;
    case Action::Home:
        home(b, slot.code, column);
        break;
    case Action::StoreHome:
        (slot.info->param == 28 ? m_home28 : m_home30) = m_position;
        break;
    case Action::LocalOffset:
    case Action::AxisOffset:
        setAxisOffset(b, *slot.info, column);
        break;
    case Action::ResetAxisOffset:
        m_g92 = Position{};
        m_g92Saved = Position{};
        m_unknownOffsets = 0;
        break;
    case Action::SuspendAxisOffset:
        m_g92 = Position{};
        m_unknownOffsets = 0;
        break;
    case Action::RestoreAxisOffset:
        m_g92 = m_g92Saved;
        break;
    default: // G4 and G53 run in their own steps
        break;
    }
}

void Interpreter::setAxisOffset(const Block &b, const CodeInfo &info, std::uint32_t column)
{
    if (!(b.words & info.needs)) {
        m_sink.error(code::kMissingAxis, b.line, column,
                     gName(info.tenths) + " needs at least one axis word.");
        return;
    }
    const bool g92 = info.action == Action::AxisOffset;
    // G92 measures in the frame before the offset: program + offset (rotated back).
    const Position here = framePoint(m_position, m_coordSystem);
    for (int i = 0; i < 6; ++i) {
        const char l = kAxisLetters[i];
        if (!b.has(l))
            continue;
        const double v = b.get(l) * (i < 3 ? m_unit : 1.0);
        const auto k = static_cast<std::size_t>(i);
        const auto axis = static_cast<std::uint8_t>(1u << i);
        // G92 measures from where the machine is: unknown if that is unknown.
        if (g92 && (m_unknownAxes & axis))
            m_unknownOffsets |= axis;
        else
            m_unknownOffsets = static_cast<std::uint8_t>(m_unknownOffsets & ~axis);
        // G92: the current point gets the coordinate v; G52: the offset is v.
        m_g92[k] = g92 ? here[k] - v : v;
    }
    m_g92Saved = m_g92;
}

void Interpreter::setCoordinateSystem(const Block &b, std::uint32_t column)
{
    if (!b.has('L')) {
        m_sink.error(code::kMissingWord, b.line, column,
                     "G10 needs an L word (L2 or L20 to set a coordinate system, L1, L10 or L11 "
                     "to change the tool table).");
        return;
    }
    const int l = static_cast<int>(b.get('L'));
    if (l == 0 || l == 1 || l == 10 || l == 11) {
        setToolEntry(b, l, column);
        return;
    }
    if (l != 2 && l != 20) {
        m_sink.error(code::kUnsupported, b.line, b.columnOf('L'),
                     cat("unsupported: G10 L", std::to_string(l),
                         " (only L0, L1, L2, L10, L11 and L20 are known)"));
        return;
    }
    if (b.has('R') && l == 20) {
        m_sink.error(code::kModalConflict, b.line, b.columnOf('R'),
                     "G10 L20 cannot set a rotation (R); set it with G10 L2 R (LinuxCNC refuses "
                     "it too).");
        return;
    }
    if (!b.has('P')) {
        m_sink.error(code::kMissingWord, b.line, column,
                     cat("G10 L", std::to_string(l))
                         + " needs a P word with the coordinate system (1 = G54 ... 9 = G59.3, 0 "
                           "= the active one).");
        return;
    }
    const double p = b.get('P');
    if (p < 0 || p > 9 || !isWhole(p)) {
        m_sink.error(code::kNumberRange, b.line, b.columnOf('P'),
                     cat("P", formatNumber(p, 6))
                         + " is not a coordinate system: use 1 (G54) ... 9 (G59.3), or 0 for the "
                           "active one.");
        return;
    }
    const auto system = static_cast<std::size_t>(p == 0 ? m_coordSystem : static_cast<int>(p) - 1);
    if (b.has('R'))
        m_rotationDeg[system] = b.get('R');
    const bool rotatedL20 = l == 20 && m_rotationDeg[system] != 0.0;
    if (rotatedL20 && (b.has('X') || b.has('Y')))
        setOriginRotated(b, system);
    for (int i = 0; i < 6; ++i) {
        const char letter = kAxisLetters[i];
        if (!b.has(letter) || (rotatedL20 && i < 2))
            continue;
        const auto k = static_cast<std::size_t>(i);
        const double v = b.get(letter) * (i < 3 ? m_unit : 1.0);
        // L2: the origin is v (machine coordinates); L20: the current point gets coordinate v.
        m_workOffsets[system][k] = l == 2 ? v : m_position[k] - m_g92[k] - v;
        const auto axis = static_cast<std::uint8_t>(1u << i);
        if (l == 20 && (m_unknownAxes & axis))
            m_unknownOffsets |= axis;
        else
            m_unknownOffsets = static_cast<std::uint8_t>(m_unknownOffsets & ~axis);
    }
}

void Interpreter::home(const Block &b, int code, std::uint32_t column)
{
    const Position &reference = code == 280 ? m_home28 : m_home30;
    const bool hasAxis = (b.words & kAxisWords) != 0;
    if (hasAxis) {
        // First to the intermediate point (current coordinate system and distance mode).
        const std::uint8_t unknownBefore = m_unknownAxes;
        const std::uint8_t present = axisBits(b.words);
        if (!m_incremental)
            m_unknownAxes = static_cast<std::uint8_t>((m_unknownAxes & ~present)
                                                      | (m_unknownOffsets & present));
        m_position = target(b, false);
        if ((unknownBefore | m_unknownAxes) == 0) {
            Command &c = emit(CommandKind::Motion, b.line, column);
            c.motion = MotionKind::Rapid;
            c.flags = kHomeMove;
        }
    }
    // Then the named axes (all when none is named) to the reference point.
    const std::uint8_t unknownBefore = m_unknownAxes;
    for (int i = 0; i < 6; ++i) {
        if (!hasAxis || b.has(kAxisLetters[i])) {
            m_position[static_cast<std::size_t>(i)] = reference[static_cast<std::size_t>(i)];
            m_unknownAxes = static_cast<std::uint8_t>(m_unknownAxes & ~(1u << i));
        }
    }
    if ((unknownBefore | m_unknownAxes) != 0)
        return;
    Command &c = emit(CommandKind::Motion, b.line, column);
    c.motion = MotionKind::Rapid;
    c.flags = kHomeMove;
}

} // namespace hexamill::gcode
