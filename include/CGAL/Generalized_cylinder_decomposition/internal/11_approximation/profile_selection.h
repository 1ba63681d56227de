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
// rather than its centroid, so that a profile keeps where it lies around the axis. A part
// swept with one profile sweeps the one about the middle of its axis unchanged along it;
// with more, its two end profiles and those between them, linearly interpolated. How badly
// a part is described is the sum, over its dense profiles, of their mean distance to the
// curve its sweep puts in their plane (profile_error): the error integrated along the axis.
// For each number of profiles, where they lie is chosen to make that sum least, by dynamic
// programming over the sections, rather than one at a time, worst first, as the measure's
// recursive insertion does (which spends a profile where it splits the worst interval, not
// where the pair it leaves describes the part best). The budget is shared out over the
// whole shape at once: every part starts with one profile, and the next ones go, while the
// budget allows, to the part where they lower the error most per profile, a step of up to
// three at a time, since one more profile can gain nothing until another is placed (a part
// given a second one trades its middle profile for its two ends). A budget below one
// profile per part gets one for each.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/polyline.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/2_cylindricity/profile_variation.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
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
  // Interval_errors' sums, by first and last section, negative until computed; shared by
  // the copies of the part, which have the same sections (the budget is shared out more
  // than once over the same candidates)
  mutable std::shared_ptr<std::vector<double>> interval_error_sums;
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

// The summed error of the dense profiles strictly between two sections of a part to the
// linear interpolation of those two (zero with none between), computed once for the part
// and its copies when first asked for: the dynamic programming asks for every interval
// only when it places four profiles or more.
class Interval_errors
{
public:
  explicit Interval_errors(const Sliced_part& part) : part_(part), count_(part.curves.size())
  {
    if (!part.interval_error_sums)
      part.interval_error_sums = std::make_shared<std::vector<double>>(count_ * count_, -1.);
    sums_ = part.interval_error_sums.get();
  }

  double operator()(std::size_t first, std::size_t last)
  {
    double& sum = (*sums_)[first * count_ + last];
    if (sum < 0.) sum = summed_error(first, last);
    return sum;
  }

private:
  double summed_error(std::size_t first, std::size_t last) const
  {
    if (last <= first + 1) return 0.;
    const std::size_t offset = best_cyclic_offset(part_.curves[first], part_.curves[last]);
    double sum = 0.;
    for (std::size_t i = first + 1; i < last; ++i)
      sum += profile_error(part_.curves[i], interpolate(part_.curves[first], part_.curves[last], offset,
                                                        interpolation_parameter(part_, first, last, i)));
    return sum;
  }

  const Sliced_part& part_;
  std::size_t count_;
  std::vector<double>* sums_;
};

// The section nearest the middle of the part's axis, by arc length (the first of two).
inline std::size_t middle_section(const Sliced_part& part)
{
  const double half = 0.5 * part.arc_length.back();
  std::size_t middle = 0;
  for (std::size_t i = 1; i < part.arc_length.size(); ++i)
    if (std::abs(part.arc_length[i] - half) < std::abs(part.arc_length[middle] - half)) middle = i;
  return middle;
}

// For each number k of profiles of a part, from 1 to at most `most`, the least summed
// error of its dense profiles to its sweep and the sections of the k profiles, sorted.
struct Profile_placements
{
  std::vector<double> error;                     // by k; error[0] unused
  std::vector<std::vector<std::size_t>> chosen;  // by k
};

// The summed error of the dense profiles of `part` swept with `profile` unchanged.
inline double one_profile_error(const Sliced_part& part, std::size_t profile)
{
  double sum = 0.;
  for (const Rectified_curve& curve : part.curves) sum += profile_error(curve, part.curves[profile]);
  return sum;
}

// The sections of the `k` profiles whose last is section `last`, the first section 0, as
// the dynamic programming's `previous[k][last]` links them.
inline std::vector<std::size_t> linked_sections(const std::vector<std::vector<std::size_t>>& previous, std::size_t k,
                                                std::size_t last)
{
  std::vector<std::size_t> sections(k);
  for (std::size_t c = k; c >= 1; --c) {
    sections[c - 1] = last;
    if (c > 1) last = previous[c][last];
  }
  return sections;
}

// The placements of 1 to `most` profiles on `part` (fewer on a part with fewer sections):
// for k of 2 or more, `least[k][j]` is the least summed error of k profiles from the
// first section to section j, both chosen, over the choices of the one before j.
inline Profile_placements optimal_placements(const Sliced_part& part, std::size_t most)
{
  const std::size_t n = part.curves.size();
  most = std::max<std::size_t>(1, std::min(most, n));
  Profile_placements placements{std::vector<double>(most + 1, 0.), std::vector<std::vector<std::size_t>>(most + 1)};
  const std::size_t middle = middle_section(part);
  placements.error[1] = one_profile_error(part, middle);
  placements.chosen[1] = {middle};
  if (most < 2) return placements;
  Interval_errors interval_error(part);
  const double none = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> least(most + 1, std::vector<double>(n, none));
  std::vector<std::vector<std::size_t>> previous(most + 1, std::vector<std::size_t>(n, 0));
  least[1][0] = 0.;
  for (std::size_t k = 2; k <= most; ++k) {
    // the last layer is asked only for the whole part
    for (std::size_t j = k == most ? n - 1 : k - 1; j < n; ++j)
      for (std::size_t i = k - 2; i < j; ++i) {
        if (least[k - 1][i] == none) continue;
        const double error = least[k - 1][i] + interval_error(i, j);
        if (error < least[k][j]) {
          least[k][j] = error;
          previous[k][j] = i;
        }
      }
    placements.error[k] = least[k][n - 1];
    placements.chosen[k] = linked_sections(previous, k, n - 1);
  }
  return placements;
}

// The next step for a part given `count` profiles, with room for `room` more: of up to
// three more profiles, the number that lowers its error most per profile, and that drop.
inline std::pair<std::size_t, double> best_step(const Profile_placements& placements, std::size_t count,
                                                std::size_t room)
{
  constexpr std::size_t longest_step = 3;
  std::pair<std::size_t, double> best{0, 0.};
  for (std::size_t step = 1; step <= std::min(longest_step, room) && count + step < placements.error.size(); ++step) {
    const double drop = (placements.error[count] - placements.error[count + step]) / double(step);
    if (drop > best.second) best = {step, drop};
  }
  return best;
}

// Chooses at most `budget` profile curves over all parts (at least one each), recorded in
// each part's `chosen`; returns how many were chosen.
inline std::size_t choose_profiles(std::vector<Sliced_part>& parts, std::size_t budget)
{
  const std::size_t most = budget > parts.size() ? budget - parts.size() + 1 : 1;
  std::vector<Profile_placements> placements;
  for (const Sliced_part& part : parts) placements.push_back(optimal_placements(part, most));
  std::vector<std::size_t> count(parts.size(), 1);
  std::size_t chosen = parts.size();
  while (chosen < budget) {
    std::size_t best_part = parts.size();
    std::pair<std::size_t, double> best{0, 0.};
    for (std::size_t p = 0; p < parts.size(); ++p) {
      const std::pair<std::size_t, double> step = best_step(placements[p], count[p], budget - chosen);
      if (step.second > best.second) {  // the first part of equals
        best = step;
        best_part = p;
      }
    }
    if (best_part == parts.size()) break;
    count[best_part] += best.first;
    chosen += best.first;
  }
  for (std::size_t p = 0; p < parts.size(); ++p) parts[p].chosen = placements[p].chosen[count[p]];
  return chosen;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_PROFILE_SELECTION_H
