#include "kinematics/jacobian.h"

#include "hexamill/kinematics/rotation.h"
#include "hexamill/machine/machine_model.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <limits>

namespace hexamill {

Matrix6d twistJacobian(const LegGeometry &geometry, const Pose &pose, LegVector *lengths)
{
    LegFrame frame;
    const LegVector l = inverseKinematics(geometry, pose, &frame);
    Matrix6d j;
    for (int i = 0; i < kLegCount; ++i) {
        const Eigen::Vector3d u = frame.leg[i] / l[i];
        j.block<1, 3>(i, 0) = u.transpose();
        j.block<1, 3>(i, 3) = frame.arm[i].cross(u).transpose();
    }
    if (lengths)
        *lengths = l;
    return j;
}

Matrix6d parameterJacobian(const LegGeometry &geometry, const Pose &pose, LegVector *lengths)
{
    // J_q row i = (u_iᵀ, (R t_i × u_i)ᵀ E), from one evaluation of the sines and cosines.
    Eigen::Matrix3d r, e;
    rotationAndEulerRate(pose.angles, r, e);
    Matrix6d j;
    for (int i = 0; i < kLegCount; ++i) {
        const Eigen::Vector3d arm = r * geometry.platform[i];
        const Eigen::Vector3d leg = arm + pose.position - geometry.base[i];
        const double l = leg.norm();
        const Eigen::Vector3d u = leg / l;
        j.block<1, 3>(i, 0) = u.transpose();
        j.block<1, 3>(i, 3) = (arm.cross(u)).transpose() * e;
        if (lengths)
            (*lengths)[i] = l;
    }
    return j;
}

double conditionNumber(const LegGeometry &geometry, const Pose &pose, double lengthScaleMm)
{
    Matrix6d j = twistJacobian(geometry, pose);
    if (!j.allFinite())
        return std::numeric_limits<double>::infinity();
    j.rightCols<3>() /= lengthScaleMm;
    // σ_max/σ_min from the eigenvalues of JᵀJ (σ² = λ): a symmetric eigensolver is several
    // times cheaper than the SVD, and the validator asks for this at every few millimetres of
    // path. Squaring costs accuracy only near singularity (relative error ~ ε·κ²); there the
    // SVD decides.
    const Matrix6d a = j.transpose() * j;
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(a, Eigen::EigenvaluesOnly);
    const auto &l = eig.eigenvalues(); // ascending
    if (eig.info() == Eigen::Success && l[0] > 1e-10 * l[5])
        return std::sqrt(l[5] / l[0]);
    const Eigen::JacobiSVD<Matrix6d> svd(j);
    const auto &s = svd.singularValues();
    if (!(s[5] > 0.0))
        return std::numeric_limits<double>::infinity();
    return s[0] / s[5];
}

double characteristicLengthMm(const MachineModel &machine)
{
    double sum = 0.0;
    for (const Eigen::Vector3d &t : machine.platformJoints)
        sum += t.norm();
    return sum > 0.0 ? sum / kLegCount : 1.0;
}

double conditionNumber(const MachineModel &machine, const Pose &pose)
{
    return conditionNumber(legGeometry(machine), pose, characteristicLengthMm(machine));
}

} // namespace hexamill
