#pragma once
// Basic geometric types shared by every part of cdecom. Units: metres and radians.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace cdecom {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
// A rigid frame: columns of linear() are the frame axes (x, y, z), translation() its origin.
using Frame = Eigen::Isometry3d;

}  // namespace cdecom
