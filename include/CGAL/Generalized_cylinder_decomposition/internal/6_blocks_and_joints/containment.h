// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_6_BLOCKS_AND_JOINTS_CONTAINMENT_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_6_BLOCKS_AND_JOINTS_CONTAINMENT_H

// Paper section 4, "Candidate GCs for ECP", before the building blocks are made: the
// cylinders that would only cut others into fragments are dropped.
//
// - A cylinder whose cover lies mostly inside a larger one (the threshold is
//   `containment`).
// - A cylinder that crosses a larger one: their large overlap falls apart into pieces (a
//   cylinder across a wide body, whose overlap with the body's own cylinder is two stripes
//   on either side). The stripes would be blocks that no cylinder has two sections on,
//   and the body would be lost to the joints.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/mesh_faces.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/6_blocks_and_joints/regions.h>

#include <algorithm>
#include <cstddef>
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

// Drops the cylinders that lie mostly inside a larger one, and those that cross a larger
// one; keeps the order of the others. Only a kept cylinder drops another: the largest are
// decided first, so that a cylinder is not lost to a larger one that is itself dropped
// (a fin's own cylinder inside a cylinder of the fin with a stripe of the body, which
// the body's cylinder drops, would leave the fin with none).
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
  std::vector<std::size_t> largest_first(cylinders.size());
  for (std::size_t c = 0; c < cylinders.size(); ++c) largest_first[c] = c;
  std::sort(largest_first.begin(), largest_first.end(), larger);
  std::vector<bool> dropped(cylinders.size(), false);
  for (std::size_t c : largest_first) {
    for (const auto& [d, a] : shared_areas(cylinders[c].faces, covering, area)) {
      if (d == c || dropped[c] || dropped[d] || !larger(d, c)) continue;
      dropped[c] = a >= parameters.containment * own[c] ||
                   (a >= parameters.crossing_overlap * own[c] &&
                    crosses(cylinders[c], cylinders[d], neighbours, area, parameters.small_overlap));
    }
  }
  std::vector<Cylinder> kept;
  for (std::size_t c = 0; c < cylinders.size(); ++c)
    if (!dropped[c]) kept.push_back(std::move(cylinders[c]));
  return kept;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_6_BLOCKS_AND_JOINTS_CONTAINMENT_H
