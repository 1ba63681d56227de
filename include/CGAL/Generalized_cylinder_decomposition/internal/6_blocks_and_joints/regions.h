// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_6_BLOCKS_AND_JOINTS_REGIONS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_6_BLOCKS_AND_JOINTS_REGIONS_H

// Connected regions of faces, the unit of the blocks, the joints and the overlaps the
// stage looks at; and the stage's parameters.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Building_block_parameters
{
  double containment = 0.8;
  double small_overlap = 0.2;
  /// a cylinder that crosses a larger one is dropped when at least this share of its area
  /// overlaps it (a transverse cylinder of a body lies mostly on the body; a handle meets
  /// the cup's outer wall at its two ends only)
  double crossing_overlap = 0.4;
  /// a cylinder is cut lengthwise through a part when its profiles reach farther than
  /// this times its half axis length and than their own nearest point (a plane through a
  /// tube's length rather than across it); see `cut_lengthwise()`
  double lengthwise_reach = 3.;
  double minimum_block_area = 0.001;  // as a fraction of the area of the shape
  /// a joint that borders one cylinder joins its block when its area is at most this
  /// times the area of the blocks it borders (a cap); a larger one stays a joint
  double largest_cap = 1.;
};

struct Region
{
  std::vector<std::size_t> faces;
  double area = 0.;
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

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_6_BLOCKS_AND_JOINTS_REGIONS_H
