#include "gcode/dump.h"

#include "gcode/diagnostic_sink.h"

namespace hexamill::gcode {

namespace {

void appendPosition(std::string &out, const Position &p)
{
    static const char *const names[6] = {"X", "Y", "Z", "A", "B", "C"};
    for (int i = 0; i < 6; ++i) {
        out += ' ';
        out += names[i];
        out += formatNumber(p[static_cast<std::size_t>(i)], 6);
    }
}

void appendVector(std::string &out, double x, double y, double z)
{
    out += ' ';
    out += formatNumber(x, 6);
    out += ' ';
    out += formatNumber(y, 6);
    out += ' ';
    out += formatNumber(z, 6);
}

} // namespace

std::string_view commandKindName(CommandKind kind)
{
    switch (kind) {
    case CommandKind::Motion:
        return "motion";
    case CommandKind::Dwell:
        return "dwell";
    case CommandKind::ToolOffset:
        return "tool-offset";
    case CommandKind::PathMode:
        return "path-mode";
    case CommandKind::Stop:
        return "stop";
    case CommandKind::End:
        return "end";
    case CommandKind::Spindle:
        return "spindle";
    case CommandKind::ToolChange:
        return "tool-change";
    case CommandKind::Message:
        return "message";
    }
    return "?";
}

std::string_view motionKindName(MotionKind kind)
{
    switch (kind) {
    case MotionKind::Rapid:
        return "rapid";
    case MotionKind::Linear:
        return "linear";
    case MotionKind::ArcCW:
        return "arc-cw";
    case MotionKind::ArcCCW:
        return "arc-ccw";
    }
    return "?";
}

std::string_view planeName(Plane plane)
{
    switch (plane) {
    case Plane::XY:
        return "XY";
    case Plane::ZX:
        return "ZX";
    case Plane::YZ:
        return "YZ";
    }
    return "?";
}

namespace {

/// "rapid X.. Y.. Z.. A.. B.. C.." and, for feeds and arcs, the feed and the centre.
void appendMotion(std::string &out, const Program &program, const Command &c)
{
    out += motionKindName(c.motion);
    appendPosition(out, c.end);
    if (c.motion != MotionKind::Rapid) {
        out += " F";
        out += formatNumber(c.value, 6);
    }
    if (c.isArc() && c.aux < program.arcs.size()) {
        const ArcData &a = program.arcs[c.aux];
        out += ' ';
        out += planeName(c.plane);
        out += " centre";
        appendVector(out, a.centre.x(), a.centre.y(), a.centre.z());
        if (a.extraTurns > 0) {
            out += " turns ";
            out += std::to_string(a.extraTurns + 1);
        }
    }
    if (c.flags & kInverseTime)
        out += " inverse-time";
    if (c.flags & kHomeMove)
        out += " home";
    if (c.flags & kMachineCoords)
        out += " machine";
    if (c.flags & kProbe)
        out += " probe";
}

/// One command without its "line:column " prefix.
void appendCommand(std::string &out, const Program &program, const Command &c)
{
    switch (c.kind) {
    case CommandKind::Motion:
        appendMotion(out, program, c);
        break;
    case CommandKind::Dwell:
        out += "dwell ";
        out += formatNumber(c.value, 6);
        break;
    case CommandKind::ToolOffset:
        out += "tool-offset";
        appendVector(out, c.end[0], c.end[1], c.end[2]);
        out += " T";
        out += std::to_string(c.aux);
        out += " length ";
        out += formatNumber(c.value, 6);
        break;
    case CommandKind::PathMode:
        out += "path-mode ";
        out += c.value < 0    ? std::string("default")
               : c.value == 0 ? std::string("exact")
                              : formatNumber(c.value, 6);
        out += c.aux == 610 ? " G61" : c.aux == 611 ? " G61.1" : " G64";
        break;
    case CommandKind::Stop:
        out += c.aux == 1 ? "stop M1" : "stop M0";
        break;
    case CommandKind::End:
        out += c.aux == 0 ? std::string("end %") : cat("end M", std::to_string(c.aux));
        break;
    case CommandKind::Spindle:
        out += "spindle M";
        out += std::to_string(c.aux);
        out += " S";
        out += formatNumber(c.value, 6);
        break;
    case CommandKind::ToolChange:
        out += "tool-change T";
        out += std::to_string(c.aux);
        break;
    case CommandKind::Message:
        out += "message \"";
        if (c.aux < program.texts.size())
            out += program.texts[c.aux];
        out += '"';
        break;
    }
}

void appendDiagnostics(std::string &out, const Program &program)
{
    for (const Diagnostic &d : program.diagnostics) {
        out += severityName(d.severity);
        out += ' ';
        out += std::to_string(d.line);
        out += ':';
        out += std::to_string(d.column);
        out += ' ';
        out += d.code;
        out += ": ";
        out += d.message;
        out += '\n';
    }
}

} // namespace

std::string dumpProgram(const Program &program)
{
    std::string out;
    out.reserve(64 + program.commands.size() * 80);
    out += "start";
    appendPosition(out, program.start);
    out += " tool-offset";
    appendVector(out, program.startToolOffset.x(), program.startToolOffset.y(),
                 program.startToolOffset.z());
    out += '\n';
    for (const Command &c : program.commands) {
        out += std::to_string(c.line);
        out += ':';
        out += std::to_string(c.column);
        out += ' ';
        appendCommand(out, program, c);
        out += '\n';
    }
    appendDiagnostics(out, program);
    return out;
}

} // namespace hexamill::gcode
