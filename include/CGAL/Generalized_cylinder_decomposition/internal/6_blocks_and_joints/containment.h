// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_6_BLOCKS_AND_JOINTS_CONTAINMENT_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_6_BLOCKS_AND_JOINTS_CONTAINMENT_H

// Paper section 4, "Candidate GCs for ECP", before the building blocks are made: the
// cylinders that would only cut others into fragments are dropped.
//
// - Of two cylinders that cross, the one the measure finds worse: their large overlap
//   falls apart into pieces (a cylinder across a wide body, whose overlap with the body's
//   own cylinder is two stripes on either side). The stripes would be blocks that no
//   cylinder has two sections on, and the body would be lost to the joints.
// - Then a cylinder whose cover lies mostly inside a larger one (the threshold is
//   `containment`).

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/mesh_faces.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/6_blocks_and_joints/regions.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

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

// The indices of the cylinders, in the order `before` says.
template <class Before>
std::vector<std::size_t> ordered_indices(std::size_t count, const Before& before)
{
  std::vector<std::size_t> order(count);
  for (std::size_t c = 0; c < count; ++c) order[c] = c;
  std::sort(order.begin(), order.end(), before);
  return order;
}

// Decides the cylinders in `order`: each is dropped when `drops(c, d, shared area)` holds
// for a cylinder d decided before it and kept, so that a dropped cylinder drops no other.
template <class Cylinder, class Drops>
void drop_in_order(const std::vector<std::size_t>& order, const std::vector<Cylinder>& cylinders,
                   const std::vector<std::vector<std::uint32_t>>& covering, const std::vector<double>& area,
                   const Drops& drops, std::vector<bool>& dropped)
{
  std::vector<std::size_t> rank(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = i;
  for (std::size_t c : order) {
    if (dropped[c]) continue;
    for (const auto& [d, a] : shared_areas(cylinders[c].faces, covering, area))
      if (d != c && !dropped[d] && rank[d] < rank[c] && drops(c, std::size_t(d), a)) {
        dropped[c] = true;
        break;
      }
  }
}

// Drops the cylinders that cross another one and describe their faces worse (a higher
// `cylindricity`), then those that lie mostly inside a larger one; keeps the order of the
// others. Crossings go by the measure, not by size: where fins cut a body's own cylinder
// in two, a cylinder across the whole body is the larger, and it is the one to drop.
// Only a kept cylinder drops another: a cylinder is not lost to one that is itself
// dropped (a fin's own cylinder inside a cylinder of the fin with a stripe of the body,
// which the body's cylinder drops, would leave the fin with none).
template <class Cylinder>
std::vector<Cylinder> drop_contained_or_crossing(std::vector<Cylinder> cylinders, const std::vector<double>& cylindricity,
                                                 const std::vector<std::vector<std::size_t>>& neighbours,
                                                 const std::vector<double>& area,
                                                 const Building_block_parameters& parameters)
{
  const auto covering = face_incidence(cylinders, neighbours.size());
  std::vector<double> own;
  for (const Cylinder& c : cylinders) own.push_back(faces_area(c.faces, area));
  const auto larger = [&](std::size_t a, std::size_t b) { return own[a] > own[b] || (own[a] == own[b] && a < b); };
  const auto better = [&](std::size_t a, std::size_t b) {
    return cylindricity[a] < cylindricity[b] || (cylindricity[a] == cylindricity[b] && larger(a, b));
  };
  std::vector<bool> dropped(cylinders.size(), false);
  drop_in_order(ordered_indices(cylinders.size(), better), cylinders, covering, area,
                [&](std::size_t c, std::size_t d, double shared) {
                  return shared >= parameters.crossing_overlap * std::min(own[c], own[d]) &&
                         crosses(cylinders[c], cylinders[d], neighbours, area, parameters.small_overlap);
                },
                dropped);
  drop_in_order(ordered_indices(cylinders.size(), larger), cylinders, covering, area,
                [&](std::size_t c, std::size_t, double shared) { return shared >= parameters.containment * own[c]; },
                dropped);
  std::vector<Cylinder> kept;
  for (std::size_t c = 0; c < cylinders.size(); ++c)
    if (!dropped[c]) kept.push_back(std::move(cylinders[c]));
  return kept;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_6_BLOCKS_AND_JOINTS_CONTAINMENT_H
