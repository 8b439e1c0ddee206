#include "hexamill/validate/stock.h"

#include "hexamill/common/units.h"
#include "validate/codes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace hexamill::validate {

namespace {

constexpr double kStockEpsMm = 1e-6;
/// A stock is at least this thick, so that a program that only cuts at its top has a box.
constexpr double kMinStockThicknessMm = 1.0;

Eigen::Vector3d turnedAboutZ(const Eigen::Vector3d &p, double deg)
{
    if (deg == 0.0)
        return p;
    const double c = std::cos(degToRad(deg)), s = std::sin(degToRad(deg));
    return {c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z()};
}

Eigen::Vector3d xyz(const gcode::Position &p)
{
    return {p[0], p[1], p[2]};
}

/// A running box.
struct Extent
{
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;

    void add(const Eigen::Vector3d &p)
    {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    bool empty() const { return !(lo.x() <= hi.x()); }
};

/// One cutting move in work coordinates: a line, or an arc with its extremes.
struct CutMove
{
    Eigen::Vector3d start, end;
    Extent box; ///< the whole move (an arc's true extremes)
    double toolRadiusMm = 0.0;
    bool arc = false;
};

/// Plane axes (first, second, normal) of a Command's plane.
void planeAxes(gcode::Plane plane, int &a, int &b, int &n)
{
    switch (plane) {
    case gcode::Plane::XY:
        a = 0, b = 1, n = 2;
        return;
    case gcode::Plane::ZX:
        a = 2, b = 0, n = 1;
        return;
    case gcode::Plane::YZ:
        a = 1, b = 2, n = 0;
        return;
    }
}

/// The extremes of an arc (start, end, centre in work coordinates): the ends and every
/// quadrant point its sweep passes.
Extent arcExtent(const Eigen::Vector3d &s, const Eigen::Vector3d &e, const Eigen::Vector3d &c,
                 gcode::Plane plane, bool ccw, std::uint32_t extraTurns)
{
    int a = 0, b = 1, n = 2;
    planeAxes(plane, a, b, n);
    Extent box;
    box.add(s);
    box.add(e);
    const double rs = std::hypot(s[a] - c[a], s[b] - c[b]);
    const double re = std::hypot(e[a] - c[a], e[b] - c[b]);
    const double r = std::max(rs, re); // (a spiral when they differ: the larger one bounds it)
    const double t0 = std::atan2(s[b] - c[b], s[a] - c[a]);
    const double t1 = std::atan2(e[b] - c[b], e[a] - c[a]);
    double sweep = ccw ? t1 - t0 : t0 - t1;
    while (sweep <= 1e-12)
        sweep += 2.0 * kPi;
    sweep += 2.0 * kPi * extraTurns;
    for (int q = 0; q < 4; ++q) {
        const double angle = q * 0.5 * kPi;
        double d = ccw ? angle - t0 : t0 - angle;
        d -= 2.0 * kPi * std::floor(d / (2.0 * kPi));
        if (d > sweep)
            continue;
        Eigen::Vector3d p = s;
        p[a] = c[a] + r * std::cos(angle);
        p[b] = c[b] + r * std::sin(angle);
        p[n] = s[n] + (e[n] - s[n]) * (d / sweep);
        box.add(p);
    }
    return box;
}

/// The feed moves that cut (no rapids, G53, home or probe moves), in work coordinates, with
/// the radius of the tool in the spindle.
std::vector<CutMove> cuttingMoves(const gcode::Program &program, const StockFrame &frame,
                                  const gcode::ToolTable &tools)
{
    std::vector<CutMove> moves;
    Eigen::Vector3d at = frame.toWork(xyz(program.start));
    double radius = 0.0;
    constexpr std::uint8_t kNotCuts = gcode::kHomeMove | gcode::kMachineCoords | gcode::kProbe;
    for (const gcode::Command &c : program.commands) {
        if (c.kind == gcode::CommandKind::ToolChange) {
            const auto tool = tools.find(int(c.aux));
            radius = tool == tools.end() ? 0.0 : 0.5 * std::max(0.0, tool->second.diameterMm);
            continue;
        }
        if (!c.isMotion())
            continue;
        const Eigen::Vector3d end = frame.toWork(xyz(c.end));
        if (c.motion != gcode::MotionKind::Rapid && !(c.flags & kNotCuts)) {
            CutMove m{at, end, {}, radius, c.isArc()};
            if (c.isArc() && c.aux < program.arcs.size()) {
                m.box = arcExtent(at, end, frame.toWork(program.arcs[c.aux].centre), c.plane,
                                  c.motion == gcode::MotionKind::ArcCCW,
                                  program.arcs[c.aux].extraTurns);
            } else {
                m.box.add(at);
                m.box.add(end);
            }
            moves.push_back(m);
        }
        at = end;
    }
    return moves;
}

/// The stock's top: Z0 when the cuts go below it, else the highest horizontal feed.
double stockTop(const std::vector<CutMove> &moves, double lowest)
{
    if (lowest < -kStockEpsMm)
        return 0.0;
    double top = -std::numeric_limits<double>::infinity(), highestEnd = top;
    for (const CutMove &m : moves) {
        highestEnd = std::max(highestEnd, m.end.z());
        const bool level = std::abs(m.end.z() - m.start.z()) <= kStockEpsMm;
        const bool travels
            = std::hypot(m.end.x() - m.start.x(), m.end.y() - m.start.y()) > kStockEpsMm;
        if (level && travels)
            top = std::max(top, m.end.z());
    }
    return std::isfinite(top) ? top : highestEnd;
}

/// Adds the part of a move at or below `top` (in XY, grown by the tool radius).
void addBelow(const CutMove &m, double top, Extent &xy)
{
    if (m.box.lo.z() > top + kStockEpsMm)
        return; // in the air
    Extent part;
    // (An arc that rises above the top, a helical entry, counts whole.)
    if (m.box.hi.z() <= top + kStockEpsMm || m.arc) {
        part = m.box;
    } else {
        // A line from above the top: from where it crosses the top.
        const Eigen::Vector3d &hiEnd = m.start.z() > m.end.z() ? m.start : m.end;
        const Eigen::Vector3d &loEnd = m.start.z() > m.end.z() ? m.end : m.start;
        const double t = (hiEnd.z() - top) / (hiEnd.z() - loEnd.z());
        part.add(loEnd);
        part.add(hiEnd + t * (loEnd - hiEnd));
    }
    const Eigen::Vector3d grow(m.toolRadiusMm, m.toolRadiusMm, 0.0);
    xy.add(part.lo - grow);
    xy.add(part.hi + grow);
}

} // namespace

Eigen::Vector3d StockFrame::toMachine(const Eigen::Vector3d &work) const
{
    return origin + turnedAboutZ(work + local, rotationDeg);
}

Eigen::Vector3d StockFrame::toWork(const Eigen::Vector3d &machine) const
{
    return turnedAboutZ(machine - origin, -rotationDeg) - local;
}

StockFrame stockFrameOf(const gcode::ModalState &modal)
{
    StockFrame f;
    f.origin = xyz(modal.workOrigin);
    f.local = xyz(modal.localOffset);
    f.rotationDeg = modal.rotationDeg;
    return f;
}

StockFrame firstMoveFrame(const gcode::Program &program)
{
    for (std::size_t i = 0; i < program.commands.size(); ++i)
        if (program.commands[i].isMotion())
            return stockFrameOf(program.modalAt(i));
    return stockFrameOf(program.endModal);
}

std::optional<StockBox> stockFromExtents(const gcode::Program &program, const StockFrame &frame,
                                         const gcode::ToolTable &tools)
{
    const std::vector<CutMove> moves = cuttingMoves(program, frame, tools);
    if (moves.empty())
        return std::nullopt;
    double lowest = std::numeric_limits<double>::infinity();
    for (const CutMove &m : moves)
        lowest = std::min(lowest, m.box.lo.z());
    const double top = stockTop(moves, lowest);
    Extent xy;
    for (const CutMove &m : moves)
        addBelow(m, top, xy);
    if (xy.empty() || !std::isfinite(lowest))
        return std::nullopt;
    StockBox box;
    box.min = {xy.lo.x(), xy.lo.y(), std::min(lowest, top - kMinStockThicknessMm)};
    box.max = {xy.hi.x(), xy.hi.y(), top};
    // A cut along one line (a slot along X) still has a width: the thickness's minimum.
    for (int i = 0; i < 2; ++i)
        if (box.max[i] - box.min[i] < kMinStockThicknessMm) {
            const double mid = 0.5 * (box.max[i] + box.min[i]);
            box.min[i] = mid - 0.5 * kMinStockThicknessMm;
            box.max[i] = mid + 0.5 * kMinStockThicknessMm;
        }
    return box;
}

StockBox machineBounds(const StockBox &stock, const StockFrame &frame)
{
    Extent e;
    for (int k = 0; k < 8; ++k)
        e.add(frame.toMachine({k & 1 ? stock.max.x() : stock.min.x(),
                               k & 2 ? stock.max.y() : stock.min.y(),
                               k & 4 ? stock.max.z() : stock.min.z()}));
    return StockBox{e.lo, e.hi};
}

namespace {

/// The margin of the grid point nearest `p`, NaN outside the grid.
double workspaceMarginAt(const Workspace &w, const Eigen::Vector3d &p)
{
    if (w.margin.empty() || w.stepMm <= 0.0)
        return std::numeric_limits<double>::quiet_NaN();
    const Eigen::Vector3d g = (p - w.origin) / w.stepMm;
    const int x = int(std::lround(g.x())), y = int(std::lround(g.y())), z = int(std::lround(g.z()));
    if (x < 0 || y < 0 || z < 0 || x >= w.nx || y >= w.ny || z >= w.nz)
        return std::numeric_limits<double>::quiet_NaN();
    return w.margin[w.index(x, y, z)];
}

/// Whether any point of the stock's top face (a 9 × 9 grid) is in the workspace.
bool topInReach(const StockBox &stock, const StockFrame &frame, const Workspace &w)
{
    constexpr int kSteps = 8;
    for (int i = 0; i <= kSteps; ++i)
        for (int j = 0; j <= kSteps; ++j) {
            const Eigen::Vector3d work(stock.min.x() + stock.size().x() * i / kSteps,
                                       stock.min.y() + stock.size().y() * j / kSteps,
                                       stock.max.z());
            if (workspaceMarginAt(w, frame.toMachine(work)) >= 0.0)
                return true;
        }
    return false;
}

std::string mm(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

} // namespace

std::vector<Diagnostic> checkStock(const StockBox &stock, const StockFrame &frame,
                                   const Workspace &workspace, const std::string &fileName,
                                   std::uint32_t line, std::uint32_t column)
{
    std::vector<Diagnostic> out;
    const StockBox placed = machineBounds(stock, frame);
    if (placed.min.z() < -kStockEpsMm)
        out.push_back({fileName, line, column, Severity::Warning, codes::kStockBelowTable,
                       "the stock's bottom is " + mm(-placed.min.z())
                           + " mm below the table top: the work offset puts the part into the "
                             "table (raise G54 Z or fix the stock's Z)"});
    if (!workspace.margin.empty() && !workspace.tooLarge && !topInReach(stock, frame, workspace))
        out.push_back({fileName, line, column, Severity::Warning, codes::kStockOutOfReach,
                       "no point of the stock's top (machine Z " + mm(placed.max.z())
                           + " mm) is within the machine's reach: check the stock and the work "
                             "offset"});
    return out;
}

} // namespace hexamill::validate
