#pragma once

#include <Eigen/Core>

namespace hexamill {

/// R = Rz(c) · Ry(b) · Rx(a) for angles = (a, b, c) [rad] (paper, Equation 4, with the
/// printed typos of r12, r22 and r33 corrected; ARCHITECTURE.md §2).
Eigen::Matrix3d rotationMatrix(const Eigen::Vector3d &angles);

/// Maps Euler-angle rates (ȧ, ḃ, ċ) to the angular velocity ω in the machine frame:
/// ω = E(angles) · (ȧ, ḃ, ċ). Columns: Rz·Ry·x̂, Rz·ŷ, ẑ.
Eigen::Matrix3d eulerRateMatrix(const Eigen::Vector3d &angles);

/// Both of the above from one evaluation of the sines and cosines.
void rotationAndEulerRate(const Eigen::Vector3d &angles, Eigen::Matrix3d &rotation,
                          Eigen::Matrix3d &eulerRate);

/// sin and cos of the three angles (a, b, c), four lanes at once.
void sinCos3(const Eigen::Vector3d &angles, double s[3], double c[3]);
/// rotationAndEulerRate() from the angles' sines and cosines (sinCos3()), for callers that
/// need those too: the same matrices, bit for bit, without evaluating them twice.
void rotationAndEulerRate(const double s[3], const double c[3], Eigen::Matrix3d &rotation,
                          Eigen::Matrix3d &eulerRate);

/// Angles (a, b, c) [rad] of a rotation matrix, with b in [-π/2, π/2]. At gimbal lock
/// (|b| = π/2) a is set to 0.
Eigen::Vector3d anglesFromRotation(const Eigen::Matrix3d &rotation);

} // namespace hexamill
