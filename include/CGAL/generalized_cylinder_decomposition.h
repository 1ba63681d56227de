// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_H

#include <CGAL/Generalized_cylinder_decomposition/Decomposition.h>
#include <CGAL/Generalized_cylinder_decomposition/Exact_cover_solver.h>
#include <CGAL/Generalized_cylinder_decomposition/Greedy_set_cover_solver.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/Stage_clock.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/iterator.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <cstddef>
#include <functional>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// Runs the stages before the cover; false when the callback stopped the run.
template <class Decomposition>
bool run_stages_before_cover(Decomposition& decomposition)
{
  return decomposition.sample() && decomposition.build_local_cylinders() && decomposition.merge() &&
         decomposition.build_blocks_and_joints() && decomposition.build_candidates();
}

// The cover by the solver of the named parameters; by default the exact cover, or the
// greedy set cover for an overlapping cover.
template <class Decomposition, class NamedParameters>
Set_cover solve_cover(Decomposition& decomposition, const NamedParameters& np, bool overlapping)
{
  using parameters::get_parameter;
  if constexpr (parameters::is_default_parameter<NamedParameters, internal_np::gcd_cover_solver_t>::value) {
    if (overlapping) return decomposition.solve(Greedy_set_cover_solver());
    return decomposition.solve(Exact_cover_solver());
  } else {
    return decomposition.solve(get_parameter(np, internal_np::gcd_cover_solver));
  }
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition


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

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
        `CGAL::Parallel_if_available_tag` (the default), as for
        `Generalized_cylinder_decomposition::Decomposition`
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
       `cylindricity_threshold`, `cylindricity_measure`, `cover_solver`,
       `overlapping_cover`, `boundary_refinement`, `joint_pricing`, `joint_measurement`,
       `joint_parts`, `step_splitting`, `waist_splitting`, `inner_and_outer_walls`,
       `generalized_cylinders`, `statistics`) to chain the others in any order; a chain of
       CGAL's parameters alone is accepted too.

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
    \cgalParamDescription{`epsilon`, the distance under which no control point or profile is inserted, of the default
                          measure; the merged cylinders, joints and parts are cut into sections four `epsilon`
                          apart}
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
  \cgalParamNBegin{cover_solver}
    \cgalParamDescription{the solver that chooses the parts among the candidates
                          (`exact_cover_solver` is its former, deprecated name)}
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
  \cgalParamNBegin{boundary_refinement}
    \cgalParamDescription{whether the boundaries between the parts are moved by a graph cut
                          to where the parts describe the faces as well and the surface
                          folds inwards (beyond the paper); not done for an overlapping cover.
                          Without it, the parts are still cut at their steps and waists
                          (`step_splitting`, `waist_splitting`): the paper's labels need all
                          three off}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{joint_pricing}
    \cgalParamDescription{whether a candidate pays for each joint it takes by how badly its
                          profiles describe the joint (see the user manual); if not, a
                          candidate takes the joints it borders for free, as this package
                          did before (for ablations)}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{joint_measurement}
    \cgalParamDescription{whether a candidate that chains cylinders through a joint is
                          measured on sections cut across the joint too, along the Hermite
                          curve between its pieces' ends, as the paper measures its joint
                          GCs (each section clipped to what lies on the joint and on the
                          chain's own blocks, and left out if that is less than half of
                          it); if not, only the pieces' own sections are measured and a
                          chain pays nothing for how its profiles change inside the joint
                          (for ablations)}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{joint_parts}
    \cgalParamDescription{whether each joint is also a candidate part of its own, described
                          by sections along its longest principal axis and priced as the
                          simplest cylinder plus the area those sections leave undescribed
                          (the paper's section 7 makes a region no cylinder describes, as a
                          sphere, a part); if not, every joint goes to a neighbouring part,
                          as this package did before (for ablations)}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{step_splitting}
    \cgalParamDescription{whether each part of the cover is cut where its profile steps
                          (its radius changes by a tenth or more between two dense profiles,
                          and little on either side), before its boundaries are refined
                          (beyond the paper, whose measure prices a step by less than a second
                          axis); not done for an overlapping cover}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{waist_splitting}
    \cgalParamDescription{whether each part of the cover is cut at its waists, where it
                          narrows and widens again (a profile 12% or more narrower than the
                          largest radius two consecutive profiles reach on each side of it:
                          a neck, the bridge of a pair of glasses), before its boundaries are
                          refined (beyond the paper, whose measure prices a smooth waist as a
                          varying profile and keeps a region no cylinder describes whole);
                          not done for an overlapping cover}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{inner_and_outer_walls}
    \cgalParamDescription{whether each local cylinder follows the wall its sample lies on
                          (paper, Figure 15): where a plane cuts a hollow part (a cup, a
                          pipe) in nested closed profiles around the axis, a sample on the
                          outer wall gets a cylinder of the outer profiles, one on the inner
                          wall of the inner ones. Each wall is then described by cylinders of
                          its own, and a part described along an outer wall takes in the part
                          of the wall just inside it, which becomes one of its
                          `Generalized_cylinder::inner_walls`. Without it, every cylinder
                          follows the innermost profile around its axis, and a hollow part's
                          outer wall has no cylinder of its own. The parts are joined when the
                          boundaries are refined, so not for an overlapping cover}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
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
    \cgalParamDescription{called on the calling thread with the fraction of the work
                          done, which never decreases: every 0.1 s or so inside the long
                          stages and at the end of each stage. Returning `false` stops the
                          run within a fraction of a second: the function then returns 0,
                          leaves `face_part_map` and the output iterator untouched and sets
                          `statistics->cancelled`. A last call with 1 comes once the output
                          is written; what it returns is then ignored.}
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
\throws Generalized_cylinder_decomposition::No_cover_found when a user's `cover_solver`
        finds no cover

\sa `Generalized_cylinder_decomposition::Decomposition`, to run the stages one by one
*/
template <class ConcurrencyTag = Parallel_if_available_tag, class TriangleMesh, class FacePartMap,
          class NamedParameters = parameters::Default_named_parameters>
std::size_t generalized_cylinder_decomposition(const TriangleMesh& tm, FacePartMap face_part_map,
                                               const NamedParameters& np = parameters::default_values())
{
  namespace GCD = Generalized_cylinder_decomposition;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using Geom_traits = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Vertex_point_map = typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type;
  using Measure =
      typename internal_np::Lookup_named_param_def<internal_np::gcd_cylindricity_measure_t, NamedParameters,
                                                   GCD::Cylindricity_measure<Geom_traits>>::type;
  using Decomposition = GCD::Decomposition<TriangleMesh, Geom_traits, Vertex_point_map, Measure, ConcurrencyTag>;

  GCD::internal::Stage_clock clock;
  Decomposition decomposition(tm, np);
  GCD::Decomposition_statistics* statistics = choose_parameter(get_parameter(np, internal_np::gcd_statistics),
                                                               static_cast<GCD::Decomposition_statistics*>(nullptr));
  const auto publish_statistics = [&] {
    decomposition.statistics().total_seconds = clock.elapsed();
    if (statistics) *statistics = decomposition.statistics();
  };
  const auto stopped = [&] {
    publish_statistics();
    return std::size_t(0);
  };
  if (!GCD::internal::run_stages_before_cover(decomposition)) return stopped();
  const bool overlapping = choose_parameter(get_parameter(np, internal_np::gcd_overlapping_cover), false);
  const GCD::Set_cover cover = GCD::internal::solve_cover(decomposition, np, overlapping);
  if (decomposition.cancelled()) return stopped();
  std::vector<std::size_t> face_part;
  auto parts = decomposition.parts(cover, face_part);
  if (!overlapping && !decomposition.refine_boundaries(parts, face_part)) return stopped();
  const auto& face_list = decomposition.face_list();
  for (std::size_t i = 0; i < face_list.size(); ++i) put(face_part_map, face_list[i], face_part[i]);
  auto output = choose_parameter(get_parameter(np, internal_np::gcd_generalized_cylinders), Emptyset_iterator());
  for (const auto& gc : parts) *output++ = gc;
  publish_statistics();
  decomposition.finish();
  return parts.size();
}

}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_H
