// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A CGAL face graph as the metrics take it (Segmentation_metrics.h has no CGAL in it): its
// points and triangles by index, and the area of each face, in face order. Shared by
// psb_benchmark and the Python module's segmentation_metrics().

#ifndef GCD_INDEXED_MESH_OF_H
#define GCD_INDEXED_MESH_OF_H

#include "Segmentation_metrics.h"

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cstddef>
#include <vector>

namespace Segmentation_metrics {

template <class Mesh>
Indexed_mesh indexed_mesh_of(const Mesh& mesh)
{
  Indexed_mesh m;
  for (auto v : vertices(mesh)) {
    const auto& p = mesh.point(v);
    m.points.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  }
  for (auto f : faces(mesh)) {
    std::array<std::size_t, 3> face{};
    int k = 0;
    for (auto v : vertices_around_face(halfedge(f, mesh), mesh)) face[k++] = std::size_t(v);
    m.faces.push_back(face);
  }
  return m;
}

template <class Mesh>
std::vector<double> face_areas_of(const Mesh& mesh)
{
  std::vector<double> area;
  for (auto f : faces(mesh)) area.push_back(CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, mesh)));
  return area;
}

}  // namespace Segmentation_metrics

#endif  // GCD_INDEXED_MESH_OF_H
