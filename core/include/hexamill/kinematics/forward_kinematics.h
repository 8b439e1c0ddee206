#pragma once

#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/machine/pose.h"

#include <Eigen/Core>
#include <Eigen/LU>
#include <string_view>

namespace hexamill {

struct MachineModel;

enum class FkStatus {
    Converged,    ///< max |l_i(pose) − l_i| ≤ tolerance
    NotConverged, ///< iteration limit reached, or no step reduced the residual
    Singular,     ///< the Jacobian could not be inverted on the way (at or near a singularity)
    InvalidInput, ///< non-finite or non-positive lengths, or a non-finite guess
};

std::string_view fkStatusName(FkStatus status);

struct FkOptions
{
    double toleranceMm = 1e-10; ///< on the largest leg length residual [mm]
    int maxIterations = 50;
};

struct FkResult
{
    Pose pose;               ///< the solution (or the last iterate when not converged)
    int iterations = 0;      ///< Newton steps taken
    double residualMm = 0.0; ///< max |l_i(pose) − l_i| at `pose` [mm]
    FkStatus status = FkStatus::NotConverged;

    bool ok() const { return status == FkStatus::Converged; }
};

/// Forward kinematics: the pose whose leg lengths are `lengths`, by Newton–Raphson on the six
/// leg equations in q = (x, y, z, a, b, c) with the exact Jacobian ∂l/∂q, seeded with `guess`
/// (the previous pose when tracking, home otherwise) and a backtracking line search so that a
/// far start does not diverge. Never returns a wrong pose silently: check `status`.
FkResult forwardKinematics(const LegGeometry &geometry, const LegVector &lengths, const Pose &guess,
                           const FkOptions &options = {});
FkResult forwardKinematics(const MachineModel &machine, const LegVector &lengths, const Pose &guess,
                           const FkOptions &options = {});

/// Forward kinematics for tracking a pose that moves a little between calls (a control loop):
/// Newton's chord method, reusing the inverted Jacobian of an earlier solve (kept up to date with
/// Broyden's update along the motion's secant and each chord step's) for as long as it
/// converges fast, and falling back to forwardKinematics() when it does not. Same answer and
/// tolerance as forwardKinematics(), at a fraction of the cost per sample.
class FkTracker
{
public:
    FkTracker() = default;
    explicit FkTracker(const Pose &start) { reset(start); }

    /// Forgets the cached Jacobian and starts from `pose`.
    void reset(const Pose &pose);
    /// Solves for `lengths` starting from the last solution.
    FkResult solve(const LegGeometry &geometry, const LegVector &lengths,
                   const FkOptions &options = {});
    const Pose &pose() const { return m_pose; }

private:
    /// Takes q as the solution for `lengths`; with `tracking` its change from the last one
    /// predicts the next.
    void accept(const Vector6d &q, const LegVector &lengths, bool tracking);

    Pose m_pose;
    LegVector m_lengths = LegVector::Zero();   ///< the lengths m_pose was solved for
    Vector6d m_velocity = Vector6d::Zero();    ///< change of the pose at the last solve
    LegVector m_legDelta = LegVector::Zero();  ///< change of the lengths at the last solve
    LegVector m_curvature = LegVector::Zero(); ///< l(q + q̇) − l − Δl, estimated [mm]
    LegVector m_nextCurvature = LegVector::Zero();
    Matrix6d m_inverse; ///< J⁻¹ at the last refactorisation
    const LegGeometry *m_geometry = nullptr;
    bool m_haveLu = false;
    bool m_haveLengths = false;
};

} // namespace hexamill
