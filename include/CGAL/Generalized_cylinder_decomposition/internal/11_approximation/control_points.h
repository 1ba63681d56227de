// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_CONTROL_POINTS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_CONTROL_POINTS_H

// The control points of the chosen profile curves, under one budget for the whole shape:
// each profile curve is the polygon through its control points, chosen as Douglas-Peucker
// chooses them, the farthest sample from the polygon over all the curves first. A closed
// curve starts with three control points (its first sample, the sample farthest from it,
// then the farthest from that polygon), an open one with its two ends.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/2_cylindricity/profile_variation.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <queue>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Controlled_curve
{
  const Rectified_curve* curve = nullptr;
  std::vector<std::size_t> controls;  // sample indices, sorted
};

struct Worst_sample
{
  double error = 0.;
  std::size_t curve = 0, first = 0, last = 0, index = 0;  // samples strictly from first to last, cyclically
  bool operator<(const Worst_sample& other) const
  {
    return std::make_tuple(error, -double(curve), -double(first)) <
           std::make_tuple(other.error, -double(other.curve), -double(other.first));
  }
};

inline Worst_sample worst_sample_between(const Rectified_curve& curve, std::size_t curve_index, std::size_t first,
                                         std::size_t last)
{
  const std::size_t n = curve.samples.size();
  Worst_sample worst{0., curve_index, first, last, first};
  for (std::size_t i = (first + 1) % n; i != last; i = (i + 1) % n) {
    const double d = std::sqrt(squared_distance_to_segment(curve.samples[i], curve.samples[first], curve.samples[last]));
    if (d > worst.error) {
      worst.error = d;
      worst.index = i;
    }
  }
  return worst;
}

// The intervals between consecutive control points: cyclic for a closed curve.
inline std::vector<std::pair<std::size_t, std::size_t>> control_intervals(const Controlled_curve& c)
{
  std::vector<std::pair<std::size_t, std::size_t>> intervals;
  const std::size_t k = c.controls.size();
  for (std::size_t i = 0; i + 1 < k; ++i) intervals.emplace_back(c.controls[i], c.controls[i + 1]);
  if (c.curve->closed && k > 1) intervals.emplace_back(c.controls.back(), c.controls.front());
  return intervals;
}

inline void insert_sorted(std::vector<std::size_t>& controls, std::size_t index)
{
  controls.insert(std::upper_bound(controls.begin(), controls.end(), index), index);
}

// The starting control points of a curve: 3 for a closed one, its ends for an open one.
inline std::vector<std::size_t> initial_controls(const Rectified_curve& curve)
{
  const std::size_t n = curve.samples.size();
  if (!curve.closed) return {0, n - 1};
  std::size_t farthest = 0;
  double farthest_distance = -1.;
  for (std::size_t i = 1; i < n; ++i) {
    const double d = norm(sub(curve.samples[i], curve.samples[0]));
    if (d > farthest_distance) {
      farthest_distance = d;
      farthest = i;
    }
  }
  std::vector<std::size_t> controls{0, farthest};
  const Worst_sample a = worst_sample_between(curve, 0, 0, farthest);
  const Worst_sample b = worst_sample_between(curve, 0, farthest, 0);
  const Worst_sample& third = a.error >= b.error ? a : b;
  if (third.index != third.first) insert_sorted(controls, third.index);
  return controls;
}

// Chooses control points on every curve, at most `budget` in all (at least the initial
// ones); returns how many.
inline std::size_t choose_control_points(std::vector<Controlled_curve>& curves, std::size_t budget)
{
  std::size_t chosen = 0;
  std::priority_queue<Worst_sample> queue;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    curves[c].controls = initial_controls(*curves[c].curve);
    chosen += curves[c].controls.size();
    for (const auto& [first, last] : control_intervals(curves[c]))
      queue.push(worst_sample_between(*curves[c].curve, c, first, last));
  }
  while (chosen < budget && !queue.empty()) {
    const Worst_sample worst = queue.top();
    queue.pop();
    if (!(worst.error > 0.)) break;
    insert_sorted(curves[worst.curve].controls, worst.index);
    ++chosen;
    queue.push(worst_sample_between(*curves[worst.curve].curve, worst.curve, worst.first, worst.index));
    queue.push(worst_sample_between(*curves[worst.curve].curve, worst.curve, worst.index, worst.last));
  }
  return chosen;
}

// The curve through the control points, resampled with as many samples as the original.
inline Rectified_curve curve_through_controls(const Controlled_curve& c)
{
  std::vector<Vec2> polygon;
  for (std::size_t i : c.controls) polygon.push_back(c.curve->samples[i]);
  return {resample(polygon, c.curve->closed, c.curve->samples.size()), c.curve->closed};
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_CONTROL_POINTS_H
