// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_9_LABELS_PROFILE_STEPS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_9_LABELS_PROFILE_STEPS_H

// Beyond the paper: a part is cut where its profile steps. The measure prices a step in
// the profile (a shaft that narrows at a shoulder, a bushing's flange) by the few control
// profiles around it, less than the description length C of a second axis, so the cover
// keeps a stepped shaft whole; a person cuts it at the step. A step is where the size of
// consecutive dense profiles (their length, as the radius of a circle as long) changes by
// a share of it, while the changes just before and just after it are much smaller (a cone
// or a taper changes alike all along), and the profiles stay on either side of it at
// their sizes next to it for a few profiles more (a profile cut at a tilt, as merged
// cylinders keep some, is longer for a profile or two, and is no step).

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/9_labels/boundary_refinement.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Profile_step_parameters
{
  /// whether parts are cut at their steps (the named parameter `step_splitting`)
  bool split = true;
  /// a step changes the profile's radius by at least this share of the larger radius
  double relative_step = 0.1;
  /// the changes between the profiles just before and just after a step are at most this
  /// share of the step
  double isolation = 0.3;
  /// the profiles on either side of a step that stay at their side's size
  std::size_t plateau = 2;
};

// The radius of the circle as long as profile `k` of `part` (closed).
inline double profile_radius(const Part_profiles& part, std::size_t k)
{
  double length = 0.;
  for (std::size_t i = part.begin[k]; i < part.begin[k + 1]; ++i) {
    const std::size_t next = i + 1 < part.begin[k + 1] ? i + 1 : part.begin[k];
    length += norm(sub(part.points[next], part.points[i]));
  }
  return length / (2. * 3.14159265358979323846);
}

// Whether the radii on either side of the step after profile `k` stay, for `count`
// profiles (as far as there are), nearer to the radius next to the step on their side than
// to the other side's.
inline bool stays(const std::vector<double>& radius, std::size_t k, std::size_t count)
{
  const double step = radius[k + 1] - radius[k];
  for (std::size_t j = 1; j <= count; ++j) {
    if (k + 1 + j < radius.size() && !((radius[k + 1 + j] - radius[k]) * step > 0.5 * step * step)) return false;
    if (k >= j && !((radius[k + 1] - radius[k - j]) * step > 0.5 * step * step)) return false;
  }
  return true;
}

// The profiles of `part` after which it steps, in order; at least two profiles are left
// on either side of each.
inline std::vector<std::size_t> profile_steps(const Part_profiles& part, const Profile_step_parameters& parameters)
{
  const std::size_t n = part.axis_points.size();
  std::vector<std::size_t> steps;
  if (n < 4) return steps;
  std::vector<double> radius(n), change(n - 1);
  for (std::size_t k = 0; k < n; ++k) radius[k] = profile_radius(part, k);
  for (std::size_t k = 0; k + 1 < n; ++k) change[k] = std::abs(radius[k + 1] - radius[k]);
  for (std::size_t k = 1; k + 2 < n; ++k) {
    const double step = change[k];
    if (step > parameters.relative_step * std::max(radius[k], radius[k + 1]) &&
        change[k - 1] < parameters.isolation * step && change[k + 1] < parameters.isolation * step &&
        stays(radius, k, parameters.plateau))
      steps.push_back(k);
  }
  return steps;
}

// The profiles `from` to `to` (excluded) of `part`.
inline Part_profiles profile_range(const Part_profiles& part, std::size_t from, std::size_t to)
{
  Part_profiles range;
  range.spacing = part.spacing;
  for (std::size_t k = from; k < to; ++k) {
    range.begin.push_back(range.points.size());
    range.axis_points.push_back(part.axis_points[k]);
    range.directions.push_back(part.directions[k]);
    range.points.insert(range.points.end(), part.points.begin() + std::ptrdiff_t(part.begin[k]),
                        part.points.begin() + std::ptrdiff_t(part.begin[k + 1]));
  }
  range.begin.push_back(range.points.size());
  return range;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_9_LABELS_PROFILE_STEPS_H
