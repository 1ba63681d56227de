// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_SWEPT_SURFACE_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_SWEPT_SURFACE_H

// The surface of one part of the approximation: at every dense section along the axis, a
// ring interpolated linearly between the two chosen profile curves around it, matched with
// the best cyclic offset (the interpolation the measure assumes), placed in that section's
// frame about its axis point; consecutive rings are joined by triangles. A part keeps its
// length: where its end is on the surface (a capped or rounded end), a closed part's end
// ring is carried on to where its own faces end along the axis, narrowed as the part
// narrows there, and closed by a fan, so that a flat end is closed flat and a rounded one
// rounded; an end inside the shape, where the part meets another, has its end ring
// repeated where the part's faces end and is left open: a fan there would lie across the
// other part, far from any surface.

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

// The rings of a part: `simplified[k]` is the curve of chosen profile `part.chosen[k]`.
inline std::vector<std::vector<Vec3>> interpolated_rings(const Sliced_part& part,
                                                         const std::vector<Rectified_curve>& simplified)
{
  std::vector<std::vector<Vec3>> rings;
  const auto place = [&](const Rectified_curve& curve, std::size_t section, std::size_t shift) {
    rings.push_back(placed_ring(part, curve, section, shift));
  };
  if (part.chosen.size() == 1) {
    place(simplified[0], part.chosen[0], 0);
    return rings;
  }
  std::size_t shift = 0;  // keeps sample j of every ring on one line along the part
  for (std::size_t k = 0; k + 1 < part.chosen.size(); ++k) {
    const std::size_t first = part.chosen[k], last = part.chosen[k + 1];
    const std::size_t offset = best_cyclic_offset(simplified[k], simplified[k + 1]);
    for (std::size_t i = first; i < last; ++i)
      place(interpolate(simplified[k], simplified[k + 1], offset, interpolation_parameter(part, first, last, i)), i,
            shift);
    shift = (shift + offset) % simplified[k].samples.size();
  }
  place(simplified.back(), part.chosen.back(), shift);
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
