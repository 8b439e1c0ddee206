// `hexamill interpret`: the commands the G-code interpreter hands the planner, as the program
// dump, as JSON, or in the text form of LinuxCNC's `rs274 -g` (the canonical machine commands),
// so that HexaMill's interpreter can be compared line by line with LinuxCNC's own
// (tests/oracle/compare_rs274.py).

#include "cli/args.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "hexamill/common/format.h"
#include "hexamill/gcode/dump.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/gcode/tool_table.h"
#include "hexamill/validate/validator.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

namespace hexamill::cli {

namespace {

using gcode::CommandKind;
using gcode::MotionKind;
using gcode::Plane;
using gcode::Position;
using gcode::Program;

/// --start / --home X Y Z [A B C] (A B C default to 0).
bool positionFromArgs(const Args &args, const char *option, const char *what, Position &p,
                      std::ostream &err)
{
    const auto *v = args.values(option);
    if (!v)
        return true;
    double n[6] = {0, 0, 0, 0, 0, 0};
    if (!parseNumbers(*v, n, v->size(), "interpret", what, err))
        return false;
    p = {n[0], n[1], n[2], n[3], n[4], n[5]};
    return true;
}

// ---------------------------------------------------------------------------------------------
// --canon: the text of `rs274 -g`

/// Writes the canonical commands like rs274 does: "%5d " + the block's N word (or "N.....")
/// in 7 columns + the call, numbers with 4 decimals, positions in the program frame and units.
class CanonWriter
{
public:
    CanonWriter(const Program &program, const gcode::ParseOptions &options, std::ostream &out)
        : m_program(program)
        , m_options(options)
        , m_out(out)
    {}

    void write()
    {
        // The state LinuxCNC's interpreter reports when it starts (rs274 prints the same six
        // lines), here with the real G54 origin.
        const Position &g54 = m_options.workOffsets[0];
        emit("N.....", "USE_LENGTH_UNITS(CANON_UNITS_MM)");
        emit("N.....", "SET_G5X_OFFSET(1, " + list(g54, 6, 1.0) + ")");
        emit("N.....", "SET_G92_OFFSET(" + list(Position{}, 6, 1.0) + ")");
        emit("N.....", "SET_XY_ROTATION(0.0000)");
        emit("N.....", "SET_FEED_REFERENCE(CANON_XYZ)");
        emit("N.....", "ON_RESET()");
        m_last = m_program.start;
        std::size_t spline = 0;
        for (std::size_t i = 0; i < m_program.commands.size(); ++i) {
            const auto &splines = m_program.splines;
            if (spline < splines.size() && splines[spline].firstCommand == i
                && splines[spline].commandCount > 0) {
                i = nurbsFeed(splines[spline++]);
                continue;
            }
            command(i);
        }
    }

private:
    static std::string num(double v) { return formatNumber(v, 4); }

    /// The first `count` values of `p` divided by `unit` (X Y Z) or as they are (A B C).
    static std::string list(const Position &p, int count, double unit)
    {
        std::string s;
        for (int k = 0; k < count; ++k)
            s += (k ? ", " : "") + num(k < 3 ? p[std::size_t(k)] / unit : p[std::size_t(k)]);
        return s;
    }

    void emit(const std::string &n, const std::string &call)
    {
        char counter[16];
        std::snprintf(counter, sizeof counter, "%5d ", ++m_counter);
        std::string field = n;
        if (field.size() < 7)
            field.resize(7, ' ');
        m_out << counter << field << call << '\n';
    }

    gcode::CanonFrame frame(std::size_t i) const
    {
        return i < m_program.frames.size() ? m_program.frames[i] : gcode::CanonFrame{};
    }

    /// Program coordinates of a machine position in frame `f`.
    static Position programPosition(const Position &p, const gcode::CanonFrame &f)
    {
        Position out;
        for (std::size_t k = 0; k < 6; ++k)
            out[k] = k < 3 ? (p[k] - f.offset[k]) / f.unit : p[k] - f.offset[k];
        if (f.rotationDeg != 0.0) {
            // Turned back about the origin, then the G52/G92 offset (ARCHITECTURE.md §4.3).
            const double x = p[0] - (f.offset[0] - f.localX);
            const double y = p[1] - (f.offset[1] - f.localY);
            const double r = -f.rotationDeg * M_PI / 180.0;
            out[0] = (std::cos(r) * x - std::sin(r) * y - f.localX) / f.unit;
            out[1] = (std::sin(r) * x + std::cos(r) * y - f.localY) / f.unit;
        }
        return out;
    }

    void command(std::size_t i)
    {
        const gcode::Command &c = m_program.commands[i];
        const gcode::CanonFrame f = frame(i);
        const std::string n = nWord(i);
        if (f.unit != m_unit) {
            m_unit = f.unit;
            emit(n, m_unit == 1.0 ? "USE_LENGTH_UNITS(CANON_UNITS_MM)"
                                  : "USE_LENGTH_UNITS(CANON_UNITS_INCHES)");
        }
        switch (c.kind) {
        case CommandKind::Motion:
            motion(c, f, n);
            break;
        case CommandKind::Dwell:
            emit(n, "DWELL(" + num(c.value) + ")");
            break;
        case CommandKind::ToolOffset: {
            const Eigen::Vector3d d = (c.toolOffset() - m_options.baseToolOffset) / f.unit;
            emit(n, "USE_TOOL_LENGTH_OFFSET(" + num(d.x()) + " " + num(d.y()) + " " + num(d.z())
                        + ", 0.0000 0.0000 0.0000, 0.0000 0.0000 0.0000)");
            break;
        }
        case CommandKind::PathMode:
            if (c.aux == 610)
                emit(n, "SET_MOTION_CONTROL_MODE(CANON_EXACT_PATH)");
            else if (c.aux == 611)
                emit(n, "SET_MOTION_CONTROL_MODE(CANON_EXACT_STOP)");
            else
                emit(n, "SET_MOTION_CONTROL_MODE(CANON_CONTINUOUS, "
                            + formatNumber(c.value > 0 ? c.value / f.unit : 0.0, 6) + ")");
            break;
        case CommandKind::Stop:
            emit(n, c.aux == 1 ? "OPTIONAL_PROGRAM_STOP()" : "PROGRAM_STOP()");
            break;
        case CommandKind::End:
            if (c.aux == 0) {
                emit(n, "FINISH()"); // the closing %
                break;
            }
            if (c.aux == 30)
                emit(n, "PALLET_SHUTTLE()");
            emit(n, "PROGRAM_END()");
            break;
        case CommandKind::Spindle:
            if (c.aux == 5) {
                emit(n, "STOP_SPINDLE_TURNING(0)");
                break;
            }
            if (c.value != m_speed) {
                m_speed = c.value;
                emit(n, "SET_SPINDLE_SPEED(0, " + num(c.value) + ")");
            }
            emit(n,
                 c.aux == 3 ? "START_SPINDLE_CLOCKWISE(0)" : "START_SPINDLE_COUNTERCLOCKWISE(0)");
            break;
        case CommandKind::ToolChange:
            emit(n, "SELECT_TOOL(" + std::to_string(c.aux) + ")");
            emit(n, "START_CHANGE()");
            emit(n, "CHANGE_TOOL(" + std::to_string(c.aux) + ")");
            break;
        case CommandKind::Message: {
            const std::string text = c.aux < m_program.texts.size() ? m_program.texts[c.aux] : "";
            if (c.flags & gcode::kPrintOnly)
                m_out << text << '\n'; // rs274 prints (PRINT, ...) bare, without a number
            else
                emit(n, "MESSAGE(\"" + text + "\")");
            break;
        }
        }
    }

    /// A spline (G5, G5.1, G5.2 ... G5.3): LinuxCNC's canon gets one NURBS_FEED with the
    /// number of control points (rs274 -g prints nothing else of it); its arcs are skipped.
    /// Returns the index of the spline's last command.
    std::size_t nurbsFeed(const gcode::SplineRun &run)
    {
        const std::size_t first = run.firstCommand;
        const std::size_t last = first + run.commandCount - 1;
        const gcode::CanonFrame f = frame(first);
        const std::string n = nWord(first);
        if (f.unit != m_unit) {
            m_unit = f.unit;
            emit(n, m_unit == 1.0 ? "USE_LENGTH_UNITS(CANON_UNITS_MM)"
                                  : "USE_LENGTH_UNITS(CANON_UNITS_INCHES)");
        }
        // In G93 LinuxCNC sets no feed rate for a NURBS.
        const double feed = m_program.commands[first].value / f.unit;
        if (!run.inverseTime && feed != m_feed) {
            m_feed = feed;
            emit(n, "SET_FEED_RATE(" + num(feed) + ")");
        }
        emit(n, "NURBS_FEED(" + std::to_string(run.controlPoints) + ", ...)");
        m_last = m_program.commands[last].end;
        return last;
    }

    void motion(const gcode::Command &c, const gcode::CanonFrame &f, const std::string &n)
    {
        const Position p = programPosition(c.end, f);
        struct Advance
        {
            Position &last;
            const Position &to;
            ~Advance() { last = to; }
        } advance{m_last, c.end};
        if (c.motion == MotionKind::Rapid) {
            emit(n, "STRAIGHT_TRAVERSE(" + list(p, 6, 1.0) + ")");
            return;
        }
        // Inverse time (G93): LinuxCNC's canon gets the rate that finishes the move in 1/F
        // minutes, the move's length (XYZ, or ABC when only those move) times F.
        const double feed
            = c.flags & gcode::kInverseTime ? c.value * moveLength(c) / f.unit : c.value / f.unit;
        if (feed != m_feed) {
            m_feed = feed;
            emit(n, "SET_FEED_RATE(" + num(feed) + ")");
        }
        if (c.flags & gcode::kProbe) {
            emit(n, "TURN_PROBE_ON()");
            emit(n, "STRAIGHT_PROBE(" + list(p, 6, 1.0) + ")");
            emit(n, "TURN_PROBE_OFF()");
            return;
        }
        if (!c.isArc()) {
            emit(n, "STRAIGHT_FEED(" + list(p, 6, 1.0) + ")");
            return;
        }
        if (c.aux >= m_program.arcs.size())
            return;
        const gcode::ArcData &arc = m_program.arcs[c.aux];
        Position centre{arc.centre.x(), arc.centre.y(), arc.centre.z(), 0, 0, 0};
        centre = programPosition(centre, f);
        // LinuxCNC's order: the plane's first and second axis, then the one along its normal
        // (G17 X Y Z, G18 Z X Y, G19 Y Z X); the rotation is +turns counter-clockwise (G3) and
        // -turns clockwise (G2).
        int first = 0, second = 1, normal = 2;
        if (c.plane == Plane::ZX) {
            first = 2, second = 0, normal = 1;
        } else if (c.plane == Plane::YZ) {
            first = 1, second = 2, normal = 0;
        }
        if (c.plane != m_plane) {
            m_plane = c.plane;
            emit(n, c.plane == Plane::XY   ? "SELECT_PLANE(CANON_PLANE_XY)"
                    : c.plane == Plane::ZX ? "SELECT_PLANE(CANON_PLANE_XZ)"
                                           : "SELECT_PLANE(CANON_PLANE_YZ)");
        }
        const int turns = static_cast<int>(arc.extraTurns) + 1;
        const int rotation = c.motion == MotionKind::ArcCCW ? turns : -turns;
        auto at = [](const Position &q, int k) { return num(q[std::size_t(k)]); };
        emit(n, "ARC_FEED(" + at(p, first) + ", " + at(p, second) + ", " + at(centre, first) + ", "
                    + at(centre, second) + ", " + std::to_string(rotation) + ", " + at(p, normal)
                    + ", " + at(p, 3) + ", " + at(p, 4) + ", " + at(p, 5) + ")");
    }

    /// The length of a motion from the previous one's end [mm, or degrees for a rotary-only
    /// move], as LinuxCNC measures it for inverse time feeds.
    double moveLength(const gcode::Command &c) const
    {
        const Position &from = m_last;
        double linear = 0.0, rotary = 0.0;
        for (std::size_t k = 0; k < 3; ++k)
            linear += (c.end[k] - from[k]) * (c.end[k] - from[k]);
        for (std::size_t k = 3; k < 6; ++k)
            rotary += (c.end[k] - from[k]) * (c.end[k] - from[k]);
        if (c.isArc() && c.aux < m_program.arcs.size()) {
            const gcode::ArcData &arc = m_program.arcs[c.aux];
            int a = 0, b = 1, n = 2;
            if (c.plane == Plane::ZX) {
                a = 2, b = 0, n = 1;
            } else if (c.plane == Plane::YZ) {
                a = 1, b = 2, n = 0;
            }
            const double sa = from[std::size_t(a)] - arc.centre[a];
            const double sb = from[std::size_t(b)] - arc.centre[b];
            const double ea = c.end[std::size_t(a)] - arc.centre[a];
            const double eb = c.end[std::size_t(b)] - arc.centre[b];
            double sweep = std::atan2(sa * eb - sb * ea, sa * ea + sb * eb);
            const bool ccw = c.motion == MotionKind::ArcCCW;
            if (ccw && sweep <= 0)
                sweep += 2 * M_PI;
            if (!ccw && sweep >= 0)
                sweep -= 2 * M_PI;
            sweep = std::fabs(sweep) + 2 * M_PI * arc.extraTurns;
            const double radius = std::hypot(sa, sb);
            const double rise = c.end[std::size_t(n)] - from[std::size_t(n)];
            return std::hypot(radius * sweep, rise);
        }
        return linear > 0 ? std::sqrt(linear) : std::sqrt(rotary);
    }

    /// "N10" when the command's block starts with an N word, else "N.....".
    std::string nWord(std::size_t i)
    {
        const gcode::Command &c = m_program.commands[i];
        const std::string_view text = sourceLine(m_program.runOf(i).file, c.line);
        std::size_t k = 0;
        auto blanks = [&] {
            while (k < text.size() && (text[k] == ' ' || text[k] == '\t'))
                ++k;
        };
        blanks();
        if (k < text.size() && text[k] == '/') {
            ++k;
            blanks();
        }
        if (k >= text.size() || (text[k] != 'N' && text[k] != 'n'))
            return "N.....";
        ++k;
        std::string digits;
        for (; k < text.size(); ++k) {
            if (text[k] >= '0' && text[k] <= '9')
                digits += text[k];
            else if (text[k] != ' ' && text[k] != '\t')
                break;
        }
        return digits.empty() ? "N....." : "N" + digits;
    }

    std::string_view sourceLine(std::uint32_t file, std::uint32_t line)
    {
        if (m_sources.size() <= file)
            m_sources.resize(file + 1);
        auto &source = m_sources[file];
        if (!source) {
            source.emplace();
            if (file < m_program.files.size()) {
                std::ifstream in(m_program.files[file], std::ios::binary);
                source->text.assign(std::istreambuf_iterator<char>(in),
                                    std::istreambuf_iterator<char>());
            }
            const std::string_view t = source->text;
            std::size_t from = 0;
            while (from < t.size()) {
                std::size_t end = t.find_first_of("\r\n", from);
                if (end == std::string_view::npos)
                    end = t.size();
                source->lines.push_back(t.substr(from, end - from));
                from = end + (t.compare(end, 2, "\r\n") == 0 ? 2 : 1);
            }
        }
        return line >= 1 && line <= source->lines.size() ? source->lines[line - 1]
                                                         : std::string_view{};
    }

    struct Source
    {
        std::string text;
        std::vector<std::string_view> lines;
    };

    const Program &m_program;
    const gcode::ParseOptions &m_options;
    std::ostream &m_out;
    int m_counter = 0;
    double m_unit = 1.0;
    double m_feed = NAN;
    double m_speed = NAN;
    Position m_last; ///< the end of the last motion [machine mm, deg]
    Plane m_plane = Plane::XY;
    std::vector<std::optional<Source>> m_sources;
};

// ---------------------------------------------------------------------------------------------
// --json

nlohmann::json commandJson(const Program &p, const gcode::Command &c, std::size_t index)
{
    nlohmann::json j = {{"file", p.runOf(index).file},
                        {"line", c.line},
                        {"column", c.column},
                        {"kind", std::string(gcode::commandKindName(c.kind))}};
    switch (c.kind) {
    case CommandKind::Motion: {
        j["motion"] = std::string(gcode::motionKindName(c.motion));
        j["end"] = c.end;
        j["feed"]
            = c.motion == MotionKind::Rapid ? nlohmann::json(nullptr) : nlohmann::json(c.value);
        j["inverseTime"] = (c.flags & gcode::kInverseTime) != 0;
        j["home"] = (c.flags & gcode::kHomeMove) != 0;
        j["machineCoords"] = (c.flags & gcode::kMachineCoords) != 0;
        if (c.isArc() && c.aux < p.arcs.size()) {
            const gcode::ArcData &a = p.arcs[c.aux];
            j["plane"] = std::string(gcode::planeName(c.plane));
            j["centre"] = {a.centre.x(), a.centre.y(), a.centre.z()};
            j["turns"] = a.extraTurns + 1;
        }
        break;
    }
    case CommandKind::Dwell:
        j["seconds"] = c.value;
        break;
    case CommandKind::ToolOffset:
        j["toolOffset"] = {c.end[0], c.end[1], c.end[2]};
        j["tool"] = c.aux;
        j["lengthMm"] = c.value;
        break;
    case CommandKind::PathMode:
        j["code"] = c.aux == 610 ? "G61" : c.aux == 611 ? "G61.1" : "G64";
        j["toleranceMm"] = c.value < 0 ? nlohmann::json(nullptr) : nlohmann::json(c.value);
        break;
    case CommandKind::Stop:
        j["optional"] = c.aux == 1;
        break;
    case CommandKind::End:
        j["code"] = c.aux == 0 ? std::string("%") : "M" + std::to_string(c.aux);
        break;
    case CommandKind::Spindle:
        j["code"] = "M" + std::to_string(c.aux);
        j["speed"] = c.value;
        break;
    case CommandKind::ToolChange:
        j["tool"] = c.aux;
        break;
    case CommandKind::Message:
        j["text"] = c.aux < p.texts.size() ? p.texts[c.aux] : std::string();
        j["debug"] = (c.flags & gcode::kDebugMessage) != 0;
        j["printOnly"] = (c.flags & gcode::kPrintOnly) != 0;
        break;
    }
    return j;
}

nlohmann::json programJson(const Program &p)
{
    nlohmann::json commands = nlohmann::json::array();
    for (std::size_t i = 0; i < p.commands.size(); ++i)
        commands.push_back(commandJson(p, p.commands[i], i));
    nlohmann::json diagnostics = nlohmann::json::array();
    for (const Diagnostic &d : p.diagnostics)
        diagnostics.push_back({{"file", d.file},
                               {"line", d.line},
                               {"column", d.column},
                               {"severity", std::string(severityName(d.severity))},
                               {"code", d.code},
                               {"message", d.message}});
    return {
        {"format", "hexamill-interpretation"},
        {"version", 1},
        {"file", p.fileName},
        {"files", p.files},
        {"valid", !p.hasErrors()},
        {"lines", p.lineCount},
        {"start",
         {{"position", p.start},
          {"toolOffset", {p.startToolOffset.x(), p.startToolOffset.y(), p.startToolOffset.z()}}}},
        {"commands", commands},
        {"diagnostics", diagnostics}};
}

} // namespace

ExitCode runInterpret(const std::vector<std::string> &tokens, std::ostream &out, std::ostream &err)
{
    std::string error;
    const auto args = parseArgs(tokens,
                                {{"--machine", 1, 1},
                                 {"--work-offset", 3, 6},
                                 {"--tool-table", 1, 1},
                                 {"--tool-units", 1, 1},
                                 {"--subroutine-path", 1, 1},
                                 {"--start", 3, 6},
                                 {"--home", 3, 6},
                                 {"--canon", 0, 0},
                                 {"--json", 0, 0}},
                                error);
    if (!args) {
        err << "hexamill interpret: " << error << '\n';
        return ExitCode::Usage;
    }
    if (args->positional.size() != 1) {
        err << "hexamill interpret: expected one FILE (see hexamill --help)\n";
        return ExitCode::Usage;
    }
    if (args->has("--canon") && args->has("--json")) {
        err << "hexamill interpret: --canon and --json exclude each other\n";
        return ExitCode::Usage;
    }
    const std::string file = args->positional.front();
    Position workOffset;
    if (!workOffsetFromArgs(*args, workOffset, "interpret", err))
        return ExitCode::Usage;
    const auto machine = machineFromArgs(*args, err);
    if (!machine)
        return ExitCode::Usage;

    gcode::ParseOptions po = validate::parseOptionsFor(*machine, workOffset);
    po.fileName = file;
    po.recordFrames = args->has("--canon");
    if (!positionFromArgs(*args, "--start", "--start X Y Z [A B C]", po.start, err)
        || !positionFromArgs(*args, "--home", "--home X Y Z [A B C]", po.home, err))
        return ExitCode::Usage;
    if (const auto *s = args->values("--subroutine-path"))
        po.subroutinePath = splitSearchPath(s->front());
    double mmPerToolUnit = 1.0;
    if (const auto *u = args->values("--tool-units")) {
        if (u->front() == "inch")
            mmPerToolUnit = 25.4;
        else if (u->front() != "mm") {
            err << "hexamill interpret: --tool-units is mm or inch, not '" << u->front() << "'\n";
            return ExitCode::Usage;
        }
    }
    if (const auto *t = args->values("--tool-table")) {
        const gcode::ToolTableFile table = gcode::readToolTable(t->front(), mmPerToolUnit);
        for (const Diagnostic &d : table.diagnostics)
            err << formatDiagnostic(d) << '\n';
        if (table.hasErrors()) {
            err << "hexamill interpret: the tool table " << t->front() << " has errors\n";
            return ExitCode::Usage;
        }
        po.tools = table.tools;
    } else if (args->has("--tool-units")) {
        err << "hexamill interpret: --tool-units needs --tool-table\n";
        return ExitCode::Usage;
    }
    {
        std::ifstream f(file, std::ios::binary);
        if (!f) {
            err << "hexamill interpret: cannot read " << file << '\n';
            return ExitCode::Usage;
        }
    }

    const Program program = gcode::parseFile(file, po);
    for (const Diagnostic &d : program.diagnostics)
        err << formatDiagnostic(d) << '\n';
    if (args->has("--json"))
        out << programJson(program).dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
            << '\n';
    else if (args->has("--canon"))
        CanonWriter(program, po, out).write();
    else
        out << gcode::dumpProgram(program);
    return program.hasErrors() ? ExitCode::Failure : ExitCode::Ok;
}

} // namespace hexamill::cli
