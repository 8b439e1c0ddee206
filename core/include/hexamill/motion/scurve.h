#pragma once

namespace hexamill::motion {

/// Jerk-limited (S-curve) motion along one path parameter, with zero acceleration at both
/// ends of every velocity change. Units are those of the parameter (mm or deg, s).

/// Kinematic state along the parameter.
struct ScalarState
{
    double s = 0.0; ///< position
    double v = 0.0; ///< velocity
    double a = 0.0; ///< acceleration
    double j = 0.0; ///< jerk
};

/// Time of a change of velocity by dv ≥ 0 with |a| ≤ amax, |j| ≤ jmax, starting and ending at
/// zero acceleration: dv/amax + amax/jmax when the acceleration saturates, else 2√(dv/jmax).
double velocityChangeTime(double dv, double amax, double jmax);

/// Distance covered by a change from v0 to v1 (either direction): (v0 + v1)/2 · time.
double velocityChangeDistance(double v0, double v1, double amax, double jmax);

/// Largest velocity reachable from v0 within `distance` (accelerating, zero acceleration at
/// both ends), capped at vcap. Also the largest v0 from which v1 can be reached (symmetric).
double reachableVelocity(double v0, double distance, double amax, double jmax, double vcap);

/// State at time t ∈ [0, velocityChangeTime] of the change from v0 to v1 (s starts at 0).
ScalarState velocityChangeState(double v0, double v1, double amax, double jmax, double t);

/// One piece of the profile: accelerate from v0 to vp, cruise at vp, decelerate to v1 over
/// the length it was planned for. Built by planProfile(); evaluated by profileState(). The
/// length is not stored: a trajectory piece has it already (u1 − u0), and it keeps one profile
/// per piece, millions of them.
struct Profile
{
    double v0 = 0.0, vp = 0.0, v1 = 0.0;
    double tCruise = 0.0;
    /// Bounds of the profile (floats: a trajectory keeps one profile per piece, millions of
    /// them; planProfile() works with exactly these values).
    float amax = 0.0f, jmax = 0.0f;

    double tAcc() const { return velocityChangeTime(vp - v0, amax, jmax); }
    double tDec() const { return velocityChangeTime(vp - v1, amax, jmax); }
    double duration() const { return tAcc() + tCruise + tDec(); }
};

/// The largest float not above x (for storing a limit without exceeding it).
float floatBelow(double x);

/// The fastest profile over `length` from v0 to v1 with peak ≤ vmax. Requires that v1 is
/// reachable from v0 within length (the planner's forward/backward passes ensure it); if it
/// is not, the end velocity is relaxed towards what is reachable and `feasible` is false.
Profile planProfile(double length, double v0, double v1, double vmax, double amax, double jmax,
                    bool *feasible = nullptr);

/// State at time t ∈ [0, duration] (clamped) of `profile`, planned over `length`.
ScalarState profileState(const Profile &profile, double length, double t);

} // namespace hexamill::motion
