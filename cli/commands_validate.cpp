#include "cli/args.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "hexamill/common/format.h"
#include "hexamill/common/units.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/motion/trajectory.h"
#include "hexamill/validate/placement.h"
#include "hexamill/validate/validator.h"
#include "hexamill/validate/workspace.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>

namespace hexamill::cli {

namespace {

/// "1:23.456 (83.456 s)", "unknown" when not finite.
std::string duration(double seconds)
{
    if (!std::isfinite(seconds))
        return "unknown";
    return formatDuration(seconds, 3, 3) + " (" + formatNumber(seconds, 3) + " s)";
}

void printSummary(const validate::Report &r, const std::string &file, std::ostream &out)
{
    const validate::Summary &s = r.summary;
    auto note = [&](const std::string &code, const std::string &text) {
        out << file << ": note: " << code << ": " << text << '\n';
    };
    auto deg = [](double rad) { return formatNumber(radToDeg(rad), 3); };
    note("summary", std::string(s.valid ? "valid" : "invalid") + " (" + std::to_string(s.errors)
                        + " errors, " + std::to_string(s.warnings) + " warnings; "
                        + std::to_string(s.lines) + " lines, " + std::to_string(s.motions)
                        + " moves)");
    if (!r.planned)
        return;
    note("summary.cycle-time", duration(s.cycleTimeS));
    note("summary.path-length", formatNumber(s.pathLengthMm, 3) + " mm");
    note("summary.envelope",
         "X [" + formatNumber(s.envelopeMin.x(), 3) + ", " + formatNumber(s.envelopeMax.x(), 3)
             + "] Y [" + formatNumber(s.envelopeMin.y(), 3) + ", "
             + formatNumber(s.envelopeMax.y(), 3) + "] Z [" + formatNumber(s.envelopeMin.z(), 3)
             + ", " + formatNumber(s.envelopeMax.z(), 3) + "] mm; A [" + deg(s.anglesMinRad.x())
             + ", " + deg(s.anglesMaxRad.x()) + "] B [" + deg(s.anglesMinRad.y()) + ", "
             + deg(s.anglesMaxRad.y()) + "] C [" + deg(s.anglesMinRad.z()) + ", "
             + deg(s.anglesMaxRad.z()) + "] deg");
    std::string legs;
    for (int i = 0; i < 6; ++i)
        legs += (i ? "; " : "") + std::to_string(i + 1) + " [" + formatNumber(s.legs[i].minMm, 3)
                + ", " + formatNumber(s.legs[i].maxMm, 3) + "]";
    note("summary.legs", legs + " mm");
    note("summary.margins", "stroke " + formatNumber(s.worstStrokeMarginMm, 3) + " mm (actuator "
                                + std::to_string(s.worstStrokeLeg + 1) + ", line "
                                + std::to_string(s.worstStrokeLine) + "); joints "
                                + formatNumber(radToDeg(s.worstJointMarginRad), 2) + " deg (line "
                                + std::to_string(s.worstJointLine) + "); condition number "
                                + formatNumber(s.maxConditionNumber, 2) + " (line "
                                + std::to_string(s.maxConditionLine) + "); leg clearance "
                                + formatNumber(s.minLegClearanceMm, 1) + " mm (actuators "
                                + std::to_string(s.minLegClearancePair[0] + 1) + " and "
                                + std::to_string(s.minLegClearancePair[1] + 1) + ")");
    std::string limits;
    double total = 0.0;
    const auto uses = validate::bindingLimitsInReportOrder(s);
    for (const auto &[key, use] : uses)
        total += use.seconds;
    for (const auto &[key, use] : uses)
        limits += (limits.empty() ? "" : ", ") + motion::limitName(key) + " "
                  + formatNumber(total > 0 ? 100.0 * use.seconds / total : 0.0, 1) + " %";
    if (!limits.empty())
        note("summary.limits", "time bound by " + limits);
}

bool readable(const std::string &path, std::ostream &err, const char *command)
{
    std::ifstream f(path, std::ios::binary);
    if (!f) {
        err << "hexamill " << command << ": cannot read " << path << '\n';
        return false;
    }
    return true;
}

} // namespace

bool workOffsetFromArgs(const Args &args, gcode::Position &offset, const char *command,
                        std::ostream &err)
{
    offset = {};
    if (const auto *w = args.values("--work-offset")) {
        double v[6] = {0, 0, 0, 0, 0, 0};
        if (!parseNumbers(*w, v, w->size(), command, "--work-offset X Y Z [A B C]", err))
            return false;
        for (std::size_t i = 0; i < w->size(); ++i)
            offset[i] = v[i];
    }
    return true;
}

ExitCode runValidate(const std::vector<std::string> &tokens, std::ostream &out, std::ostream &err)
{
    std::string error;
    const auto args = parseArgs(tokens,
                                {{"--machine", 1, 1},
                                 {"--work-offset", 3, 6},
                                 {"--subroutine-path", 1, 1},
                                 {"--strict", 0, 0},
                                 {"--place", 0, 0},
                                 {"--paper", 0, 0},
                                 {"--json", 0, 0}},
                                error);
    if (!args) {
        err << "hexamill validate: " << error << '\n';
        return ExitCode::Usage;
    }
    if (args->positional.size() != 1) {
        err << "hexamill validate: expected one FILE (see hexamill --help)\n";
        return ExitCode::Usage;
    }
    const std::string file = args->positional.front();
    gcode::Position workOffset;
    if (!workOffsetFromArgs(*args, workOffset, "validate", err))
        return ExitCode::Usage;
    const auto machine = machineFromArgs(*args, err);
    if (!machine)
        return ExitCode::Usage;
    if (!readable(file, err, "validate"))
        return ExitCode::Usage;

    validate::ValidateOptions vo;
    vo.strict = args->has("--strict");
    vo.paperMode = args->has("--paper");
    gcode::ParseOptions po = validate::parseOptionsFor(*machine, workOffset);
    if (const auto *sp = args->values("--subroutine-path"))
        po.subroutinePath = splitSearchPath(sp->front());
    po.fileName = file;

    nlohmann::json placementJson;
    if (args->has("--place")) {
        gcode::ParseOptions zero = po;
        zero.workOffsets[0] = {};
        const gcode::Program base = gcode::parseFile(file, zero);
        const validate::Placement place = validate::placeProgram(base, *machine);
        placementJson = {{"found", place.found},
                         {"offset", place.offset},
                         {"gcode", validate::placementGcode(place.offset)},
                         {"marginMm", place.marginMm},
                         {"samples", place.samples},
                         {"obstacle", place.obstacle},
                         {"obstacleLines", place.obstacleLines}};
        if (!args->has("--json")) {
            if (place.found) {
                out << file << ": note: placement: " << validate::placementGcode(place.offset)
                    << " (worst stroke margin " << formatNumber(place.marginMm, 3) << " mm on "
                    << place.samples << " sampled poses)\n";
            } else {
                out << file << ": error: placement.none: " << place.obstacle;
                if (!place.obstacleLines.empty()) {
                    out << "; lines out of reach:";
                    for (std::uint32_t l : place.obstacleLines)
                        out << ' ' << l;
                }
                out << '\n';
            }
        }
        if (!place.found) {
            if (args->has("--json"))
                out << nlohmann::json{{"format", "hexamill-validation"},
                                      {"version", 1},
                                      {"file", file},
                                      {"valid", false},
                                      {"placement", placementJson}}
                           .dump(2)
                    << '\n';
            return ExitCode::Failure;
        }
        po.workOffsets[0] = place.offset;
    }

    // Only the report is needed: planned and checked in bounded windows (memory does not grow
    // with the program beyond the Program).
    validate::StreamReportStats stats;
    const validate::Report report = validate::validateFileReport(file, *machine, po, vo, &stats);
    if (stats.fellBack)
        err << "hexamill validate: note: the streamed plan was not confirmed; validated on the "
               "whole trajectory instead (please report this program)\n";

    if (args->has("--json")) {
        nlohmann::json j = nlohmann::json::parse(validate::reportToJson(report));
        if (!placementJson.is_null())
            j["placement"] = placementJson;
        out << j.dump(2) << '\n';
    } else {
        for (const Diagnostic &d : report.diagnostics)
            out << formatDiagnostic(d) << '\n';
        printSummary(report, file, out);
    }
    return report.valid() ? ExitCode::Ok : ExitCode::Failure;
}

ExitCode runWorkspace(const std::vector<std::string> &tokens, std::ostream &out, std::ostream &err)
{
    std::string error;
    const auto args = parseArgs(tokens,
                                {{"--machine", 1, 1},
                                 {"--orientation", 3, 3},
                                 {"--step", 1, 1},
                                 {"--csv", 1, 1},
                                 {"--json", 0, 0}},
                                error);
    if (!args) {
        err << "hexamill workspace: " << error << '\n';
        return ExitCode::Usage;
    }
    if (!args->positional.empty()) {
        err << "hexamill workspace: unexpected argument '" << args->positional.front() << "'\n";
        return ExitCode::Usage;
    }
    const auto machine = machineFromArgs(*args, err);
    if (!machine)
        return ExitCode::Usage;
    validate::WorkspaceOptions wo;
    if (const auto *o = args->values("--orientation")) {
        double v[3];
        if (!parseNumbers(*o, v, 3, "workspace", "--orientation A B C", err))
            return ExitCode::Usage;
        wo.angles = {degToRad(v[0]), degToRad(v[1]), degToRad(v[2])};
    }
    if (const auto *s = args->values("--step")) {
        double v;
        if (!parseNumbers(*s, &v, 1, "workspace", "--step MM", err))
            return ExitCode::Usage;
        if (!(v >= 0.1 && v <= 1000.0)) {
            err << "hexamill workspace: --step must be between 0.1 and 1000 mm\n";
            return ExitCode::Usage;
        }
        wo.stepMm = v;
    }
    const validate::Workspace ws = validate::computeWorkspace(*machine, wo);
    if (ws.tooLarge) {
        err << "hexamill workspace: the grid is too large at this step; use a larger --step\n";
        return ExitCode::Usage;
    }
    const std::uint64_t total = std::uint64_t(ws.nx) * ws.ny * ws.nz;
    if (const auto *csv = args->values("--csv")) {
        std::ofstream f(csv->front());
        if (!f) {
            err << "hexamill workspace: cannot write " << csv->front() << '\n';
            return ExitCode::Usage;
        }
        f << "x_mm,y_mm,z_mm,stroke_margin_mm\n";
        for (int z = 0; z < ws.nz; ++z)
            for (int y = 0; y < ws.ny; ++y)
                for (int x = 0; x < ws.nx; ++x) {
                    const std::size_t i = ws.index(x, y, z);
                    if (!ws.reachable(i))
                        continue;
                    const Eigen::Vector3d p = ws.point(x, y, z);
                    f << formatNumber(p.x(), 3) << ',' << formatNumber(p.y(), 3) << ','
                      << formatNumber(p.z(), 3) << ',' << formatNumber(ws.margin[i], 3) << '\n';
                }
        if (!f) {
            err << "hexamill workspace: writing " << csv->front() << " failed\n";
            return ExitCode::Usage;
        }
    }
    if (args->has("--json")) {
        nlohmann::json j
            = {{"format", "hexamill-workspace"},
               {"version", 1},
               {"orientationDeg",
                {radToDeg(wo.angles.x()), radToDeg(wo.angles.y()), radToDeg(wo.angles.z())}},
               {"stepMm", ws.stepMm},
               {"gridPoints", total},
               {"reachablePoints", ws.reachableCount},
               {"volumeMm3", ws.volumeMm3},
               {"boundsMm",
                {{"min", {ws.min.x(), ws.min.y(), ws.min.z()}},
                 {"max", {ws.max.x(), ws.max.y(), ws.max.z()}}}}};
        out << j.dump(2) << '\n';
        return ExitCode::Ok;
    }
    out << "orientation: A " << formatNumber(radToDeg(wo.angles.x()), 3) << " B "
        << formatNumber(radToDeg(wo.angles.y()), 3) << " C "
        << formatNumber(radToDeg(wo.angles.z()), 3) << " deg\n";
    out << "grid: " << ws.nx << " x " << ws.ny << " x " << ws.nz << " points, step "
        << formatNumber(ws.stepMm, 3) << " mm\n";
    out << "reachable: " << ws.reachableCount << " of " << total << " points\n";
    out << "volume: " << formatNumber(ws.volumeMm3, 0) << " mm^3 ("
        << formatNumber(ws.volumeMm3 * 1e-6, 3) << " litres)\n";
    if (ws.reachableCount > 0)
        out << "bounds: X [" << formatNumber(ws.min.x(), 3) << ", " << formatNumber(ws.max.x(), 3)
            << "] Y [" << formatNumber(ws.min.y(), 3) << ", " << formatNumber(ws.max.y(), 3)
            << "] Z [" << formatNumber(ws.min.z(), 3) << ", " << formatNumber(ws.max.z(), 3)
            << "] mm\n";
    return ExitCode::Ok;
}

} // namespace hexamill::cli
