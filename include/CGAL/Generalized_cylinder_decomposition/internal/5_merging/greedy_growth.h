// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_GREEDY_GROWTH_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_GREEDY_GROWTH_H

// Paper section 4 and Figures 7 and 19: the baseline of purely local growing. The local
// cylinder of lowest cylindricity not used yet is the seed; it takes, one at a time, the
// cheapest unused local cylinder it overlaps or touches that passes criterion (5), each
// tried once per seed, until none does; then the next seed. Each face goes to the first
// grown cylinder that covers it. Its objective, the sum of the cylindricities of the
// grown cylinders that got faces, and for the faces none covers their share of the
// mesh's area at `unmeasured_cost` (what the candidates pay for a joint they do not
// describe at all), is what the exact cover is compared with on the same local cylinders.
//
// The grown cylinders are also a second merge order for the over-complete cover: where
// one covers what a lazily merged cylinder covers, the cheaper description of the two is
// kept (see take_cheaper_of_same_cover in better_descriptions.h).

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/mesh_faces.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/5_merging/lazy_merging.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <numeric>
#include <set>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Greedy_decomposition
{
  std::vector<std::size_t> face_part;  // the part of each face; -1 for faces no cylinder covers
  std::vector<double> part_cylindricity;
  double uncovered_share = 0.;  // of the mesh's area
  double objective = 0.;
};

// The grown cylinders, in the order of their seeds; counts the merges measured, and polls
// `progress` (if any) after each. The gaps' sections are cut by, and kept in, `gaps`,
// which may be shared with the other merge order; `covering` is face_incidence(local).
template <class Slicer, class Measure, class Cylinder>
std::vector<Cylinder> grow_cylinders(Gap_section_cache<Slicer, typename Measure::Geom_traits>& gaps,
                                     const Measure& measure, const std::vector<Cylinder>& local,
                                     const std::vector<std::vector<std::uint32_t>>& covering,
                                     const std::vector<std::vector<std::size_t>>& neighbours, double spacing,
                                     double normalization_length, std::size_t& measured,
                                     Progress* progress = nullptr)
{
  std::vector<std::size_t> order(local.size());
  std::iota(order.begin(), order.end(), 0);
  const auto cheaper = [&](std::size_t a, std::size_t b) {
    return local[a].cylindricity() < local[b].cylindricity() ||
           (local[a].cylindricity() == local[b].cylindricity() && a < b);
  };
  std::stable_sort(order.begin(), order.end(), cheaper);
  std::vector<bool> used(local.size(), false);
  std::vector<Cylinder> grown;
  // the cover only grows, so the unused local cylinders it overlaps or touches are kept
  // as a frontier, cheapest first, extended by the faces each merge adds
  std::vector<std::size_t> scanned(neighbours.size(), std::size_t(-1));
  std::size_t seeds_done = 0;
  for (std::size_t seed : order) {
    ++seeds_done;
    if (used[seed]) continue;
    used[seed] = true;
    Cylinder current = local[seed];
    std::vector<bool> tried(local.size(), false);
    const auto by_cost = [&](std::size_t a, std::size_t b) { return cheaper(a, b); };
    std::set<std::size_t, decltype(by_cost)> frontier(by_cost);
    const auto scan = [&](const std::vector<std::size_t>& faces) {
      const auto add = [&](std::size_t f) {
        for (std::uint32_t c : covering[f])
          if (!used[c] && !tried[c]) {
            tried[c] = true;
            frontier.insert(c);
          }
      };
      for (std::size_t f : faces) {
        if (scanned[f] == seed) continue;
        scanned[f] = seed;
        add(f);
        for (std::size_t g : neighbours[f]) add(g);
      }
    };
    scan(current.faces);
    for (auto next = frontier.begin(); next != frontier.end();) {
      const std::size_t c = *next;
      frontier.erase(next);
      if (used[c]) continue;
      const double parts = current.cylindricity() + local[c].cylindricity();
      Cylinder merged = merged_cylinder(gaps, measure, current, local[c], normalization_length, parts);
      ++measured;
      if (progress != nullptr) progress->poll(double(seeds_done) / double(order.size() + 1));
      if (merged.cylindricity() < parts) {
        thin_sections(merged.sections, spacing);
        std::vector<std::size_t> added;
        std::set_difference(merged.faces.begin(), merged.faces.end(), current.faces.begin(), current.faces.end(),
                            std::back_inserter(added));
        current = std::move(merged);
        used[c] = true;
        scan(added);
      }
      next = frontier.begin();
    }
    grown.push_back(std::move(current));
  }
  return grown;
}

// The decomposition of the grown cylinders: each face to the first that covers it.
template <class Cylinder>
Greedy_decomposition greedy_decomposition(const std::vector<Cylinder>& grown, const std::vector<double>& area,
                                          double unmeasured_cost)
{
  Greedy_decomposition result;
  result.face_part.assign(area.size(), std::size_t(-1));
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
  double total = 0., uncovered = 0.;
  for (std::size_t f = 0; f < area.size(); ++f) {
    total += area[f];
    if (result.face_part[f] == std::size_t(-1)) uncovered += area[f];
  }
  result.uncovered_share = total > 0. ? uncovered / total : 0.;
  result.objective += unmeasured_cost * result.uncovered_share;
  return result;
}

template <class Slicer, class Measure, class Cylinder>
Greedy_decomposition greedy_merging(const Slicer& slicer, const Measure& measure, const std::vector<Cylinder>& local,
                                    const std::vector<std::vector<std::size_t>>& neighbours,
                                    const std::vector<double>& area, double spacing, double normalization_length,
                                    double unmeasured_cost)
{
  std::size_t measured = 0;
  Gap_section_cache<Slicer, typename Measure::Geom_traits> gaps(slicer, spacing);
  return greedy_decomposition(grow_cylinders(gaps, measure, local, face_incidence(local, neighbours.size()), neighbours,
                                             spacing, normalization_length, measured),
                              area, unmeasured_cost);
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_GREEDY_GROWTH_H
