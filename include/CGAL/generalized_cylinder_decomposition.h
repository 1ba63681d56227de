// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_H

#include <CGAL/Generalized_cylinder_decomposition/Cylindricity_measure.h>
#include <CGAL/Generalized_cylinder_decomposition/Decomposition_statistics.h>
#include <CGAL/Generalized_cylinder_decomposition/Exact_cover_solver.h>
#include <CGAL/Generalized_cylinder_decomposition/Generalized_cylinder.h>
#include <CGAL/Generalized_cylinder_decomposition/Greedy_set_cover_solver.h>
#include <CGAL/Generalized_cylinder_decomposition/Invalid_input.h>
#include <CGAL/Generalized_cylinder_decomposition/Named_parameters.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/decomposition_pipeline.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/iterator.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <cstddef>
#include <functional>
#include <vector>

namespace CGAL {

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

decomposes the triangle mesh `tm` into generalized cylinders, as Zhou et al. (2015) do:
local cylinders at surface samples (ROSA axes, kept below the cylindricity threshold),
merged while merging lowers the cylindricity, split into building blocks with the joints
between them, and the candidate cylinders over blocks and joints chosen by the
minimum-cost exact cover (or, with `overlapping_cover(true)`, a greedy overlapping cover).

Every face gets a part id in `0 .. n - 1`, where `n` is the returned number of parts;
parts are numbered in the order of their first face. The same mesh and seed give the
same parts, whatever the number of threads.

Parameters are in units of the normalized shape (bounding-box diagonal 1); results are
in the input's coordinates.

\tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`, triangulated
\tparam FacePartMap a model of `WritablePropertyMap` with
        `boost::graph_traits<TriangleMesh>::%face_descriptor` as key and `std::size_t` as value
\tparam NamedParameters a sequence of named parameters

\param tm the mesh: triangles only; open borders, several components, degenerate faces
       and non-manifold vertices are accepted
\param face_part_map receives the part of every face
\param np an optional sequence of named parameters among the ones listed below.
       CGAL 5.5 cannot add members to its own chain, so begin the chain with one of the
       package's parameters (`description_length`, `profile_weight`, `tolerance`,
       `cylindricity_threshold`, `cylindricity_measure`, `exact_cover_solver`,
       `overlapping_cover`, `generalized_cylinders`, `statistics`) to chain the others
       in any order; a chain of CGAL's parameters alone is accepted too.

\cgalNamedParamsBegin
  \cgalParamNBegin{number_of_samples}
    \cgalParamDescription{|Omega|, the number of surface samples the local cylinders start from}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{500}
  \cgalParamNEnd
  \cgalParamNBegin{random_seed}
    \cgalParamDescription{the seed of the samples}
    \cgalParamType{`unsigned int`}
    \cgalParamDefault{1}
  \cgalParamNEnd
  \cgalParamNBegin{description_length}
    \cgalParamDescription{`C`, the cost of an axis with its two end points, of the default measure}
    \cgalParamType{`double`}
    \cgalParamDefault{0.1}
  \cgalParamNEnd
  \cgalParamNBegin{profile_weight}
    \cgalParamDescription{`alpha`, the weight of the profile variation, of the default measure}
    \cgalParamType{`double`}
    \cgalParamDefault{1}
  \cgalParamNEnd
  \cgalParamNBegin{tolerance}
    \cgalParamDescription{`epsilon`, the distance under which no control point or profile is inserted, of the default measure}
    \cgalParamType{`double`}
    \cgalParamDefault{0.005}
  \cgalParamNEnd
  \cgalParamNBegin{cylindricity_threshold}
    \cgalParamDescription{`tau`: local cylinders at or above it are dropped}
    \cgalParamType{`double`}
    \cgalParamDefault{0.15}
  \cgalParamNEnd
  \cgalParamNBegin{cylindricity_measure}
    \cgalParamDescription{the measure of every cylinder; when given, `description_length`,
                          `profile_weight` and `tolerance` are not used}
    \cgalParamType{a model of `CylindricityMeasure`}
    \cgalParamDefault{`Generalized_cylinder_decomposition::Cylindricity_measure<GeomTraits>(C, alpha, epsilon)`}
  \cgalParamNEnd
  \cgalParamNBegin{exact_cover_solver}
    \cgalParamDescription{the solver that chooses the parts among the candidates}
    \cgalParamType{a model of `CoverSolver`}
    \cgalParamDefault{`Generalized_cylinder_decomposition::Exact_cover_solver()`, or
                      `Generalized_cylinder_decomposition::Greedy_set_cover_solver()` for an overlapping cover}
  \cgalParamNEnd
  \cgalParamNBegin{overlapping_cover}
    \cgalParamDescription{whether parts may overlap (paper section 5.1): the faces
                          covered by several parts get the cheapest of them}
    \cgalParamType{`bool`}
    \cgalParamDefault{`false`}
  \cgalParamNEnd
  \cgalParamNBegin{generalized_cylinders}
    \cgalParamDescription{receives every part as a `Generalized_cylinder_decomposition::Generalized_cylinder<TriangleMesh, GeomTraits>`, in part order}
    \cgalParamType{an output iterator}
    \cgalParamDefault{none}
  \cgalParamNEnd
  \cgalParamNBegin{statistics}
    \cgalParamDescription{receives the counts and times of the run}
    \cgalParamType{`Generalized_cylinder_decomposition::Decomposition_statistics*`}
    \cgalParamDefault{none}
  \cgalParamNEnd
  \cgalParamNBegin{callback}
    \cgalParamDescription{called after each stage with the fraction of the work done;
                          returning `false` stops the run, which then returns 0, leaves
                          `face_part_map` as it was and sets `statistics->cancelled`}
    \cgalParamType{a callable `bool(double)`}
    \cgalParamDefault{none}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{the points of the vertices of `tm`}
    \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key and `GeomTraits::Point_3` as value}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{an instance of the geometric traits}
    \cgalParamType{a model of `GeneralizedCylinderDecompositionTraits`}
    \cgalParamDefault{the kernel of the point type, from `CGAL::Kernel_traits`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the number of parts, or 0 if the callback stopped the run
\throws Generalized_cylinder_decomposition::Invalid_input for a mesh without faces or
        extent, a face that is not a triangle, a coordinate that is not finite, or a
        parameter out of its range
*/
template <class TriangleMesh, class FacePartMap, class NamedParameters = parameters::Default_named_parameters>
std::size_t generalized_cylinder_decomposition(const TriangleMesh& tm, FacePartMap face_part_map,
                                               const NamedParameters& np = parameters::default_values())
{
  namespace GCD = Generalized_cylinder_decomposition;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using Geom_traits = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Vertex_point_map = typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type;
  using Default_measure = GCD::Cylindricity_measure<Geom_traits>;
  using Measure =
      typename internal_np::Lookup_named_param_def<internal_np::gcd_cylindricity_measure_t, NamedParameters,
                                                   Default_measure>::type;
  using Pipeline = GCD::internal::Decomposition_pipeline<Parallel_if_available_tag, TriangleMesh, Vertex_point_map,
                                                         Geom_traits, Measure>;

  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, internal_np::geom_traits));
  const Vertex_point_map vpm =
      choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  // the defaults of the named parameters are those of the measure and the pipeline
  const Default_measure defaults;
  const Default_measure default_measure(
      choose_parameter(get_parameter(np, internal_np::gcd_description_length), defaults.description_length()),
      choose_parameter(get_parameter(np, internal_np::gcd_profile_weight), defaults.profile_weight()),
      choose_parameter(get_parameter(np, internal_np::gcd_tolerance), defaults.tolerance()));
  const Measure measure = choose_parameter(get_parameter(np, internal_np::gcd_cylindricity_measure), default_measure);

  GCD::internal::Pipeline_parameters parameters;
  parameters.number_of_samples =
      choose_parameter(get_parameter(np, internal_np::number_of_samples), parameters.number_of_samples);
  parameters.random_seed = choose_parameter(get_parameter(np, internal_np::random_seed), parameters.random_seed);
  parameters.local.cylindricity_threshold = choose_parameter(
      get_parameter(np, internal_np::gcd_cylindricity_threshold), parameters.local.cylindricity_threshold);
  if (parameters.number_of_samples == 0 || !(parameters.local.cylindricity_threshold > 0.))
    throw GCD::Invalid_input("generalized_cylinder_decomposition: a parameter is out of its range");
  const bool overlapping = choose_parameter(get_parameter(np, internal_np::gcd_overlapping_cover), false);
  GCD::Decomposition_statistics* statistics =
      choose_parameter(get_parameter(np, internal_np::gcd_statistics), static_cast<GCD::Decomposition_statistics*>(nullptr));
  const std::function<bool(double)> callback =
      choose_parameter(get_parameter(np, internal_np::callback), std::function<bool(double)>());
  auto output = choose_parameter(get_parameter(np, internal_np::gcd_generalized_cylinders), Emptyset_iterator());

  GCD::internal::Stage_clock total;
  Pipeline pipeline(tm, vpm, gt, measure, parameters);
  const auto publish_statistics = [&] {
    pipeline.statistics().total_seconds = total.seconds();
    if (statistics) *statistics = pipeline.statistics();
  };
  const auto stop_at = [&](double fraction) {
    if (!callback || callback(fraction)) return false;
    pipeline.statistics().cancelled = true;
    publish_statistics();
    return true;
  };
  pipeline.sample();
  if (stop_at(0.05)) return 0;
  pipeline.build_local_cylinders();
  if (stop_at(0.5)) return 0;
  pipeline.merge();
  if (stop_at(0.7)) return 0;
  pipeline.build_blocks();
  if (stop_at(0.75)) return 0;
  pipeline.build_candidates();
  if (stop_at(0.9)) return 0;

  GCD::Set_cover cover;
  if constexpr (parameters::is_default_parameter<NamedParameters, internal_np::gcd_exact_cover_solver_t>::value) {
    cover = overlapping ? pipeline.solve(GCD::Greedy_set_cover_solver()) : pipeline.solve(GCD::Exact_cover_solver());
  } else {
    cover = pipeline.solve(choose_parameter(get_parameter(np, internal_np::gcd_exact_cover_solver),
                                            GCD::Exact_cover_solver()));
  }
  std::vector<std::size_t> face_part;
  const auto parts = pipeline.parts(cover, face_part);
  const auto& face_list = pipeline.face_list();
  for (std::size_t i = 0; i < face_list.size(); ++i) put(face_part_map, face_list[i], face_part[i]);
  for (const auto& gc : parts) *output++ = gc;
  publish_statistics();
  if (callback) callback(1.);
  return parts.size();
}

}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_H
