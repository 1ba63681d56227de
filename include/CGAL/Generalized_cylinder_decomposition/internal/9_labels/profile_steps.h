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
//
// Likewise a part is cut at its waists, where it narrows and widens again (the minima rule
// of Hoffman and Richards, 1984): a neck between a head and shoulders, the bridge between
// two lenses, the waist of an ant. The measure prices a smooth waist as a varying profile,
// and a region no cylinder describes (a joint part) is priced whole, so the cover keeps
// both; a person cuts at the narrowest profile. A waist is a profile narrower by a share
// than each side's size, the largest radius that two consecutive profiles of the side
// reach: one long profile at a part's end, where a section runs into its neighbour, sets
// no size.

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
  /// whether parts are cut at their waists (the named parameter `waist_splitting`)
  bool split_at_waists = true;
  /// a waist is a profile whose radius is at least this share below the size of each side
  /// of it (the largest radius `plateau` consecutive profiles of the side all reach)
  double waist_depth = 0.12;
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

// The radius of each profile of `part`, in order.
inline std::vector<double> profile_radii(const Part_profiles& part)
{
  std::vector<double> radius(part.axis_points.size());
  for (std::size_t k = 0; k < radius.size(); ++k) radius[k] = profile_radius(part, k);
  return radius;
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

// The profiles after which a part whose profiles have radii `radius` steps, in order; at
// least two profiles are left on either side of each.
inline std::vector<std::size_t> profile_steps(const std::vector<double>& radius,
                                              const Profile_step_parameters& parameters)
{
  const std::size_t n = radius.size();
  std::vector<std::size_t> steps;
  if (n < 4) return steps;
  std::vector<double> change(n - 1);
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

// The largest radius that `width` consecutive profiles of [from, to) all reach: the size
// of a side of a waist, which one long profile (a section that runs into a neighbouring
// part at a part's end) does not set.
inline double sustained_radius(const std::vector<double>& radius, std::size_t from, std::size_t to, std::size_t width)
{
  double largest = 0.;
  for (std::size_t k = from; k + width <= to; ++k)
    largest = std::max(largest, *std::min_element(radius.begin() + std::ptrdiff_t(k),
                                                  radius.begin() + std::ptrdiff_t(k + width)));
  return largest;
}

// How far the radius of profile `k`, a local minimum, is below the sustained radius of
// each side of it within [from, to), as a share of the smaller of the two; 0 elsewhere.
inline double waist_depth(const std::vector<double>& radius, std::size_t from, std::size_t k, std::size_t to,
                          std::size_t width)
{
  if (radius[k] > radius[k - 1] || radius[k] > radius[k + 1]) return 0.;
  const double smaller = std::min(sustained_radius(radius, from, k, width), sustained_radius(radius, k + 1, to, width));
  return smaller > 0. ? 1. - radius[k] / smaller : 0.;
}

// The waists of the profiles [from, to), in order: the deepest, then those of either side
// of it, each side on its own, so that a dip beside a deeper waist is measured against its
// own side. A waist leaves `plateau` profiles at least on either side.
inline void add_waists(const std::vector<double>& radius, std::size_t from, std::size_t to,
                       const Profile_step_parameters& parameters, std::vector<std::size_t>& waists)
{
  const std::size_t margin = std::max<std::size_t>(parameters.plateau, 1);
  if (to - from < 2 * margin + 1) return;
  std::size_t deepest = 0;
  double depth = 0.;
  for (std::size_t k = from + margin; k + margin < to; ++k) {
    const double d = waist_depth(radius, from, k, to, margin);
    if (d > depth) {
      depth = d;
      deepest = k;
    }
  }
  if (!(depth >= parameters.waist_depth)) return;
  add_waists(radius, from, deepest + 1, parameters, waists);
  waists.push_back(deepest);
  add_waists(radius, deepest + 1, to, parameters, waists);
}

// The profiles at which a part whose profiles have radii `radius` narrows to a waist, in
// order.
inline std::vector<std::size_t> profile_waists(const std::vector<double>& radius,
                                               const Profile_step_parameters& parameters)
{
  std::vector<std::size_t> waists;
  add_waists(radius, 0, radius.size(), parameters, waists);
  return waists;
}

// Where a part is cut: after the profile of a step; at the profile of a waist, which
// neither piece keeps, so that the faces around it go to the nearer of the profiles on
// either side (the narrowest profile may lie a little past the crease the cut belongs on).
struct Profile_cut
{
  std::size_t profile;
  bool at_waist;
};

// The cuts at `steps` and at those of `waists` farther than `margin` profiles from every
// step, in order.
inline std::vector<Profile_cut> steps_and_waists(const std::vector<std::size_t>& steps,
                                                 const std::vector<std::size_t>& waists, std::size_t margin)
{
  std::vector<Profile_cut> cuts;
  for (std::size_t k : steps) cuts.push_back({k, false});
  for (std::size_t w : waists)
    if (std::none_of(steps.begin(), steps.end(), [&](std::size_t k) { return (k > w ? k - w : w - k) <= margin; }))
      cuts.push_back({w, true});
  std::sort(cuts.begin(), cuts.end(), [](const Profile_cut& a, const Profile_cut& b) { return a.profile < b.profile; });
  return cuts;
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
