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
// - Before both, a cylinder cut lengthwise through a part that a smaller cylinder along
//   the part crosses: the larger of two crossing cylinders is not the better one when its
//   planes run along the part (fins that cut a body's own cylinder in two leave a cylinder
//   across the whole body the larger).

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/mesh_faces.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/5_merging/Measured_cylinder.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/6_blocks_and_joints/regions.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <iterator>
#include <limits>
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

inline double median_of(std::vector<double> values)
{
  if (values.empty()) return 0.;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// Whether `cylinder` is cut lengthwise through a part: its profiles reach farther from
// their axis points than `reach` times half its axis length, and than `reach` times their
// own nearest point. Planes through a tube's length give long thin loops, swept across the
// tube's thickness. A drum's profiles are round, and a plate cut along its length has
// profiles that reach half its width; medians, so that the caps' sections count for little.
template <class Cylinder>
bool cut_lengthwise(const Cylinder& cylinder, double reach)
{
  const auto& sections = cylinder.sections;
  double axis_length = 0.;
  for (std::size_t k = 1; k < sections.size(); ++k)
    axis_length += norm(sub(section_point(sections[k]), section_point(sections[k - 1])));
  std::vector<double> farthest, nearest;
  for (const auto& s : sections) {
    if (s.section.points.empty()) continue;
    double far = 0., near = std::numeric_limits<double>::infinity();
    for (const auto& p : s.section.points) {
      const double r = norm(sub(to_array(p), section_point(s)));
      far = (std::max)(far, r);
      near = (std::min)(near, r);
    }
    farthest.push_back(far);
    nearest.push_back(near);
  }
  const double profile_reach = median_of(farthest);
  return profile_reach > reach * 0.5 * axis_length && profile_reach > reach * median_of(nearest);
}

// Marks dropped the cylinders cut lengthwise that a smaller cylinder, not cut lengthwise,
// crosses: of the two, the one along the part is kept though it is the smaller. This comes
// before the other passes, so the smaller one may still be dropped by them.
template <class Cylinder, class Covering, class Larger>
void drop_lengthwise_crossed(const std::vector<Cylinder>& cylinders, const Covering& covering,
                             const std::vector<std::vector<std::size_t>>& neighbours, const std::vector<double>& area,
                             const std::vector<double>& own, const Larger& larger,
                             const Building_block_parameters& parameters, std::vector<bool>& dropped)
{
  std::vector<bool> lengthwise(cylinders.size());
  for (std::size_t c = 0; c < cylinders.size(); ++c)
    lengthwise[c] = cut_lengthwise(cylinders[c], parameters.lengthwise_reach);
  for (std::size_t c = 0; c < cylinders.size(); ++c) {
    if (lengthwise[c]) continue;
    for (const auto& [d, a] : shared_areas(cylinders[c].faces, covering, area))
      if (d != c && lengthwise[d] && !dropped[d] && larger(d, c) && a >= parameters.crossing_overlap * own[c] &&
          crosses(cylinders[c], cylinders[d], neighbours, area, parameters.small_overlap))
        dropped[d] = true;
  }
}

// Drops the cylinders cut lengthwise that a cylinder along the part crosses, then those
// that lie mostly inside a larger one, and those that cross a larger one; keeps the order
// of the others. In the second pass only a kept cylinder drops another: the largest are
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
  drop_lengthwise_crossed(cylinders, covering, neighbours, area, own, larger, parameters, dropped);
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
