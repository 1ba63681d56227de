// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_6_BLOCKS_AND_JOINTS_BUILDING_BLOCKS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_6_BLOCKS_AND_JOINTS_BUILDING_BLOCKS_H

// Paper section 4, "Candidate GCs for ECP": the building blocks and the joints of the
// non-local cylinders left by containment.h.
//
// - Two cylinders that overlap on a small area (less than `small_overlap` of the smaller)
//   are both retracted from it; larger overlaps are kept, and the candidates split them.
// - The faces covered by the same set of cylinders, taken as connected regions, are the
//   blocks. Blocks smaller than `minimum_block_area` of the shape, and blocks on which no
//   cylinder has two sections (no cylinder describes them), are not kept.
// - The faces no block holds, taken as connected regions, are the joints. A joint that
//   borders one cylinder only and is no larger than the blocks it borders (the cap at the
//   end of a limb) joins the block of that cylinder it shares the longest boundary with.
//   A larger one (a vase's body beside its spout's cylinder) is no cap: absorbed, it
//   would be a part no cylinder describes, at no cost; it stays a joint, which a
//   candidate pays for or which is a part of its own, as is a joint that borders none.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/mesh_faces.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/sorted_sets.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/6_blocks_and_joints/regions.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <map>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Building_blocks
{
  std::vector<Region> blocks;
  std::vector<std::vector<std::uint32_t>> block_cylinders;  // the cylinders that cover each block, sorted
  std::vector<std::vector<std::uint32_t>> block_neighbours;  // blocks sharing an edge, sorted
  std::vector<Region> joints;
  std::vector<std::vector<std::uint32_t>> joint_blocks;  // blocks bordering each joint, sorted
  std::vector<std::pair<std::uint32_t, std::uint32_t>> large_overlaps;  // pairs of cylinders
  std::vector<int> face_block;  // -1 when in a joint
};

// Whether each region has at least two sections of some cylinder lying mostly on it: a
// region no cylinder has a profile on is not described by any, and is left to the joints.
template <class Cylinder>
std::vector<bool> described_regions(const std::vector<Cylinder>& cylinders, const std::vector<Region>& regions,
                                    const std::vector<int>& region_of)
{
  std::vector<std::size_t> sections_on(regions.size(), 0);
  std::map<int, std::size_t> count;
  for (const Cylinder& c : cylinders)
    for (const auto& s : c.sections) {
      count.clear();
      for (std::size_t f : s.faces) ++count[region_of[f]];
      for (const auto& [r, n] : count)
        if (r >= 0 && 2 * n > s.faces.size()) ++sections_on[std::size_t(r)];
    }
  std::vector<bool> described(regions.size());
  for (std::size_t r = 0; r < regions.size(); ++r) described[r] = sections_on[r] >= 2;
  return described;
}

// The area each pair of cylinders (first < second) shares, over the pairs that share any.
inline std::map<std::pair<std::uint32_t, std::uint32_t>, double>
pairwise_overlaps(const std::vector<std::vector<std::uint32_t>>& covering, const std::vector<double>& area)
{
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> overlap;
  for (std::size_t f = 0; f < covering.size(); ++f)
    for (std::size_t i = 0; i < covering[f].size(); ++i)
      for (std::size_t j = i + 1; j < covering[f].size(); ++j) overlap[{covering[f][i], covering[f][j]}] += area[f];
  return overlap;
}

// Takes both cylinders of each small overlap off its faces in `covering`; returns the
// pairs whose overlap is large.
template <class Cylinder>
std::vector<std::pair<std::uint32_t, std::uint32_t>>
retract_small_overlaps(const std::vector<Cylinder>& cylinders, std::vector<std::vector<std::uint32_t>>& covering,
                       const std::vector<double>& area, const Building_block_parameters& parameters)
{
  std::vector<double> own(cylinders.size());
  for (std::size_t c = 0; c < cylinders.size(); ++c) own[c] = faces_area(cylinders[c].faces, area);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> large;
  std::vector<std::vector<std::uint32_t>> retract_from(covering.size());
  for (const auto& [pair, a] : pairwise_overlaps(covering, area)) {
    if (!(a < parameters.small_overlap * std::min(own[pair.first], own[pair.second]))) {
      large.push_back(pair);
      continue;
    }
    for (std::size_t f : cylinders[pair.first].faces)
      if (std::binary_search(covering[f].begin(), covering[f].end(), pair.second)) {
        retract_from[f].push_back(pair.first);
        retract_from[f].push_back(pair.second);
      }
  }
  for (std::size_t f = 0; f < covering.size(); ++f) {
    if (retract_from[f].empty()) continue;
    std::sort(retract_from[f].begin(), retract_from[f].end());
    std::vector<std::uint32_t> kept;
    std::set_difference(covering[f].begin(), covering[f].end(), retract_from[f].begin(), retract_from[f].end(),
                        std::back_inserter(kept));
    covering[f] = std::move(kept);
  }
  return large;
}

// The blocks: connected regions of the faces covered by the same cylinders, those large
// enough and described by some cylinder.
template <class Cylinder>
void add_blocks(const std::vector<Cylinder>& cylinders, const std::vector<std::vector<std::uint32_t>>& covering,
                const std::vector<std::vector<std::size_t>>& neighbours, const std::vector<double>& area,
                double minimum_area, Building_blocks& result)
{
  std::map<std::vector<std::uint32_t>, int> signature_id;
  std::vector<std::vector<std::uint32_t>> signatures;
  std::vector<int> key(covering.size(), -1);
  for (std::size_t f = 0; f < covering.size(); ++f) {
    if (covering[f].empty()) continue;
    const auto found = signature_id.emplace(covering[f], int(signatures.size()));
    if (found.second) signatures.push_back(covering[f]);
    key[f] = found.first->second;
  }
  std::vector<int> region_of;
  std::vector<Region> regions = connected_regions(key, neighbours, area, region_of);
  result.face_block.assign(covering.size(), -1);
  const std::vector<bool> described = described_regions(cylinders, regions, region_of);
  for (std::size_t r = 0; r < regions.size(); ++r) {
    if (regions[r].area < minimum_area || !described[r]) continue;
    for (std::size_t f : regions[r].faces) result.face_block[f] = int(result.blocks.size());
    result.block_cylinders.push_back(signatures[std::size_t(key[regions[r].faces.front()])]);
    result.blocks.push_back(std::move(regions[r]));
  }
}

// Adds `joint` to the block it shares the most edges with, of those in `border`.
inline void absorb_cap(Region& joint, const std::map<std::uint32_t, std::size_t>& border, Building_blocks& result)
{
  std::uint32_t best = border.begin()->first;
  for (const auto& [b, edges] : border)
    if (edges > border.at(best)) best = b;
  Region& block = result.blocks[best];
  for (std::size_t f : joint.faces) result.face_block[f] = int(best);
  block.faces.insert(block.faces.end(), joint.faces.begin(), joint.faces.end());
  std::sort(block.faces.begin(), block.faces.end());
  block.area += joint.area;
}

// The joints: connected regions of the faces in no block; a joint that borders a single
// cylinder and is at most `largest_cap` times the area of the blocks it borders is a
// cap, and joins its block.
inline void add_joints(const std::vector<std::vector<std::size_t>>& neighbours, const std::vector<double>& area,
                       double largest_cap, Building_blocks& result)
{
  std::vector<int> uncovered(neighbours.size(), -1);
  for (std::size_t f = 0; f < neighbours.size(); ++f)
    if (result.face_block[f] < 0) uncovered[f] = 0;
  std::vector<int> joint_of;
  for (Region& joint : connected_regions(uncovered, neighbours, area, joint_of)) {
    std::map<std::uint32_t, std::size_t> border;  // block -> shared edges
    for (std::size_t f : joint.faces)
      for (std::size_t g : neighbours[f])
        if (result.face_block[g] >= 0) ++border[std::uint32_t(result.face_block[g])];
    std::vector<std::uint32_t> bordering_cylinders;
    for (const auto& [b, edges] : border)
      bordering_cylinders.insert(bordering_cylinders.end(), result.block_cylinders[b].begin(),
                                 result.block_cylinders[b].end());
    sort_unique(bordering_cylinders);
    double bordered_area = 0.;
    for (const auto& [b, edges] : border) bordered_area += result.blocks[b].area;
    if (bordering_cylinders.size() == 1 && joint.area <= largest_cap * bordered_area) {
      absorb_cap(joint, border, result);
      continue;
    }
    std::vector<std::uint32_t> bordering_blocks;
    for (const auto& [b, edges] : border) bordering_blocks.push_back(b);
    result.joint_blocks.push_back(std::move(bordering_blocks));
    result.joints.push_back(std::move(joint));
  }
}

inline void add_block_adjacency(const std::vector<std::vector<std::size_t>>& neighbours, Building_blocks& result)
{
  result.block_neighbours.assign(result.blocks.size(), {});
  for (std::size_t f = 0; f < neighbours.size(); ++f) {
    if (result.face_block[f] < 0) continue;
    for (std::size_t g : neighbours[f])
      if (result.face_block[g] >= 0 && result.face_block[g] != result.face_block[f])
        result.block_neighbours[std::size_t(result.face_block[f])].push_back(std::uint32_t(result.face_block[g]));
  }
  for (auto& list : result.block_neighbours) sort_unique(list);
}

template <class Cylinder>
Building_blocks building_blocks(const std::vector<Cylinder>& cylinders, const std::vector<std::vector<std::size_t>>& neighbours,
                                const std::vector<double>& area, const Building_block_parameters& parameters)
{
  double total_area = 0.;
  for (double a : area) total_area += a;
  std::vector<std::vector<std::uint32_t>> covering = face_incidence(cylinders, neighbours.size());
  Building_blocks result;
  result.large_overlaps = retract_small_overlaps(cylinders, covering, area, parameters);
  add_blocks(cylinders, covering, neighbours, area, parameters.minimum_block_area * total_area, result);
  add_joints(neighbours, area, parameters.largest_cap, result);
  add_block_adjacency(neighbours, result);
  return result;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_6_BLOCKS_AND_JOINTS_BUILDING_BLOCKS_H
