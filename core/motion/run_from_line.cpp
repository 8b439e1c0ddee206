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

/// The line of the program (files[0]) that command k belongs to: the line of the call that
/// led to it for a command of a call, else its own line.
std::uint32_t programLine(const gcode::Program &program, std::size_t k)
{
    const gcode::SourceRun run = program.runOf(k);
    return run.callLine != 0 ? run.callLine : program.commands[k].line;
}

/// A line of the program that runs only inside calls: it has commands of its own (file 0,
/// its line number) and all of them come from calls. The call line of the first, else 0.
std::uint32_t onlyCalledFrom(const gcode::Program &program, std::uint32_t line)
{
    std::uint32_t firstCall = 0;
    for (std::size_t k = 0; k < program.commands.size(); ++k) {
        if (program.commands[k].line != line)
            continue;
        const gcode::SourceRun run = program.runOf(k);
        if (run.file != 0)
            continue;
        if (run.callLine == 0)
            return 0;
        if (firstCall == 0)
            firstCall = run.callLine;
    }
    return firstCall;
}

/// The outermost O-word block of the program's own file that `line` lies inside (null: none):
/// a subroutine from its `sub` line to its `endsub`, an if or a loop after its opening line
/// (starting on the opening line runs the whole block).
const gcode::OBlock *enclosingBlock(const gcode::Program &program, std::uint32_t line)
{
    for (const gcode::OBlock &b : program.blocks) {
        const bool inside = b.kind == gcode::OBlock::Kind::Sub
                                ? b.firstLine <= line && line <= b.lastLine
                                : b.firstLine < line && line <= b.lastLine;
        if (inside)
            return &b; // (by opening line: the first that holds `line` is the outermost)
    }
    return nullptr;
}

/// Why Run from Line cannot start at `line` of a block, in words an operator understands.
std::string insideBlockError(const gcode::Program &program, const gcode::OBlock &b,
                             std::uint32_t line)
{
    const std::string at = "line " + std::to_string(line);
    const std::string span
        = " (lines " + std::to_string(b.firstLine) + "-" + std::to_string(b.lastLine) + ")";
    switch (b.kind) {
    case gcode::OBlock::Kind::Sub: {
        std::string s = at + " is inside the subroutine " + b.label + span
                        + ": it runs only when the subroutine is called, with the arguments of "
                          "each call. Run from Line cannot start inside a subroutine; start at "
                          "the line of a call instead";
        if (const std::uint32_t call = onlyCalledFrom(program, b.firstLine + 1))
            s += " (it is first called from line " + std::to_string(call) + ")";
        return s;
    }
    case gcode::OBlock::Kind::Loop:
        return at + " is inside the loop " + b.label + span
               + ": starting there would skip the loop's condition and the passes before it. "
                 "Run from Line cannot start inside an O-word loop; start at line "
               + std::to_string(b.firstLine) + " instead";
    case gcode::OBlock::Kind::If:
        break;
    }
    return at + " is inside " + b.label + " if" + span
           + ": starting there would skip the condition that chooses the branch. Run from Line "
             "cannot start inside an O-word if; start at line "
           + std::to_string(b.firstLine) + " instead";
}

/// The program's header (files, start, arcs, texts, sizes) and its diagnostics from `line` on
/// (all of those of its subroutine files).
gcode::Program emptyCopy(const gcode::Program &program, std::uint32_t line)
{
    gcode::Program p;
    p.fileName = program.fileName;
    p.files = program.files;
    p.start = program.start;
    p.startToolOffset = program.startToolOffset;
    p.arcs = program.arcs;
    p.texts = program.texts;
    p.lineCount = program.lineCount;
    p.byteCount = program.byteCount;
    // The programmed path of compensated moves (the overlay) from the resumed line on.
    for (const gcode::ProgrammedMove &m : program.programmedPath)
        if (m.line >= line)
            p.programmedPath.push_back(m);
    for (const Diagnostic &d : program.diagnostics)
        if (d.line == 0 || d.line >= line || d.file != program.fileName)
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
    // Lines are the program's (files[0]): a command of a call counts at the call's line, so a
    // call line starts the whole call. A line inside a subroutine body cannot be the start (it
    // runs once per call, with the arguments of each), nor one inside an O-word loop or if
    // (the commands were interpreted with the conditions of each pass).
    if (const gcode::OBlock *b = enclosingBlock(program, line)) {
        out.error = insideBlockError(program, *b, line);
        return out;
    }
    if (const std::uint32_t call = onlyCalledFrom(program, line)) {
        out.error = "line " + std::to_string(line)
                    + " is inside a subroutine (it runs only when called, first from line "
                    + std::to_string(call)
                    + "): Run from Line cannot start inside a subroutine; start at the line "
                      "of a call instead";
        return out;
    }
    std::size_t k = 0;
    while (k < cmds.size() && !(cmds[k].isMotion() && programLine(program, k) >= line))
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
    // The re-issued commands and the approach belong to the program's line where the run
    // starts (the call's line when it starts inside a call).
    const std::uint32_t at = programLine(program, k);
    const bool inCall = program.runOf(k).callLine != 0;
    const std::uint32_t column = inCall ? 1 : cmds[k].column;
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
    // The runs, shifted to the new command indices: the added commands are the program's own,
    // then come the run holding k (from k on) and the runs after it.
    if (!program.runs.empty()) {
        const auto added = std::uint32_t(p.commands.size());
        if (added > 0)
            p.runs.push_back({0, 0, 0});
        gcode::SourceRun current = program.runOf(k);
        current.firstCommand = added;
        p.runs.push_back(current);
        for (const gcode::SourceRun &run : program.runs)
            if (run.firstCommand > k)
                p.runs.push_back(
                    {std::uint32_t(run.firstCommand - k + added), run.file, run.callLine});
    }
    p.commands.insert(p.commands.end(), cmds.begin() + std::ptrdiff_t(k), cmds.end());
    out.program = std::move(p);
    out.firstLine = at;
    return out;
}

} // namespace hexamill::motion
