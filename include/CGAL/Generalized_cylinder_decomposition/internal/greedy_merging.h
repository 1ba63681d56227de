// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_GREEDY_MERGING_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_GREEDY_MERGING_H

// The baseline of the paper's Figures 7 and 19: purely local growing. The local cylinder
// of lowest cylindricity not used yet is the seed; it takes, one at a time, the cheapest
// unused local cylinder it overlaps or touches that passes criterion (5), until none
// does; then the next seed. Each face goes to the first grown cylinder that covers it.
// Its objective, the sum of the cylindricities of the grown cylinders that got faces, is
// what the exact cover is compared with on the same local cylinders.

#include <CGAL/Generalized_cylinder_decomposition/internal/non_local_cylinders.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Greedy_decomposition
{
  std::vector<std::size_t> face_part;  // the part of each face; -1 for faces no cylinder covers
  std::vector<double> part_cylindricity;
  double objective = 0.;
};

template <class Slicer, class Measure, class Cylinder>
Greedy_decomposition greedy_merging(const Slicer& slicer, const Measure& measure, const std::vector<Cylinder>& local,
                                    const std::vector<std::vector<std::size_t>>& neighbours, double spacing,
                                    double normalization_length)
{
  const auto covering = face_incidence(local, neighbours.size());
  std::vector<std::size_t> order(local.size());
  std::iota(order.begin(), order.end(), 0);
  const auto cheaper = [&](std::size_t a, std::size_t b) {
    return local[a].cylindricity() < local[b].cylindricity() ||
           (local[a].cylindricity() == local[b].cylindricity() && a < b);
  };
  std::stable_sort(order.begin(), order.end(), cheaper);
  std::vector<bool> used(local.size(), false);
  std::vector<Cylinder> grown;
  for (std::size_t seed : order) {
    if (used[seed]) continue;
    used[seed] = true;
    Cylinder current = local[seed];
    std::vector<bool> rejected(local.size(), false);
    for (;;) {
      std::vector<std::size_t> touching;
      for (std::size_t f : current.faces) {
        for (std::uint32_t c : covering[f]) touching.push_back(c);
        for (std::size_t g : neighbours[f])
          for (std::uint32_t c : covering[g]) touching.push_back(c);
      }
      std::sort(touching.begin(), touching.end());
      touching.erase(std::unique(touching.begin(), touching.end()), touching.end());
      touching.erase(std::remove_if(touching.begin(), touching.end(),
                                    [&](std::size_t c) { return used[c] || rejected[c]; }),
                     touching.end());
      std::stable_sort(touching.begin(), touching.end(), cheaper);
      bool merged_one = false;
      for (std::size_t c : touching) {
        Cylinder merged = merged_cylinder(slicer, measure, current, local[c], spacing, normalization_length);
        if (merged.cylindricity() < current.cylindricity() + local[c].cylindricity()) {
          thin_sections(merged.sections, spacing);
          current = std::move(merged);
          used[c] = true;
          merged_one = true;
          break;
        }
        rejected[c] = true;
      }
      if (!merged_one) break;
    }
    grown.push_back(std::move(current));
  }

  Greedy_decomposition result;
  result.face_part.assign(neighbours.size(), std::size_t(-1));
  std::vector<std::size_t> part_of_grown(grown.size(), std::size_t(-1));
  for (std::size_t g = 0; g < grown.size(); ++g)
    for (std::size_t f : grown[g].faces) {
      if (result.face_part[f] != std::size_t(-1)) continue;
      if (part_of_grown[g] == std::size_t(-1)) {
        part_of_grown[g] = result.part_cylindricity.size();
        result.part_cylindricity.push_back(grown[g].cylindricity());
        result.objective += grown[g].cylindricity();
      }
      result.face_part[f] = part_of_grown[g];
    }
  return result;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_GREEDY_MERGING_H
