// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_BUILDING_BLOCKS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_BUILDING_BLOCKS_H

// Building blocks and joints (paper section 4, after the merging).
//
// - A cylinder whose cover lies mostly inside a larger one would only cut the larger one
//   into fragments; it is dropped (the threshold is `containment`). So is a cylinder that
//   crosses a larger one: their large overlap falls apart into pieces (a cylinder across
//   a wide body, whose overlap with the body's own cylinder is two stripes on either side);
//   the stripes would be blocks that no cylinder has two sections on, and the body would
//   be lost to the joints.
// - Two cylinders that overlap on a small area (less than `small_overlap` of the smaller)
//   are both retracted from it; larger overlaps are kept, and the candidates split them.
// - The faces covered by the same set of cylinders, taken as connected regions, are the
//   blocks. Blocks smaller than `minimum_block_area` of the shape, and blocks on which no
//   cylinder has two sections (no cylinder describes them), are not kept.
// - The faces no block holds, taken as connected regions, are the joints. A joint that
//   borders one cylinder only (the cap at the end of a limb) joins the block of that
//   cylinder it shares the longest boundary with; a joint that borders none (a sphere)
//   is left to become a part of its own.

#include <CGAL/Generalized_cylinder_decomposition/internal/measured_cylinder.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <map>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Building_block_parameters
{
  double containment = 0.8;
  double small_overlap = 0.2;
  double minimum_block_area = 0.001;  // as a fraction of the area of the shape
};

struct Region
{
  std::vector<std::size_t> faces;
  double area = 0.;
};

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

// Connected regions of the faces for which `key` is not -1, of equal key.
inline std::vector<Region> connected_regions(const std::vector<int>& key,
                                             const std::vector<std::vector<std::size_t>>& neighbours,
                                             const std::vector<double>& area, std::vector<int>& region_of)
{
  std::vector<Region> regions;
  region_of.assign(key.size(), -1);
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < key.size(); ++seed) {
    if (key[seed] < 0 || region_of[seed] >= 0) continue;
    Region region;
    region_of[seed] = int(regions.size());
    stack.push_back(seed);
    while (!stack.empty()) {
      const std::size_t f = stack.back();
      stack.pop_back();
      region.faces.push_back(f);
      region.area += area[f];
      for (std::size_t g : neighbours[f])
        if (region_of[g] < 0 && key[g] == key[seed]) {
          region_of[g] = int(regions.size());
          stack.push_back(g);
        }
    }
    std::sort(region.faces.begin(), region.faces.end());
    regions.push_back(std::move(region));
  }
  return regions;
}

// Whether the faces `shared` (sorted) fall apart into several sizeable connected pieces:
// the second largest holds at least `share` of their area.
inline bool falls_apart(const std::vector<std::size_t>& shared, const std::vector<std::vector<std::size_t>>& neighbours,
                        const std::vector<double>& area, double share)
{
  std::vector<int> key(neighbours.size(), -1);
  for (std::size_t f : shared) key[f] = 0;
  std::vector<int> region_of;
  std::vector<Region> pieces = connected_regions(key, neighbours, area, region_of);
  if (pieces.size() < 2) return false;
  std::vector<double> areas;
  double total = 0.;
  for (const Region& piece : pieces) {
    areas.push_back(piece.area);
    total += piece.area;
  }
  std::sort(areas.begin(), areas.end(), std::greater<double>());
  return areas[1] >= share * total;
}

// Whether `small` crosses `large`: they overlap much, and the overlap falls apart into
// pieces, as where the axis of one goes across the other's and each would cut the other
// into stripes, none of which either describes.
template <class Cylinder>
bool crosses(const Cylinder& small, const Cylinder& large, const std::vector<std::vector<std::size_t>>& neighbours,
             const std::vector<double>& area, double small_overlap)
{
  std::vector<std::size_t> both;
  std::set_intersection(small.faces.begin(), small.faces.end(), large.faces.begin(), large.faces.end(),
                        std::back_inserter(both));
  return falls_apart(both, neighbours, area, small_overlap);
}

// Drops the cylinders that lie mostly inside a larger one, and those that cross a larger
// one; keeps the order of the others.
template <class Cylinder>
std::vector<Cylinder> drop_contained_or_crossing(std::vector<Cylinder> cylinders,
                                                 const std::vector<std::vector<std::size_t>>& neighbours,
                                                 const std::vector<double>& area,
                                                 const Building_block_parameters& parameters)
{
  const auto covering = face_incidence(cylinders, neighbours.size());
  std::vector<double> own(cylinders.size());
  for (std::size_t c = 0; c < cylinders.size(); ++c) own[c] = faces_area(cylinders[c].faces, area);
  const auto larger = [&](std::size_t a, std::size_t b) { return own[a] > own[b] || (own[a] == own[b] && a < b); };
  std::vector<bool> dropped(cylinders.size(), false);
  for (std::size_t c = 0; c < cylinders.size(); ++c) {
    for (const auto& [d, a] : shared_areas(cylinders[c].faces, covering, area)) {
      if (d == c || dropped[c] || !larger(d, c)) continue;
      dropped[c] = a >= parameters.containment * own[c] ||
                   (a >= parameters.small_overlap * own[c] &&
                    crosses(cylinders[c], cylinders[d], neighbours, area, parameters.small_overlap));
    }
  }
  std::vector<Cylinder> kept;
  for (std::size_t c = 0; c < cylinders.size(); ++c)
    if (!dropped[c]) kept.push_back(std::move(cylinders[c]));
  return kept;
}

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

template <class Cylinder>
Building_blocks building_blocks(const std::vector<Cylinder>& cylinders, const std::vector<std::vector<std::size_t>>& neighbours,
                                const std::vector<double>& area, const Building_block_parameters& parameters)
{
  const std::size_t face_count = neighbours.size();
  double total_area = 0.;
  for (double a : area) total_area += a;

  // overlaps of pairs, by area
  std::vector<std::vector<std::uint32_t>> covering = face_incidence(cylinders, face_count);
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> overlap;
  for (std::size_t f = 0; f < face_count; ++f)
    for (std::size_t i = 0; i < covering[f].size(); ++i)
      for (std::size_t j = i + 1; j < covering[f].size(); ++j) overlap[{covering[f][i], covering[f][j]}] += area[f];

  Building_blocks result;
  std::vector<double> own(cylinders.size());
  for (std::size_t c = 0; c < cylinders.size(); ++c) own[c] = faces_area(cylinders[c].faces, area);
  std::vector<std::vector<std::uint32_t>> retract_from(face_count);
  for (const auto& [pair, a] : overlap) {
    if (a < parameters.small_overlap * std::min(own[pair.first], own[pair.second])) {
      for (std::size_t f : cylinders[pair.first].faces)
        if (std::binary_search(covering[f].begin(), covering[f].end(), pair.second)) {
          retract_from[f].push_back(pair.first);
          retract_from[f].push_back(pair.second);
        }
    } else {
      result.large_overlaps.push_back(pair);
    }
  }
  for (std::size_t f = 0; f < face_count; ++f) {
    if (retract_from[f].empty()) continue;
    std::sort(retract_from[f].begin(), retract_from[f].end());
    std::vector<std::uint32_t> kept;
    std::set_difference(covering[f].begin(), covering[f].end(), retract_from[f].begin(), retract_from[f].end(),
                        std::back_inserter(kept));
    covering[f] = std::move(kept);
  }

  // blocks: connected regions of equal signature
  std::map<std::vector<std::uint32_t>, int> signature_id;
  std::vector<std::vector<std::uint32_t>> signatures;
  std::vector<int> key(face_count, -1);
  for (std::size_t f = 0; f < face_count; ++f) {
    if (covering[f].empty()) continue;
    const auto found = signature_id.emplace(covering[f], int(signatures.size()));
    if (found.second) signatures.push_back(covering[f]);
    key[f] = found.first->second;
  }
  std::vector<int> region_of;
  std::vector<Region> regions = connected_regions(key, neighbours, area, region_of);
  result.face_block.assign(face_count, -1);
  const std::vector<bool> described = described_regions(cylinders, regions, region_of);
  for (std::size_t r = 0; r < regions.size(); ++r) {
    if (regions[r].area < parameters.minimum_block_area * total_area || !described[r]) continue;
    for (std::size_t f : regions[r].faces) result.face_block[f] = int(result.blocks.size());
    result.block_cylinders.push_back(signatures[std::size_t(key[regions[r].faces.front()])]);
    result.blocks.push_back(std::move(regions[r]));
  }

  // joints, and the caps that join the one cylinder they border
  std::vector<int> uncovered(face_count, -1);
  for (std::size_t f = 0; f < face_count; ++f)
    if (result.face_block[f] < 0) uncovered[f] = 0;
  std::vector<int> joint_of;
  std::vector<Region> joints = connected_regions(uncovered, neighbours, area, joint_of);
  for (Region& joint : joints) {
    std::map<std::uint32_t, std::size_t> border;  // block -> shared edges
    for (std::size_t f : joint.faces)
      for (std::size_t g : neighbours[f])
        if (result.face_block[g] >= 0) ++border[std::uint32_t(result.face_block[g])];
    std::vector<std::uint32_t> bordering_cylinders;
    for (const auto& [b, edges] : border)
      bordering_cylinders.insert(bordering_cylinders.end(), result.block_cylinders[b].begin(),
                                 result.block_cylinders[b].end());
    std::sort(bordering_cylinders.begin(), bordering_cylinders.end());
    bordering_cylinders.erase(std::unique(bordering_cylinders.begin(), bordering_cylinders.end()),
                              bordering_cylinders.end());
    if (bordering_cylinders.size() == 1) {
      std::uint32_t best = border.begin()->first;
      for (const auto& [b, edges] : border)
        if (edges > border[best]) best = b;
      Region& block = result.blocks[best];
      for (std::size_t f : joint.faces) result.face_block[f] = int(best);
      block.faces.insert(block.faces.end(), joint.faces.begin(), joint.faces.end());
      std::sort(block.faces.begin(), block.faces.end());
      block.area += joint.area;
      continue;
    }
    std::vector<std::uint32_t> bordering_blocks;
    for (const auto& [b, edges] : border) bordering_blocks.push_back(b);
    result.joint_blocks.push_back(std::move(bordering_blocks));
    result.joints.push_back(std::move(joint));
  }
  result.block_neighbours.assign(result.blocks.size(), {});
  for (std::size_t f = 0; f < face_count; ++f) {
    if (result.face_block[f] < 0) continue;
    for (std::size_t g : neighbours[f])
      if (result.face_block[g] >= 0 && result.face_block[g] != result.face_block[f])
        result.block_neighbours[std::size_t(result.face_block[f])].push_back(std::uint32_t(result.face_block[g]));
  }
  for (auto& list : result.block_neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return result;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_BUILDING_BLOCKS_H
