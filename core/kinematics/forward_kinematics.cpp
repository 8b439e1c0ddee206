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

namespace {
/// Leg-length changes that differ from the predicted ones by less are not corrected for [mm].
constexpr double kJitterMm = 1e-6;
/// Shorter chord secants are not used to update J⁻¹: the lengths (~600 mm) carry ~1e-13 mm of
/// rounding, which would reach H relative to the secant [mm].
constexpr double kSecantMm = 1e-8;
} // namespace

void FkTracker::reset(const Pose &pose)
{
    m_pose = pose;
    m_velocity.setZero();
    m_legDelta.setZero();
    m_curvature.setZero();
    m_nextCurvature.setZero();
    m_haveLu = false;
    m_haveLengths = false;
    m_geometry = nullptr;
}

void FkTracker::accept(const Vector6d &q, const LegVector &lengths, bool tracking)
{
    m_velocity = q - m_pose.toVector();
    m_legDelta = lengths - m_lengths;
    m_curvature = m_nextCurvature;
    if (!tracking) {
        m_velocity.setZero();
        m_legDelta.setZero();
        m_curvature.setZero();
    } else if (m_haveLu && m_legDelta.squaredNorm() > 1e-14) {
        // Broyden's update of H (the "bad" one, on the inverse): from two solutions the step
        // (Δq, Δl) is an exact secant, so after it H Δl = Δq. The chord steps go mostly along
        // the motion, and there H stays as good as a fresh Jacobian's inverse, where without
        // it the chord converged more slowly the further the pose had moved since the last
        // refactorisation. (Elsewhere H ages as before; slow convergence still refactorises.)
        const Vector6d r = m_velocity - m_inverse * m_legDelta;
        m_inverse += r * (m_legDelta.transpose() / m_legDelta.squaredNorm());
    }
    m_pose = Pose::fromVector(q);
    m_lengths = lengths;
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
        // Chord iterations q ← q − H f(q) with H ≈ J⁻¹ (a matrix-vector product: cheaper than
        // the two triangular solves of an LU), from a prediction: the last pose moved on by the
        // last change q̇, where the legs would have changed by about the last change of the
        // lengths plus the curvature c along q̇. The difference of the lengths asked for from
        // that is mapped through H: a noisy drive's legs jitter from period to period, which
        // the pose alone mispredicts (by far more than the curvature), while c is smooth: it is
        // estimated from the residual of the first evaluation, c ← c + f₀ (with the true c,
        // f₀ is only second order in the step).
        // A smooth motion's lengths need no correction, and its pose prediction is better
        // without (third-order terms): correct only what clearly is jitter.
        Vector6d q = m_pose.toVector() + m_velocity;
        LegVector jitter = (lengths - m_lengths) - m_legDelta - m_curvature;
        if (jitter.cwiseAbs().maxCoeff() > kJitterMm)
            q += m_inverse * jitter;
        else
            jitter.setZero();
        double previous = std::numeric_limits<double>::infinity();
        Vector6d step = Vector6d::Zero(),
                 fPrevious = Vector6d::Zero(); // (set at it = 0, used from 1)
        for (int it = 0; it < 4; ++it) {
            const Vector6d f = inverseKinematics(geometry, Pose::fromVector(q)) - lengths;
            const double residual = f.cwiseAbs().maxCoeff();
            if (it == 0) // c = l(q + q̇) − l − Δl = f₀ + Δl_now − Δl − (what q was corrected for)
                m_nextCurvature = f + (lengths - m_lengths) - m_legDelta - jitter;
            else {
                // The chord step and the change of the residual it made are a secant too:
                // Broyden's update along it corrects H in the jitter's direction, which the
                // motion's secant (accept()) never visits.
                const Vector6d y = f - fPrevious;
                const double yy = y.squaredNorm();
                if (yy > kSecantMm * kSecantMm)
                    m_inverse += (step - m_inverse * y) * (y.transpose() / yy);
            }
            if (residual <= options.toleranceMm) {
                accept(q, lengths, true);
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
            step = -(m_inverse * f);
            fPrevious = f;
            q += step;
        }
    }
    // Full Newton from the last pose, then keep its Jacobian's inverse for the next calls.
    result = forwardKinematics(geometry, lengths, m_pose, options);
    if (result.ok()) {
        const Vector6d q = result.pose.toVector();
        // A jump, not tracking: predict nothing from it.
        m_haveLu = false;          // no secant update: the inverse is recomputed here
        m_nextCurvature.setZero(); // and the curvature estimated anew
        accept(q, lengths, m_haveLengths && (q - m_pose.toVector()).cwiseAbs().maxCoeff() < 1.0);
        m_haveLengths = true;
        const Eigen::PartialPivLU<Matrix6d> lu(parameterJacobian(geometry, m_pose));
        m_inverse = lu.inverse();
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
