// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_VECTOR_MATH_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_VECTOR_MATH_H

// Small double-precision vector helpers for the measuring stages, which work on
// constructed coordinates anyway: whatever the kernel's number type, the measure is
// computed in doubles.

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

using Vec3 = std::array<double, 3>;
using Vec2 = std::array<double, 2>;

template <class PointOrVector>
Vec3 to_array(const PointOrVector& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}
// so that helpers over points take points already converted as well
inline Vec3 to_array(const Vec3& p) { return p; }

inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalized(const Vec3& a)
{
  const double n = norm(a);
  return n > 0. ? scale(a, 1. / n) : a;
}
inline Vec3 lerp(const Vec3& a, const Vec3& b, double t) { return add(a, scale(sub(b, a), t)); }

inline Vec2 sub(const Vec2& a, const Vec2& b) { return {a[0] - b[0], a[1] - b[1]}; }
inline double dot(const Vec2& a, const Vec2& b) { return a[0] * b[0] + a[1] * b[1]; }
inline double cross(const Vec2& a, const Vec2& b) { return a[0] * b[1] - a[1] * b[0]; }
inline double norm(const Vec2& a) { return std::sqrt(dot(a, a)); }

template <class V>
double squared_distance_to_segment(const V& p, const V& a, const V& b)
{
  const V ab = sub(b, a), ap = sub(p, a);
  const double length2 = dot(ab, ab);
  const double t = length2 > 0. ? std::clamp(dot(ap, ab) / length2, 0., 1.) : 0.;
  V q = a;
  for (std::size_t i = 0; i < q.size(); ++i) q[i] += t * ab[i];
  const V d = sub(p, q);
  return dot(d, d);
}

// A unit vector orthogonal to `n`, chosen from `n` alone.
inline Vec3 any_orthogonal(const Vec3& n)
{
  const double ax = std::abs(n[0]), ay = std::abs(n[1]), az = std::abs(n[2]);
  const Vec3 e = (ax <= ay && ax <= az) ? Vec3{1, 0, 0} : (ay <= az) ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
  return normalized(cross(n, e));
}

// A right-handed orthonormal frame (u, v, n) of a plane with normal n.
struct Plane_frame
{
  Vec3 u, v, n;
  explicit Plane_frame(const Vec3& normal) : n(normalized(normal))
  {
    u = any_orthogonal(n);
    v = cross(n, u);
  }
  Plane_frame(const Vec3& normal, const Vec3& first_axis) : n(normalized(normal))
  {
    u = normalized(sub(first_axis, scale(n, dot(first_axis, n))));
    v = cross(n, u);
  }
  Vec2 coordinates(const Vec3& p, const Vec3& origin) const
  {
    const Vec3 d = sub(p, origin);
    return {dot(d, u), dot(d, v)};
  }
};

// Winding number of the closed polyline of `profile` about `center`, in the frame's plane.
template <class Profile>
int winding_number(const Profile& profile, const Plane_frame& frame, const Vec3& center)
{
  int winding = 0;
  const std::size_t n = profile.points.size();
  if (n == 0) return 0;
  // each point's coordinates are computed once, as the end of one edge and the start of the next
  const Vec2 first = frame.coordinates(to_array(profile.points[0]), center);
  Vec2 a = first;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 b = i + 1 < n ? frame.coordinates(to_array(profile.points[i + 1]), center) : first;
    const double side = cross(sub(b, a), sub(Vec2{0., 0.}, a));
    if (a[1] <= 0.) {
      if (b[1] > 0. && side > 0.) ++winding;
    } else if (b[1] <= 0. && side < 0.) {
      --winding;
    }
    a = b;
  }
  return winding;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_VECTOR_MATH_H
