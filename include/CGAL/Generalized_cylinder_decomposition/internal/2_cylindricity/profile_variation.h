// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_2_CYLINDRICITY_PROFILE_VARIATION_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_2_CYLINDRICITY_PROFILE_VARIATION_H

// Paper section 3, equation (4): the profile variation term Ev.
//
// Profiles are rectified: each is expressed in 2D in its own cutting plane, about its
// centroid, in a frame carried along the axis by parallel transport, so that a
// cylinder's profiles coincide whatever the bending of its axis. Each is resampled with
// the same number of points, starting where the frame's first axis leaves the centroid,
// so that equal profiles give equal samples. Then, as Douglas-Peucker does for the
// axis, control profiles are inserted while some profile is farther than the tolerance
// from the linear interpolation of its two neighbouring control profiles, matched with
// the best cyclic index offset.
//
// Distances between profiles are Hausdorff distances between the samples of one and
// the polyline of the other (both ways): sample-to-sample distances would add up to half
// a sample spacing of noise for identical curves sampled with different phases. The
// skeleton+profile approximation measures its profile curves by the mean of the same
// distances instead (profile_error), with the same polyline segments.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/polyline.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/2_cylindricity/recursive_insertion.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Section_points
{
  Vec3 axis_point;
  Vec3 axis_direction;
  std::vector<Vec3> points;
  bool closed = true;
};

struct Rectified_curve
{
  std::vector<Vec2> samples;
  bool closed = true;
};

// The length-weighted centroid of a profile; its first point when it has no length.
template <class PointRange>
Vec3 polyline_centroid(const PointRange& points, bool closed)
{
  return length_weighted_centroid(points, closed).value_or(to_array(points[0]));
}

inline double signed_area(const std::vector<Vec2>& polygon)
{
  double area = 0.;
  for (std::size_t i = 0; i < polygon.size(); ++i) area += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return 0.5 * area;
}

// Where a closed curve is first met going along +x from the origin: the outermost
// crossing of the positive x half-axis, as (segment, parameter); else its rightmost point.
inline std::pair<std::size_t, double> anchor_on_positive_x(const std::vector<Vec2>& curve)
{
  const std::size_t n = curve.size();
  std::pair<std::size_t, double> best{0, 0.};
  double best_x = -std::numeric_limits<double>::infinity();
  bool crossing_found = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = curve[i];
    const Vec2& b = curve[(i + 1) % n];
    if ((a[1] < 0.) == (b[1] < 0.)) continue;
    const double t = (a[1] == b[1]) ? 0. : a[1] / (a[1] - b[1]);
    const double x = a[0] + t * (b[0] - a[0]);
    if (x > 0. && x > best_x) {
      best_x = x;
      best = {i, t};
      crossing_found = true;
    }
  }
  if (crossing_found) return best;
  for (std::size_t i = 0; i < n; ++i)
    if (curve[i][0] > best_x) {
      best_x = curve[i][0];
      best = {i, 0.};
    }
  return best;
}

// The buffers `resample_into` walks a curve with, reused from one curve to the next.
struct Resample_buffers
{
  std::vector<Vec2> around;    // a closed curve from its anchor once around
  std::vector<double> length;  // the arc length at each point of the path walked
};

// `count` points equally spaced by arc length along the curve, into `samples`; a closed
// curve starts at the anchor, an open one at its first point and ends at its last.
inline void resample_into(const std::vector<Vec2>& curve, bool closed, std::size_t count, Resample_buffers& buffers,
                          std::vector<Vec2>& samples)
{
  samples.clear();
  // a profile of one point (found by the fuzzer) has no segment to walk along
  if (curve.size() < 2) {
    samples.assign(count, curve.empty() ? Vec2{0., 0.} : curve.front());
    return;
  }
  // a closed curve is walked from its anchor once around; an open one as it is, in place
  std::vector<Vec2>& around = buffers.around;
  if (closed) {
    const auto [segment, t] = anchor_on_positive_x(curve);
    const std::size_t n = curve.size();
    const Vec2& a = curve[segment];
    const Vec2& b = curve[(segment + 1) % n];
    around.clear();
    around.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
    for (std::size_t k = 1; k <= n; ++k) around.push_back(curve[(segment + k) % n]);
    around.push_back(around.front());
  }
  const std::vector<Vec2>& path = closed ? around : curve;
  arc_lengths_into(path.size(), [&](std::size_t i) { return path[i]; }, buffers.length);
  const std::vector<double>& length = buffers.length;
  const double total = length.back();
  const std::size_t divisions = closed ? count : std::max<std::size_t>(count - 1, 1);
  std::size_t i = 1;
  for (std::size_t k = 0; k < count; ++k) {
    const double target = total * double(k) / double(divisions);
    while (i + 1 < path.size() && length[i] < target) ++i;
    const double span = length[i] - length[i - 1];
    const double t = span > 0. ? std::clamp((target - length[i - 1]) / span, 0., 1.) : 0.;
    samples.push_back({path[i - 1][0] + t * (path[i][0] - path[i - 1][0]),
                       path[i - 1][1] + t * (path[i][1] - path[i - 1][1])});
  }
}

inline std::vector<Vec2> resample(const std::vector<Vec2>& curve, bool closed, std::size_t count)
{
  Resample_buffers buffers;
  std::vector<Vec2> samples;
  resample_into(curve, closed, count, buffers, samples);
  return samples;
}

// The number of segments of the polyline through the samples of `curve`: a closed one
// joins its last sample to its first, and a single sample is a segment of no length.
inline std::size_t polyline_segments(const Rectified_curve& curve)
{
  const std::size_t n = curve.samples.size();
  return curve.closed ? n : (n > 1 ? n - 1 : 1);
}

// The sample at the end of segment `j` of the polyline through the samples of `curve`
// (it starts at sample `j`).
inline const Vec2& polyline_segment_end(const Rectified_curve& curve, std::size_t j)
{
  const std::size_t n = curve.samples.size();
  return curve.samples[n > 1 ? (j + 1) % n : j];
}

// The squared distance from `p` to segment `j` of the polyline through the samples of `curve`.
inline double squared_distance_to_polyline_segment(const Vec2& p, const Rectified_curve& curve, std::size_t j)
{
  return squared_distance_to_segment(p, curve.samples[j], polyline_segment_end(curve, j));
}

// Largest distance from a sample of `from` to the polyline of `to`, or `at_least` when no
// sample is farther than that. The search for the nearest segment starts where the
// previous sample found it and stops as soon as the sample cannot raise the maximum (Taha
// and Hanbury's early break): exact, and close to linear for similar curves; the sooner
// the larger `at_least` is, which a caller that only needs the largest of several
// distances passes as the largest found so far.
inline double directed_hausdorff(const Rectified_curve& from, const Rectified_curve& to, double at_least = 0.)
{
  const std::size_t segments = polyline_segments(to);
  double maximum = at_least * at_least;
  std::size_t hint = 0;
  for (const Vec2& p : from.samples) {
    double minimum = std::numeric_limits<double>::infinity();
    const std::size_t start = hint;
    for (std::size_t step = 0; step < segments; ++step) {
      const std::size_t j = (start + step) % segments;
      const double d = squared_distance_to_polyline_segment(p, to, j);
      if (d < minimum) {
        minimum = d;
        hint = j;
      }
      if (minimum <= maximum) break;
    }
    maximum = std::max(maximum, minimum);
  }
  // `at_least` itself, not the root of its square, which may differ from it in the last bit
  return maximum > at_least * at_least ? std::sqrt(maximum) : at_least;
}

// The Hausdorff distance between the curves, or `at_least` when they are no farther apart
inline double hausdorff_distance(const Rectified_curve& a, const Rectified_curve& b, double at_least = 0.)
{
  return directed_hausdorff(b, a, directed_hausdorff(a, b, at_least));
}

// The bounding boxes of runs of consecutive segments of a polyline, so that a search for
// the segment nearest a point skips the runs whose box lies farther than a segment it has
// already found: the same minimum as a search through every segment, in a fraction of
// the distances. The polyline has at least one sample.
struct Segment_runs
{
  static constexpr std::size_t capacity = 32;
  std::size_t length = 8;  // segments in a run
  std::array<std::array<double, 4>, capacity> boxes;  // min x, min y, max x, max y
  std::size_t count = 0;

  Segment_runs(const Rectified_curve& curve, std::size_t segments)
  {
    if (segments > length * capacity) {  // one run over all: no box skips any
      count = 1;
      boxes[0] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
      length = std::max<std::size_t>(segments, 1);
      return;
    }
    count = (segments + length - 1) / length;
    for (std::size_t r = 0; r < count; ++r) {
      auto& box = boxes[r];
      const Vec2& first = curve.samples[r * length];
      box = {first[0], first[1], first[0], first[1]};
      for (std::size_t j = r * length; j < std::min(segments, (r + 1) * length); ++j) {
        const Vec2& q = polyline_segment_end(curve, j);
        box = {std::min(box[0], q[0]), std::min(box[1], q[1]), std::max(box[2], q[0]), std::max(box[3], q[1])};
      }
    }
  }

  double squared_distance(std::size_t r, const Vec2& p) const
  {
    const auto& box = boxes[r];
    const double dx = std::max({box[0] - p[0], 0., p[0] - box[2]});
    const double dy = std::max({box[1] - p[1], 0., p[1] - box[3]});
    return dx * dx + dy * dy;
  }
};

// The mean distance from a sample of `from` to the polyline of `to` (infinite when `to`
// has no sample), the nearest segment searched from the previous sample's, through the
// runs not farther than it (Segment_runs).
inline double directed_mean_distance(const Rectified_curve& from, const Rectified_curve& to)
{
  if (to.samples.empty()) return from.samples.empty() ? 0. : std::numeric_limits<double>::infinity();
  const std::size_t segments = polyline_segments(to);
  const Segment_runs runs(to, segments);
  double sum = 0.;
  std::size_t hint = 0;
  for (const Vec2& p : from.samples) {
    double minimum = squared_distance_to_polyline_segment(p, to, hint);
    for (std::size_t r = 0; r < runs.count; ++r) {
      if (runs.squared_distance(r, p) > minimum) continue;
      const std::size_t end = std::min(segments, (r + 1) * runs.length);
      for (std::size_t j = r * runs.length; j < end; ++j) {
        const double d = squared_distance_to_polyline_segment(p, to, j);
        if (d < minimum) {
          minimum = d;
          hint = j;
        }
      }
    }
    sum += std::sqrt(minimum);
  }
  return from.samples.empty() ? 0. : sum / double(from.samples.size());
}

// How far a dense profile is from the curve that stands for it: the mean of the two
// directed mean distances. The mean rather than the Hausdorff distance, as the errors
// the budget is spent on are mean distances between the surfaces: a section with a
// spike (where it grazes another part) is not worse described than one that is wrong
// all round.
inline double profile_error(const Rectified_curve& a, const Rectified_curve& b)
{
  return 0.5 * (directed_mean_distance(a, b) + directed_mean_distance(b, a));
}

// Whether each sample of `a` is within `bound` of the sample of `b` of the same index,
// with a relative margin of 1e-9 for the rounding of the distances computed otherwise.
// Each sample of one curve lies on the other's polyline, so the curves are then within
// `bound` in Hausdorff distance: a test of 64 point distances instead of two searches.
inline bool samplewise_within(const Rectified_curve& a, const Rectified_curve& b, double bound)
{
  if (a.samples.size() != b.samples.size()) return false;
  const double limit = bound * bound * (1. - 1e-9);
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    const Vec2 d = sub(a.samples[k], b.samples[k]);
    if (dot(d, d) > limit) return false;
  }
  return true;
}

// The cyclic offset m minimizing the sum of squared distances from a[k] to b[k + m].
inline std::size_t best_cyclic_offset(const Rectified_curve& a, const Rectified_curve& b)
{
  if (!a.closed || !b.closed || a.samples.size() != b.samples.size()) return 0;
  const std::size_t n = a.samples.size();
  std::size_t best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t m = 0; m < n; ++m) {
    double cost = 0.;
    for (std::size_t k = 0; k < n && cost < best_cost; ++k) {
      const Vec2 d = sub(a.samples[k], b.samples[(k + m) % n]);
      cost += dot(d, d);
    }
    if (cost < best_cost) {
      best_cost = cost;
      best = m;
    }
  }
  return best;
}

// The curve `lambda` of the way from `a` to `b` (matched with `offset`), written into
// `result`, whose storage is reused: the measure interpolates once per section it tests.
inline void interpolate_into(const Rectified_curve& a, const Rectified_curve& b, std::size_t offset, double lambda,
                             Rectified_curve& result)
{
  result.closed = a.closed && b.closed;
  const std::size_t n = std::min(a.samples.size(), b.samples.size());
  result.samples.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& p = a.samples[k];
    const Vec2& q = b.samples[(k + offset) % b.samples.size()];
    result.samples[k] = {(1. - lambda) * p[0] + lambda * q[0], (1. - lambda) * p[1] + lambda * q[1]};
  }
}

inline Rectified_curve interpolate(const Rectified_curve& a, const Rectified_curve& b, std::size_t offset,
                                   double lambda)
{
  Rectified_curve result;
  interpolate_into(a, b, offset, lambda, result);
  return result;
}

// The sections the functions below take: any type with `axis_point`, `axis_direction`,
// `points` (a random-access range of points or Vec3s) and `closed`, as Section_points and
// Cross_section have, in a range with `size()` and `operator[]`, such as a vector or the
// view below; read where they are, not copied.

// Pointers to sections seen as the sections themselves.
template <class Pointer>
struct Dereferenced
{
  const std::vector<Pointer>& pointers;
  std::size_t size() const { return pointers.size(); }
  decltype(auto) operator[](std::size_t i) const { return *pointers[i]; }
};

// The frames carried along the axis, into `frames`: u_0 points from the first profile's
// centroid to its farthest point (a choice made by the shape, not the coordinate system),
// then each u_i is u_{i-1} made orthogonal to the next axis direction.
template <class SectionRange>
void transported_frames_into(const SectionRange& sections, const std::vector<Vec3>& centroids,
                             std::vector<Plane_frame>& frames)
{
  frames.clear();
  const Vec3 t0 = normalized(to_array(sections[0].axis_direction));
  Vec3 reference = any_orthogonal(t0);
  double farthest = 0.;
  for (const auto& point : sections[0].points) {
    Vec3 d = sub(to_array(point), centroids[0]);
    d = sub(d, scale(t0, dot(d, t0)));
    if (norm(d) > farthest) {
      farthest = norm(d);
      reference = d;
    }
  }
  frames.emplace_back(t0, reference);
  for (std::size_t i = 1; i < sections.size(); ++i) {
    const Vec3 t = normalized(to_array(sections[i].axis_direction));
    Vec3 u = sub(frames.back().u, scale(t, dot(frames.back().u, t)));
    if (norm(u) < 1e-6) u = any_orthogonal(t);
    frames.emplace_back(t, u);
  }
}

template <class SectionRange>
std::vector<Plane_frame> transported_frames(const SectionRange& sections, const std::vector<Vec3>& centroids)
{
  std::vector<Plane_frame> frames;
  frames.reserve(sections.size());
  transported_frames_into(sections, centroids, frames);
  return frames;
}

// The length-weighted centroid of each section's profile, into `centroids`.
template <class SectionRange>
void profile_centroids_into(const SectionRange& sections, std::vector<Vec3>& centroids)
{
  centroids.clear();
  for (std::size_t i = 0; i < sections.size(); ++i)
    centroids.push_back(polyline_centroid(sections[i].points, sections[i].closed));
}

template <class SectionRange>
std::vector<Vec3> profile_centroids(const SectionRange& sections)
{
  std::vector<Vec3> centroids;
  centroids.reserve(sections.size());
  profile_centroids_into(sections, centroids);
  return centroids;
}

// The profile of `section` in the plane coordinates of `frame` about `origin`, in units of
// `length`, counterclockwise when closed, resampled with `samples` points into `result`;
// `curve` (the plane coordinates) and `buffers` are reused from one section to the next.
template <class Section>
void rectified_profile_into(const Section& section, const Plane_frame& frame, const Vec3& origin, double length,
                            std::size_t samples, std::vector<Vec2>& curve, Resample_buffers& buffers,
                            Rectified_curve& result)
{
  curve.clear();
  for (const auto& point : section.points) {
    const Vec2 q = frame.coordinates(to_array(point), origin);
    curve.push_back({q[0] / length, q[1] / length});
  }
  if (section.closed && signed_area(curve) < 0.) std::reverse(curve.begin(), curve.end());
  resample_into(curve, section.closed, samples, buffers, result.samples);
  result.closed = section.closed;
}

template <class Section>
Rectified_curve rectified_profile(const Section& section, const Plane_frame& frame, const Vec3& origin,
                                  double length, std::size_t samples, std::vector<Vec2>& curve)
{
  Resample_buffers buffers;
  Rectified_curve result;
  rectified_profile_into(section, frame, origin, length, samples, curve, buffers, result);
  return result;
}

// What the profile variation of a range of sections is computed in: every buffer the
// measure needs, reused from one call to the next, so that a measure that keeps one (one
// per thread) allocates nothing once its buffers have grown to the largest trial.
struct Profile_variation_workspace
{
  // the first `count` are the sections' rectified profiles; never shrunk, so that the
  // samples of each keep their storage
  std::vector<Rectified_curve> curves;
  std::size_t count = 0;
  std::vector<Vec3> centroids;
  std::vector<Plane_frame> frames;
  std::vector<Vec2> plane_curve;
  Resample_buffers resample;
  std::vector<double> axis_length;
  Rectified_curve between;
  Insertion insertion;  // its `control`: the control profiles, sorted, both ends included
  std::vector<std::pair<std::size_t, std::size_t>> pending;
};

// Each section's profile about its centroid, in its transported frame, in units of
// `normalization_length`, into the first `sections.size()` curves of `workspace`.
template <class SectionRange>
void rectify_into(const SectionRange& sections, std::size_t samples, double normalization_length,
                  Profile_variation_workspace& workspace)
{
  profile_centroids_into(sections, workspace.centroids);
  transported_frames_into(sections, workspace.centroids, workspace.frames);
  workspace.count = sections.size();
  if (workspace.curves.size() < workspace.count) workspace.curves.resize(workspace.count);
  for (std::size_t i = 0; i < sections.size(); ++i)
    rectified_profile_into(sections[i], workspace.frames[i], workspace.centroids[i], normalization_length, samples,
                           workspace.plane_curve, workspace.resample, workspace.curves[i]);
}

// The value of Ev and whether the bound stopped it, as `profile_variation_in` returns them.
struct Profile_variation_value
{
  double value = 0.;
  bool stopped = false;
};

// Ev for the sections, ordered along the axis, with at least two of them, computed in
// `workspace`: the sections' rectified profiles are left in its curves, the control
// profiles in its insertion's `control`. If `reached(Ev so far)` returns true, which the
// value only grows to, the measure stops there and `stopped` is set (its control profiles
// are then incomplete).
template <class SectionRange, class Reached = Unbounded>
Profile_variation_value profile_variation_in(const SectionRange& sections, std::size_t samples, double tolerance,
                                             double normalization_length, Reached reached,
                                             Profile_variation_workspace& workspace)
{
  Profile_variation_value result;
  rectify_into(sections, samples, normalization_length, workspace);
  const std::vector<Rectified_curve>& curves = workspace.curves;
  const std::size_t n = workspace.count;
  workspace.insertion.control.clear();

  arc_lengths_into(n, [&](std::size_t i) { return to_array(sections[i].axis_point); }, workspace.axis_length);
  const std::vector<double>& arc_length = workspace.axis_length;

  const double ends = hausdorff_distance(curves.front(), curves[n - 1]);
  if (reached(ends)) {
    result.stopped = true;
    return result;
  }
  Rectified_curve& between = workspace.between;  // reused by every section tested
  const auto worst_between = [&](std::size_t first, std::size_t last) {
    const std::size_t offset = best_cyclic_offset(curves[first], curves[last]);
    const double span = arc_length[last] - arc_length[first];
    // A section within the tolerance is never inserted, so how far within does not
    // matter: the search starts at the tolerance, and sections nearer stop early.
    std::pair<std::size_t, double> worst{first, tolerance};
    for (std::size_t i = first + 1; i < last; ++i) {
      const double lambda = span > 0. ? (arc_length[i] - arc_length[first]) / span
                                      : double(i - first) / double(last - first);
      interpolate_into(curves[first], curves[last], offset, lambda, between);
      // only a section farther than the worst so far matters: the others are skipped
      // when their samples say so, and otherwise stop early
      if (samplewise_within(curves[i], between, worst.second)) continue;
      const double error = hausdorff_distance(curves[i], between, worst.second);
      if (error > worst.second) worst = {i, error};
    }
    return worst;
  };
  recursive_insertion_into(
      0, n - 1, tolerance, worst_between, [&](double inserted) { return reached(ends + inserted); },
      workspace.insertion, workspace.pending);
  result.value = ends + workspace.insertion.inserted_error;
  result.stopped = workspace.insertion.stopped;
  return result;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_2_CYLINDRICITY_PROFILE_VARIATION_H
