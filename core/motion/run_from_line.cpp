#include "hexamill/motion/run_from_line.h"

namespace hexamill::motion {

namespace {

/// The modal state in effect before command k: where the tool is and the last tool offset,
/// path mode and spindle commands (null: none given).
struct ModalState
{
    gcode::Position position{};
    const gcode::Command *tool = nullptr, *pathMode = nullptr, *spindle = nullptr;
};

ModalState modalStateBefore(const gcode::Program &program, std::size_t k)
{
    ModalState s;
    s.position = program.start;
    for (std::size_t i = 0; i < k; ++i) {
        const gcode::Command &c = program.commands[i];
        switch (c.kind) {
        case gcode::CommandKind::Motion:
            s.position = c.end;
            break;
        case gcode::CommandKind::ToolOffset:
            s.tool = &c;
            break;
        case gcode::CommandKind::PathMode:
            s.pathMode = &c;
            break;
        case gcode::CommandKind::Spindle:
            s.spindle = &c;
            break;
        default:
            break;
        }
    }
    return s;
}

/// The program's header (file, start, arcs, texts, sizes) and its diagnostics from `line` on.
gcode::Program emptyCopy(const gcode::Program &program, std::uint32_t line)
{
    gcode::Program p;
    p.fileName = program.fileName;
    p.start = program.start;
    p.startToolOffset = program.startToolOffset;
    p.arcs = program.arcs;
    p.texts = program.texts;
    p.lineCount = program.lineCount;
    p.byteCount = program.byteCount;
    for (const Diagnostic &d : program.diagnostics)
        if (d.line == 0 || d.line >= line)
            p.diagnostics.push_back(d);
    return p;
}

/// Over the first point at the start's height, then down to it at `feed` [mm/min].
void appendApproach(gcode::Program &p, const gcode::Position &startPoint, std::uint32_t line,
                    std::uint32_t column, double feed)
{
    gcode::Command rapid;
    rapid.kind = gcode::CommandKind::Motion;
    rapid.motion = gcode::MotionKind::Rapid;
    rapid.line = line;
    rapid.column = column;
    rapid.end = startPoint;
    if (startPoint[2] < p.start[2]) {
        rapid.end[2] = p.start[2];
        p.commands.push_back(rapid);
        gcode::Command down = rapid;
        down.motion = gcode::MotionKind::Linear;
        down.end = startPoint;
        down.value = feed;
        p.commands.push_back(down);
    } else {
        p.commands.push_back(rapid);
    }
}

} // namespace

RunFromLine programFromLine(const gcode::Program &program, std::uint32_t line,
                            double approachFeedMmPerMin)
{
    RunFromLine out;
    const auto &cmds = program.commands;
    std::size_t k = 0;
    while (k < cmds.size() && !(cmds[k].line >= line && cmds[k].isMotion()))
        ++k;
    if (k == cmds.size()) {
        out.error = "there is no move at or after line " + std::to_string(line);
        return out;
    }
    for (std::size_t i = 0; i < k; ++i)
        if (cmds[i].kind == gcode::CommandKind::End) {
            out.error = "the program ends (line " + std::to_string(cmds[i].line) + ") before line "
                        + std::to_string(line);
            return out;
        }
    const ModalState state = modalStateBefore(program, k);
    gcode::Program p = emptyCopy(program, line);
    const std::uint32_t at = cmds[k].line;
    const std::uint32_t column = cmds[k].column;
    auto reissue = [&](const gcode::Command *c) {
        if (!c)
            return;
        gcode::Command copy = *c;
        copy.line = at;
        copy.column = column;
        p.commands.push_back(copy);
    };
    reissue(state.tool);
    reissue(state.pathMode);
    reissue(state.spindle);
    appendApproach(p, state.position, at, column, approachFeedMmPerMin);
    p.commands.insert(p.commands.end(), cmds.begin() + std::ptrdiff_t(k), cmds.end());
    out.program = std::move(p);
    out.firstLine = at;
    return out;
}

} // namespace hexamill::motion
