// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_CONTROL_POINTS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_CONTROL_POINTS_H

// The control points of the chosen profile curves, under one budget for the whole shape:
// the control points are chosen as Douglas-Peucker chooses them, the farthest sample from
// the polygon through them over all the curves first, and each curve is then drawn from
// them as is nearest to it (curve_through_controls): the polygon or the spline through the
// samples chosen, or the polygon or the closed B-spline on control points moved to where
// their curve is nearest to the samples in the least-squares sense. A closed curve starts
// with three control points (its first sample, the sample farthest from it, then the
// farthest from that polygon), an open one with its two ends.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/2_cylindricity/profile_variation.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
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

// The points a curve of `spans` spans draws, `per_span` points a span: `point_at(i, f)`,
// the point at fraction `f` of span `i`, then the end point `end` of an open curve.
template <class PointAt>
std::vector<Vec2> evaluated_curve(std::size_t spans, std::size_t per_span, const PointAt& point_at,
                                  const std::optional<Vec2>& end)
{
  std::vector<Vec2> curve;
  for (std::size_t i = 0; i < spans; ++i)
    for (std::size_t j = 0; j < per_span; ++j) curve.push_back(point_at(i, double(j) / double(per_span)));
  if (end) curve.push_back(*end);
  return curve;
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
  return evaluated_curve(
      closed ? k : k - 1, per_span, [&q](std::size_t i, double f) { return catmull_rom_point(&q[i], f); },
      closed ? std::nullopt : std::optional<Vec2>(controls.back()));
}

// The parameter of each sample of the curve along the curve fitted to its control points:
// control point a at a, the samples between two control points evenly between them, so
// that the fit is finer where the control points are denser.
inline std::vector<double> sample_parameters(const Controlled_curve& c)
{
  const std::size_t n = c.curve->samples.size();
  std::vector<double> parameter(n, 0.);
  const auto intervals = control_intervals(c);
  for (std::size_t a = 0; a < intervals.size(); ++a) {
    const auto [first, last] = intervals[a];
    const std::size_t length = (last + n - first) % n;
    for (std::size_t step = 0; step < length; ++step)
      parameter[(first + step) % n] = double(a) + double(step) / double(length);
  }
  if (!c.curve->closed) parameter[c.controls.back()] = double(intervals.size());
  return parameter;
}

// The control points that weigh at parameter `t` of the curve on `k` of them, with their
// weights: the four around `t` on the closed uniform cubic B-spline (`cubic`), or the two
// ends of its segment of the polygon (and two more that weigh 0).
inline std::array<std::pair<std::size_t, double>, 4> fit_weights(double t, std::size_t k, bool closed, bool cubic)
{
  const std::size_t segment = std::min(std::size_t(t), closed ? k - 1 : k - 2);
  const double f = t - double(segment);
  if (!cubic)
    return {{{segment, 1. - f}, {(segment + 1) % k, f}, {0, 0.}, {0, 0.}}};
  const double g = 1. - f;
  return {{{(segment + k - 1) % k, g * g * g / 6.},
           {segment, (3. * f * f * f - 6. * f * f + 4.) / 6.},
           {(segment + 1) % k, (-3. * f * f * f + 3. * f * f + 3. * f + 1.) / 6.},
           {(segment + 2) % k, f * f * f / 6.}}};
}

// The control points of the polygon (or, `cubic`, of the closed cubic B-spline) nearest
// to the samples at `parameter`, in the least-squares sense; a control point on which no
// sample weighs stays at `previous`.
inline std::vector<Vec2> least_squares_controls(const Controlled_curve& c, const std::vector<double>& parameter,
                                                bool cubic, const std::vector<Vec2>& previous)
{
  const std::size_t k = c.controls.size();
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(long(k), long(k));
  Eigen::MatrixXd right = Eigen::MatrixXd::Zero(long(k), 2);
  for (std::size_t j = 0; j < parameter.size(); ++j) {
    const auto weights = fit_weights(parameter[j], k, c.curve->closed, cubic);
    for (const auto& [a, wa] : weights) {
      right(long(a), 0) += wa * c.curve->samples[j][0];
      right(long(a), 1) += wa * c.curve->samples[j][1];
      for (const auto& [b, wb] : weights) normal(long(a), long(b)) += wa * wb;
    }
  }
  for (std::size_t a = 0; a < k; ++a)
    if (!(normal(long(a), long(a)) > 0.)) {
      normal(long(a), long(a)) = 1.;
      right(long(a), 0) = previous[a][0];
      right(long(a), 1) = previous[a][1];
    }
  const Eigen::MatrixXd solution = normal.ldlt().solve(right);
  std::vector<Vec2> controls(k);
  for (std::size_t a = 0; a < k; ++a) controls[a] = {solution(long(a), 0), solution(long(a), 1)};
  return controls;
}

// The point at `t` of the polygon (or, `cubic`, the closed cubic B-spline) on `controls`.
inline Vec2 fitted_point(const std::vector<Vec2>& controls, double t, bool closed, bool cubic)
{
  Vec2 q{0., 0.};
  for (const auto& [a, w] : fit_weights(t, controls.size(), closed, cubic))
    q = {q[0] + w * controls[a][0], q[1] + w * controls[a][1]};
  return q;
}

// The parameter, within a span of `from`, of the point of the polygon (or, `cubic`, the
// closed cubic B-spline) on `controls` nearest to `sample`, among those `per_span` to a
// span.
inline double nearest_parameter(const std::vector<Vec2>& controls, const Vec2& sample, double from, bool closed,
                                bool cubic, std::size_t per_span)
{
  const double spans = double(closed ? controls.size() : controls.size() - 1);
  const long centre = std::lround(from * double(per_span));
  double nearest = from, best = std::numeric_limits<double>::max();
  for (long m = centre - long(per_span); m <= centre + long(per_span); ++m) {
    double t = double(m) / double(per_span);
    if (closed) t = std::fmod(t + spans, spans);
    else if (t < 0. || t > spans) continue;
    const double d = norm(sub(fitted_point(controls, t, closed, cubic), sample));
    if (d < best) {
      best = d;
      nearest = t;
    }
  }
  return nearest;
}

// The polygon (or, `cubic`, the closed cubic B-spline) on as many control points as `c`
// has, placed by least squares nearest to its samples at `parameter` (sample_parameters),
// starting from `controls`, `per_span` points a span. Each sample's parameter is then
// moved to that of the nearest of those points within a span of it and the control points
// placed again, three times: where the curve bends, the samples are not where their first
// parameters put them.
inline std::vector<Vec2> least_squares_curve(const Controlled_curve& c, std::vector<Vec2> controls,
                                             std::vector<double> parameter, bool cubic, std::size_t per_span)
{
  constexpr int corrections = 3;
  const bool closed = c.curve->closed;
  controls = least_squares_controls(c, parameter, cubic, controls);
  for (int round = 0; round < corrections; ++round) {
    for (std::size_t j = 0; j < parameter.size(); ++j)
      parameter[j] = nearest_parameter(controls, c.curve->samples[j], parameter[j], closed, cubic, per_span);
    controls = least_squares_controls(c, parameter, cubic, controls);
  }
  return evaluated_curve(
      closed ? controls.size() : controls.size() - 1, per_span,
      [&](std::size_t i, double f) { return fitted_point(controls, double(i) + f, closed, cubic); },
      closed ? std::nullopt : std::optional<Vec2>(controls.back()));
}

// The curve through the control points, resampled with as many samples as the original:
// of the polygon through them, the centripetal Catmull-Rom spline through them, and the
// polygon and the closed cubic B-spline on control points placed by least squares, the
// nearest to the original (profile_error, the mean distance, as the errors M12 and M21 are
// means), so that a round profile is round and a profile with corners keeps them (a
// spline bulges past a rectangle's corners). The paper's approximation interpolates its
// control points to higher order. A control point is two coordinates wherever it lies, so
// placing it off the samples costs the budget nothing; the choice of curve is two bits.
inline Rectified_curve curve_through_controls(const Controlled_curve& c)
{
  constexpr std::size_t points_per_span = 16;
  std::vector<Vec2> controls;
  for (std::size_t i : c.controls) controls.push_back(c.curve->samples[i]);
  const std::size_t samples = c.curve->samples.size();
  const bool closed = c.curve->closed;
  std::vector<Rectified_curve> candidates{{resample(controls, closed, samples), closed}};
  if (controls.size() >= 3) {
    candidates.push_back({resample(spline_through(controls, closed, points_per_span), closed, samples), closed});
    const std::vector<double> parameter = sample_parameters(c);
    for (bool cubic : {false, true})
      if (closed || !cubic)
        candidates.push_back(
            {resample(least_squares_curve(c, controls, parameter, cubic, points_per_span), closed, samples), closed});
  }
  std::vector<double> errors;
  for (const Rectified_curve& candidate : candidates) errors.push_back(profile_error(candidate, *c.curve));
  return candidates[std::size_t(std::min_element(errors.begin(), errors.end()) - errors.begin())];
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_CONTROL_POINTS_H
