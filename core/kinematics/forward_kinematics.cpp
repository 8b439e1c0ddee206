#include "hexamill/kinematics/forward_kinematics.h"

#include "hexamill/machine/machine_model.h"
#include "kinematics/jacobian.h"

#include <Eigen/LU>
#include <cmath>
#include <limits>

namespace hexamill {

std::string_view fkStatusName(FkStatus status)
{
    switch (status) {
    case FkStatus::Converged:
        return "converged";
    case FkStatus::NotConverged:
        return "not converged";
    case FkStatus::Singular:
        return "singular";
    case FkStatus::InvalidInput:
        return "invalid input";
    }
    return "invalid input";
}

FkResult forwardKinematics(const LegGeometry &geometry, const LegVector &lengths, const Pose &guess,
                           const FkOptions &options)
{
    FkResult result;
    result.pose = guess;
    if (!lengths.allFinite() || (lengths.array() <= 0.0).any() || !guess.position.allFinite()
        || !guess.angles.allFinite()) {
        result.status = FkStatus::InvalidInput;
        result.residualMm = std::numeric_limits<double>::infinity();
        return result;
    }

    Vector6d q = guess.toVector();
    LegVector l;
    Matrix6d j = parameterJacobian(geometry, guess, &l);
    Vector6d f = l - lengths;
    double residual = f.cwiseAbs().maxCoeff();

    for (;;) {
        if (residual <= options.toleranceMm) {
            result.status = FkStatus::Converged;
            break;
        }
        if (result.iterations >= options.maxIterations) {
            result.status = FkStatus::NotConverged;
            break;
        }
        const Eigen::PartialPivLU<Matrix6d> lu(j);
        // PartialPivLU does not report singularity; a tiny pivot ratio means the Jacobian has
        // (numerically) lost rank and the Newton step is meaningless.
        const auto diag = lu.matrixLU().diagonal().cwiseAbs();
        if (!(diag.minCoeff() > 1e-12 * diag.maxCoeff())) {
            result.status = FkStatus::Singular;
            break;
        }
        const Vector6d step = lu.solve(f);
        // Backtracking: the full Newton step is taken whenever it reduces the residual (always
        // close to the solution); otherwise it is halved.
        double lambda = 1.0;
        bool accepted = false;
        Vector6d qNext;
        LegVector lNext;
        Matrix6d jNext;
        double residualNext = residual;
        for (int k = 0; k < 30 && !accepted; ++k, lambda *= 0.5) {
            qNext = q - lambda * step;
            jNext = parameterJacobian(geometry, Pose::fromVector(qNext), &lNext);
            residualNext = (lNext - lengths).cwiseAbs().maxCoeff();
            accepted = std::isfinite(residualNext) && residualNext < residual;
        }
        if (!accepted) {
            // No descent even for tiny steps: stuck at a local minimum of the residual away
            // from a solution (the lengths are not reachable from this start).
            result.status = FkStatus::NotConverged;
            break;
        }
        ++result.iterations;
        q = qNext;
        l = lNext;
        j = jNext;
        f = l - lengths;
        residual = residualNext;
    }
    result.pose = Pose::fromVector(q);
    result.residualMm = residual;
    return result;
}

void FkTracker::reset(const Pose &pose)
{
    m_pose = pose;
    m_velocity.setZero();
    m_haveLu = false;
    m_geometry = nullptr;
}

FkResult FkTracker::solve(const LegGeometry &geometry, const LegVector &lengths,
                          const FkOptions &options)
{
    if (m_geometry != &geometry)
        m_haveLu = false; // another tool: another Jacobian
    m_geometry = &geometry;
    FkResult result;
    result.pose = m_pose;
    if (!lengths.allFinite()) {
        result.status = FkStatus::InvalidInput;
        result.residualMm = std::numeric_limits<double>::infinity();
        return result;
    }
    if (m_haveLu) {
        // Chord iterations: q ← q − J₀⁻¹ f(q) with the cached factorisation of J₀, from the
        // last pose moved on by the last change (a pose tracked at a fixed rate moves
        // smoothly: the prediction is off by the acceleration only).
        Vector6d q = m_pose.toVector() + m_velocity;
        double previous = std::numeric_limits<double>::infinity();
        for (int it = 0; it < 4; ++it) {
            const Vector6d f = inverseKinematics(geometry, Pose::fromVector(q)) - lengths;
            const double residual = f.cwiseAbs().maxCoeff();
            if (residual <= options.toleranceMm) {
                m_velocity = q - m_pose.toVector();
                m_pose = Pose::fromVector(q);
                result.pose = m_pose;
                result.iterations = it;
                result.residualMm = residual;
                result.status = FkStatus::Converged;
                return result;
            }
            // Too slow (the Jacobian has changed too much): refactorise below.
            if (!(residual < 0.25 * previous) && it > 0)
                break;
            previous = residual;
            q -= m_lu.solve(f);
        }
    }
    // Full Newton from the last pose, then keep its Jacobian for the next calls.
    result = forwardKinematics(geometry, lengths, m_pose, options);
    if (result.ok()) {
        m_velocity = result.pose.toVector() - m_pose.toVector();
        if (!(m_velocity.cwiseAbs().maxCoeff() < 1.0)) // a jump, not tracking
            m_velocity.setZero();
        m_pose = result.pose;
        m_lu.compute(parameterJacobian(geometry, m_pose));
        m_haveLu = true;
        result.iterations += 1; // the refactorisation costs about one Newton step
    }
    return result;
}

FkResult forwardKinematics(const MachineModel &machine, const LegVector &lengths, const Pose &guess,
                           const FkOptions &options)
{
    return forwardKinematics(legGeometry(machine), lengths, guess, options);
}

} // namespace hexamill
