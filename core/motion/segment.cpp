#include "hexamill/motion/segment.h"

#include "hexamill/common/units.h"

#include <cmath>

namespace hexamill::motion {

Pose toPose(const gcode::Position &p)
{
    return Pose{{p[0], p[1], p[2]}, {degToRad(p[3]), degToRad(p[4]), degToRad(p[5])}};
}

gcode::Position toPosition(const Pose &pose)
{
    return {pose.position.x(),         pose.position.y(),         pose.position.z(),
            radToDeg(pose.angles.x()), radToDeg(pose.angles.y()), radToDeg(pose.angles.z())};
}

Curve makeSegmentCurve(const gcode::Program &program, const gcode::Position &start,
                       const gcode::Command &cmd)
{
    Curve c;
    c.p0 = {start[0], start[1], start[2]};
    c.p1 = {cmd.end[0], cmd.end[1], cmd.end[2]};
    c.th0 = {degToRad(start[3]), degToRad(start[4]), degToRad(start[5])};
    c.th1 = {degToRad(cmd.end[3]), degToRad(cmd.end[4]), degToRad(cmd.end[5])};
    const double angleDeg = std::sqrt((cmd.end[3] - start[3]) * (cmd.end[3] - start[3])
                                      + (cmd.end[4] - start[4]) * (cmd.end[4] - start[4])
                                      + (cmd.end[5] - start[5]) * (cmd.end[5] - start[5]));

    if (cmd.isArc() && cmd.aux < program.arcs.size()) {
        const gcode::ArcData &arc = program.arcs[cmd.aux];
        Eigen::Vector3d n;
        switch (cmd.plane) {
        case gcode::Plane::XY:
            n = Eigen::Vector3d::UnitZ();
            break;
        case gcode::Plane::ZX:
            n = Eigen::Vector3d::UnitY();
            break;
        case gcode::Plane::YZ:
        default:
            n = Eigen::Vector3d::UnitX();
            break;
        }
        // Centre in the start's plane; radial vectors in the plane.
        Eigen::Vector3d centre = arc.centre;
        centre += (c.p0 - centre).dot(n) * n;
        const Eigen::Vector3d r0 = c.p0 - centre;
        const Eigen::Vector3d r1v = c.p1 - centre;
        const Eigen::Vector3d r1 = r1v - r1v.dot(n) * n;
        const double radius = r0.norm();
        if (radius > kMinLinearMm) {
            c.kind = Curve::Kind::Arc;
            c.centre = centre;
            c.n = n;
            c.e1 = r0 / radius;
            c.e2 = n.cross(c.e1);
            c.radius = radius;
            double phi = std::atan2(r1.dot(c.e2), r1.dot(c.e1)); // (−π, π]
            const bool ccw = cmd.motion == gcode::MotionKind::ArcCCW;
            // Start == end (in the plane) is a full circle.
            const bool full = (r1 - r0).norm() <= 1e-9 * std::max(1.0, radius);
            if (ccw) {
                if (full || phi <= 0.0)
                    phi += 2.0 * kPi;
            } else {
                if (full || phi >= 0.0)
                    phi -= 2.0 * kPi;
            }
            if (full)
                phi = ccw ? 2.0 * kPi : -2.0 * kPi;
            phi += (ccw ? 2.0 : -2.0) * kPi * double(arc.extraTurns);
            c.sweep = phi;
            c.rise = (c.p1 - c.p0).dot(n);
            const double rhoEnd = r1.norm();
            const double meanRho = 0.5 * (radius + rhoEnd);
            c.length = std::sqrt(meanRho * phi * meanRho * phi + c.rise * c.rise);
            return c;
        }
    }
    c.kind = Curve::Kind::Line;
    const double linear = (c.p1 - c.p0).norm();
    if (linear > kMinLinearMm) {
        c.length = linear;
    } else {
        c.rotaryOnly = true;
        c.length = angleDeg;
    }
    return c;
}

} // namespace hexamill::motion
