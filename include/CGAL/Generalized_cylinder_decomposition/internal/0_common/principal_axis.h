// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_PRINCIPAL_AXIS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_PRINCIPAL_AXIS_H

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// The segment through the area-weighted centroid of `faces` (indices into `centroid` and
// `area`) along the direction of their largest spread, from the lowest to the highest of
// their centroids along it; empty for faces of no area.
inline std::vector<Vec3> longest_principal_axis(const std::vector<std::size_t>& faces,
                                                const std::vector<Vec3>& centroid, const std::vector<double>& area)
{
  double total = 0.;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (std::size_t f : faces) {
    const Eigen::Vector3d c(centroid[f][0], centroid[f][1], centroid[f][2]);
    total += area[f];
    first += area[f] * c;
    second += area[f] * c * c.transpose();
  }
  if (!(total > 0.)) return {};
  const Eigen::Vector3d mean = first / total;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(second / total - mean * mean.transpose());
  if (solver.info() != Eigen::Success) return {};
  const Eigen::Vector3d e = solver.eigenvectors().col(2);
  const Vec3 centre{mean[0], mean[1], mean[2]}, direction{e[0], e[1], e[2]};
  double low = std::numeric_limits<double>::max(), high = std::numeric_limits<double>::lowest();
  for (std::size_t f : faces) {
    const double along = dot(sub(centroid[f], centre), direction);
    low = std::min(low, along);
    high = std::max(high, along);
  }
  if (!(high > low)) return {};
  return {add(centre, scale(direction, low)), add(centre, scale(direction, high))};
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_PRINCIPAL_AXIS_H
