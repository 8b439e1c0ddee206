#pragma once

#include "hexamill/kinematics/inverse_kinematics.h"

namespace hexamill::validate {

/// Closest approach of two legs, modelled as the segments between their joint centres.
struct LegClearance
{
    double distanceMm = 0.0; ///< axis to axis [mm]
    int legA = 0, legB = 1;  ///< 0-based
};

/// The smallest axis-to-axis distance over all 15 pairs of legs at a pose.
LegClearance legClearance(const LegGeometry &geometry, const Pose &pose);

/// Distance between the segments [p0, p1] and [q0, q1].
double segmentDistance(const Eigen::Vector3d &p0, const Eigen::Vector3d &p1,
                       const Eigen::Vector3d &q0, const Eigen::Vector3d &q1);

} // namespace hexamill::validate
