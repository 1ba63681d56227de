// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_3_SAMPLING_SURFACE_SAMPLES_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_3_SAMPLING_SURFACE_SAMPLES_H

// Paper section 4, "Overlapping local GCs": the sample set Omega, points spread evenly
// over the surface. Candidates are drawn at random, uniformly by area, many times more
// than needed; farthest-point sampling then keeps the requested number, each the
// candidate farthest from those already kept. The result is blue noise (no two samples
// close together, no large hole), which plain random sampling is not. Both steps depend
// on the seed alone.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/mesh_faces.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>

#include <CGAL/Random.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

template <class FaceDescriptor>
struct Surface_sample
{
  Vec3 point;
  FaceDescriptor face;
  std::array<double, 3> barycentric;  // weights of the face's points, in the order of face_points()
  Vec3 normal;                        // unit normal of the face
};

// `count` samples of the surface (fewer if the surface has no area), deterministic for
// `seed`. `candidates_per_sample` candidates are drawn for each sample kept.
template <class TriangleMesh, class VertexPointMap>
std::vector<Surface_sample<typename boost::graph_traits<TriangleMesh>::face_descriptor>>
sample_surface(const TriangleMesh& tm, const VertexPointMap& vpm, std::size_t count, unsigned int seed,
               std::size_t candidates_per_sample = 16)
{
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using Sample = Surface_sample<face_descriptor>;

  std::vector<face_descriptor> face_list;
  std::vector<double> cumulative_area;
  double total = 0.;
  for (face_descriptor f : faces(tm)) {
    const double area = triangle_area(face_points(f, tm, vpm));
    if (!(area > 0.)) continue;
    total += area;
    face_list.push_back(f);
    cumulative_area.push_back(total);
  }
  if (face_list.empty() || count == 0) return {};

  CGAL::Random random(seed);
  const std::size_t candidate_count = count * std::max<std::size_t>(candidates_per_sample, 1);
  std::vector<Sample> candidates;
  candidates.reserve(candidate_count);
  for (std::size_t i = 0; i < candidate_count; ++i) {
    const double target = random.get_double(0., total);
    const std::size_t k = std::min<std::size_t>(
        std::lower_bound(cumulative_area.begin(), cumulative_area.end(), target) - cumulative_area.begin(),
        face_list.size() - 1);
    // Uniform in the triangle: the square root folds the unit square onto it.
    const double r1 = std::sqrt(random.get_double(0., 1.)), r2 = random.get_double(0., 1.);
    const std::array<double, 3> w = {1. - r1, r1 * (1. - r2), r1 * r2};
    const std::array<Vec3, 3> p = face_points(face_list[k], tm, vpm);
    const Vec3 point = add(add(scale(p[0], w[0]), scale(p[1], w[1])), scale(p[2], w[2]));
    candidates.push_back(Sample{point, face_list[k], w, triangle_normal(p)});
  }

  // Farthest-point sampling: `distance[i]` is the distance of candidate i to the kept set.
  std::vector<double> distance(candidates.size(), std::numeric_limits<double>::infinity());
  std::vector<Sample> samples;
  std::size_t next_sample = 0;
  for (std::size_t s = 0; s < std::min(count, candidates.size()); ++s) {
    samples.push_back(candidates[next_sample]);
    const Vec3 kept = candidates[next_sample].point;
    double farthest = -1.;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const Vec3 d = sub(candidates[i].point, kept);
      distance[i] = std::min(distance[i], dot(d, d));
      if (distance[i] > farthest) {
        farthest = distance[i];
        next_sample = i;
      }
    }
  }
  return samples;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_3_SAMPLING_SURFACE_SAMPLES_H
