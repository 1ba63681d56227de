// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_IO_MESH_REPAIR_REPORT_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_IO_MESH_REPAIR_REPORT_H

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

What `read_and_repair_mesh()` read and what it changed to bring a file to a triangle
mesh the decomposition takes. Every count is 0 for a file that needed no repair.
*/
struct Mesh_repair_report
{
  /// why the file could not be read or repaired; empty on success
  std::string error;
  std::size_t points_read = 0;                 ///< the points of the file
  std::size_t polygons_read = 0;               ///< the polygons of the file
  std::size_t invalid_polygons_removed = 0;    ///< polygons with a vertex index out of range or a non-finite point
  std::size_t soup_points_removed = 0;         ///< duplicate and isolated points, by `repair_polygon_soup()`
  std::size_t soup_polygons_removed = 0;       ///< degenerate and duplicate polygons, by `repair_polygon_soup()`
  std::size_t points_duplicated = 0;           ///< points split by `orient_polygon_soup()` where the surface is not manifold
  bool orientation_changed = false;            ///< whether `orient_polygon_soup()` had to change the soup
  std::size_t faces_triangulated = 0;          ///< faces of more than three vertices, by `triangulate_faces()`
  std::size_t faces_not_triangulated = 0;      ///< such faces that could not be triangulated, removed
  std::size_t degenerate_faces_repaired = 0;   ///< zero-area triangles removed or flipped away, by `remove_degenerate_faces()`
  std::size_t borders_stitched = 0;            ///< halfedge pairs, by `stitch_borders()`
  std::size_t isolated_vertices_removed = 0;   ///< by `remove_isolated_vertices()`

  /// whether the mesh is the file's polygons unchanged
  bool nothing_changed() const { return changes().empty(); }

  /// what was changed, one sentence per repair
  std::vector<std::string> changes() const
  {
    std::vector<std::string> lines;
    const auto say = [&](std::size_t count, const char* what) {
      if (count > 0) lines.push_back(std::to_string(count) + " " + what);
    };
    say(invalid_polygons_removed, "polygons with an index out of range or a non-finite point removed");
    say(soup_points_removed, "duplicate or isolated points removed");
    say(soup_polygons_removed, "degenerate or duplicate polygons removed");
    say(points_duplicated, "points duplicated where the surface is not manifold");
    if (orientation_changed && points_duplicated == 0) lines.push_back("polygons reoriented consistently");
    say(faces_triangulated, "faces of more than three vertices triangulated");
    say(faces_not_triangulated, "faces that could not be triangulated removed");
    say(degenerate_faces_repaired, "zero-area faces removed or flipped away");
    say(borders_stitched, "border edge pairs stitched");
    say(isolated_vertices_removed, "isolated vertices removed");
    return lines;
  }
};

}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_IO_MESH_REPAIR_REPORT_H
