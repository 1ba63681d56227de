// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_AXIS_SECTIONS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_AXIS_SECTIONS_H

// The cross-sections of a mesh along an axis (paper section 3, the dense profiles the
// measure compares): planes orthogonal to the axis at equally spaced points, each cut
// around its axis point.

#include <CGAL/Generalized_cylinder_decomposition/Cross_section.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/polyline.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Axis_sample
{
  Vec3 point;
  Vec3 tangent;
};

// The points of the polyline at the arc lengths `targets` (increasing), with the tangent
// of the polyline smoothed over the neighbouring points.
inline std::vector<Axis_sample> samples_at_arc_lengths(const std::vector<Vec3>& axis, const std::vector<double>& length,
                                                       const std::vector<double>& targets)
{
  std::vector<Vec3> points;
  std::size_t i = 1;
  for (double target : targets) {
    while (i + 1 < axis.size() && length[i] < target) ++i;
    const double span = length[i] - length[i - 1];
    const double t = span > 0. ? std::clamp((target - length[i - 1]) / span, 0., 1.) : 0.;
    points.push_back(lerp(axis[i - 1], axis[i], t));
  }
  std::vector<Axis_sample> samples;
  const std::size_t count = points.size();
  for (std::size_t k = 0; k < count; ++k) {
    const Vec3& before = points[k == 0 ? 0 : k - 1];
    const Vec3& after = points[k + 1 == count ? k : k + 1];
    samples.push_back({points[k], normalized(sub(after, before))});
  }
  return samples;
}

// Where the first and last samples of a resampled axis lie.
enum class Axis_ends
{
  // half an interval inside the ends, at the middles of equal intervals: a plane at the
  // very end of a capped part would lie on the cap, and the slightest tilt of the axis
  // would make it cut the cap instead of the rim
  half_interval_inside,
  // on the ends: for an axis whose points are already profile centres inside the part,
  // so that a description cut along it spans the same length
  on_the_ends
};

// Points equally spaced by arc length on the polyline, at most `spacing` apart, at least
// `minimum_count` and at most `maximum_count` of them.
inline std::vector<Axis_sample> resample_axis(const std::vector<Vec3>& axis, double spacing,
                                              std::size_t minimum_count, std::size_t maximum_count,
                                              Axis_ends ends = Axis_ends::half_interval_inside)
{
  if (axis.size() < 2) return {};
  const std::vector<double> length = arc_lengths(axis);
  const double total = length.back();
  if (total <= 0.) return {};
  const bool on_ends = ends == Axis_ends::on_the_ends;
  const std::size_t intervals = std::size_t(std::ceil(total / spacing));
  const std::size_t count = std::clamp<std::size_t>(on_ends ? intervals + 1 : intervals,
                                                    std::max<std::size_t>(minimum_count, on_ends ? 2 : 1), maximum_count);
  std::vector<double> targets;
  for (std::size_t k = 0; k < count; ++k)
    targets.push_back(on_ends ? total * double(k) / double(count - 1) : total * (double(k) + 0.5) / double(count));
  return samples_at_arc_lengths(axis, length, targets);
}

// The profile of the plane through `point` with `normal`, around `point`, when it is a
// cross-section of the part `point` is inside of: a closed profile that encloses it (the
// wall `wall` of those, see Profile_slicer::profile_of_wall), or an open one (cut off by a
// border), written to `profile`, whose storage is reused. A closed profile that does not
// enclose it is of some other part of the shape, and none is: returns whether there is one.
template <class Slicer>
bool enclosing_profile(const Slicer& slicer, const typename Slicer::Point_3& point,
                       const typename Slicer::Vector_3& normal, typename Slicer::Profile& profile,
                       std::size_t wall = 0)
{
  bool encloses = false;
  if (!slicer.profile_of_wall(typename Slicer::Plane_3(point, normal), point, wall, profile, &encloses)) return false;
  return !profile.closed || encloses;
}

// The same, returned.
template <class Slicer>
std::optional<typename Slicer::Profile> enclosing_profile(const Slicer& slicer, const typename Slicer::Point_3& point,
                                                          const typename Slicer::Vector_3& normal,
                                                          std::size_t wall = 0)
{
  thread_local typename Slicer::Profile found;
  if (!enclosing_profile(slicer, point, normal, found, wall)) return std::nullopt;
  return typename Slicer::Profile(found);  // a copy holds no more storage than its points take
}

template <class Slicer>
std::optional<typename Slicer::Profile> enclosing_profile(const Slicer& slicer, const Vec3& point, const Vec3& normal,
                                                          std::size_t wall = 0)
{
  return enclosing_profile(slicer, typename Slicer::Point_3(point[0], point[1], point[2]),
                           typename Slicer::Vector_3(normal[0], normal[1], normal[2]), wall);
}

// The cross-sections of the wall `wall` at the samples, where `enclosing_profile` finds one.
template <class Slicer, class GeomTraits>
std::vector<Cross_section<GeomTraits>> sections_along(const Slicer& slicer, const std::vector<Axis_sample>& samples,
                                                      std::size_t wall = 0)
{
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  std::vector<Cross_section<GeomTraits>> sections;
  for (const Axis_sample& sample : samples) {
    const Point_3 p(sample.point[0], sample.point[1], sample.point[2]);
    const Vector_3 t(sample.tangent[0], sample.tangent[1], sample.tangent[2]);
    if (auto profile = enclosing_profile(slicer, p, t, wall))
      sections.push_back(Cross_section<GeomTraits>{p, t, std::move(profile->points), profile->closed, wall});
  }
  return sections;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_AXIS_SECTIONS_H
