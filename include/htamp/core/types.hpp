#pragma once
// Eigen aliases and small value types shared by every layer. Depends on std and Eigen only.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>

namespace htamp {

using Index = std::ptrdiff_t;

using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using VectorX = Eigen::VectorXd;
using Matrix3 = Eigen::Matrix3d;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using MatrixX = Eigen::MatrixXd;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Quaternion = Eigen::Quaterniond;
/// A rigid transform a_T_b: maps b-coordinates to a-coordinates.
using Isometry3 = Eigen::Isometry3d;

/// A humanoid's left or right limb (leg, arm, hand, sole).
enum class Side { left, right };

}  // namespace htamp
