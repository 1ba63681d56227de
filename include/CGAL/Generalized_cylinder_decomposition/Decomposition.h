// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_DECOMPOSITION_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_DECOMPOSITION_H

#include <CGAL/Generalized_cylinder_decomposition/Cylindricity_measure.h>
#include <CGAL/Generalized_cylinder_decomposition/Decomposition_statistics.h>
#include <CGAL/Generalized_cylinder_decomposition/Generalized_cylinder.h>
#include <CGAL/Generalized_cylinder_decomposition/Invalid_input.h>
#include <CGAL/Generalized_cylinder_decomposition/Named_parameters.h>
#include <CGAL/Generalized_cylinder_decomposition/No_cover_found.h>
#include <CGAL/Generalized_cylinder_decomposition/Profile_slicer.h>
#include <CGAL/Generalized_cylinder_decomposition/Set_cover_result.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/Progress.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/Stage_clock.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/bounding_box_diagonal.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/mesh_faces.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/polyline.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/principal_axis.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/3_sampling/surface_samples.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/4_local_cylinders/local_cylinders.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/5_merging/better_descriptions.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/5_merging/greedy_growth.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/5_merging/lazy_merging.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/6_blocks_and_joints/building_blocks.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/6_blocks_and_joints/containment.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/7_candidates/candidates.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/9_labels/boundary_refinement.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/9_labels/inner_walls.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/9_labels/profile_steps.h>

#include <CGAL/Default.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/assertions.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <boost/range/iterator_range.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// The parameters of the stages that the named parameters do not reach.
struct Pipeline_parameters
{
  std::size_t number_of_samples = 500;
  unsigned int random_seed = 1;
  /// the distance between the dense sections of merged cylinders, of joints and of parts,
  /// in units of the measure's tolerance epsilon (see tolerance_of), so that a looser
  /// measure cuts fewer sections; it is also the unit of the distances that price a joint
  /// and refine a boundary. On the PSB models at epsilon 0.005 (benchmark/README.md), 2,
  /// 4, 5, 6 and 8 tolerances gave 1 - Rand index 0.1739, 0.1608, 0.1611, 0.1594 and
  /// 0.1680; 6 gains at a second seed too (0.1661 -> 0.1643), but cuts two legs of the
  /// synthetic table at their ends, whose sections run oblique, so 4 stays.
  double section_spacing_in_tolerances = 4.;
  /// two merged cylinders cover the same faces when each overlaps the other on this
  /// share of its area (see take_cheaper_of_same_cover)
  double same_cover = 0.9;
  Local_cylinder_parameters local;
  Building_block_parameters blocks;
  Candidate_parameters candidates;
  Boundary_refinement_parameters boundaries;
  Profile_step_parameters steps;
};

// The tolerance epsilon of `measure`, in normalized units, if it has one (the package's
// measure does); else that of the package's measure at its defaults.
template <class Measure>
auto tolerance_of(const Measure& measure, int) -> decltype(double(measure.tolerance()))
{
  return measure.tolerance();
}
template <class Measure>
double tolerance_of(const Measure&, long)
{
  return Cylindricity_measure<typename Measure::Geom_traits>().tolerance();
}

// The measure of the decomposition: the one given as a named parameter; else, for the
// package's measure, the one of the named parameters `description_length`,
// `profile_weight` and `tolerance`; else a default-constructed one.
template <class Measure, class GeomTraits, class NamedParameters>
Measure measure_of(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  if constexpr (!parameters::is_default_parameter<NamedParameters, internal_np::gcd_cylindricity_measure_t>::value) {
    return get_parameter(np, internal_np::gcd_cylindricity_measure);
  } else if constexpr (std::is_same<Measure, Cylindricity_measure<GeomTraits>>::value) {
    const Measure defaults;
    return Measure(
        choose_parameter(get_parameter(np, internal_np::gcd_description_length), defaults.description_length()),
        choose_parameter(get_parameter(np, internal_np::gcd_profile_weight), defaults.profile_weight()),
        choose_parameter(get_parameter(np, internal_np::gcd_tolerance), defaults.tolerance()));
  } else {
    return Measure();
  }
}

}  // namespace internal

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

The decomposition of a triangle mesh into generalized cylinders, stage by stage, as
Zhou et al. (2015) describe it in their section 4: surface samples, local cylinders at
them (ROSA axes, kept below the cylindricity threshold), merging into non-local
cylinders, building blocks and the joints between them, the candidate cylinders over
blocks and joints, and the cover chosen among them. Each stage is a member function to
be called in that order, and its result can be read after it. The free function
`CGAL::generalized_cylinder_decomposition()` runs all of them.

With a `callback` among the named parameters of the constructor, every stage calls it
on the calling thread with the fraction of the run done (every 0.1 s or so inside the
long stages, and at the end of each stage), and stops when it returns `false`: the
stage then returns `false` (`solve()` an empty cover), `cancelled()` becomes true, the
results of the stage are incomplete and no later stage may be called.

The result types of the stages before the cover are the package's internal types: they
may change from one release to the next, and only the counts of
`Decomposition_statistics` are kept stable.

\tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`, triangulated
\tparam GeomTraits a model of `GeneralizedCylinderDecompositionTraits`; by default the
        kernel of the point type of `VertexPointMap`
\tparam VertexPointMap a model of `ReadablePropertyMap` from vertices to
        `GeomTraits::Point_3`; by default the internal vertex point map of `TriangleMesh`
\tparam CylindricityMeasure a model of `CylindricityMeasure`; by default
        `Cylindricity_measure<GeomTraits>`
\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
        `CGAL::Parallel_if_available_tag` (the default): the local cylinders, the
        descriptions of merged cylinders, the two merge orders and the candidates run on
        TBB's threads with a parallel tag and TBB linked. The result does not depend on it.
*/
template <class TriangleMesh, class GeomTraits = Default, class VertexPointMap = Default,
          class CylindricityMeasure = Default, class ConcurrencyTag = Parallel_if_available_tag>
class Decomposition
{
public:
  /// \name Types
  /// @{

  /// the profile slicer of the mesh
  using Slicer = Profile_slicer<TriangleMesh, GeomTraits, VertexPointMap>;
  /// the vertex point map type
  using Vertex_point_map = typename Slicer::Vertex_point_map;
  /// the geometric traits type
  using Geom_traits = typename Slicer::Geom_traits;
  /// the cylindricity measure type
  using Measure = typename Default::Get<CylindricityMeasure, Cylindricity_measure<Geom_traits>>::type;
  /// the face descriptor of the mesh
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// a part of the decomposition
  using Part = Generalized_cylinder<TriangleMesh, Geom_traits>;
  /// a surface sample (internal)
  using Sample = internal::Surface_sample<face_descriptor>;
  /// a local cylinder (internal)
  using Local_cylinder = internal::Local_cylinder<typename Measure::Evaluation, face_descriptor>;
  /// a cylinder as the stages after the local one handle it: its sections, the faces it
  /// covers by index, and its evaluation, whose `sections` are left empty since the
  /// cylinder's own are those (internal)
  using Cylinder = internal::Measured_cylinder<Geom_traits, typename Measure::Evaluation>;
  /// the building blocks and the joints (internal)
  using Building_blocks = internal::Building_blocks;
  /// the candidates of the cover and their descriptions (internal)
  using Candidates = internal::Candidate_set<Geom_traits, typename Measure::Evaluation>;
  /// @}

  /// \name Creation
  /// @{

  /*!
  prepares the decomposition of `tm`: builds the AABB tree of its faces and the face
  adjacency. The mesh must stay unchanged and alive while the object is used.

  \param tm the mesh
  \param np the named parameters of `CGAL::generalized_cylinder_decomposition()` that the
         stages take: `number_of_samples`, `random_seed`, `cylindricity_threshold`,
         `description_length`, `profile_weight`, `tolerance`, `cylindricity_measure`,
         `joint_pricing`, `joint_measurement`, `joint_parts`, `step_splitting`,
         `waist_splitting`, `inner_and_outer_walls`, `callback`, `vertex_point_map` and
         `geom_traits`; the others
         are ignored

  \throws Invalid_input for a mesh without faces or extent, a face that is not a
          triangle, a coordinate that is not finite, or a parameter out of its range
  */
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Decomposition(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
    : tm_(tm),
      vpm_(parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                        get_const_property_map(vertex_point, tm))),
      measure_(internal::measure_of<Measure, Geom_traits>(np)),
      parameters_(pipeline_parameters(np)),
      progress_(parameters::choose_parameter(parameters::get_parameter(np, internal_np::callback),
                                             std::function<bool(double)>())),
      slicer_(tm, vpm_, parameters::choose_parameter<Geom_traits>(parameters::get_parameter(np, internal_np::geom_traits)))
  {
    if (faces(tm).empty()) throw Invalid_input("generalized_cylinder_decomposition: the mesh has no face; nothing to decompose");
    normalization_length_ = internal::bounding_box_diagonal(tm_, vpm_);
    if (!(normalization_length_ > 0.))
      throw Invalid_input("generalized_cylinder_decomposition: the mesh has no extent (all its vertices are at "
                          "one point); nothing to decompose");
    spacing_ = parameters_.section_spacing_in_tolerances * internal::tolerance_of(measure_, 0) * normalization_length_;
    index_faces();
  }
  /// @}

  /// \name Stages, in the order they must be called
  /// @{

  /// draws the surface samples (blue noise, deterministic for the seed).
  /// \returns false if the callback stopped the run
  bool sample();

  /// finds the local cylinders at the samples.
  /// \pre `sample()` was called
  /// \returns false if the callback stopped the run
  bool build_local_cylinders();

  /// merges the local cylinders into non-local ones, in two merge orders (the lazy
  /// merging by largest gain, and the greedy growth of the paper's Figure 7, side by
  /// side), each merged cylinder then taking the simplest description found for it.
  /// \pre `build_local_cylinders()` was called
  /// \returns false if the callback stopped the run
  bool merge();

  /// drops the non-local cylinders contained in or crossing larger ones, and splits the
  /// surface into building blocks and joints.
  /// \pre `merge()` was called
  /// \returns false if the callback stopped the run
  bool build_blocks_and_joints();

  /// builds the candidate cylinders over the blocks and joints, with their costs.
  /// \pre `build_blocks_and_joints()` was called
  /// \returns false if the callback stopped the run
  bool build_candidates();

  /*!
  returns the cheapest cover of the blocks and joints by the candidates that `solver`
  finds. Where the candidates admit none (joints that no combination of candidates can
  take), each joint becomes a candidate alone and the solver runs again.

  \tparam CoverSolver a model of `CoverSolver`
  \pre `build_candidates()` was called
  \returns the cover; an empty one if the callback stopped the run
  \throws No_cover_found if the solver finds no cover even then
  */
  template <class CoverSolver>
  Set_cover solve(const CoverSolver& solver)
  {
    CGAL_precondition(stage_ >= Stage::candidates);
    Set_cover cover;
    run_stage(Stage::solved, 0.92, 0.96, [&] { cover = cheapest_cover(solver); });
    return cover;
  }

  /*!
  returns the parts of `cover`, ordered by their first face index and numbered so, and
  sets `face_part` to the part of every face, by face index (see `face_list()`): in an
  overlapping cover, the cheapest part that covers the face.

  \pre `cover` was returned by `solve()`
  */
  std::vector<Part> parts(const Set_cover& cover, std::vector<std::size_t>& face_part);

  /*!
  cuts each part of a cover without overlaps where its profile steps and at its waists
  (with the named parameters `step_splitting` and `waist_splitting`, each piece described
  by its own profiles), then, with the named parameter `boundary_refinement`, moves the
  boundaries between the parts by a graph cut over the faces near them (beyond the paper,
  which does no boundary optimization): each face may go to a nearby part that describes
  it as well (it lies as near to the part's profiles), and the cut moves to concave
  creases. Last, with the named parameter `inner_and_outer_walls`, a part described along
  a hollow part's outer wall takes in the part of the wall inside it, as one of its
  `inner_walls`. Does nothing when all four are off. Updates `face_part` and `parts`; a part
  left with no face is removed, and the parts are numbered again in the order of their
  first face.

  \pre `parts` and `face_part` are what `parts()` returned and set, for a cover whose
  parts do not overlap
  \returns false if the callback stopped the run: `parts` and `face_part` are then as
  they were
  */
  bool refine_boundaries(std::vector<Part>& parts, std::vector<std::size_t>& face_part);

  /// calls the callback, if any, a last time with 1, once the caller has its output; what
  /// it returns is then ignored
  void finish() { progress_.finish(); }
  /// @}

  /// \name Results of the stages
  /// @{

  /// the surface samples
  const std::vector<Sample>& samples() const { return samples_; }
  /// the local cylinders, in sample order
  const std::vector<Local_cylinder>& local_cylinders() const { return local_; }
  /// the local cylinders as merging takes them: their sections centred on their profiles, measured again
  std::vector<Cylinder> measured_local_cylinders() const { return measured_local_cylinders(nullptr); }
  /// the non-local cylinders: after `merge()`, all of them; after `build_blocks_and_joints()`, those kept
  const std::vector<Cylinder>& non_local_cylinders() const { return non_local_; }
  /// the building blocks and joints
  const Building_blocks& building_blocks() const { return blocks_; }
  /// the candidates
  const Candidates& candidates() const { return candidates_; }
  /// the number of elements of the cover: the blocks, then the joints
  std::size_t number_of_elements() const { return blocks_.blocks.size() + blocks_.joints.size(); }
  /// the counts and times of the stages run so far
  Decomposition_statistics& statistics() { return statistics_; }
  /// whether the callback stopped the run
  bool cancelled() const { return statistics_.cancelled; }
  /// @}

  /// \name Access
  /// @{

  /// the length the measure's parameters are in units of: the bounding-box diagonal
  double normalization_length() const { return normalization_length_; }
  /// the distance between the dense sections of merged cylinders, in the input's units:
  /// four times the measure's tolerance (its `tolerance()`, else 0.005) times
  /// `normalization_length()`
  double section_spacing() const { return spacing_; }
  /// the profile slicer of the mesh
  const Slicer& slicer() const { return slicer_; }
  /// the cylindricity measure
  const Measure& measure() const { return measure_; }
  /// the faces, by the face index the stages use
  const std::vector<face_descriptor>& face_list() const { return face_list_; }
  /// the faces across each edge of every face, by face index
  const std::vector<std::vector<std::size_t>>& face_neighbours_by_index() const { return neighbours_; }
  /// the area of every face, by face index
  const std::vector<double>& face_areas() const { return area_; }
  /// @}

private:
  enum class Stage { created, sampled, local, merged, blocks, candidates, solved, refined };

  // `work` as the stage that reaches `reached`, the fractions [from, to] of the run; false
  // (and cancelled) when the callback stopped it, inside or at its end
  template <class Work>
  bool run_stage(Stage reached, double from, double to, const Work& work)
  {
    CGAL_precondition(!cancelled());
    progress_.begin_stage(from, to);
    try {
      work();
    } catch (const internal::Run_cancelled&) {
      statistics_.cancelled = true;
      return false;
    }
    if (!progress_.end_stage()) {
      statistics_.cancelled = true;
      return false;
    }
    stage_ = std::max(stage_, reached);
    return true;
  }

  void merge_in_two_orders();

  std::vector<Cylinder> measured_local_cylinders(internal::Progress* progress) const;

  // the solver's cheapest cover; with the joints as candidates alone if it finds none
  template <class CoverSolver>
  Set_cover cheapest_cover(const CoverSolver& solver)
  {
    Set_cover_result result = solver(number_of_elements(), candidate_sets(), candidate_costs(), element_weights());
    if (result.covers.empty()) {
      add_joints_alone();
      result = solver(number_of_elements(), candidate_sets(), candidate_costs(), element_weights());
    }
    if (result.covers.empty())
      throw No_cover_found("generalized_cylinder_decomposition: the cover solver found no cover");
    statistics_.proven_optimal = result.proven_optimal;
    statistics_.explored_nodes = result.explored_nodes;
    statistics_.objective = result.covers.front().cost;
    statistics_.cover_seconds = clock_.lap();
    return result.covers.front();
  }

  template <class NamedParameters>
  static internal::Pipeline_parameters pipeline_parameters(const NamedParameters& np)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    internal::Pipeline_parameters p;
    p.number_of_samples = choose_parameter(get_parameter(np, internal_np::number_of_samples), p.number_of_samples);
    p.random_seed = choose_parameter(get_parameter(np, internal_np::random_seed), p.random_seed);
    p.local.cylindricity_threshold = choose_parameter(get_parameter(np, internal_np::gcd_cylindricity_threshold),
                                                      p.local.cylindricity_threshold);
    p.candidates.price_joints =
        choose_parameter(get_parameter(np, internal_np::gcd_joint_pricing), p.candidates.price_joints);
    p.candidates.measure_joints =
        choose_parameter(get_parameter(np, internal_np::gcd_joint_measurement), p.candidates.measure_joints);
    p.candidates.joint_parts =
        choose_parameter(get_parameter(np, internal_np::gcd_joint_parts), p.candidates.joint_parts);
    p.boundaries.graph_cut =
        choose_parameter(get_parameter(np, internal_np::gcd_boundary_refinement), p.boundaries.graph_cut);
    p.steps.split = choose_parameter(get_parameter(np, internal_np::gcd_step_splitting), p.steps.split);
    p.local.follow_walls =
        choose_parameter(get_parameter(np, internal_np::gcd_inner_and_outer_walls), p.local.follow_walls);
    p.steps.split_at_waists =
        choose_parameter(get_parameter(np, internal_np::gcd_waist_splitting), p.steps.split_at_waists);
    if (p.number_of_samples == 0 || !(p.local.cylindricity_threshold > 0.))
      throw Invalid_input("generalized_cylinder_decomposition: a parameter is out of its range: number_of_samples "
                          "must be at least 1 and cylindricity_threshold positive");
    return p;
  }

  // the faces by index, their neighbours, areas and centroids
  void index_faces();

  // the area-weighted centroid of each joint (of its faces, if they have no area)
  std::vector<internal::Vec3> joint_centroids() const
  {
    std::vector<internal::Vec3> centroids;
    for (const internal::Region& joint : blocks_.joints) {
      internal::Vec3 c{0., 0., 0.};
      double weight = 0.;
      for (std::size_t f : joint.faces) {
        const double w = area_[f] > 0. ? area_[f] : 1e-300;
        c = internal::add(c, internal::scale(centroid_[f], w));
        weight += w;
      }
      centroids.push_back(internal::scale(c, 1. / weight));
    }
    return centroids;
  }

  // At most `joint_sample_count` faces of each joint, spread over its faces in index order,
  // their centroids weighted so that they add up to the joint's share of the mesh's area.
  std::vector<internal::Joint_samples> joint_samples() const
  {
    constexpr std::size_t joint_sample_count = 32;
    double mesh_area = 0.;
    for (double a : area_) mesh_area += a;
    std::vector<internal::Joint_samples> samples;
    for (const internal::Region& joint : blocks_.joints) {
      internal::Joint_samples s;
      const std::size_t step = std::max<std::size_t>(1, joint.faces.size() / joint_sample_count);
      double joint_area = 0., chosen_area = 0.;
      for (std::size_t k = 0; k < joint.faces.size(); ++k) {
        const std::size_t f = joint.faces[k];
        joint_area += area_[f];
        if (k % step != 0) continue;
        s.points.push_back(centroid_[f]);
        s.weights.push_back(area_[f]);
        chosen_area += area_[f];
      }
      const double scale = chosen_area > 0. && mesh_area > 0. ? joint_area / chosen_area / mesh_area : 0.;
      for (double& w : s.weights) w *= scale;
      s.axis = internal::longest_principal_axis(joint.faces, centroid_, area_);
      samples.push_back(std::move(s));
    }
    return samples;
  }

  std::vector<std::vector<std::size_t>> candidate_sets() const
  {
    std::vector<std::vector<std::size_t>> sets;
    for (const internal::Candidate& c : candidates_.candidates) sets.push_back(c.elements);
    return sets;
  }

  std::vector<double> candidate_costs() const
  {
    std::vector<double> costs;
    for (const internal::Candidate& c : candidates_.candidates) costs.push_back(c.cost);
    return costs;
  }

  // What a candidate describes is its blocks: a joint it takes adds no description (its
  // profiles are not measured), so joints weigh nothing to a weighted heuristic.
  std::vector<double> element_weights() const
  {
    std::vector<double> weights;
    for (const internal::Region& b : blocks_.blocks) weights.push_back(b.area);
    weights.resize(number_of_elements(), 0.);
    return weights;
  }

  // every joint as a candidate alone, at the cost of a part the measure cannot describe
  void add_joints_alone()
  {
    const double cost = parameters_.candidates.unmeasured_cost;
    for (std::size_t j = 0; j < blocks_.joints.size(); ++j) {
      internal::Candidate_description<Geom_traits, typename Measure::Evaluation> d;
      d.joints = {std::uint32_t(j)};
      d.cost = cost;
      candidates_.descriptions.push_back(std::move(d));
      candidates_.candidates.push_back(
          internal::Candidate{{blocks_.blocks.size() + j}, candidates_.descriptions.size() - 1, cost});
    }
    statistics_.candidate_cylinders = candidates_.candidates.size();
  }

  std::vector<std::size_t> candidate_faces(const internal::Candidate& candidate) const
  {
    std::vector<std::size_t> result;
    const std::size_t block_count = blocks_.blocks.size();
    for (std::size_t e : candidate.elements) {
      const internal::Region& region = e < block_count ? blocks_.blocks[e] : blocks_.joints[e - block_count];
      result.insert(result.end(), region.faces.begin(), region.faces.end());
    }
    std::sort(result.begin(), result.end());
    return result;
  }

  // the points of the dense profiles of a candidate's description, and their spacing
  internal::Part_profiles part_profiles(const internal::Candidate& candidate) const
  {
    internal::Part_profiles profiles;
    const auto& sections = candidates_.descriptions[candidate.description].evaluation.sections;
    if (!candidates_.descriptions[candidate.description].evaluation.is_valid || sections.size() < 2) return profiles;
    for (const auto& s : sections) {
      profiles.begin.push_back(profiles.points.size());
      profiles.axis_points.push_back(internal::to_array(s.axis_point));
      profiles.directions.push_back(internal::normalized(internal::to_array(s.axis_direction)));
      for (const auto& p : s.points) profiles.points.push_back(internal::to_array(p));
    }
    profiles.begin.push_back(profiles.points.size());
    const double length = internal::arc_lengths(sections.size(), [&](std::size_t i) {
                            return internal::to_array(sections[i].axis_point);
                          }).back();
    profiles.spacing = length / double(sections.size() - 1);
    return profiles;
  }

  // the faces of each part from `face_part`; parts with none removed, the others numbered
  // in the order of their first face
  void reassign_faces(std::vector<Part>& parts, std::vector<std::size_t>& face_part) const
  {
    std::vector<std::size_t> renumbered(parts.size(), std::size_t(-1));
    std::vector<Part> kept;
    for (Part& p : parts) p.faces.clear();
    for (std::size_t f = 0; f < face_part.size(); ++f) {
      std::size_t& id = renumbered[face_part[f]];
      if (id == std::size_t(-1)) {
        id = kept.size();
        kept.push_back(std::move(parts[face_part[f]]));
        kept.back().part = id;
        for (Part& wall : kept.back().inner_walls) wall.part = id;
      }
      kept[id].faces.push_back(face_list_[f]);
      face_part[f] = id;
    }
    parts = std::move(kept);
  }

  // Each part that is the inner wall of another (see inner_walls.h) joins it, as one of
  // its `inner_walls`; the parts are left to be numbered again.
  void join_inner_walls(std::vector<Part>& parts, std::vector<std::size_t>& face_part) const
  {
    const std::vector<std::size_t> outer = internal::outer_wall_parts(slicer_, parts, face_part);
    for (std::size_t p = 0; p < parts.size(); ++p)
      if (outer[p] != p) parts[outer[p]].inner_walls.push_back(parts[p]);
    for (std::size_t& id : face_part) id = outer[id];
  }

  Part part(const internal::Candidate& candidate, const std::vector<std::size_t>& faces_of, std::size_t id) const
  {
    const auto& description = candidates_.descriptions[candidate.description];
    const auto& e = description.evaluation;
    Part gc;
    gc.part = id;
    for (std::size_t f : faces_of) gc.faces.push_back(face_list_[f]);
    gc.cylindricity = description.cost;
    gc.joint_cost = candidate.cost - description.cost;
    gc.chained_cylinders = description.cylinders.size();
    describe(gc, e);
    return gc;
  }

  // the axis, profiles and terms of `gc` from the evaluation `e` of its sections
  static void describe(Part& gc, const typename Measure::Evaluation& e)
  {
    gc.is_measured = e.is_valid;
    gc.axis.clear();
    gc.axis_control_points.clear();
    gc.control_sections.clear();
    gc.control_profiles.clear();
    if (!e.is_valid) return;
    gc.axis = e.axis;
    gc.axis_control_points = e.axis_control_points;
    for (std::size_t i : e.control_profile_indices) gc.control_sections.push_back(e.sections[i]);
    gc.control_profiles = e.rectified_control_profiles;
    gc.straightness = e.straightness;
    gc.profile_variation = e.profile_variation;
  }

  // Where `part` is cut: at its steps and its waists, as far as they are asked for; a
  // waist within `plateau` profiles of a step is the step's.
  std::vector<internal::Profile_cut> cuts_of(const internal::Part_profiles& part) const
  {
    const internal::Profile_step_parameters& p = parameters_.steps;
    const std::vector<double> radius = internal::profile_radii(part);
    const std::vector<std::size_t> steps = p.split ? internal::profile_steps(radius, p) : std::vector<std::size_t>();
    const std::vector<std::size_t> waists =
        p.split_at_waists ? internal::profile_waists(radius, p) : std::vector<std::size_t>();
    return internal::steps_and_waists(steps, waists, p.plateau);
  }

  // Cuts each part at the steps and waists of its profiles (see profile_steps.h), before
  // the boundaries are refined: the faces go to the piece of their nearest profile, and
  // each piece is described and priced by its own profiles, measured. The first piece
  // keeps the part's id, the others are added after the parts; `profiles` follows.
  void split_at_steps_and_waists(std::vector<Part>& parts, std::vector<internal::Part_profiles>& profiles,
                                 std::vector<std::size_t>& face_part) const
  {
    const std::size_t count = parts.size();
    for (std::size_t part = 0; part < count; ++part) {
      const std::vector<internal::Profile_cut> cuts = cuts_of(profiles[part]);
      if (cuts.empty()) continue;
      const internal::Part_profiles whole = profiles[part];
      const Part original = parts[part];
      const auto& description = candidates_.descriptions[candidates_.candidates[part_candidates_[part]].description];
      const auto& sections = description.evaluation.sections;
      std::vector<std::size_t> piece_of_profile(whole.axis_points.size());
      std::vector<bool> dropped(whole.axis_points.size(), false);
      for (std::size_t c = 0, from = 0; c <= cuts.size(); ++c) {
        const std::size_t to = c == cuts.size() ? whole.axis_points.size() : cuts[c].profile + !cuts[c].at_waist;
        const std::size_t id = c == 0 ? part : parts.size();
        if (c > 0) {
          parts.push_back(original);
          profiles.emplace_back();
        }
        profiles[id] = internal::profile_range(whole, from, to);
        describe_piece(parts[id], sections, from, to);
        std::fill(piece_of_profile.begin() + std::ptrdiff_t(from), piece_of_profile.begin() + std::ptrdiff_t(to), id);
        if (c < cuts.size()) {
          dropped[cuts[c].profile] = cuts[c].at_waist;
          from = cuts[c].profile + 1;
        }
      }
      for (std::size_t f = 0; f < face_part.size(); ++f)
        if (face_part[f] == part)
          face_part[f] = piece_of_profile[internal::nearest_profile(whole, centroid_[f], &dropped)];
    }
  }

  // `piece`, described and priced by the sections [from, to) of its part, measured.
  template <class Sections>
  void describe_piece(Part& piece, const Sections& sections, std::size_t from, std::size_t to) const
  {
    const auto e = internal::measure_cross_sections(
        measure_,
        boost::make_iterator_range(sections.begin() + std::ptrdiff_t(from), sections.begin() + std::ptrdiff_t(to)),
        normalization_length_);
    piece.cylindricity = e.is_valid ? e.cylindricity : parameters_.candidates.unmeasured_cost;
    piece.joint_cost = 0.;
    describe(piece, e);
  }

  const TriangleMesh& tm_;
  Vertex_point_map vpm_;
  Measure measure_;
  internal::Pipeline_parameters parameters_;
  internal::Progress progress_;
  Slicer slicer_;
  double normalization_length_ = 1.;
  double spacing_ = 0.01;
  std::vector<face_descriptor> face_list_;
  std::vector<std::vector<std::size_t>> neighbours_;
  std::vector<double> area_;
  std::vector<internal::Vec3> centroid_;
  std::vector<Sample> samples_;
  std::vector<Local_cylinder> local_;
  std::vector<Cylinder> non_local_;
  Building_blocks blocks_;
  Candidates candidates_;
  std::vector<std::size_t> part_candidates_;  // the candidate of each part, by part id
  Decomposition_statistics statistics_;
  internal::Stage_clock clock_;
  Stage stage_ = Stage::created;
};

// The stages are defined outside the class, so that they are not inline: a translation
// unit that declares an explicit instantiation of the class (`extern template`) then
// compiles none of them, where GCC compiles an inline member for inlining anyway.

template <class TriangleMesh, class GeomTraits, class VertexPointMap, class CylindricityMeasure,
          class ConcurrencyTag>
bool Decomposition<TriangleMesh, GeomTraits, VertexPointMap, CylindricityMeasure, ConcurrencyTag>::sample()
{
  return run_stage(Stage::sampled, 0., 0.02, [&] {
    samples_ = internal::sample_surface(tm_, vpm_, parameters_.number_of_samples, parameters_.random_seed);
    statistics_.samples = samples_.size();
    statistics_.sampling_seconds = clock_.lap();
  });
}

template <class TriangleMesh, class GeomTraits, class VertexPointMap, class CylindricityMeasure,
          class ConcurrencyTag>
bool Decomposition<TriangleMesh, GeomTraits, VertexPointMap, CylindricityMeasure, ConcurrencyTag>::
    build_local_cylinders()
{
  CGAL_precondition(stage_ >= Stage::sampled);
  return run_stage(Stage::local, 0.02, 0.45, [&] {
    local_ = internal::local_cylinders<ConcurrencyTag>(slicer_, measure_, samples_, normalization_length_,
                                                      parameters_.local, &progress_);
    statistics_.local_cylinders = local_.size();
    statistics_.local_cylinder_seconds = clock_.lap();
  });
}

template <class TriangleMesh, class GeomTraits, class VertexPointMap, class CylindricityMeasure,
          class ConcurrencyTag>
bool Decomposition<TriangleMesh, GeomTraits, VertexPointMap, CylindricityMeasure, ConcurrencyTag>::merge()
{
  CGAL_precondition(stage_ >= Stage::local);
  return run_stage(Stage::merged, 0.45, 0.85, [&] { merge_in_two_orders(); });
}

template <class TriangleMesh, class GeomTraits, class VertexPointMap, class CylindricityMeasure,
          class ConcurrencyTag>
bool Decomposition<TriangleMesh, GeomTraits, VertexPointMap, CylindricityMeasure, ConcurrencyTag>::
    build_blocks_and_joints()
{
  CGAL_precondition(stage_ >= Stage::merged);
  return run_stage(Stage::blocks, 0.85, 0.88, [&] {
    non_local_ = internal::drop_contained_or_crossing(std::move(non_local_), neighbours_, area_, parameters_.blocks);
    blocks_ = internal::building_blocks(non_local_, neighbours_, area_, parameters_.blocks);
    statistics_.building_blocks = blocks_.blocks.size();
    statistics_.joints = blocks_.joints.size();
    statistics_.building_block_seconds = clock_.lap();
  });
}

template <class TriangleMesh, class GeomTraits, class VertexPointMap, class CylindricityMeasure,
          class ConcurrencyTag>
bool Decomposition<TriangleMesh, GeomTraits, VertexPointMap, CylindricityMeasure, ConcurrencyTag>::build_candidates()
{
  CGAL_precondition(stage_ >= Stage::blocks);
  return run_stage(Stage::candidates, 0.88, 0.92, [&] {
    candidates_ = internal::Candidate_builder<ConcurrencyTag, Measure, Cylinder, Slicer>(
                      slicer_, measure_, non_local_, blocks_, joint_centroids(), joint_samples(), spacing_,
                      normalization_length_, parameters_.candidates)
                      .build();
    statistics_.chains = candidates_.chains;
    statistics_.candidate_cylinders = candidates_.candidates.size();
    statistics_.candidate_seconds = clock_.lap();
  });
}

template <class TriangleMesh, class GeomTraits, class VertexPointMap, class CylindricityMeasure,
          class ConcurrencyTag>
auto Decomposition<TriangleMesh, GeomTraits, VertexPointMap, CylindricityMeasure, ConcurrencyTag>::
    parts(const Set_cover& cover, std::vector<std::size_t>& face_part) -> std::vector<Part>
{
  std::vector<std::vector<std::size_t>> part_faces;
  for (std::size_t c : cover.sets) part_faces.push_back(candidate_faces(candidates_.candidates[c]));
  std::vector<std::size_t> order(cover.sets.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return part_faces[a].front() < part_faces[b].front(); });
  std::vector<Part> output;
  part_candidates_.clear();
  face_part.assign(face_list_.size(), std::size_t(-1));
  std::vector<double> face_cost(face_list_.size(), std::numeric_limits<double>::infinity());
  for (std::size_t id = 0; id < order.size(); ++id) {
    const internal::Candidate& candidate = candidates_.candidates[cover.sets[order[id]]];
    output.push_back(part(candidate, part_faces[order[id]], id));
    part_candidates_.push_back(cover.sets[order[id]]);
    for (std::size_t f : part_faces[order[id]])
      if (candidate.cost < face_cost[f]) {
        face_cost[f] = candidate.cost;
        face_part[f] = id;
      }
  }
  statistics_.parts = output.size();
  return output;
}

template <class TriangleMesh, class GeomTraits, class VertexPointMap, class CylindricityMeasure,
          class ConcurrencyTag>
bool Decomposition<TriangleMesh, GeomTraits, VertexPointMap, CylindricityMeasure, ConcurrencyTag>::
    refine_boundaries(std::vector<Part>& parts, std::vector<std::size_t>& face_part)
{
  CGAL_precondition(parts.size() == part_candidates_.size());
  const bool splits = parameters_.steps.split || parameters_.steps.split_at_waists;
  if (!splits && !parameters_.boundaries.graph_cut && !parameters_.local.follow_walls) return true;
  std::vector<std::size_t> refined = face_part;
  std::vector<Part> pieces = parts;
  const bool done = run_stage(Stage::refined, 0.96, 0.99, [&] {
    std::vector<internal::Part_profiles> profiles;
    for (std::size_t c : part_candidates_) profiles.push_back(part_profiles(candidates_.candidates[c]));
    if (splits) split_at_steps_and_waists(pieces, profiles, refined);
    if (parameters_.boundaries.graph_cut)
      internal::Boundary_refinement<TriangleMesh, Vertex_point_map, typename Slicer::Face_index_map>(
          tm_, vpm_, slicer_.face_index_map(), face_list_, neighbours_, area_, centroid_,
          internal::face_normals(slicer_), parameters_.boundaries)
          .refine(refined, profiles);
    statistics_.boundary_seconds = clock_.lap();
  });
  if (!done) return false;
  face_part = std::move(refined);
  parts = std::move(pieces);
  if (parameters_.local.follow_walls) join_inner_walls(parts, face_part);
  reassign_faces(parts, face_part);
  statistics_.parts = parts.size();
  return true;
}

template <class TriangleMesh, class GeomTraits, class VertexPointMap, class CylindricityMeasure,
          class ConcurrencyTag>
void Decomposition<TriangleMesh, GeomTraits, VertexPointMap, CylindricityMeasure, ConcurrencyTag>::merge_in_two_orders()
{
  const std::vector<Cylinder> local = measured_local_cylinders(&progress_);
  std::vector<Cylinder> grown;
  std::size_t merges_measured[2] = {0, 0};
  internal::Gap_section_cache<Slicer, typename Measure::Geom_traits> gaps(slicer_, spacing_);
  const auto covering = internal::face_incidence(local, neighbours_.size());
  internal::parallel_loop<ConcurrencyTag>(2, [&](std::size_t order) {
    if (order == 0)
      non_local_ = internal::merge_cylinders<ConcurrencyTag>(gaps, measure_, local, covering, neighbours_, spacing_,
                                                             normalization_length_, merges_measured[0], &progress_);
    else
      grown = internal::grow_cylinders(gaps, measure_, local, covering, neighbours_, spacing_, normalization_length_,
                                       merges_measured[1], &progress_);
  });
  statistics_.merges_tried = merges_measured[0] + merges_measured[1];
  internal::take_cheaper_of_same_cover(non_local_, grown, area_, parameters_.same_cover);
  internal::parallel_loop<ConcurrencyTag>(
      non_local_.size(),
      [&](std::size_t c) {
        internal::describe_afresh(slicer_, measure_, non_local_[c], spacing_, normalization_length_);
      },
      &progress_);
  statistics_.non_local_cylinders = non_local_.size();
  statistics_.merging_seconds = clock_.lap();
}

template <class TriangleMesh, class GeomTraits, class VertexPointMap, class CylindricityMeasure,
          class ConcurrencyTag>
auto Decomposition<TriangleMesh, GeomTraits, VertexPointMap, CylindricityMeasure, ConcurrencyTag>::
    measured_local_cylinders(internal::Progress* progress) const -> std::vector<Cylinder>
{
  std::vector<std::optional<Cylinder>> measured(local_.size());
  internal::parallel_loop<ConcurrencyTag>(
      local_.size(),
      [&](std::size_t i) {
        measured[i] =
            internal::measured_local_cylinder(measure_, local_[i], slicer_.face_index_map(), normalization_length_);
      },
      progress);
  std::vector<Cylinder> cylinders;
  for (auto& cylinder : measured) cylinders.push_back(std::move(*cylinder));
  return cylinders;
}

template <class TriangleMesh, class GeomTraits, class VertexPointMap, class CylindricityMeasure,
          class ConcurrencyTag>
void Decomposition<TriangleMesh, GeomTraits, VertexPointMap, CylindricityMeasure, ConcurrencyTag>::index_faces()
{
  face_list_.resize(num_faces(tm_));
  for (face_descriptor f : faces(tm_)) face_list_[get(slicer_.face_index_map(), f)] = f;
  neighbours_ = internal::face_neighbours(tm_, slicer_.face_index_map());
  area_.resize(face_list_.size());
  centroid_.resize(face_list_.size());
  for (std::size_t i = 0; i < face_list_.size(); ++i) {
    const auto p = internal::face_points(face_list_[i], tm_, vpm_);
    area_[i] = internal::triangle_area(p);
    centroid_[i] = internal::scale(internal::add(internal::add(p[0], p[1]), p[2]), 1. / 3.);
  }
}

}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_DECOMPOSITION_H
