// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_7_CANDIDATES_CANDIDATES_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_7_CANDIDATES_CANDIDATES_H

// Paper section 4, "Candidate GCs for ECP": the candidate generalized cylinders of the
// exact cover. The elements to cover are the building blocks and the joints.
//
// - A piece is a cylinder restricted to a connected set of its blocks, measured on the
//   sections whose profiles lie mostly on those blocks: each cylinder whole, its parts
//   outside and inside each cylinder it overlaps much (A - B, A and B with the axis of A),
//   and each of its blocks alone, so that an exact cover always exists.
// - A chain is pieces of different cylinders joined through the joints between them:
//   the joint GC between two pieces is the Hermite curve from the end of one's axis to
//   the start of the other's, through the joint, with sections cut along it a section
//   spacing apart as merging cuts a gap, each clipped to what lies on that joint and on
//   the chain's own blocks (see bridge_sections). A chain is measured on the sections of
//   its pieces and joints in order, so the bend of its axis at the joint is priced by the
//   straightness and a profile that changes inside the joint by the profile variation (a
//   bird's wings chained through its body are not one cylinder). Without
//   `measure_joints`, the joints' sections are left out, and a chain pays only for the
//   jump between its pieces' profiles. A chain is kept, and grown further, only while it
//   is cheaper than its pieces apart: criterion (5) again.
// - Each candidate may take any of the joints it borders, bridged or not, and pays for
//   each by how badly its description fits the joint: the area of the joint farther from
//   the candidate's profiles (a chain's with its sections across its joints: a body's
//   cylinders chained through the body's middle, where fins leave it, describe that
//   middle) than a section spacing or so, at `unmeasured_cost` for the whole mesh's area.
//   Area that no cylinder describes is never free, and a joint goes to the neighbour
//   whose profiles it continues (a cup's rim to the cup, not to the handle). A chain
//   never goes from one wall of a hollow part to another.
// - A joint is also a candidate alone (paper section 7: a region no cylinder describes,
//   a sphere, is a part): described by sections along its own longest principal axis,
//   and priced as the simplest cylinder with their profile plus the area they leave
//   undescribed (see add_joint_parts); a joint that borders no block (a shape with no
//   cylinder at all) too. Such a joint is also a part by itself at `unmeasured_cost`, for
//   when its sections cannot be measured (or joint parts are off); and where the candidates
//   admit no cover at all, the decomposition makes every joint such a part and solves
//   again (Decomposition::solve).

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/parallel_loop.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/sorted_sets.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/axis_sections.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/5_merging/Measured_cylinder.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/5_merging/merged_sections.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/6_blocks_and_joints/building_blocks.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Candidate_parameters
{
  /// the cost of a part the measure cannot describe (fewer than two sections on it)
  double unmeasured_cost = 1.;
  /// the most pieces in a chain
  std::size_t chain_length = 4;
  /// joints a candidate borders beyond which only none, one or all of them are taken
  std::size_t joint_subsets = 4;
  /// whether a candidate pays for the joints it takes by how badly it describes them;
  /// without, joints are free (the named parameter `joint_pricing`, for ablations)
  bool price_joints = true;
  /// the distance from a candidate's profiles, in section spacings, up to which a point
  /// of a joint is described by it, and from which it is not described at all
  double described_distance = 1.;
  double undescribed_distance = 3.;
  /// whether each joint is also a candidate alone, described by its own sections along its
  /// longest principal axis and priced as the simplest cylinder plus its undescribed area
  /// (the named parameter `joint_parts`); without, a joint always goes to a neighbour
  bool joint_parts = true;
  /// whether a chain is measured on sections cut across its joints too, along the
  /// Hermite curve between its pieces' ends (the paper's joint GC); without, only the
  /// pieces' own sections are measured (the named parameter `joint_measurement`, for
  /// ablations)
  bool measure_joints = true;
};

// Points spread over a joint, each standing for a share of the mesh's area (together,
// the joint's share).
struct Joint_samples
{
  std::vector<Vec3> points;
  std::vector<double> weights;
  std::vector<Vec3> axis;  // the joint's longest principal axis, end to end; empty if none
};

template <class GeomTraits, class Evaluation>
struct Candidate_description
{
  std::vector<std::uint32_t> cylinders;   // the cylinders of its pieces, in chain order
  std::vector<std::uint32_t> blocks;      // sorted
  std::vector<std::uint32_t> joints;      // the joints it bridges, sorted
  Evaluation evaluation;                  // not valid for an unmeasured part
  double cost = 0.;
};

struct Candidate
{
  std::vector<std::size_t> elements;  // blocks, then joints shifted by the number of blocks
  std::size_t description = 0;
  double cost = 0.;
};

template <class GeomTraits, class Evaluation>
struct Candidate_set
{
  std::vector<Candidate_description<GeomTraits, Evaluation>> descriptions;
  std::vector<Candidate> candidates;
  std::size_t chains = 0;
};

// Connected components of `blocks` (sorted) in the block adjacency.
inline std::vector<std::vector<std::uint32_t>> block_components(const std::vector<std::uint32_t>& blocks,
                                                                const Building_blocks& bb)
{
  std::vector<std::vector<std::uint32_t>> components;
  std::set<std::uint32_t> left(blocks.begin(), blocks.end());
  while (!left.empty()) {
    std::vector<std::uint32_t> component, stack{*left.begin()};
    left.erase(left.begin());
    while (!stack.empty()) {
      const std::uint32_t b = stack.back();
      stack.pop_back();
      component.push_back(b);
      for (std::uint32_t n : bb.block_neighbours[b])
        if (left.erase(n)) stack.push_back(n);
    }
    std::sort(component.begin(), component.end());
    components.push_back(std::move(component));
  }
  return components;
}

// The pieces: (cylinder, connected set of its blocks), each once.
inline std::vector<std::pair<std::uint32_t, std::vector<std::uint32_t>>>
piece_block_sets(std::size_t cylinder_count, const Building_blocks& bb, std::vector<bool>& chainable)
{
  std::vector<std::vector<std::uint32_t>> blocks_of(cylinder_count);
  for (std::uint32_t b = 0; b < bb.blocks.size(); ++b)
    for (std::uint32_t c : bb.block_cylinders[b]) blocks_of[c].push_back(b);
  std::set<std::pair<std::uint32_t, std::vector<std::uint32_t>>> seen;
  std::vector<std::pair<std::uint32_t, std::vector<std::uint32_t>>> pieces;
  const auto add = [&](std::uint32_t c, const std::vector<std::uint32_t>& blocks, bool chain) {
    for (auto& component : block_components(blocks, bb))
      if (seen.insert({c, component}).second) {
        pieces.emplace_back(c, std::move(component));
        chainable.push_back(chain);
      }
  };
  for (std::uint32_t c = 0; c < cylinder_count; ++c) add(c, blocks_of[c], true);
  for (const auto& [a, b] : bb.large_overlaps)
    for (const auto& [x, y] : {std::pair{a, b}, std::pair{b, a}}) {
      std::vector<std::uint32_t> only, shared;
      std::set_difference(blocks_of[x].begin(), blocks_of[x].end(), blocks_of[y].begin(), blocks_of[y].end(),
                          std::back_inserter(only));
      std::set_intersection(blocks_of[x].begin(), blocks_of[x].end(), blocks_of[y].begin(), blocks_of[y].end(),
                            std::back_inserter(shared));
      add(x, only, true);
      add(x, shared, true);
    }
  for (std::uint32_t c = 0; c < cylinder_count; ++c)
    for (std::uint32_t b : blocks_of[c]) add(c, {b}, false);
  return pieces;
}

template <class GeomTraits>
Vec3 end_point(const std::vector<Dense_section<GeomTraits>>& sections, bool last)
{
  return section_point(last ? sections.back() : sections.front());
}

template <class ConcurrencyTag, class Measure, class Cylinder, class Slicer>
class Candidate_builder
{
  using Geom_traits = typename Measure::Geom_traits;
  using Evaluation = typename Measure::Evaluation;
  using Sections = std::vector<Dense_section<Geom_traits>>;
  using Description = Candidate_description<Geom_traits, Evaluation>;

  struct Piece
  {
    std::uint32_t cylinder;
    std::vector<std::uint32_t> blocks;
    std::vector<std::uint32_t> joints;  // bordering joints, sorted
    Sections sections;
    std::vector<Vec3> profile_points;  // of its sections
    std::size_t description;
    bool chainable;
  };

  struct Chain
  {
    std::vector<std::size_t> pieces;
    std::vector<std::uint32_t> joints;
    Sections sections;  // oriented: the last piece's exit end last
    double cost;
    std::vector<Vec3> bridge_points;  // of the sections across its joints
  };

public:
  // `section_spacing` is the distance between the cylinders' sections, in the mesh's units.
  Candidate_builder(const Slicer& slicer, const Measure& measure, const std::vector<Cylinder>& cylinders,
                    const Building_blocks& bb,
                    const std::vector<Vec3>& joint_centroids, const std::vector<Joint_samples>& joint_samples,
                    double section_spacing, double normalization_length, const Candidate_parameters& parameters)
    : slicer_(slicer), measure_(measure), cylinders_(cylinders), bb_(bb), joint_centroids_(joint_centroids),
      joint_samples_(joint_samples), section_spacing_(section_spacing), normalization_length_(normalization_length),
      parameters_(parameters)
  {}

  Candidate_set<Geom_traits, Evaluation> build()
  {
    make_pieces();
    for (std::size_t p = 0; p < pieces_.size(); ++p) {
      const Piece& piece = pieces_[p];
      add_with_joints(piece.description, piece.blocks, {}, piece.joints);
    }
    make_chains();
    if (parameters_.joint_parts) add_joint_parts();
    for (std::uint32_t j = 0; j < bb_.joints.size(); ++j)
      if (bb_.joint_blocks[j].empty()) {
        Description d;
        d.joints = {j};
        d.cost = parameters_.unmeasured_cost;
        result_.descriptions.push_back(std::move(d));
        description_pieces_.emplace_back();
        add_candidate(result_.descriptions.size() - 1, {}, {j});
      }
    return std::move(result_);
  }

private:
  double cost_of(const Evaluation& e) const
  {
    return e.is_valid ? e.cylindricity : parameters_.unmeasured_cost;
  }

  void make_pieces()
  {
    std::vector<bool> chainable;
    const auto sets = piece_block_sets(cylinders_.size(), bb_, chainable);
    std::vector<std::vector<std::uint32_t>> joints_of_block(bb_.blocks.size());
    for (std::uint32_t j = 0; j < bb_.joints.size(); ++j)
      for (std::uint32_t b : bb_.joint_blocks[j]) joints_of_block[b].push_back(j);
    pieces_.resize(sets.size());
    std::vector<Evaluation> evaluations(sets.size());
    parallel_loop<ConcurrencyTag>(sets.size(), [&](std::size_t p) {
      Piece& piece = pieces_[p];
      piece.cylinder = sets[p].first;
      piece.blocks = sets[p].second;
      piece.chainable = chainable[p];
      piece.sections = sections_on(cylinders_[piece.cylinder].sections, [&](std::size_t f) {
        const int b = bb_.face_block[f];
        return b >= 0 && std::binary_search(piece.blocks.begin(), piece.blocks.end(), std::uint32_t(b));
      });
      evaluations[p] = measure_sections(measure_, piece.sections, normalization_length_);
      for (std::uint32_t b : piece.blocks)
        piece.joints.insert(piece.joints.end(), joints_of_block[b].begin(), joints_of_block[b].end());
      sort_unique(piece.joints);
      for (const auto& section : piece.sections)
        for (const auto& point : section.section.points) piece.profile_points.push_back(to_array(point));
    });
    for (std::size_t p = 0; p < sets.size(); ++p) {
      Description d;
      d.cylinders = {pieces_[p].cylinder};
      d.blocks = pieces_[p].blocks;
      d.cost = cost_of(evaluations[p]);
      d.evaluation = std::move(evaluations[p]);
      pieces_[p].description = result_.descriptions.size();
      result_.descriptions.push_back(std::move(d));
      description_pieces_.push_back({p});
    }
  }

  // The sections of joint `j` alone: cut along its longest principal axis a section
  // spacing apart, each clipped to the joint (see clip_to_faces), in order along the axis.
  Sections joint_sections(std::uint32_t j) const
  {
    const std::vector<std::size_t>& faces = bb_.joints[j].faces;
    const auto take = [&](const typename Slicer::Profile& profile, Dense_section<Geom_traits>& section) {
      return clip_to_faces(profile, [&](std::size_t f) { return std::binary_search(faces.begin(), faces.end(), f); },
                           section);
    };
    Sections sections;
    for (const Axis_sample& sample : resample_axis(joint_samples_[j].axis, section_spacing_, 3, 512)) {
      Dense_section<Geom_traits> section;
      if (cut_dense_section_taking<Slicer, Geom_traits>(slicer_, sample.point, sample.tangent, section, take))
        sections.push_back(std::move(section));
    }
    orient_along_axis(sections);
    return sections;
  }

  // What the measure charges the simplest cylinder with the profile of `section`: the
  // profile itself again, a section spacing along a straight axis.
  double simplest_cost(const Dense_section<Geom_traits>& section) const
  {
    using Vector_3 = typename Geom_traits::Vector_3;
    const Vec3 step = scale(normalized(to_array(section.section.axis_direction)), section_spacing_);
    Sections two{section, section};
    const Vector_3 shift(step[0], step[1], step[2]);
    for (auto& point : two[1].section.points) point = point + shift;
    two[1].section.axis_point = two[1].section.axis_point + shift;
    const Evaluation e = measure_sections(measure_, two, normalization_length_);
    return e.is_valid ? e.cylindricity : parameters_.unmeasured_cost;
  }

  // Each joint as a part of its own (paper section 7: the regions no cylinder describes,
  // as spheres, are parts of the decomposition): described by its own sections, and
  // priced as the simplest cylinder with their profile, plus (as its joint cost) its area
  // that they do not describe, as any candidate pays for a joint. The measure does not
  // price its shape, which no cylinder describes: a body that limbs leave, or a head on
  // it, would otherwise go to one of its limbs, at the cost of its area. A joint of a tenth
  // of the area, undescribed by its neighbours, costs them about as much as it costs alone.
  void add_joint_parts()
  {
    std::vector<Evaluation> evaluations(bb_.joints.size());
    std::vector<double> costs(bb_.joints.size(), 0.), undescribed(bb_.joints.size(), 0.);
    parallel_loop<ConcurrencyTag>(bb_.joints.size(), [&](std::size_t j) {
      if (joint_samples_[j].axis.size() < 2) return;
      const Sections sections = joint_sections(std::uint32_t(j));
      if (sections.size() < 2) return;
      evaluations[j] = measure_sections(measure_, sections, normalization_length_);
      if (!evaluations[j].is_valid) return;
      std::vector<Vec3> points;
      for (const auto& section : sections)
        for (const auto& point : section.section.points) points.push_back(to_array(point));
      costs[j] = simplest_cost(sections[sections.size() / 2]);
      undescribed[j] = undescribed_share(joint_samples_[j], {&points});
    });
    for (std::uint32_t j = 0; j < bb_.joints.size(); ++j) {
      if (!evaluations[j].is_valid) continue;
      Description d;
      d.joints = {j};
      d.cost = costs[j];
      d.evaluation = std::move(evaluations[j]);
      result_.descriptions.push_back(std::move(d));
      description_pieces_.emplace_back();
      joint_cost_of_.emplace(std::make_pair(result_.descriptions.size() - 1, j), undescribed[j]);
      add_candidate(result_.descriptions.size() - 1, {}, {j});
    }
  }

  // Writes into `section` the part of `profile` on the faces `keep` accepts, the parts
  // left out bridged by a chord; false when that is less than half of it.
  template <class Keep>
  bool clip_to_faces(const typename Slicer::Profile& profile, const Keep& keep,
                     Dense_section<Geom_traits>& section) const
  {
    auto& points = section.section.points;
    section.section.closed = profile.closed;
    double length = 0., kept_length = 0.;
    for (std::size_t i = 0; i < profile.number_of_segments(); ++i) {
      const std::size_t f = get(slicer_.face_index_map(), profile.faces[i]);
      const double segment_length =
          std::sqrt(CGAL::to_double(CGAL::squared_distance(profile.points[i], profile.segment_target(i))));
      length += segment_length;
      if (!keep(f)) continue;
      kept_length += segment_length;
      if (points.empty() || !(points.back() == profile.points[i])) points.push_back(profile.points[i]);
      points.push_back(profile.segment_target(i));
      section.faces.push_back(f);
    }
    if (points.size() > 1 && points.back() == points.front()) points.pop_back();
    sort_unique(section.faces);
    return points.size() >= 3 && kept_length >= 0.5 * length;
  }

  // The candidate of `description` with the blocks and bridged joints, and with each
  // allowed subset of the other joints it borders.
  void add_with_joints(std::size_t description, const std::vector<std::uint32_t>& blocks,
                       const std::vector<std::uint32_t>& bridged, const std::vector<std::uint32_t>& bordering)
  {
    std::vector<std::uint32_t> free;
    std::set_difference(bordering.begin(), bordering.end(), bridged.begin(), bridged.end(), std::back_inserter(free));
    std::vector<std::vector<std::uint32_t>> subsets;
    if (free.size() <= parameters_.joint_subsets) {
      for (std::size_t mask = 0; mask < (std::size_t(1) << free.size()); ++mask) {
        std::vector<std::uint32_t> subset;
        for (std::size_t k = 0; k < free.size(); ++k)
          if (mask & (std::size_t(1) << k)) subset.push_back(free[k]);
        subsets.push_back(std::move(subset));
      }
    } else {
      subsets.push_back({});
      for (std::uint32_t j : free) subsets.push_back({j});
      subsets.push_back(free);
    }
    for (auto& subset : subsets) {
      std::vector<std::uint32_t> joints = bridged;
      joints.insert(joints.end(), subset.begin(), subset.end());
      std::sort(joints.begin(), joints.end());
      add_candidate(description, blocks, joints);
    }
  }

  void add_candidate(std::size_t description, const std::vector<std::uint32_t>& blocks,
                     const std::vector<std::uint32_t>& joints)
  {
    Candidate candidate;
    for (std::uint32_t b : blocks) candidate.elements.push_back(b);
    for (std::uint32_t j : joints) candidate.elements.push_back(bb_.blocks.size() + j);
    std::sort(candidate.elements.begin(), candidate.elements.end());
    candidate.description = description;
    candidate.cost = result_.descriptions[description].cost;
    for (std::uint32_t j : joints) candidate.cost += joint_cost(description, j);
    // of two candidates over the same elements, the cheaper is the only one worth keeping
    const auto found = best_over_.find(candidate.elements);
    if (found != best_over_.end()) {
      if (!(candidate.cost < result_.candidates[found->second].cost)) return;
      result_.candidates[found->second] = std::move(candidate);
      return;
    }
    best_over_.emplace(candidate.elements, result_.candidates.size());
    result_.candidates.push_back(std::move(candidate));
  }

  // What taking joint `j` costs the candidates of `description`: its share of the area
  // that the description's profiles, a chain's sections across its joints included, do
  // not describe (see undescribed_share), all of it for a description the measure could
  // not describe. A joint part (no pieces) pays what add_joint_parts found, or nothing
  // for a joint that borders no block, which its description already prices.
  double joint_cost(std::size_t description, std::uint32_t j)
  {
    if (!parameters_.price_joints) return 0.;
    const auto key = std::make_pair(description, j);
    const auto found = joint_cost_of_.find(key);
    if (found != joint_cost_of_.end()) return found->second;
    if (description_pieces_[description].empty()) return 0.;
    std::vector<const std::vector<Vec3>*> profiles;
    if (result_.descriptions[description].evaluation.is_valid) {
      for (std::size_t p : description_pieces_[description]) profiles.push_back(&pieces_[p].profile_points);
      const auto bridge = bridge_points_.find(description);
      if (bridge != bridge_points_.end()) profiles.push_back(&bridge->second);
    }
    const double cost = undescribed_share(joint_samples_[j], profiles);
    joint_cost_of_.emplace(key, cost);
    return cost;
  }

  // `unmeasured_cost` times the share of the mesh's area, among the points of `samples`,
  // that the profile points `profiles` do not describe: each point counts for its weight,
  // scaled from 0 where the profiles pass within `described_distance` section spacings of
  // it to 1 from `undescribed_distance`.
  double undescribed_share(const Joint_samples& samples, const std::vector<const std::vector<Vec3>*>& profiles) const
  {
    const double span = parameters_.undescribed_distance - parameters_.described_distance;
    double share = 0.;
    for (std::size_t i = 0; i < samples.points.size(); ++i) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const std::vector<Vec3>* points : profiles)
        for (const Vec3& q : *points) {
          const Vec3 d = sub(samples.points[i], q);
          nearest = std::min(nearest, dot(d, d));
        }
      const double distance = std::sqrt(nearest) / section_spacing_;
      share += samples.weights[i] * std::clamp((distance - parameters_.described_distance) / span, 0., 1.);
    }
    return parameters_.unmeasured_cost * share;
  }

  // `sections` of a piece in the order that ends nearest to `toward` (or starts there).
  static Sections oriented(Sections sections, const Vec3& toward, bool end_there)
  {
    const bool last_nearer =
        norm(sub(end_point(sections, true), toward)) <= norm(sub(end_point(sections, false), toward));
    if (last_nearer != end_there) std::reverse(sections.begin(), sections.end());
    return sections;
  }

  std::vector<std::uint32_t> chain_blocks(const Chain& chain) const
  {
    std::vector<std::uint32_t> blocks;
    for (std::size_t p : chain.pieces) blocks.insert(blocks.end(), pieces_[p].blocks.begin(), pieces_[p].blocks.end());
    std::sort(blocks.begin(), blocks.end());
    return blocks;
  }

  // Whether face index `f` lies on the joint `joint` or on one of the blocks `own` (sorted).
  bool on_joint_or_own(std::size_t f, std::uint32_t joint, const std::vector<std::uint32_t>& own) const
  {
    const int block = bb_.face_block[f];
    if (block < 0) return std::binary_search(bb_.joints[joint].faces.begin(), bb_.joints[joint].faces.end(), f);
    return std::binary_search(own.begin(), own.end(), std::uint32_t(block));
  }

  // Writes into `section` the part of `profile` on the joint `joint` or on the blocks `own`,
  // the parts left out bridged by a chord; false when that is less than half of it.
  bool clip_to(const typename Slicer::Profile& profile, std::uint32_t joint, const std::vector<std::uint32_t>& own,
               Dense_section<Geom_traits>& section) const
  {
    return clip_to_faces(profile, [&](std::size_t f) { return on_joint_or_own(f, joint, own); }, section);
  }

  // The sections across the joint `joint` between `a` and `b`, cut along the Hermite curve
  // between them a section spacing apart, as merging cuts a gap, each keeping only the
  // part of its profile that lies on that joint or on the chain's own blocks `own` (the
  // parts left out bridged by a chord). A plane across a bar where a branch leaves it also
  // runs along the branch, whose blocks are another cylinder's: that length is not the
  // bar's profile; nor is the bump of a rod lying across a plate, another joint than the
  // one the plate's halves are chained through. The body a limb is chained through is a
  // joint, and its profile is the chain's. A section that keeps less than half its length
  // is mostly another cylinder's and is not measured (the bar's circle with chords where a
  // branch as wide as it leaves would read as a narrowing of the bar).
  Sections bridge_sections(const Dense_section<Geom_traits>& a, const Dense_section<Geom_traits>& b,
                           std::uint32_t joint, const std::vector<std::uint32_t>& own) const
  {
    const auto clipped = [&](const typename Slicer::Profile& profile, Dense_section<Geom_traits>& section) {
      return clip_to(profile, joint, own, section);
    };
    return gap_sections_cut_by(a, b, section_spacing_,
                               [&](const Vec3& p, const Vec3& t, Dense_section<Geom_traits>& section) {
                                 return cut_dense_section_taking<Slicer, Geom_traits>(slicer_, p, t, section, clipped,
                                                                                      a.section.wall);
                               });
  }

  // The chains that extend `chain` by one joint and one piece at its last end.
  std::vector<Chain> extensions(const Chain& chain) const
  {
    std::vector<Chain> grown;
    const Piece& last = pieces_[chain.pieces.back()];
    if (last.sections.size() < 2) return grown;
    const std::vector<std::uint32_t> blocks = chain_blocks(chain);
    const Vec3 exit = section_point(chain.sections.back());
    const Vec3 entry = end_point(last.sections, false) == exit ? end_point(last.sections, true)
                                                                : end_point(last.sections, false);
    for (std::uint32_t j : last.joints) {
      if (std::binary_search(chain.joints.begin(), chain.joints.end(), j)) continue;
      const Vec3& c = joint_centroids_[j];
      // a chain goes on through the far end of its last piece, never back
      if (chain.pieces.size() > 1 && !(norm(sub(exit, c)) < norm(sub(entry, c)))) continue;
      for (std::size_t q : pieces_by_joint_[j]) {
        const Piece& next = pieces_[q];
        if (!sorted_disjoint(next.blocks, blocks) || next.sections.size() < 2) continue;
        // a hollow part's two walls are two surfaces, which no axis runs along both of
        if (wall_of(next) != wall_of(last)) continue;
        Chain extended;
        extended.pieces = chain.pieces;
        extended.pieces.push_back(q);
        extended.joints = chain.joints;
        extended.bridge_points = chain.bridge_points;
        extended.joints.insert(std::lower_bound(extended.joints.begin(), extended.joints.end(), j), j);
        extended.sections = chain.pieces.size() > 1 ? chain.sections : oriented(chain.sections, c, true);
        const Sections tail = oriented(next.sections, c, false);
        if (parameters_.measure_joints) {
          const Sections bridge =
              bridge_sections(extended.sections.back(), tail.front(), j, sorted_union(blocks, next.blocks));
          extended.sections.insert(extended.sections.end(), bridge.begin(), bridge.end());
          for (const auto& section : bridge)
            for (const auto& point : section.section.points) extended.bridge_points.push_back(to_array(point));
        }
        extended.sections.insert(extended.sections.end(), tail.begin(), tail.end());
        orient_along_axis(extended.sections);
        grown.push_back(std::move(extended));
      }
    }
    return grown;
  }

  void make_chains()
  {
    pieces_by_joint_.assign(bb_.joints.size(), {});
    for (std::size_t p = 0; p < pieces_.size(); ++p)
      if (pieces_[p].chainable)
        for (std::uint32_t j : pieces_[p].joints) pieces_by_joint_[j].push_back(p);
    std::vector<Chain> frontier;
    for (std::size_t p = 0; p < pieces_.size(); ++p)
      if (pieces_[p].chainable && pieces_[p].sections.size() >= 2)
        frontier.push_back(Chain{{p}, {}, pieces_[p].sections, result_.descriptions[pieces_[p].description].cost, {}});
    std::set<std::vector<std::size_t>> seen;
    for (std::size_t length = 2; length <= parameters_.chain_length && !frontier.empty(); ++length) {
      std::vector<Chain> next;
      for (const Chain& chain : frontier)
        for (Chain& grown : extensions(chain)) {
          std::vector<std::size_t> key = grown.pieces;
          if (key.front() > key.back()) std::reverse(key.begin(), key.end());
          if (seen.insert(key).second) next.push_back(std::move(grown));
        }
      std::vector<Evaluation> evaluations(next.size());
      parallel_loop<ConcurrencyTag>(next.size(), [&](std::size_t k) {
        evaluations[k] = measure_sections(measure_, next[k].sections, normalization_length_);
      });
      frontier.clear();
      for (std::size_t k = 0; k < next.size(); ++k) {
        if (!evaluations[k].is_valid) continue;
        Chain& chain = next[k];
        const double apart = prefix_cost(chain) + result_.descriptions[pieces_[chain.pieces.back()].description].cost;
        chain.cost = evaluations[k].cylindricity;
        if (!(chain.cost < apart)) continue;
        add_chain(chain, std::move(evaluations[k]));
        frontier.push_back(std::move(chain));
      }
    }
  }

  // the cost of the chain without its last piece
  double prefix_cost(const Chain& chain) const
  {
    const std::vector<std::size_t> prefix(chain.pieces.begin(), chain.pieces.end() - 1);
    const auto found = chain_cost_.find(prefix);
    return found != chain_cost_.end() ? found->second : result_.descriptions[pieces_[prefix.front()].description].cost;
  }

  void add_chain(const Chain& chain, Evaluation evaluation)
  {
    chain_cost_[chain.pieces] = chain.cost;
    Description d;
    std::vector<std::uint32_t> bordering;
    for (std::size_t p : chain.pieces) {
      d.cylinders.push_back(pieces_[p].cylinder);
      bordering.insert(bordering.end(), pieces_[p].joints.begin(), pieces_[p].joints.end());
    }
    sort_unique(bordering);
    d.blocks = chain_blocks(chain);
    d.joints = chain.joints;
    d.cost = chain.cost;
    d.evaluation = std::move(evaluation);
    result_.descriptions.push_back(std::move(d));
    description_pieces_.push_back(chain.pieces);
    bridge_points_.emplace(result_.descriptions.size() - 1, chain.bridge_points);
    ++result_.chains;
    const auto& stored = result_.descriptions.back();
    add_with_joints(result_.descriptions.size() - 1, stored.blocks, stored.joints, bordering);
  }

  const Slicer& slicer_;
  const Measure& measure_;
  const std::vector<Cylinder>& cylinders_;
  const Building_blocks& bb_;
  const std::vector<Vec3>& joint_centroids_;
  const std::vector<Joint_samples>& joint_samples_;
  double section_spacing_;
  double normalization_length_;
  Candidate_parameters parameters_;
  std::vector<Piece> pieces_;
  std::vector<std::vector<std::size_t>> description_pieces_;  // the pieces of each description
  std::map<std::size_t, std::vector<Vec3>> bridge_points_;    // a chain's description -> its Chain::bridge_points
  std::map<std::pair<std::size_t, std::uint32_t>, double> joint_cost_of_;
  std::vector<std::vector<std::size_t>> pieces_by_joint_;
  std::map<std::vector<std::size_t>, double> chain_cost_;
  std::map<std::vector<std::size_t>, std::size_t> best_over_;
  Candidate_set<Geom_traits, Evaluation> result_;
};

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_7_CANDIDATES_CANDIDATES_H
