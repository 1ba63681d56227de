// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_9_LABELS_INNER_WALLS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_9_LABELS_INNER_WALLS_H

// The paper's Figure 15: a container's inner and outer walls are two generalized
// cylinders, since the decomposition works on the surface, not on a volume. Each local
// cylinder follows the wall its sample lies on, and the cover describes each wall by
// cylinders of its own; a person draws the cup's body as one part, both walls and the rim.
// So a part whose cylinder follows an outer wall takes in the part that its planes cut as
// the wall inside: the part that holds most of the faces that the next wall in crosses, at
// the planes of the outer part's axis, when that part's own cylinder follows that wall.
// It is kept as the inner wall of the joined part.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>

#include <algorithm>
#include <cstddef>
#include <map>
#include <set>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// The wall a part's cylinder follows (see Cross_section::wall); 0 for a part with no profile.
template <class Part>
std::size_t part_wall(const Part& part)
{
  return part.is_measured && !part.control_sections.empty() ? part.control_sections.front().wall : 0;
}

// The faces that the wall `wall` crosses at the planes orthogonal to the polyline `axis`
// at its points, where it encloses the axis point, each counted once per plane, by the
// part `face_part` gives them.
template <class Slicer, class PointRange>
std::map<std::size_t, std::size_t> parts_crossed_by_wall(const Slicer& slicer, const PointRange& axis,
                                                         std::size_t wall,
                                                         const std::vector<std::size_t>& face_part)
{
  using Vector_3 = typename Slicer::Vector_3;
  std::map<std::size_t, std::size_t> crossed;
  typename Slicer::Profile profile;
  for (std::size_t i = 0; i < axis.size(); ++i) {
    const Vec3 before = to_array(axis[i == 0 ? 0 : i - 1]), after = to_array(axis[i + 1 == axis.size() ? i : i + 1]);
    const Vec3 tangent = sub(after, before);
    if (!(norm(tangent) > 0.)) continue;
    bool encloses = false;
    const typename Slicer::Plane_3 plane(axis[i], Vector_3(tangent[0], tangent[1], tangent[2]));
    if (!slicer.profile_of_wall(plane, axis[i], wall, profile, &encloses) || !encloses) continue;
    for (auto f : profile.faces) ++crossed[face_part[get(slicer.face_index_map(), f)]];
  }
  return crossed;
}

// For each part, the part whose inner wall it is, or itself. A part follows an outer wall
// when its wall is at least 1; its inner wall is the part of the wall just inside, when
// that part holds at least half the faces the wall crosses and follows that wall itself.
template <class Slicer, class Part>
std::vector<std::size_t> outer_wall_parts(const Slicer& slicer, const std::vector<Part>& parts,
                                          const std::vector<std::size_t>& face_part)
{
  std::vector<std::size_t> outer(parts.size());
  for (std::size_t p = 0; p < parts.size(); ++p) outer[p] = p;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const std::size_t wall = part_wall(parts[p]);
    if (wall == 0) continue;
    const std::map<std::size_t, std::size_t> crossed = parts_crossed_by_wall(slicer, parts[p].axis, wall - 1, face_part);
    std::size_t total = 0, most = 0, inner = p;
    for (const auto& [q, count] : crossed) {
      total += count;
      if (q != p && q < parts.size() && count > most) {
        most = count;
        inner = q;
      }
    }
    if (inner != p && 2 * most >= total && part_wall(parts[inner]) == wall - 1 && outer[inner] == inner)
      outer[inner] = p;
  }
  // an inner wall's own inner wall goes to the outermost
  for (std::size_t p = 0; p < parts.size(); ++p)
    while (outer[outer[p]] != outer[p]) outer[p] = outer[outer[p]];
  return outer;
}

// The parts with each wall of a hollow one a part of its own: a hollow part without the
// faces of its inner walls, then its inner walls, for what describes each wall by its own
// profiles (the approximation).
template <class CylinderRange>
std::vector<typename CylinderRange::value_type> wall_cylinders(const CylinderRange& cylinders)
{
  using Cylinder = typename CylinderRange::value_type;
  std::vector<Cylinder> walls;
  for (const Cylinder& gc : cylinders) {
    walls.push_back(gc);
    if (gc.inner_walls.empty()) continue;
    Cylinder& outer = walls.back();
    outer.inner_walls.clear();
    std::set<typename Cylinder::face_descriptor> inner;
    for (const Cylinder& wall : gc.inner_walls) inner.insert(wall.faces.begin(), wall.faces.end());
    outer.faces.erase(std::remove_if(outer.faces.begin(), outer.faces.end(),
                                     [&](const auto& f) { return inner.count(f) > 0; }),
                      outer.faces.end());
    walls.insert(walls.end(), gc.inner_walls.begin(), gc.inner_walls.end());
  }
  return walls;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_9_LABELS_INNER_WALLS_H
