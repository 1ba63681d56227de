// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_MEASURE_APPROXIMATION_ERRORS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_MEASURE_APPROXIMATION_ERRORS_H

#include <CGAL/Generalized_cylinder_decomposition/Approximation_errors.h>
#include <CGAL/Generalized_cylinder_decomposition/Invalid_input.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/bounding_box_diagonal.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Kernel/global_functions.h>  // CGAL 5.5's distance.h uses midpoint() without it
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Random.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/tags.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// The mean distance from points spread uniformly at random over `from` (CGAL's sampler) to
// the surface `to`.
template <class FromMesh, class ToMesh>
double mean_distance(const FromMesh& from, const ToMesh& to, std::size_t samples, unsigned int seed)
{
  using Point = typename boost::property_traits<typename boost::property_map<FromMesh, vertex_point_t>::const_type>::value_type;
  using Kernel = typename Kernel_traits<Point>::Kernel;
  using Primitive = AABB_face_graph_triangle_primitive<ToMesh>;
  using Tree = AABB_tree<AABB_traits<Kernel, Primitive>>;
  std::vector<Point> points;
  // CGAL 5.5's sampler picks the triangle with the seeded generator but the point inside it
  // with CGAL's default one: that one is seeded too for the call, and given back after.
  Random& default_random = get_default_random();
  const Random saved = default_random;
  default_random = Random(seed);
  Polygon_mesh_processing::sample_triangle_mesh(from, std::back_inserter(points),
                                                parameters::use_random_uniform_sampling(true)
                                                    .number_of_points_on_faces(samples)
                                                    .do_sample_vertices(false)
                                                    .do_sample_edges(false)
                                                    .random_seed(seed));
  default_random = saved;
  Tree tree(faces(to).first, faces(to).second, to);
  tree.accelerate_distance_queries();
  double total = 0.;
  for (const Point& p : points) total += std::sqrt(CGAL::to_double(tree.squared_distance(p)));
  return points.empty() ? 0. : total / double(points.size());
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

measures how far `approximation` is from `original`, in percent of the length of the
bounding-box diagonal of `original`, with CGAL's distance functions:

- `H` by `Polygon_mesh_processing::bounded_error_symmetric_Hausdorff_distance()`, to
  within 0.001% of the diagonal;
- `M12` and `M21` as the mean, over `samples` points spread uniformly at random by
  `Polygon_mesh_processing::sample_triangle_mesh()` on one surface, of their distances to
  the other (an AABB tree's `squared_distance()`).

The same meshes and seed give the same errors.

\tparam OriginalMesh, ApproximationMesh models of `FaceListGraph`, triangulated, with
        points of the same kernel

\param original the original surface
\param approximation its approximation
\param samples the number of points on each surface for the mean distances
\param seed the seed of the sampler

\throws Generalized_cylinder_decomposition::Invalid_input if a mesh has no face or the
        original no extent
*/
template <class OriginalMesh, class ApproximationMesh>
Generalized_cylinder_decomposition::Approximation_errors
measure_approximation_errors(const OriginalMesh& original, const ApproximationMesh& approximation,
                             std::size_t samples = 100000, unsigned int seed = 1)
{
  namespace GCD = Generalized_cylinder_decomposition;
  if (faces(original).empty() || faces(approximation).empty())
    throw GCD::Invalid_input("measure_approximation_errors: a mesh has no face");
  const double diagonal = GCD::internal::bounding_box_diagonal(original, get(vertex_point, original));
  if (!(diagonal > 0.) || !std::isfinite(diagonal))
    throw GCD::Invalid_input("measure_approximation_errors: the original has no extent");
  const double percent = 100. / diagonal;
  GCD::Approximation_errors errors;
  errors.hausdorff = percent * Polygon_mesh_processing::bounded_error_symmetric_Hausdorff_distance<Sequential_tag>(
                                   original, approximation, 1e-5 * diagonal);
  errors.mean_original_to_approximation = percent * GCD::internal::mean_distance(original, approximation, samples, seed);
  errors.mean_approximation_to_original = percent * GCD::internal::mean_distance(approximation, original, samples, seed);
  return errors;
}

}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_MEASURE_APPROXIMATION_ERRORS_H
