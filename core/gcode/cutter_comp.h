#pragma once

// Cutter radius compensation (G40 G41 G42 G41.1 G42.1) as LinuxCNC 2.9 does it, learnt from
// the output of `rs274 -g` (docs/ARCHITECTURE.md §4): the plane geometry of offset lines and
// arcs and their corners here, the state machine in the Interpreter (cutter_comp.cpp).
//
// What LinuxCNC does, in short:
//   * The entry move (the first move with motion in the plane after G41/G42) starts where the
//     tool is and ends offset by the radius, perpendicular to its own direction at its end (a
//     line) or on the offset circle (an arc, whose centre then moves so that the arc starts
//     where the tool is). It must be longer than the radius.
//   * Every later move is the programmed one offset by the radius. Where two moves meet, the
//     corner decides: an inside corner cuts both back to where their offsets intersect; an
//     outside corner turning by 0.05 rad or more gets an arc of the tool radius around the
//     programmed corner (a straight traverse when the next move is a rapid); smaller turns
//     and tangent moves just continue.
//   * So a move is known only once the next one is: it is held back one move. A move left
//     pointing backwards by its corners would gouge, and is an error at the line of the move
//     that revealed it.
//   * After G40 the next move in the plane goes from the offset point to the programmed end,
//     and must be straight.

#include <cmath>
#include <cstdint>

namespace hexamill::gcode::comp {

struct Vec2
{
    double x = 0.0;
    double y = 0.0;
};
inline Vec2 operator+(Vec2 a, Vec2 b)
{
    return {a.x + b.x, a.y + b.y};
}
inline Vec2 operator-(Vec2 a, Vec2 b)
{
    return {a.x - b.x, a.y - b.y};
}
inline Vec2 operator*(double s, Vec2 a)
{
    return {s * a.x, s * a.y};
}
inline double dot(Vec2 a, Vec2 b)
{
    return a.x * b.x + a.y * b.y;
}
inline double cross(Vec2 a, Vec2 b)
{
    return a.x * b.y - a.y * b.x;
}
inline double norm(Vec2 a)
{
    return std::hypot(a.x, a.y);
}
/// The unit vector of `a` (zero for a zero vector).
Vec2 unit(Vec2 a);
/// `a` turned a quarter turn counterclockwise: the left of a direction.
inline Vec2 leftOf(Vec2 a)
{
    return {-a.y, a.x};
}

/// Which side of the path the tool runs on, seen from the plane's positive normal.
enum Side : int { kLeft = 1, kRight = -1 };

/// A line or circular arc of the plane. For a line, `centre`, `radius` and `ccw` are unused.
struct Element
{
    bool arc = false;
    Vec2 start;
    Vec2 end;
    Vec2 centre;
    double radius = 0.0;
    bool ccw = false;

    /// The unit direction of travel at the start and at the end.
    Vec2 startTangent() const;
    Vec2 endTangent() const;
};

/// The element offset by `radius` to `side`: a parallel line, or the arc with the same centre
/// and its radius grown or shrunk. False when an arc would shrink to nothing (the tool radius
/// is not less than the arc's).
bool offsetElement(const Element &e, int side, double radius, Element &out);

enum class Corner : std::uint8_t { Tangent, Outside, Inside };

/// LinuxCNC adds no arc at an outside corner that turns by less than this [rad].
inline constexpr double kMinCornerArcTurn = 0.05;

/// The corner between a move ending in direction `before` and one starting in direction
/// `after` (unit vectors), for a tool on `side`.
Corner classifyCorner(Vec2 before, Vec2 after, int side);

/// The points where the carriers of `a` and `b` (the infinite line, the full circle) cross:
/// how many (0, 1 or 2), in `out`.
int intersect(const Element &a, const Element &b, Vec2 out[2]);

/// Where an inside corner between `a` (the earlier offset move) and `b` (the next one) lies:
/// of the crossings of their carriers, the one reached by going back least along `a` from its
/// end. False when they do not cross.
bool insideCornerPoint(const Element &a, const Element &b, Vec2 &point);

/// The angle an arc sweeps from `from` to `to` around `centre` in its direction, in
/// [0, 2 pi).
double sweep(Vec2 centre, Vec2 from, Vec2 to, bool ccw);

/// The entry arc: a circle through `start` and `end` whose centre lies on the line from `end`
/// to `programmedCentre` (so that it leaves `end` along the offset arc). False when there is
/// none (the start is on that line's normal through `end`).
bool entryArcCentre(Vec2 start, Vec2 end, Vec2 programmedCentre, Vec2 &centre, double &radius);

/// True when a move from `start` to `end` runs against `programmedDirection` (a line) or, for
/// an arc, sweeps more than `programmedSweep`: its corners have turned it backwards.
bool reversed(const Element &offsetMove, Vec2 programmedDirection, double programmedSweep);

} // namespace hexamill::gcode::comp

namespace hexamill::gcode {

/// The Interpreter's cutter compensation state (cutter_comp.cpp).
struct CompState
{
    int side = 0;         ///< comp::kLeft, comp::kRight, or 0: off
    double radius = 0.0;  ///< [mm]
    int code = 400;       ///< G40, G41, G42, G41.1, G42.1 in tenths (#<_ccomp>)
    bool entered = false; ///< the entry move is done
    bool exiting = false; ///< after G40: the next move in the plane must be straight
    bool lost = false;    ///< on, but the path is not known (after an error): nothing emitted
    /// The move held back until the next one tells its corner: its command, where it starts
    /// (fixed), where it ends so far, the carrier of its offset (line or circle) that
    /// inside corners cut, and its programmed direction at its end.
    bool pending = false;
    std::size_t pendingIndex = 0;
    comp::Vec2 start;
    comp::Vec2 end;
    comp::Element carrier;
    comp::Vec2 direction;
    double sweep = 0.0; ///< an arc's offset sweep [rad] (0: a line or a full circle)

    bool active() const { return side != 0; }
};

} // namespace hexamill::gcode
