// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_SWEPT_SURFACE_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_SWEPT_SURFACE_H

// The surface of one part of the approximation: at every dense section along the axis, a
// ring interpolated between the chosen profile curves around it (matched with the best
// cyclic offset), linearly as the measure assumes or along a Catmull-Rom spline through
// them, placed in that section's frame about its axis point; consecutive rings are joined
// by triangles, and a capped end is closed by a fan.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/11_approximation/profile_selection.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/2_cylindricity/profile_variation.h>

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Triangle_soup
{
  std::vector<Vec3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

// The curve placed about the axis point of section `section` of `part`, starting at its
// sample `shift`.
inline std::vector<Vec3> placed_ring(const Sliced_part& part, const Rectified_curve& curve, std::size_t section,
                                     std::size_t shift)
{
  std::vector<Vec3> ring;
  const std::size_t n = curve.samples.size();
  for (std::size_t j = 0; j < n; ++j) {
    const Vec2& q = curve.samples[(j + shift) % n];
    ring.push_back(
        add(part.axis_points[section], add(scale(part.frames[section].u, q[0]), scale(part.frames[section].v, q[1]))));
  }
  return ring;
}

// The chosen curves of a part with their samples matched along it: sample j of each is
// matched to sample j of the next by the best cyclic offset between the two.
inline std::vector<Rectified_curve> matched_curves(const std::vector<Rectified_curve>& simplified)
{
  std::vector<Rectified_curve> matched;
  std::size_t shift = 0;
  for (std::size_t k = 0; k < simplified.size(); ++k) {
    const std::size_t n = simplified[k].samples.size();
    Rectified_curve curve{std::vector<Vec2>(n), simplified[k].closed};
    for (std::size_t j = 0; j < n; ++j) curve.samples[j] = simplified[k].samples[(j + shift) % n];
    matched.push_back(std::move(curve));
    if (k + 1 < simplified.size()) shift = (shift + best_cyclic_offset(simplified[k], simplified[k + 1])) % n;
  }
  return matched;
}

// The value at `t` of the Catmull-Rom spline through `q[0..3]` at the knots `knot[0..3]`,
// between q[1] and q[2] (Barry and Goldman's pyramid).
inline Vec2 catmull_rom_at(const std::array<Vec2, 4>& q, const std::array<double, 4>& knot, double t)
{
  const auto lerp = [t](const Vec2& a, const Vec2& b, double ta, double tb) {
    const double w = tb > ta ? (t - ta) / (tb - ta) : 0.;
    return Vec2{a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1])};
  };
  const Vec2 a1 = lerp(q[0], q[1], knot[0], knot[1]), a2 = lerp(q[1], q[2], knot[1], knot[2]),
             a3 = lerp(q[2], q[3], knot[2], knot[3]);
  return lerp(lerp(a1, a2, knot[0], knot[2]), lerp(a2, a3, knot[1], knot[3]), knot[1], knot[2]);
}

// The curve at section `i` of `part`, between its chosen curves `k` and `k + 1`: of the
// matched curves, linearly interpolated, or (`cubic`) along the Catmull-Rom spline through
// the four around it, at their positions along the axis (continued past the ends in a
// straight line).
inline Rectified_curve curve_between(const Sliced_part& part, const std::vector<Rectified_curve>& matched,
                                     std::size_t k, std::size_t i, bool cubic)
{
  const std::size_t first = part.chosen[k], last = part.chosen[k + 1];
  if (!cubic) return interpolate(matched[k], matched[k + 1], 0, interpolation_parameter(part, first, last, i));
  const std::size_t n = std::min(matched[k].samples.size(), matched[k + 1].samples.size());
  std::array<double, 4> knot;
  for (int m = 0; m < 4; ++m) {
    const long c = long(k) - 1 + m;
    if (c >= 0 && c < long(matched.size())) knot[m] = part.arc_length[part.chosen[c]];
  }
  if (k == 0) knot[0] = 2. * knot[1] - knot[2];
  if (k + 2 >= matched.size()) knot[3] = 2. * knot[2] - knot[1];
  const auto beyond = [](const Vec2& from, const Vec2& to) {
    return Vec2{2. * to[0] - from[0], 2. * to[1] - from[1]};
  };
  Rectified_curve curve{std::vector<Vec2>(n), matched[k].closed};
  for (std::size_t j = 0; j < n; ++j) {
    const Vec2 &p1 = matched[k].samples[j], &p2 = matched[k + 1].samples[j];
    const Vec2 p0 = k > 0 ? matched[k - 1].samples[j] : beyond(p2, p1);
    const Vec2 p3 = k + 2 < matched.size() ? matched[k + 2].samples[j] : beyond(p1, p2);
    curve.samples[j] = catmull_rom_at({p0, p1, p2, p3}, knot, part.arc_length[i]);
  }
  return curve;
}

// The curves of a part at each of its sections from its first chosen one to its last,
// between the chosen curves `matched[k]` (of chosen profile `part.chosen[k]`, as
// matched_curves matches them), as `curve_between` interpolates them.
inline std::vector<Rectified_curve> curves_along(const Sliced_part& part, const std::vector<Rectified_curve>& matched,
                                                 bool cubic)
{
  std::vector<Rectified_curve> curves;
  for (std::size_t k = 0; k + 1 < part.chosen.size(); ++k)
    for (std::size_t i = part.chosen[k]; i < part.chosen[k + 1]; ++i)
      curves.push_back(curve_between(part, matched, k, i, cubic));
  curves.push_back(matched.back());
  return curves;
}

// The mean, over a part's dense profiles, of their profile_error to `curves`.
inline double mean_profile_error(const Sliced_part& part, const std::vector<Rectified_curve>& curves)
{
  double sum = 0.;
  for (std::size_t i = 0; i < curves.size(); ++i)
    sum += profile_error(part.curves[part.chosen.front() + i], curves[i]);
  return sum / double(curves.size());
}

// The rings of a part: `simplified[k]` is the curve of chosen profile `part.chosen[k]`;
// between them, the curves are interpolated linearly, or along a Catmull-Rom spline
// through the chosen curves (the paper's higher-order interpolation), whichever is nearer
// to the part's dense profiles.
inline std::vector<std::vector<Vec3>> interpolated_rings(const Sliced_part& part,
                                                         const std::vector<Rectified_curve>& simplified)
{
  std::vector<std::vector<Vec3>> rings;
  if (part.chosen.size() == 1) {
    for (std::size_t i = 0; i < part.curves.size(); ++i) rings.push_back(placed_ring(part, simplified[0], i, 0));
    return rings;
  }
  const std::vector<Rectified_curve> matched = matched_curves(simplified);
  std::vector<Rectified_curve> curves = curves_along(part, matched, false);
  if (part.chosen.size() > 2) {
    std::vector<Rectified_curve> cubic = curves_along(part, matched, true);
    if (mean_profile_error(part, cubic) < mean_profile_error(part, curves)) curves = std::move(cubic);
  }
  for (std::size_t i = 0; i < curves.size(); ++i)
    rings.push_back(placed_ring(part, curves[i], part.chosen.front() + i, 0));
  return rings;
}

// The ring moved by `distance` along `direction`.
inline std::vector<Vec3> moved_ring(const std::vector<Vec3>& ring, const Vec3& direction, double distance)
{
  std::vector<Vec3> moved;
  for (const Vec3& p : ring) moved.push_back(add(p, scale(direction, distance)));
  return moved;
}

// The ring moved by `distance` along `direction` and scaled by `width` about `centre`
// moved with it.
inline std::vector<Vec3> narrowed_ring(const std::vector<Vec3>& ring, const Vec3& centre, const Vec3& direction,
                                       double distance, double width)
{
  std::vector<Vec3> narrowed;
  const Vec3 moved_centre = add(centre, scale(direction, distance));
  for (const Vec3& p : ring) narrowed.push_back(add(moved_centre, scale(sub(p, centre), width)));
  return narrowed;
}

inline Vec3 ring_centre(const std::vector<Vec3>& ring)
{
  Vec3 sum{0., 0., 0.};
  for (const Vec3& p : ring) sum = add(sum, p);
  return scale(sum, 1. / double(ring.size()));
}

// Adds the triangles between consecutive rings, counterclockwise rings giving outward
// triangles, and, for a closed part, the fans from the end rings to the apexes given
// (`apexes[0]` at the first ring, `apexes[1]` at the last) that close its capped ends.
inline void add_swept_surface(Triangle_soup& soup, const std::vector<std::vector<Vec3>>& rings, bool closed,
                              const std::array<std::optional<Vec3>, 2>& apexes)
{
  const std::size_t base = soup.points.size();
  const std::size_t n = rings.front().size();
  for (const auto& ring : rings) soup.points.insert(soup.points.end(), ring.begin(), ring.end());
  const std::size_t columns = closed ? n : n - 1;
  for (std::size_t r = 0; r + 1 < rings.size(); ++r)
    for (std::size_t j = 0; j < columns; ++j) {
      const std::size_t a = base + r * n + j, b = base + r * n + (j + 1) % n;
      const std::size_t c = a + n, d = b + n;
      soup.triangles.push_back({a, b, d});
      soup.triangles.push_back({a, d, c});
    }
  if (!closed) return;
  if (apexes[0]) {
    const std::size_t apex = soup.points.size();
    soup.points.push_back(*apexes[0]);
    for (std::size_t j = 0; j < n; ++j) soup.triangles.push_back({apex, base + (j + 1) % n, base + j});
  }
  if (apexes[1]) {
    const std::size_t apex = soup.points.size();
    soup.points.push_back(*apexes[1]);
    const std::size_t last = base + (rings.size() - 1) * n;
    for (std::size_t j = 0; j < n; ++j) soup.triangles.push_back({apex, last + j, last + (j + 1) % n});
  }
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_SWEPT_SURFACE_H
