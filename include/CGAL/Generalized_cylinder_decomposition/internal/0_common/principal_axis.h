// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_PRINCIPAL_AXIS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_PRINCIPAL_AXIS_H

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// The weighted centroid of some points and the eigenvectors of their weighted covariance,
// the direction of largest spread first.
struct Principal_directions
{
  Vec3 centre;
  std::array<Vec3, 3> directions;
};

// The principal directions of `points`, each weighted by `weights`; none for points of no
// weight.
inline std::optional<Principal_directions> principal_directions(const std::vector<Vec3>& points,
                                                                const std::vector<double>& weights)
{
  double total = 0.;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d c(points[i][0], points[i][1], points[i][2]);
    total += weights[i];
    first += weights[i] * c;
    second += weights[i] * c * c.transpose();
  }
  if (!(total > 0.)) return std::nullopt;
  const Eigen::Vector3d mean = first / total;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(second / total - mean * mean.transpose());
  if (solver.info() != Eigen::Success) return std::nullopt;
  Principal_directions frame{{mean[0], mean[1], mean[2]}, {}};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d e = solver.eigenvectors().col(2 - k);
    frame.directions[std::size_t(k)] = {e[0], e[1], e[2]};
  }
  return frame;
}

// The segment through the area-weighted centroid of `faces` (indices into `centroid` and
// `area`) along the direction of their largest spread, from the lowest to the highest of
// their centroids along it; empty for faces of no area.
inline std::vector<Vec3> longest_principal_axis(const std::vector<std::size_t>& faces,
                                                const std::vector<Vec3>& centroid, const std::vector<double>& area)
{
  std::vector<Vec3> points;
  std::vector<double> weights;
  for (std::size_t f : faces) {
    points.push_back(centroid[f]);
    weights.push_back(area[f]);
  }
  const std::optional<Principal_directions> frame = principal_directions(points, weights);
  if (!frame) return {};
  const Vec3& centre = frame->centre;
  const Vec3& direction = frame->directions[0];
  double low = std::numeric_limits<double>::max(), high = std::numeric_limits<double>::lowest();
  for (const Vec3& p : points) {
    const double along = dot(sub(p, centre), direction);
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
