// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_CANDIDATE_AXES_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_CANDIDATE_AXES_H

// The axes a part of the approximation may be swept along, besides the decomposition's.
// The decomposition's axis is the one its measure was computed on; for a blob-like part
// (a body, a vase's belly) the measure accepts an axis at a slant or across the part,
// whose planes cut the part lengthwise, which is no way to sweep it. The part's principal
// directions give it straight axes through its extent, and the centroids of a part's
// sections give an axis centred in it, as ROSA centres its points: the approximation
// keeps, of these, the one that describes the part best.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/mesh_faces.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/principal_axis.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/2_cylindricity/profile_variation.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// The straight axes of the part along its three principal directions (those of the
// area-weighted covariance of its faces' centroids), each through the part's centroid and
// as long as the part's extent along it; none for a part of no area.
template <class TriangleMesh, class VertexPointMap, class FaceRange>
std::vector<std::vector<Vec3>> principal_axes(const TriangleMesh& tm, const VertexPointMap& vpm,
                                              const FaceRange& part_faces)
{
  std::vector<Vec3> centroids;
  std::vector<double> areas;
  for (auto f : part_faces) {
    const std::array<Vec3, 3> t = face_points(f, tm, vpm);
    centroids.push_back(triangle_centroid(t));
    areas.push_back(triangle_area(t));
  }
  const std::optional<Principal_directions> frame = principal_directions(centroids, areas);
  if (!frame) return {};
  std::vector<std::vector<Vec3>> axes;
  const Vec3& centre = frame->centre;
  for (const Vec3& direction : frame->directions) {  // the longest first
    double low = std::numeric_limits<double>::max(), high = std::numeric_limits<double>::lowest();
    for (auto f : part_faces)
      for (const Vec3& p : face_points(f, tm, vpm)) {
        const double along = dot(sub(p, centre), direction);
        low = std::min(low, along);
        high = std::max(high, along);
      }
    if (high > low) axes.push_back({add(centre, scale(direction, low)), add(centre, scale(direction, high))});
  }
  return axes;
}

// The axis through the centroids of `sections` (ordered along an axis), each averaged
// with its two neighbours to smooth the steps between them; empty for fewer than two.
inline std::vector<Vec3> axis_through_centroids(const std::vector<Section_points>& sections)
{
  const std::vector<Vec3> centroids = profile_centroids(sections);
  if (centroids.size() < 2) return {};
  std::vector<Vec3> axis = centroids;
  for (std::size_t i = 1; i + 1 < centroids.size(); ++i)
    axis[i] = scale(add(add(centroids[i - 1], centroids[i + 1]), scale(centroids[i], 2.)), 0.25);
  return axis;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_CANDIDATE_AXES_H
