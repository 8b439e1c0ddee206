// The interpreter's line as a whole: the fast path for plain moves, the sane ranges of the
// words, and the full path that runs a decoded line in LinuxCNC's order of execution (these
// share one translation unit so that the fast path keeps its helpers inlined). The decoder is in
// interpreter_decode.cpp, the modal state in interpreter_modal.cpp, moves and arcs in
// interpreter_motion.cpp.

#include "gcode/interpreter.h"

#include "gcode/interpreter_internal.h"

#include <algorithm>
#include <cmath>

namespace hexamill::gcode {

using namespace interp;

Interpreter::Interpreter(const ParseOptions &options, Program &program, DiagnosticSink &sink)
    : m_options(options)
    , m_program(program)
    , m_sink(sink)
    , m_position(options.start)
    , m_workOffsets(options.workOffsets)
    , m_home28(options.home)
    , m_home30(options.home)
    , m_tools(options.tools)
    , m_savedModal(1)
{
    // The state a previous MDI command left (a program starts from the defaults).
    const ModalState &m = options.modal;
    m_motion = m.motion;
    m_plane = m.plane;
    m_inch = m.inch;
    m_unit = m_inch ? kMmPerInch : 1.0;
    m_incremental = m.incremental;
    m_arcAbsolute = m.arcAbsolute;
    m_inverseTime = m.inverseTime;
    m_coordSystem = std::min<int>(m.coordSystem, 8);
    m_toolLengthCode = m.toolLength;
    m_toolLengthMm = m.toolLengthMm;
    m_pathMode = m.pathMode;
    m_pathToleranceMm = m.pathToleranceMm;
    m_spindleRpm = m.spindleRpm;
    m_spindle = m.spindle;
    m_currentTool = m.tool;
    m_selectedTool = m.selectedTool;
    m_g92 = m.localOffset;
    m_g92Saved = m.localOffset;
    m_feedMmPerMin = options.feedMmPerMin;
    m_feedWord = m_inverseTime ? m_feedMmPerMin : m_feedMmPerMin / m_unit;
}

ModalState Interpreter::modalState() const
{
    ModalState m;
    m.motion = static_cast<std::int16_t>(m_motion);
    m.plane = m_plane;
    m.inch = m_inch;
    m.incremental = m_incremental;
    m.arcAbsolute = m_arcAbsolute;
    m.inverseTime = m_inverseTime;
    m.coordSystem = static_cast<std::uint8_t>(m_coordSystem);
    m.toolLength = static_cast<std::int16_t>(m_toolLengthCode);
    m.pathMode = static_cast<std::int16_t>(m_pathMode);
    m.pathToleranceMm = m_pathToleranceMm;
    m.toolLengthMm = m_toolLengthMm;
    m.spindleRpm = m_spindleRpm;
    m.spindle = static_cast<std::uint8_t>(m_spindle);
    m.tool = m_currentTool;
    m.selectedTool = m_selectedTool;
    const auto system = static_cast<std::size_t>(m_coordSystem);
    m.workOrigin = m_workOffsets[system];
    m.localOffset = m_g92;
    m.rotationDeg = m_rotationDeg[system];
    return m;
}

void Interpreter::storeEndState() const
{
    m_program.endModal = modalState();
    m_program.endFeedMmPerMin = m_feedMmPerMin;
}

void Interpreter::recordModal()
{
    // A span only where the state changes: CAM programs change it rarely.
    ModalState m = modalState();
    auto &spans = m_program.modal;
    if (!spans.empty() && spans.back().state == m)
        return;
    spans.push_back({static_cast<std::uint32_t>(m_program.commands.size() - 1), m});
}

Command &Interpreter::emit(CommandKind kind, std::uint32_t line, std::uint32_t column)
{
    auto &commands = m_program.commands;
    growGently(commands);
    Command &c = commands.emplace_back();
    c.kind = kind;
    c.line = line;
    c.column = column;
    c.end = m_position;
    c.plane = m_plane;
    if (m_options.recordFrames) [[unlikely]]
        recordFrame();
    if (m_options.recordModal)
        recordModal();
    if (kind == CommandKind::Message && m_comp.pending) [[unlikely]]
        return placeMessage();
    return c;
}

void Interpreter::recordFrame()
{
    CanonFrame &f = m_program.frames.emplace_back();
    const Position &work = m_workOffsets[static_cast<std::size_t>(m_coordSystem)];
    for (std::size_t k = 0; k < 6; ++k)
        f.offset[k] = work[k] + m_g92[k];
    f.unit = m_unit;
    f.rotationDeg = m_rotationDeg[static_cast<std::size_t>(m_coordSystem)];
    f.localX = m_g92[0];
    f.localY = m_g92[1];
}

void Interpreter::endProgram(std::uint32_t line, std::uint32_t column, std::uint32_t how)
{
    if (m_spline.open)
        dropNurbs(line, column, "the end of the program");
    emit(CommandKind::End, line, column).aux = how;
    m_ended = true;
    m_endLine = line;
}

void Interpreter::endByPercent(std::uint32_t line, std::uint32_t column, bool opened)
{
    if (!opened)
        m_sink.error(code::kStrayPercent, line, column,
                     "A '%' line ends the program only when the program also starts with a '%' "
                     "line (LinuxCNC refuses it too): delete it, or add a '%' line at the top.");
    endProgram(line, column, 0);
}

void Interpreter::execute(const Block &b)
{
    if (!b.content || m_ended)
        return;
    if (b.polar) [[unlikely]] {
        Block resolved = b;
        polarToXY(resolved); // interpreter_frames.cpp
        resolved.polar = 0;
        execute(resolved);
        m_polarStep = PolarStep{};
        return;
    }
    m_oWordDepth = std::max(0, m_oWordDepth + b.nesting);
    if (fastMove(b))
        return;
    Decoded d;
    decode(b, d);
    const Slot &units = d.g(Group::Units);
    const double unit = units.code < 0 ? m_unit : units.info->param ? kMmPerInch : 1.0;
    if (!d.bad && !checkRanges(b, unit))
        d.bad = true;
    if (!d.bad && !compAllows(b, d))
        d.bad = true;
    if (d.bad || b.error) {
        applyErrorLine(b, d);
        const Slot &stop = d.m(MGroup::Stop);
        if (stop.action() == Action::End && m_oWordDepth == 0)
            endProgram(b.line, b.column(stop.offset), static_cast<std::uint32_t>(stop.code));
        return;
    }
    run(b, d);
}

bool Interpreter::fastMove(const Block &b)
{
    // Most lines of a CAM program are "G1 X.. Y.. Z.. A.. B.. F..": a straight move with
    // nothing else on the line. They take this short way; everything else (and every line
    // that would give a diagnostic) takes the full one, which does the same for them.
    constexpr std::uint32_t kAllowed = kAxisWords | Block::bit('F') | Block::bit('N');
    if (b.error || b.mCount != 0 || b.messageCount != 0 || b.gCount > 1
        || (b.words & ~kAllowed) != 0 || (b.words & kAxisWords) == 0 || m_inverseTime
        || m_spline.open)
        return false;
    const int motion = b.gCount == 1 ? b.g[0] : m_motion;
    if (motion != 0 && motion != 10)
        return false;
    for (int i = 0; i < 6; ++i) {
        const char letter = kAxisLetters[i];
        if (b.has(letter)
            && !(std::abs(b.get(letter) * (i < 3 ? m_unit : 1.0))
                 <= (i < 3 ? kMaxLinearMm : kMaxAngleDeg)))
            return false;
    }
    if (b.has('F')) {
        const double f = b.get('F');
        if (!(f > 0.0 && f * m_unit <= kMaxFeed))
            return false;
    } else if (motion == 10 && !(m_feedMmPerMin > 0.0)) {
        return false;
    }
    if (b.has('N') && !(b.get('N') >= 0 && b.get('N') <= 1e10))
        return false;
    const std::uint32_t offset = b.gCount == 1 ? b.gOffset[0] : firstAxisOffset(b);
    if (b.has('F'))
        setFeed(b);
    m_motion = motion;
    move(b, motion, false, b.column(offset));
    return true;
}

void Interpreter::setFeed(const Block &b)
{
    const double f = b.get('F');
    m_feedWord = f;
    m_feedMmPerMin = m_inverseTime ? f : f * m_unit;
    if (!m_inverseTime)
        m_unitsFeedMmPerMin = m_feedMmPerMin;
    m_feedUnknown = false;
    m_feedClearedByG94 = false;
}

bool Interpreter::checkRanges(const Block &b, double unit)
{
    bool ok = true;
    const auto fail = [&](char letter, const std::string &why) {
        m_sink.error(code::kNumberRange, b.line, b.columnOf(letter),
                     cat(letter, formatNumber(b.get(letter), 6), " is out of range: ", why));
        ok = false;
    };
    std::uint32_t words = b.words;
    while (words) {
        const int i = __builtin_ctz(words);
        words &= words - 1;
        const char letter = static_cast<char>('A' + i);
        const double v = b.get(letter);
        switch (letter) {
        case 'X':
        case 'Y':
        case 'Z':
        case 'I':
        case 'J':
        case 'K':
        case 'R':
            if (std::abs(v * unit) > kMaxLinearMm)
                fail(letter, "lengths must be within ±1000000 mm.");
            break;
        case 'A':
        case 'B':
        case 'C':
            if (std::abs(v) > kMaxAngleDeg)
                fail(letter, "angles must be within ±1000000°.");
            break;
        case 'F':
            if (v < 0)
                fail(letter, "a feed rate cannot be negative.");
            else if (v * (m_inverseTime ? 1.0 : unit) > kMaxFeed)
                fail(letter, "feed rates must be at most 10000000 mm/min.");
            break;
        case 'S':
            if (v < 0 || v > kMaxSpindleRpm)
                fail(letter, "spindle speeds must be within 0 ... 1000000 rpm.");
            break;
        case 'T':
        case 'H':
            if (v < 0 || v > kMaxOther || !isWhole(v))
                fail(letter, "tool numbers are whole numbers from 0 to 1000000.");
            break;
        case 'L':
            // LinuxCNC reads L as an int: up to 2147483647 (a cycle bounds its own repeats).
            if (v < 0 || v > 2147483647.0 || !isWhole(v))
                fail(letter, "L must be a whole number from 0 to 2147483647.");
            break;
        case 'N':
            if (v < 0 || v > 1e10)
                fail(letter, "line numbers must be within 0 ... 10000000000.");
            break;
        default: // D P Q
            if (std::abs(v) > kMaxOther)
                fail(letter, "it must be within ±1000000.");
            break;
        }
    }
    return ok;
}

void Interpreter::run(const Block &b, const Decoded &d)
{
    // LinuxCNC's order of execution; the numbers are its steps.
    // 1. Comments: operator messages.
    emitMessages(b);
    // M70/M73 save the modal codes as they were before this line's (see interpreter_state.cpp).
    const bool modalState = d.m(MGroup::ModalState).code >= 0;
    const SavedModal before = modalState ? captureModal() : SavedModal{};
    // Units first: an F word on a G20/G21 line is read in the units that line selects.
    // 2-3. Feed mode and feed rate.
    applyModal(d);
    if (b.has('F'))
        setFeed(b);
    // 4. Spindle speed.
    spindleSpeed(b, d);
    // 5. Tool selection.
    if (b.has('T'))
        m_selectedTool = static_cast<int>(b.get('T'));
    // 6. Tool change.
    toolChange(b, d);
    // 7. Spindle on and off.
    spindleCodes(b, d);
    // 7a. Save, discard or restore the modal state (M70 ... M73).
    if (modalState)
        modalStateCodes(b, d, before);
    // 8-9. Coolant and overrides: accepted, no effect on the path.
    // 10. Dwell.
    if (d.g(Group::NonModal).action() == Action::Dwell)
        dwell(b, d);
    // 11-13. Plane, units, G40 (done), cutter compensation on.
    compCodes(b, d);
    // 14. Tool length offset.
    if (d.g(Group::ToolLength).code >= 0)
        toolLengthCodes(b, d);
    // 15. Coordinate system: done in applyModal. 16. Path control mode.
    if (d.g(Group::PathMode).code >= 0)
        pathMode(b, d);
    // 17-18. Distance modes, retract mode: done in applyModal.
    // 19. Home, coordinate system data, axis offsets.
    nonModalCodes(b, d);
    // 20. Motion.
    const int motion = resolveMotion(b, d);
    if (motion >= 0)
        runMotion(b, d, motion);
    // 21. Stops and the end of the program.
    stopCodes(b, d);

    warnUnused(b, usedWords(b, d) | (motion >= 0 ? gCode(motion).takes : 0));
}

void Interpreter::emitMessages(const Block &b)
{
    for (int i = 0; i < b.messageCount; ++i) {
        const TextSlice &t = b.messages[static_cast<std::size_t>(i)];
        Command &c = emit(CommandKind::Message, b.line, b.column(t.offset));
        c.aux = static_cast<std::uint32_t>(m_program.texts.size());
        m_program.texts.emplace_back(t.view());
    }
}

void Interpreter::spindleSpeed(const Block &b, const Decoded &d)
{
    if (!b.has('S'))
        return;
    m_spindleRpm = b.get('S');
    // A new speed for the running spindle (unless this line switches it anyway).
    if (d.m(MGroup::Spindle).code < 0 && m_spindle != 5) {
        Command &c = emit(CommandKind::Spindle, b.line, b.columnOf('S'));
        c.aux = static_cast<std::uint32_t>(m_spindle);
        c.value = m_spindleRpm;
    }
}

void Interpreter::toolChange(const Block &b, const Decoded &d)
{
    const Slot &tool = d.m(MGroup::Tool);
    const std::uint32_t column = b.column(tool.offset);
    if (tool.action() == Action::ToolChange) {
        m_currentTool = m_selectedTool;
        Command &c = emit(CommandKind::ToolChange, b.line, column);
        c.aux = static_cast<std::uint32_t>(m_currentTool);
        if (m_options.toolLengthOnM6)
            emitToolOffset(m_currentTool, toolLength(m_currentTool, b.line, column), b.line,
                           column);
    } else if (tool.action() == Action::SetTool) {
        if (!(b.words & tool.info->needs)) {
            m_sink.error(code::kMissingWord, b.line, column,
                         "M61 needs a Q word with the number of the tool in the spindle.");
        } else if (b.get('Q') < 0 || !isWhole(b.get('Q'))) {
            m_sink.error(code::kNumberRange, b.line, b.columnOf('Q'),
                         "M61 Q must be a whole tool number of at least 0.");
        } else {
            m_currentTool = static_cast<int>(b.get('Q'));
            m_selectedTool = m_currentTool;
        }
    }
}

void Interpreter::spindleCodes(const Block &b, const Decoded &d)
{
    const Slot &spindle = d.m(MGroup::Spindle);
    if (spindle.code < 0)
        return;
    m_spindle = spindle.info->param;
    Command &c = emit(CommandKind::Spindle, b.line, b.column(spindle.offset));
    c.aux = static_cast<std::uint32_t>(m_spindle);
    c.value = m_spindleRpm;
}

void Interpreter::dwell(const Block &b, const Decoded &d)
{
    const Slot &g4 = d.g(Group::NonModal);
    const std::uint32_t column = b.column(g4.offset);
    if (!(b.words & g4.info->needs)) {
        m_sink.error(code::kMissingWord, b.line, column,
                     "G4 needs a P word with the dwell time in seconds.");
    } else if (b.get('P') < 0) {
        m_sink.error(code::kNumberRange, b.line, b.columnOf('P'),
                     "The dwell time P cannot be negative.");
    } else {
        emit(CommandKind::Dwell, b.line, column).value = b.get('P');
    }
}

void Interpreter::pathMode(const Block &b, const Decoded &d)
{
    const Slot &mode = d.g(Group::PathMode);
    double tolerance = 0.0; // G61, G61.1: exact stop
    if (mode.code == 640) {
        if (b.has('P')) {
            if (b.get('P') < 0) {
                m_sink.error(code::kNumberRange, b.line, b.columnOf('P'),
                             "The blending tolerance P of G64 cannot be negative.");
                return;
            }
            tolerance = b.get('P') * m_unit;
        } else {
            tolerance = -1.0; // the machine's default blending
        }
    }
    m_pathMode = mode.code;
    m_pathToleranceMm = tolerance;
    Command &c = emit(CommandKind::PathMode, b.line, b.column(mode.offset));
    c.value = tolerance;
    c.aux = static_cast<std::uint32_t>(mode.code);
}

int Interpreter::resolveMotion(const Block &b, const Decoded &d)
{
    const Slot &motion = d.g(Group::Motion);
    const bool hasAxis = (b.words & kAxisWords) != 0;
    const bool owned = d.axesOwned();
    if (motion.code >= 0) {
        if (motion.action() != Action::CancelMotion)
            return motion.code;
        if (hasAxis && !owned)
            m_sink.error(code::kNoMotionMode, b.line, b.column(motion.offset),
                         "G80 cancels the motion mode, so the axis words on this line "
                         "cannot be used.");
        return -1;
    }
    if (!owned && hasAxis) {
        if (m_motion == kUnknownMotion) {
            // After an unsupported motion mode (reported there): not a move we know.
            m_unknownAxes = static_cast<std::uint8_t>(m_unknownAxes | axisBits(b.words));
        } else if (m_motion < 0) {
            m_sink.error(code::kNoMotionMode, b.line, b.column(firstAxisOffset(b)),
                         "Axis words need a motion mode (G0, G1, G2 or G3), and none is active.");
        } else {
            return m_motion;
        }
    } else if (!owned && (b.words & kCentreWords) && (m_motion == 20 || m_motion == 30)) {
        return m_motion; // "I5" alone in arc mode: a full circle
    }
    return -1;
}

void Interpreter::runMotion(const Block &b, const Decoded &d, int motion)
{
    const bool hasAxis = (b.words & kAxisWords) != 0;
    const bool arcMotion = motion == 20 || motion == 30;
    // The column of the motion code, else of the first axis word, else of the first centre.
    std::uint32_t offset = d.g(Group::Motion).code >= 0 ? d.g(Group::Motion).offset : 0xffffffffu;
    if (offset == 0xffffffffu) {
        offset = firstAxisOffset(b);
        if (offset == 0xffffffffu) {
            for (char l : {'I', 'J', 'K'})
                if (b.has(l))
                    offset = std::min(offset, b.offsetOf(l));
        }
    }
    if (gCode(motion).action == Action::CannedCycle) {
        cannedCycle(b, d, motion, b.column(offset));
        return;
    }
    const Slot &nonModal = d.g(Group::NonModal);
    const bool g53 = nonModal.action() == Action::MachineCoords;
    if (splineMotion(b, motion, d.g(Group::Motion).code >= 0, g53, b.column(offset)))
        return; // G5 ... G5.3 set the motion mode themselves
    if (g53 && arcMotion) {
        m_sink.error(code::kModalConflict, b.line, b.column(nonModal.offset),
                     "G53 (machine coordinates) works only with G0 or G1, not with arcs.");
    } else if (g53 && m_incremental && hasAxis) {
        m_sink.error(code::kModalConflict, b.line, b.column(nonModal.offset),
                     "G53 (machine coordinates) cannot be used in incremental mode (G91).");
    } else if (isProbe(motion) && g53) {
        m_sink.error(code::kModalConflict, b.line, b.column(nonModal.offset),
                     "G53 (machine coordinates) works only with G0 or G1, not with probing.");
    } else if (isProbe(motion)) {
        probe(b, motion, b.column(offset));
    } else if (arcMotion || hasAxis) {
        move(b, motion, g53, b.column(offset));
    }
    m_motion = motion;
}

void Interpreter::stopCodes(const Block &b, const Decoded &d)
{
    const Slot &stop = d.m(MGroup::Stop);
    if (stop.code < 0)
        return;
    const std::uint32_t column = b.column(stop.offset);
    const auto how = static_cast<std::uint32_t>(stop.code);
    if (stop.action() == Action::Stop) {
        if (stop.info->param == 0 || m_options.optionalStop)
            emit(CommandKind::Stop, b.line, column).aux = how;
    } else if (m_oWordDepth == 0) {
        endProgram(b.line, column, how);
    }
}

std::uint32_t Interpreter::usedWords(const Block &b, const Decoded &d) const
{
    // F S T N and the axis words are always read; the rest by the codes that take them (the
    // motion's words are added once it is known, it may be the modal one).
    std::uint32_t used
        = Block::bit('F') | Block::bit('S') | Block::bit('T') | Block::bit('N') | kAxisWords;
    for (std::size_t g = 0; g < kGroupCount; ++g)
        if (g != toIndex(Group::Motion) && d.gSlots[g].info)
            used |= d.gSlots[g].info->takes;
    for (const Slot &m : d.mSlots)
        if (m.info)
            used |= m.info->takes;
    if (d.ignoredWithWords)
        used |= Block::bit('P') | Block::bit('Q') | Block::bit('E') | Block::bit('L');
    return b.words & used;
}

void Interpreter::warnUnused(const Block &b, std::uint32_t used)
{
    // Words nothing used (LinuxCNC refuses them; HexaMill warns).
    std::uint32_t unused = b.words & ~used;
    while (unused) {
        const int i = __builtin_ctz(unused);
        unused &= unused - 1;
        const char letter = static_cast<char>('A' + i);
        m_sink.warning(code::kUnusedWord, b.line, b.columnOf(letter),
                       cat(letter, formatNumber(b.get(letter), 6),
                           " is not used by anything on this line and was ignored."));
    }
}

} // namespace hexamill::gcode
