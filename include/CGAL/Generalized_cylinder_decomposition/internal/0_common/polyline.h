// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_POLYLINE_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_POLYLINE_H

// Measures of polylines shared by the stages: axes (arc length along them) and profiles
// (their length-weighted centroid). Both take a point accessor, so that a polyline is
// read where it lies (axis points of sections, profile points in the kernel's type)
// without being copied first.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>

#include <cstddef>
#include <optional>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// The arc length at each of the `count` points of a polyline, `point(i)` its i-th point
// (a `Vec2` or a `Vec3`).
template <class PointAt>
void arc_lengths_into(std::size_t count, const PointAt& point, std::vector<double>& length)
{
  length.assign(count, 0.);
  for (std::size_t i = 1; i < count; ++i) length[i] = length[i - 1] + norm(sub(point(i), point(i - 1)));
}

template <class PointAt>
std::vector<double> arc_lengths(std::size_t count, const PointAt& point)
{
  std::vector<double> length;
  arc_lengths_into(count, point, length);
  return length;
}

template <class Vector>
std::vector<double> arc_lengths(const std::vector<Vector>& polyline)
{
  return arc_lengths(polyline.size(), [&](std::size_t i) { return polyline[i]; });
}

// The centroid of the segments of a polyline of points or `Vec3`s, weighted by their
// length (not of its vertices, so that it does not depend on how densely the polyline
// is sampled); none when it has no length.
template <class PointRange>
std::optional<Vec3> length_weighted_centroid(const PointRange& points, bool closed)
{
  const std::size_t n = points.size();
  const std::size_t segments = closed ? n : (n > 0 ? n - 1 : 0);
  Vec3 sum{0., 0., 0.};
  double total = 0.;
  for (std::size_t i = 0; i < segments; ++i) {
    const Vec3 a = to_array(points[i]);
    const Vec3 b = to_array(points[(i + 1) % n]);
    const double length = norm(sub(b, a));
    sum = add(sum, scale(add(a, b), 0.5 * length));
    total += length;
  }
  if (!(total > 0.)) return std::nullopt;
  return scale(sum, 1. / total);
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_POLYLINE_H
