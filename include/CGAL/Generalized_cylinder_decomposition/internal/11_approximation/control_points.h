// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_CONTROL_POINTS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_CONTROL_POINTS_H

// The control points of the chosen profile curves, under one budget for the whole shape:
// the control points are chosen as Douglas-Peucker chooses them, the farthest sample from
// the polygon through them over all the curves first, and each curve is then the polygon
// or the spline through them, whichever is nearer to it (curve_through_controls). A closed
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

// The point at `s` in [0, 1] from q[1] to q[2] of the centripetal Catmull-Rom segment
// through q[0], ..., q[3] (Barry and Goldman's pyramid).
inline Vec2 catmull_rom_point(const Vec2* q, double s)
{
  double knot[4] = {0., 0., 0., 0.};
  for (int k = 1; k < 4; ++k) knot[k] = knot[k - 1] + std::max(1e-12, std::sqrt(norm(sub(q[k], q[k - 1]))));
  const double t = knot[1] + s * (knot[2] - knot[1]);
  const auto lerp = [t](const Vec2& a, const Vec2& b, double ta, double tb) {
    const double w = (t - ta) / (tb - ta);
    return Vec2{a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1])};
  };
  const Vec2 a1 = lerp(q[0], q[1], knot[0], knot[1]), a2 = lerp(q[1], q[2], knot[1], knot[2]),
             a3 = lerp(q[2], q[3], knot[2], knot[3]);
  return lerp(lerp(a1, a2, knot[0], knot[2]), lerp(a2, a3, knot[1], knot[3]), knot[1], knot[2]);
}

// The centripetal Catmull-Rom spline through `controls` (at least three), cyclic when
// `closed`, an open one continued past its ends by reflection, `per_span` points a span.
inline std::vector<Vec2> spline_through(const std::vector<Vec2>& controls, bool closed, std::size_t per_span)
{
  const std::size_t k = controls.size();
  const auto reflected = [](const Vec2& end, const Vec2& next) {
    return Vec2{2. * end[0] - next[0], 2. * end[1] - next[1]};
  };
  std::vector<Vec2> q{closed ? controls[k - 1] : reflected(controls[0], controls[1])};
  q.insert(q.end(), controls.begin(), controls.end());
  if (closed) {
    q.push_back(controls[0]);
    q.push_back(controls[1]);
  } else {
    q.push_back(reflected(controls[k - 1], controls[k - 2]));
  }
  std::vector<Vec2> spline;
  for (std::size_t i = 0; i < (closed ? k : k - 1); ++i)
    for (std::size_t j = 0; j < per_span; ++j) spline.push_back(catmull_rom_point(&q[i], double(j) / double(per_span)));
  if (!closed) spline.push_back(controls.back());
  return spline;
}

// The curve through the control points, resampled with as many samples as the original:
// of the polygon through them and the centripetal Catmull-Rom spline through them, the
// nearer to the original (Hausdorff distance), so that a round profile is round and a
// profile with corners keeps them (the spline bulges past a rectangle's corners). The
// paper's approximation interpolates its control points to higher order; the choice is
// one bit per curve.
inline Rectified_curve curve_through_controls(const Controlled_curve& c)
{
  constexpr std::size_t points_per_span = 16;
  std::vector<Vec2> controls;
  for (std::size_t i : c.controls) controls.push_back(c.curve->samples[i]);
  const std::size_t samples = c.curve->samples.size();
  Rectified_curve polygon{resample(controls, c.curve->closed, samples), c.curve->closed};
  if (controls.size() < 3) return polygon;
  Rectified_curve spline{resample(spline_through(controls, c.curve->closed, points_per_span), c.curve->closed, samples),
                         c.curve->closed};
  return hausdorff_distance(spline, *c.curve) <= hausdorff_distance(polygon, *c.curve) ? spline : polygon;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_CONTROL_POINTS_H
