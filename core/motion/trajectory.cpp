#include "hexamill/motion/trajectory.h"

#include "hexamill/motion/legs.h"
#include "hexamill/motion/segment.h"

#include <algorithm>
#include <cmath>

namespace hexamill::motion {

std::string limitName(LimitKind kind, int actuator)
{
    const std::string leg = "actuator " + std::to_string(actuator + 1);
    switch (kind) {
    case LimitKind::None:
        return "none";
    case LimitKind::Feed:
        return "F";
    case LimitKind::Rapid:
        return "rapid rate";
    case LimitKind::MaxFeed:
        return "maximum feed";
    case LimitKind::ActuatorSpeed:
        return leg + " speed";
    case LimitKind::ActuatorAcceleration:
        return leg + " acceleration";
    case LimitKind::ActuatorJerk:
        return leg + " jerk";
    case LimitKind::Unlimited:
        return "F (actuator limits ignored)";
    }
    return "none";
}

std::string limitName(const LimitKey &key)
{
    return limitName(key.kind, key.actuator);
}

Curve Trajectory::segmentCurve(std::size_t segment) const
{
    const gcode::Program &p = *m_program;
    const auto override
        = std::lower_bound(m_startOverrides.begin(), m_startOverrides.end(), std::uint32_t(segment),
                           [](const auto &entry, std::uint32_t s) { return entry.first < s; });
    gcode::Position start;
    if (override != m_startOverrides.end() && override->first == segment)
        start = override->second;
    else if (segment == 0)
        start = p.start;
    else
        start = p.commands[m_segmentCommands[segment - 1]].end;
    return makeSegmentCurve(p, start, p.commands[m_segmentCommands[segment]]);
}

Blend Trajectory::blendCurve(std::size_t blend) const
{
    const BlendRef &b = m_blends[blend];
    return makeCornerBlend(segmentCurve(b.from), b.trim, segmentCurve(b.to()), b.trim);
}

std::size_t Trajectory::pieceAt(double t, std::size_t hint) const
{
    if (m_pieces.empty())
        return 0;
    std::size_t i = std::min(hint, m_pieces.size() - 1);
    // Sequential readers move forward by a piece or two: try that before searching.
    for (int step = 0; step < 4; ++step) {
        if (m_pieces[i].t0 <= t && (i + 1 == m_pieces.size() || m_pieces[i + 1].t0 > t))
            return i;
        if (m_pieces[i].t0 > t || i + 1 == m_pieces.size())
            break;
        ++i;
    }
    auto it = std::upper_bound(m_pieces.begin(), m_pieces.end(), t,
                               [](double time, const Piece &p) { return time < p.t0; });
    return it == m_pieces.begin() ? 0 : std::size_t(it - m_pieces.begin()) - 1;
}

PoseJet Trajectory::jetAt(const Piece &piece, double u, TrajectoryCursor &cursor) const
{
    const std::size_t index = std::size_t(&piece - m_pieces.data());
    if (!cursor.valid || cursor.piece != index) {
        cursor.piece = index;
        cursor.valid = true;
        if (piece.kind == PieceKind::Blend)
            cursor.blend = blendCurve(piece.curve);
        else if (piece.kind == PieceKind::Segment)
            cursor.curve = segmentCurve(piece.curve);
    }
    if (piece.kind == PieceKind::Blend)
        return cursor.blend.jet(u);
    return cursor.curve.jet(u);
}

Pose Trajectory::poseAt(std::size_t index, double u, TrajectoryCursor &cursor) const
{
    const Piece &piece = m_pieces[index];
    if (!piece.moves())
        return endPose(index, cursor);
    const PoseJet j = jetAt(piece, u, cursor);
    return Pose{j.p, j.th};
}

Pose Trajectory::endPose(std::size_t index, TrajectoryCursor &cursor) const
{
    // Non-moving pieces hold the pose of the last moving piece before them.
    std::size_t i = index + 1;
    while (i > 0) {
        --i;
        const Piece &p = m_pieces[i];
        if (p.moves()) {
            const PoseJet j = jetAt(p, p.u1, cursor);
            return Pose{j.p, j.th};
        }
    }
    return m_startPose;
}

void Trajectory::sample(double t, TrajectorySample &out, TrajectoryCursor &cursor) const
{
    out.time = t;
    if (m_pieces.empty()) {
        out.pose = m_startPose;
        out.length = inverseKinematics(m_geometries.front(), m_startPose);
        out.rate.setZero();
        out.acceleration.setZero();
        out.pathSpeed = 0.0;
        out.piece = out.command = out.line = 0;
        out.tool = 0;
        return;
    }
    t = std::clamp(t, 0.0, duration());
    const std::size_t index = pieceAt(t, cursor.valid ? cursor.piece : 0);
    const Piece &piece = m_pieces[index];
    out.piece = std::uint32_t(index);
    out.command = piece.command;
    out.line
        = piece.command < m_program->commands.size() ? m_program->commands[piece.command].line : 0;
    out.tool = piece.tool;
    const LegGeometry &g = m_geometries[piece.tool];
    if (!piece.moves()) {
        out.pose = endPose(index, cursor);
        out.length = inverseKinematics(g, out.pose);
        out.rate.setZero();
        out.acceleration.setZero();
        out.pathSpeed = 0.0;
        return;
    }
    const ScalarState st = profileState(piece.profile, piece.u1 - piece.u0, t - piece.t0);
    const double u = std::min(piece.u0 + st.s, piece.u1);
    const PoseJet jet = jetAt(piece, u, cursor);
    const LegJet legs = legJet(g, jet);
    out.pose = Pose{jet.p, jet.th};
    out.length = legs.l;
    // dl/dt = l' u̇,  d²l/dt² = l'' u̇² + l' ü
    out.rate = legs.dl * st.v;
    out.acceleration = legs.ddl * (st.v * st.v) + legs.dl * st.a;
    out.pathSpeed = jet.dp.norm() * st.v;
    if (piece.kind == PieceKind::Segment && cursor.curve.rotaryOnly)
        out.pathSpeed = st.v;
}

} // namespace hexamill::motion
