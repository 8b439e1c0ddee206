#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hexamill {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Pose of the tool in machine coordinates: the tool tip position and the platform
/// orientation as rotations a about X, b about Y, c about Z, R = Rz(c) Ry(b) Rx(a).
struct Pose
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< tool tip [mm]
    Eigen::Vector3d angles = Eigen::Vector3d::Zero();   ///< (a, b, c) [rad]

    static Pose fromVector(const Vector6d &q) { return Pose{q.head<3>(), q.tail<3>()}; }
    Vector6d toVector() const
    {
        Vector6d q;
        q << position, angles;
        return q;
    }
    bool operator==(const Pose &other) const = default;
};

/// Leg lengths l_1 ... l_6 [mm] (or rates [mm/s]).
using LegVector = Vector6d;

} // namespace hexamill
