// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_UNION_OF_PARTS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_UNION_OF_PARTS_H

// The approximation's surface is that of the union of the parts' solids. Parts overlap
// where they meet: a part's end reaches into its neighbour, and a profile cut where a
// neighbour joins it is closed across the joint. Those pieces of a part's surface lie
// inside the shape, away from its surface, and are no part of what the union bounds: the
// triangles of a part inside the solid of another are left out, unless they lie on the
// mesh, where they describe it better than the other part's bulge past it would. The
// walls of a hollow part's cavity bound no solid of the union; they are kept as they are.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/11_approximation/swept_surface.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// A part's swept surface, as the approximation shows it, and the solid that surface
// bounds once its open ends are closed: none for the wall of a cavity or an open strip.
struct Swept_part
{
  Triangle_soup surface;
  std::optional<Triangle_soup> solid;
  bool is_cavity_wall = false;  // kept whole: it bounds what the solids leave out
};

// Adds the soup to `output`, without the points no triangle uses, through CGAL's
// orientation of polygon soups when it is not already a polygon mesh.
template <class OutputMesh>
void write_soup(const Triangle_soup& soup, OutputMesh& output)
{
  using Output_point =
      typename boost::property_traits<typename boost::property_map<OutputMesh, CGAL::vertex_point_t>::type>::value_type;
  std::vector<Output_point> points;
  for (const auto& q : soup.points) points.emplace_back(q[0], q[1], q[2]);
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : soup.triangles) polygons.push_back({t[0], t[1], t[2]});
  Polygon_mesh_processing::remove_isolated_points_in_polygon_soup(points, polygons);
  if (!Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
    Polygon_mesh_processing::orient_polygon_soup(points, polygons);
  Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, output);
}

// Where a point lies with respect to one part's solid: the solid as a closed mesh, and
// CGAL's ray-casting side test on it.
template <class GeomTraits>
struct Part_solid
{
  using Mesh = Surface_mesh<typename GeomTraits::Point_3>;
  Mesh mesh;
  std::unique_ptr<Side_of_triangle_mesh<Mesh, GeomTraits>> side;
};

// The solids of `parts` that close into a mesh, by part; null for the others.
template <class GeomTraits>
std::vector<std::unique_ptr<Part_solid<GeomTraits>>> part_solids(const std::vector<Swept_part>& parts)
{
  std::vector<std::unique_ptr<Part_solid<GeomTraits>>> solids(parts.size());
  for (std::size_t p = 0; p < parts.size(); ++p) {
    if (!parts[p].solid || parts[p].solid->triangles.empty()) continue;
    auto solid = std::make_unique<Part_solid<GeomTraits>>();
    write_soup(*parts[p].solid, solid->mesh);
    if (faces(solid->mesh).empty() || !CGAL::is_closed(solid->mesh)) continue;
    using Side = Side_of_triangle_mesh<typename Part_solid<GeomTraits>::Mesh, GeomTraits>;
    solid->side = std::make_unique<Side>(solid->mesh);
    solids[p] = std::move(solid);
  }
  return solids;
}

// The surface of the union of the parts' solids, with the walls of cavities: every
// triangle of every part's surface but those whose centroid lies inside the solid of
// another part and not on the mesh (`on_mesh(point)`): where two parts overlap on the
// mesh, each keeps what describes it there.
template <class GeomTraits, class OnMesh>
Triangle_soup union_surface(const std::vector<Swept_part>& parts, const OnMesh& on_mesh)
{
  const auto solids = part_solids<GeomTraits>(parts);
  Triangle_soup united;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const Triangle_soup& surface = parts[p].surface;
    const std::size_t base = united.points.size();
    united.points.insert(united.points.end(), surface.points.begin(), surface.points.end());
    for (const auto& t : surface.triangles) {
      const Vec3 c = triangle_centroid({surface.points[t[0]], surface.points[t[1]], surface.points[t[2]]});
      const typename GeomTraits::Point_3 centroid(c[0], c[1], c[2]);
      bool inside_another = false;
      const bool may_be_inside = !parts[p].is_cavity_wall && !on_mesh(centroid);
      for (std::size_t q = 0; q < parts.size() && may_be_inside && !inside_another; ++q)
        inside_another = q != p && solids[q] && (*solids[q]->side)(centroid) == ON_BOUNDED_SIDE;
      if (!inside_another) united.triangles.push_back({base + t[0], base + t[1], base + t[2]});
    }
  }
  return united;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_UNION_OF_PARTS_H
