// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_MESH_FACES_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_MESH_FACES_H

// The faces of the mesh as the stages after slicing see them: by index, with their
// points, areas and neighbours, and the sets of faces that cylinders cover.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/sorted_sets.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>

#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <map>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// The points of a face, in its orientation, starting at the lexicographically smallest.
// Not at `halfedge(f)`: two copies of a mesh whose halfedge loops start at different
// vertices (as `copy_face_graph` leaves them) then get the same areas, normals, centroids
// and samples to the last bit, and so the same decomposition.
template <class TriangleMesh, class VertexPointMap>
std::array<Vec3, 3> face_points(typename boost::graph_traits<TriangleMesh>::face_descriptor f,
                                const TriangleMesh& tm, const VertexPointMap& vpm)
{
  const auto h = halfedge(f, tm);
  const std::array<Vec3, 3> p = {to_array(get(vpm, source(h, tm))), to_array(get(vpm, target(h, tm))),
                                 to_array(get(vpm, target(next(h, tm), tm)))};
  const std::size_t first = static_cast<std::size_t>(std::min_element(p.begin(), p.end()) - p.begin());
  return {p[first], p[(first + 1) % 3], p[(first + 2) % 3]};
}

inline Vec3 triangle_normal(const std::array<Vec3, 3>& p)
{
  return normalized(cross(sub(p[1], p[0]), sub(p[2], p[0])));
}

inline double triangle_area(const std::array<Vec3, 3>& p)
{
  return 0.5 * norm(cross(sub(p[1], p[0]), sub(p[2], p[0])));
}

inline Vec3 triangle_centroid(const std::array<Vec3, 3>& p) { return scale(add(add(p[0], p[1]), p[2]), 1. / 3.); }

// The indices of `faces`, sorted, each once.
template <class FaceRange, class FaceIndexMap>
std::vector<std::size_t> face_indices(const FaceRange& faces, FaceIndexMap face_index)
{
  std::vector<std::size_t> indices;
  // reserved, not grown: the indices of a section are kept for as long as the section
  indices.reserve(std::size_t(std::distance(std::begin(faces), std::end(faces))));
  for (auto f : faces) indices.push_back(get(face_index, f));
  sort_unique(indices);
  return indices;
}

// The faces across each edge of every face, by face index.
template <class TriangleMesh, class FaceIndexMap>
std::vector<std::vector<std::size_t>> face_neighbours(const TriangleMesh& tm, FaceIndexMap face_index)
{
  std::vector<std::vector<std::size_t>> neighbours(num_faces(tm));
  for (auto f : faces(tm))
    for (auto h : halfedges_around_face(halfedge(f, tm), tm)) {
      const auto g = face(opposite(h, tm), tm);
      if (g != boost::graph_traits<TriangleMesh>::null_face()) neighbours[get(face_index, f)].push_back(get(face_index, g));
    }
  return neighbours;
}

// For every face, the cylinders that cover it (their `faces`), in increasing order.
template <class Cylinder>
std::vector<std::vector<std::uint32_t>> face_incidence(const std::vector<Cylinder>& cylinders, std::size_t face_count)
{
  std::vector<std::vector<std::uint32_t>> covering(face_count);
  for (std::size_t c = 0; c < cylinders.size(); ++c)
    for (std::size_t f : cylinders[c].faces) covering[f].push_back(std::uint32_t(c));
  return covering;
}

inline double faces_area(const std::vector<std::size_t>& faces, const std::vector<double>& area)
{
  double total = 0.;
  for (std::size_t f : faces) total += area[f];
  return total;
}

// The area that `faces` share with each cylinder of `covering` (see face_incidence), by
// cylinder index.
inline std::map<std::uint32_t, double> shared_areas(const std::vector<std::size_t>& faces,
                                                    const std::vector<std::vector<std::uint32_t>>& covering,
                                                    const std::vector<double>& area)
{
  std::map<std::uint32_t, double> shared;
  for (std::size_t f : faces)
    for (std::uint32_t c : covering[f]) shared[c] += area[f];
  return shared;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_MESH_FACES_H
