// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_PROFILE_SELECTION_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_PROFILE_SELECTION_H

// Paper section 6, progressive shape approximation: the profile curves of a budget.
//
// Each part is cut by dense planes along its axis and every profile rectified in the
// frame carried along the axis, as the profile variation does, but about its axis point
// rather than its centroid, so that a profile keeps where it lies around the axis. The
// profile curves are then chosen over the whole shape at once by the measure's recursive
// insertion: every part starts with one profile, the one about the middle of its axis,
// swept unchanged along it; while the budget allows, the part or interval worst described
// (the largest mean distance from one of its dense profiles to its sweep) is refined
// next, in any part: a part swept with one profile gets its two end profiles instead, and
// between two chosen profiles, the dense one farthest from their interpolation is chosen.
// A budget below one profile per part gets one for each.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/polyline.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/2_cylindricity/profile_variation.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// A part cut along its axis: dense sections, each in its transported frame.
struct Sliced_part
{
  std::vector<Vec3> axis_points;
  std::vector<Plane_frame> frames;
  std::vector<Rectified_curve> curves;  // about the axis point, counterclockwise about the frame's normal
  std::vector<double> arc_length;
  bool closed = true;
  // the chosen profile curves, sorted: the middle one alone, or both ends and those between
  std::vector<std::size_t> chosen;
};

// The rectified profiles of `sections` (at least one, all closed or all open), `samples`
// points each, about their axis points.
inline Sliced_part rectified_about_axis(const std::vector<Section_points>& sections, std::size_t samples)
{
  Sliced_part part;
  part.frames = transported_frames(sections, profile_centroids(sections));
  part.closed = sections.front().closed;
  std::vector<Vec2> curve;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    part.curves.push_back(rectified_profile(sections[i], part.frames[i], sections[i].axis_point, 1., samples, curve));
    part.axis_points.push_back(sections[i].axis_point);
  }
  part.arc_length = arc_lengths(part.axis_points);
  return part;
}

// The position between `first` and `last` of section `i`, by arc length along the axis.
inline double interpolation_parameter(const Sliced_part& part, std::size_t first, std::size_t last, std::size_t i)
{
  const double span = part.arc_length[last] - part.arc_length[first];
  return span > 0. ? (part.arc_length[i] - part.arc_length[first]) / span : double(i - first) / double(last - first);
}

struct Worst_profile
{
  double error = 0.;
  std::size_t part = 0, first = 0, last = 0, index = 0;
  // the largest error first; among equal errors, the first part and interval
  bool operator<(const Worst_profile& other) const
  {
    return std::make_tuple(error, -double(part), -double(first)) <
           std::make_tuple(other.error, -double(other.part), -double(other.first));
  }
};

inline Worst_profile worst_profile_between(const Sliced_part& part, std::size_t part_index, std::size_t first,
                                           std::size_t last)
{
  Worst_profile worst{0., part_index, first, last, first};
  if (last <= first + 1) return worst;
  const std::size_t offset = best_cyclic_offset(part.curves[first], part.curves[last]);
  for (std::size_t i = first + 1; i < last; ++i) {
    const double lambda = interpolation_parameter(part, first, last, i);
    const double error =
        profile_error(part.curves[i], interpolate(part.curves[first], part.curves[last], offset, lambda));
    if (error > worst.error) {
      worst.error = error;
      worst.index = i;
    }
  }
  return worst;
}

// The section nearest the middle of the part's axis, by arc length (the first of two).
inline std::size_t middle_section(const Sliced_part& part)
{
  const double half = 0.5 * part.arc_length.back();
  std::size_t middle = 0;
  for (std::size_t i = 1; i < part.arc_length.size(); ++i)
    if (std::abs(part.arc_length[i] - half) < std::abs(part.arc_length[middle] - half)) middle = i;
  return middle;
}

// How badly `part` is described swept with its one chosen profile unchanged along it.
inline Worst_profile worst_profile_of_one(const Sliced_part& part, std::size_t part_index)
{
  const std::size_t n = part.curves.size();
  Worst_profile worst{0., part_index, 0, n - 1, 0};
  const Rectified_curve& swept = part.curves[part.chosen.front()];
  for (std::size_t i = 0; i < n; ++i) worst.error = std::max(worst.error, profile_error(part.curves[i], swept));
  return worst;
}

// Chooses at most `budget` profile curves over all parts (at least one each); returns how
// many were chosen.
inline std::size_t choose_profiles(std::vector<Sliced_part>& parts, std::size_t budget)
{
  std::size_t chosen = 0;
  std::priority_queue<Worst_profile> queue;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    parts[p].chosen = {middle_section(parts[p])};
    ++chosen;
    if (parts[p].curves.size() > 1) queue.push(worst_profile_of_one(parts[p], p));
  }
  while (chosen < budget && !queue.empty()) {
    const Worst_profile worst = queue.top();
    queue.pop();
    if (!(worst.error > 0.)) break;
    Sliced_part& part = parts[worst.part];
    if (part.chosen.size() == 1) {  // swept with one profile: refined, it gets its two ends
      part.chosen = {worst.first, worst.last};
      queue.push(worst_profile_between(part, worst.part, worst.first, worst.last));
    } else {
      part.chosen.push_back(worst.index);
      queue.push(worst_profile_between(part, worst.part, worst.first, worst.index));
      queue.push(worst_profile_between(part, worst.part, worst.index, worst.last));
    }
    ++chosen;
  }
  for (Sliced_part& part : parts) std::sort(part.chosen.begin(), part.chosen.end());
  return chosen;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_PROFILE_SELECTION_H
