// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_DECOMPOSITION_PIPELINE_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_DECOMPOSITION_PIPELINE_H

// The stages of the decomposition in order, each a step the free function (and the tests)
// can run and look at: samples, local cylinders, merging, building blocks and joints,
// candidates, the cover, and the parts.

#include <CGAL/Generalized_cylinder_decomposition/Decomposition_statistics.h>
#include <CGAL/Generalized_cylinder_decomposition/Generalized_cylinder.h>
#include <CGAL/Generalized_cylinder_decomposition/Invalid_input.h>
#include <CGAL/Generalized_cylinder_decomposition/Profile_slicer.h>
#include <CGAL/Generalized_cylinder_decomposition/Set_cover_result.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/building_blocks.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/candidates.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/greedy_merging.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/local_cylinders.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/non_local_cylinders.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/surface_samples.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Pipeline_parameters
{
  std::size_t number_of_samples = 500;
  unsigned int random_seed = 1;
  /// the distance between the dense sections of merged cylinders, in normalized units:
  /// twice the measure's own spacing, as merging measures every merged cylinder
  double section_spacing = 0.02;
  /// two merged cylinders cover the same faces when each overlaps the other on this
  /// share of its area (see take_cheaper_of_same_cover)
  double same_cover = 0.9;
  Local_cylinder_parameters local;
  Building_block_parameters blocks;
  Candidate_parameters candidates;
};

class Stage_clock
{
public:
  double seconds()
  {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

template <class ConcurrencyTag, class TriangleMesh, class VertexPointMap, class GeomTraits, class Measure>
class Decomposition_pipeline
{
public:
  using Slicer = Profile_slicer<TriangleMesh, GeomTraits, VertexPointMap>;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using Evaluation = typename Measure::Evaluation;
  using Local = Local_cylinder<Evaluation, face_descriptor>;
  using Cylinder = Measured_cylinder<GeomTraits, Evaluation>;
  using Candidates = Candidate_set<GeomTraits, Evaluation>;
  using Output_cylinder = Generalized_cylinder<TriangleMesh, GeomTraits>;

  Decomposition_pipeline(const TriangleMesh& tm, const VertexPointMap& vpm, const GeomTraits& gt,
                         const Measure& measure, const Pipeline_parameters& parameters)
    : tm_(tm), vpm_(vpm), measure_(measure), parameters_(parameters), slicer_(tm, vpm, gt)
  {
    if (faces(tm).empty()) throw Invalid_input("generalized_cylinder_decomposition: the mesh has no face");
    normalization_length_ = bounding_box_diagonal();
    if (!(normalization_length_ > 0.))
      throw Invalid_input("generalized_cylinder_decomposition: the mesh has no extent");
    spacing_ = parameters.section_spacing * normalization_length_;
    face_list_.resize(num_faces(tm));
    for (face_descriptor f : faces(tm)) face_list_[get(slicer_.face_index_map(), f)] = f;
    neighbours_ = face_neighbours(tm, slicer_.face_index_map());
    area_.resize(face_list_.size());
    centroid_.resize(face_list_.size());
    for (std::size_t i = 0; i < face_list_.size(); ++i) {
      const auto p = face_points(face_list_[i], tm, vpm);
      area_[i] = triangle_area(p);
      centroid_[i] = scale(add(add(p[0], p[1]), p[2]), 1. / 3.);
    }
  }

  void sample()
  {
    samples_ = sample_surface(tm_, vpm_, parameters_.number_of_samples, parameters_.random_seed);
    statistics_.samples = samples_.size();
    statistics_.sampling_seconds = clock_.seconds();
  }

  void build_local_cylinders()
  {
    local_ = local_cylinders<ConcurrencyTag>(slicer_, measure_, samples_, normalization_length_, parameters_.local);
    statistics_.local_cylinders = local_.size();
    statistics_.local_cylinder_seconds = clock_.seconds();
  }

  std::vector<Cylinder> measured_local_cylinders() const
  {
    std::vector<Cylinder> cylinders;
    for (const Local& l : local_)
      cylinders.push_back(measured_local_cylinder(measure_, l, slicer_.face_index_map(), normalization_length_));
    return cylinders;
  }

  // The lazy merging, and the greedy growth as a second merge order whose cylinders
  // replace the lazy ones they cover alike when they are simpler; the two run side by side.
  void merge()
  {
    const std::vector<Cylinder> local = measured_local_cylinders();
    std::vector<Cylinder> grown;
    std::size_t merges_measured[2] = {0, 0};
    parallel_loop<ConcurrencyTag>(2, [&](std::size_t order) {
      if (order == 0)
        non_local_ = merge_cylinders(slicer_, measure_, local, neighbours_, spacing_, normalization_length_,
                                     merges_measured[0]);
      else
        grown = grow_cylinders(slicer_, measure_, local, neighbours_, spacing_, normalization_length_,
                               merges_measured[1]);
    });
    statistics_.merges_tried = merges_measured[0] + merges_measured[1];
    take_cheaper_of_same_cover(non_local_, grown, area_, parameters_.same_cover);
    parallel_loop<ConcurrencyTag>(non_local_.size(), [&](std::size_t c) {
      describe_afresh(slicer_, measure_, non_local_[c], spacing_, normalization_length_);
    });
    statistics_.non_local_cylinders = non_local_.size();
    statistics_.merging_seconds = clock_.seconds();
  }

  void build_blocks()
  {
    non_local_ = drop_contained_or_crossing(std::move(non_local_), neighbours_, area_, parameters_.blocks);
    blocks_ = building_blocks(non_local_, neighbours_, area_, parameters_.blocks);
    statistics_.building_blocks = blocks_.blocks.size();
    statistics_.joints = blocks_.joints.size();
    statistics_.building_block_seconds = clock_.seconds();
  }

  void build_candidates()
  {
    std::vector<Vec3> joint_centroids;
    for (const Region& joint : blocks_.joints) {
      Vec3 c{0., 0., 0.};
      double weight = 0.;
      for (std::size_t f : joint.faces) {
        const double w = area_[f] > 0. ? area_[f] : 1e-300;
        c = add(c, scale(centroid_[f], w));
        weight += w;
      }
      joint_centroids.push_back(scale(c, 1. / weight));
    }
    candidates_ = Candidate_builder<ConcurrencyTag, Measure, Cylinder>(measure_, non_local_, blocks_, joint_centroids,
                                                                       normalization_length_, parameters_.candidates)
                      .build();
    statistics_.chains = candidates_.chains;
    statistics_.candidate_cylinders = candidates_.candidates.size();
    statistics_.candidate_seconds = clock_.seconds();
  }

  std::size_t number_of_elements() const { return blocks_.blocks.size() + blocks_.joints.size(); }

  // Solves the cover; when the candidates admit none (joints that no combination of
  // candidates can take), each joint becomes a candidate alone and the solver runs again.
  template <class Solver>
  Set_cover solve(const Solver& solver)
  {
    std::vector<std::vector<std::size_t>> sets;
    std::vector<double> costs;
    for (const Candidate& c : candidates_.candidates) {
      sets.push_back(c.elements);
      costs.push_back(c.cost);
    }
    // what a candidate describes is its blocks: a joint it takes adds no description
    // (its profiles are not measured), so joints weigh nothing to a weighted heuristic
    std::vector<double> weights;
    for (const Region& b : blocks_.blocks) weights.push_back(b.area);
    weights.resize(number_of_elements(), 0.);
    Set_cover_result result = solver(number_of_elements(), sets, costs, weights);
    if (result.covers.empty()) {
      for (std::size_t j = 0; j < blocks_.joints.size(); ++j) {
        Candidate_description<GeomTraits, Evaluation> d;
        d.joints = {std::uint32_t(j)};
        d.cost = parameters_.candidates.unmeasured_cost;
        candidates_.descriptions.push_back(std::move(d));
        candidates_.candidates.push_back(Candidate{{blocks_.blocks.size() + j}, candidates_.descriptions.size() - 1,
                                                   parameters_.candidates.unmeasured_cost});
        sets.push_back(candidates_.candidates.back().elements);
        costs.push_back(parameters_.candidates.unmeasured_cost);
      }
      result = solver(number_of_elements(), sets, costs, weights);
      statistics_.candidate_cylinders = candidates_.candidates.size();
    }
    if (result.covers.empty()) throw Invalid_input("generalized_cylinder_decomposition: the cover solver found no cover");
    statistics_.proven_optimal = result.proven_optimal;
    statistics_.explored_nodes = result.explored_nodes;
    statistics_.objective = result.covers.front().cost;
    statistics_.cover_seconds = clock_.seconds();
    return result.covers.front();
  }

  // The parts of `cover`, ordered by their first face index, and the part of every face:
  // in an overlapping cover, the cheapest part that covers it.
  std::vector<Output_cylinder> parts(const Set_cover& cover, std::vector<std::size_t>& face_part)
  {
    std::vector<std::vector<std::size_t>> part_faces;
    for (std::size_t c : cover.sets) part_faces.push_back(candidate_faces(candidates_.candidates[c]));
    std::vector<std::size_t> order(cover.sets.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return part_faces[a].front() < part_faces[b].front();
    });
    std::vector<Output_cylinder> output;
    face_part.assign(face_list_.size(), std::size_t(-1));
    std::vector<double> face_cost(face_list_.size(), std::numeric_limits<double>::infinity());
    for (std::size_t id = 0; id < order.size(); ++id) {
      const Candidate& candidate = candidates_.candidates[cover.sets[order[id]]];
      output.push_back(output_cylinder(candidate, part_faces[order[id]], id));
      for (std::size_t f : part_faces[order[id]])
        if (candidate.cost < face_cost[f]) {
          face_cost[f] = candidate.cost;
          face_part[f] = id;
        }
    }
    statistics_.parts = output.size();
    return output;
  }

  Decomposition_statistics& statistics() { return statistics_; }
  double normalization_length() const { return normalization_length_; }
  double section_spacing() const { return spacing_; }
  const Slicer& slicer() const { return slicer_; }
  const Measure& measure() const { return measure_; }
  const std::vector<face_descriptor>& face_list() const { return face_list_; }
  const std::vector<std::vector<std::size_t>>& face_neighbours_by_index() const { return neighbours_; }

private:
  double bounding_box_diagonal() const
  {
    Vec3 low{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
             std::numeric_limits<double>::infinity()};
    Vec3 high = scale(low, -1.);
    for (auto v : vertices(tm_)) {
      const Vec3 p = to_array(get(vpm_, v));
      for (int k = 0; k < 3; ++k) {
        low[k] = std::min(low[k], p[k]);
        high[k] = std::max(high[k], p[k]);
      }
    }
    return norm(sub(high, low));
  }

  std::vector<std::size_t> candidate_faces(const Candidate& candidate) const
  {
    std::vector<std::size_t> result;
    const std::size_t block_count = blocks_.blocks.size();
    for (std::size_t e : candidate.elements) {
      const Region& region = e < block_count ? blocks_.blocks[e] : blocks_.joints[e - block_count];
      result.insert(result.end(), region.faces.begin(), region.faces.end());
    }
    std::sort(result.begin(), result.end());
    return result;
  }

  Output_cylinder output_cylinder(const Candidate& candidate, const std::vector<std::size_t>& faces_of,
                                  std::size_t id) const
  {
    const auto& description = candidates_.descriptions[candidate.description];
    const Evaluation& e = description.evaluation;
    Output_cylinder gc;
    gc.part = id;
    for (std::size_t f : faces_of) gc.faces.push_back(face_list_[f]);
    gc.cylindricity = candidate.cost;
    gc.chained_cylinders = description.cylinders.size();
    gc.is_measured = e.is_valid;
    if (e.is_valid) {
      gc.axis = e.axis;
      gc.axis_control_points = e.axis_control_points;
      for (std::size_t i : e.control_profiles) gc.control_sections.push_back(e.sections[i]);
      gc.control_profiles = e.rectified_control_profiles;
      gc.straightness = e.straightness;
      gc.profile_variation = e.profile_variation;
    }
    return gc;
  }

  const TriangleMesh& tm_;
  VertexPointMap vpm_;
  Measure measure_;
  Pipeline_parameters parameters_;
  Slicer slicer_;
  double normalization_length_ = 1.;
  double spacing_ = 0.01;
  std::vector<face_descriptor> face_list_;
  std::vector<std::vector<std::size_t>> neighbours_;
  std::vector<double> area_;
  std::vector<Vec3> centroid_;
  std::vector<Surface_sample<face_descriptor>> samples_;
  std::vector<Local> local_;
  std::vector<Cylinder> non_local_;
  Building_blocks blocks_;
  Candidates candidates_;
  Decomposition_statistics statistics_;
  Stage_clock clock_;
};

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_DECOMPOSITION_PIPELINE_H
