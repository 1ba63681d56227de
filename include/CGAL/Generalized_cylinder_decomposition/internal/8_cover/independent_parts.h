// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_8_COVER_INDEPENDENT_PARTS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_8_COVER_INDEPENDENT_PARTS_H

// An exact cover problem cut into its independent parts: two elements are in one part when
// a set links them, through any chain of sets. The cheapest covers of the whole are the
// cheapest combinations of the parts' cheapest covers, so each part is searched on its
// own: a mesh of many components is many small searches, not one search as deep as the
// number of its parts, which would exhaust the stack and take quadratic time.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/Union_find.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/8_cover/dancing_links.h>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Cover_problem_part
{
  std::vector<std::size_t> set_ids;  // the index in the whole problem of each set of the part
  std::size_t element_count = 0;
  std::vector<std::vector<std::size_t>> sets;  // by the part's own element indices
  std::vector<double> costs;
};

// the parts, in the order of their first element; sets without elements belong to none
inline std::vector<Cover_problem_part> independent_parts(std::size_t element_count,
                                                         const std::vector<std::vector<std::size_t>>& sets,
                                                         const std::vector<double>& costs)
{
  Union_find groups(element_count);
  for (const auto& set : sets)
    for (std::size_t e : set) groups.unite(set.front(), e);
  std::vector<std::size_t> part_of_root(element_count, std::size_t(-1)), local_index(element_count);
  std::vector<Cover_problem_part> parts;
  for (std::size_t e = 0; e < element_count; ++e) {
    std::size_t& part = part_of_root[groups.find(e)];
    if (part == std::size_t(-1)) {
      part = parts.size();
      parts.emplace_back();
    }
    local_index[e] = parts[part].element_count++;
  }
  for (std::size_t s = 0; s < sets.size(); ++s) {
    if (sets[s].empty()) continue;
    Cover_problem_part& part = parts[part_of_root[groups.find(sets[s].front())]];
    part.set_ids.push_back(s);
    part.costs.push_back(costs[s]);
    part.sets.emplace_back();
    for (std::size_t e : sets[s]) part.sets.back().push_back(local_index[e]);
  }
  return parts;
}

// the `k` cheapest covers made of one of `a` and one of `b` (covers of disjoint parts)
inline std::vector<Cover> cheapest_combinations(const std::vector<Cover>& a, const std::vector<Cover>& b,
                                                std::size_t k)
{
  std::vector<Cover> combined;
  for (const Cover& x : a)
    for (const Cover& y : b) {
      Cover both;
      both.cost = x.cost + y.cost;
      std::merge(x.sets.begin(), x.sets.end(), y.sets.begin(), y.sets.end(), std::back_inserter(both.sets));
      combined.push_back(std::move(both));
    }
  std::sort(combined.begin(), combined.end(), cheaper_cover);
  if (combined.size() > k) combined.resize(k);
  return combined;
}

// The `k` cheapest exact covers of the whole problem, each part searched by Algorithm X
// within `node_budget` nodes (0: no budget); `proven` when every part's search finished.
inline std::vector<Cover> cheapest_exact_covers(std::size_t element_count,
                                                const std::vector<std::vector<std::size_t>>& sets,
                                                const std::vector<double>& costs, std::size_t k,
                                                std::size_t node_budget, bool& proven, std::size_t& nodes)
{
  proven = true;
  nodes = 0;
  std::vector<Cover> whole(1);  // the empty cover of no element
  for (const Cover_problem_part& part : independent_parts(element_count, sets, costs)) {
    bool part_proven = false;
    std::size_t part_nodes = 0;
    std::vector<Cover> covers = Dancing_links(part.element_count, part.sets, part.costs)
                                    .cheapest(k, node_budget, part_proven, part_nodes);
    proven = proven && part_proven;
    nodes += part_nodes;
    if (covers.empty()) return {};  // an element no cover of its part can take
    for (Cover& cover : covers) {
      for (std::size_t& s : cover.sets) s = part.set_ids[s];
      std::sort(cover.sets.begin(), cover.sets.end());
    }
    whole = cheapest_combinations(whole, covers, k);
  }
  return whole;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_8_COVER_INDEPENDENT_PARTS_H
