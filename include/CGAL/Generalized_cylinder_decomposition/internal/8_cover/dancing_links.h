// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_8_COVER_DANCING_LINKS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_8_COVER_DANCING_LINKS_H

// Paper section 4, the exact cover problem (ECP): Knuth's Algorithm X on dancing links,
// searching for the cheapest exact covers.
//
// The matrix has a column per element and a row per set. The search picks the column
// with the fewest rows left (Knuth's heuristic), tries its rows cheapest first, and cuts
// a branch when its cost plus a lower bound of what remains cannot beat the k-th best
// cover found so far. The bound gives each uncovered element the least cost per element
// of the rows that cover it; it never exceeds the cost of any completion, since the rows
// of a completion pay for their elements exactly. A node budget stops the search; the
// covers found by then are returned, flagged as not proven optimal.
//
// Each search node solves what is left: the uncovered elements, with the rows that lie
// within them. The cheapest covers of what is left depend on nothing else, so
//  - when no row links two groups of the uncovered elements any more (the chosen parts
//    have cut the shape in pieces), each group is searched on its own and their covers
//    combined, instead of one search whose size is the product of theirs;
//  - what a node found is kept under the set of its uncovered elements and reused when
//    another branch leaves the same elements (as two chains that cover the same blocks
//    do), within a memory cap.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/sorted_sets.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Cover
{
  std::vector<std::size_t> sets;  // sorted
  double cost = 0.;
};

inline bool cheaper_cover(const Cover& a, const Cover& b)
{
  return a.cost < b.cost || (a.cost == b.cost && a.sets < b.sets);
}

class Dancing_links
{
public:
  // `sets[i]`: the elements of set i, each below `element_count`; `costs[i]` >= 0.
  Dancing_links(std::size_t element_count, const std::vector<std::vector<std::size_t>>& sets,
                const std::vector<double>& costs)
    : costs_(costs)
  {
    const std::size_t header = element_count;  // the root, after the column headers
    const std::size_t nodes = element_count + 1;
    left_.resize(nodes);
    right_.resize(nodes);
    up_.resize(nodes);
    down_.resize(nodes);
    column_.resize(nodes);
    row_.assign(nodes, no_row);
    size_.assign(element_count, 0);
    group_parent_.resize(element_count);
    group_index_.resize(element_count);
    for (std::size_t c = 0; c <= element_count; ++c) {
      left_[c] = c == 0 ? header : c - 1;
      right_[c] = c == header ? 0 : c + 1;
      up_[c] = down_[c] = column_[c] = c;
    }
    if (element_count == 0) left_[header] = right_[header] = header;
    else {
      left_[0] = header;
      right_[header] = 0;
      left_[header] = element_count - 1;
      right_[element_count - 1] = header;
    }
    root_ = header;

    // Rows are linked cheapest first within each column, so the search tries them so.
    std::vector<std::size_t> order(sets.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return costs[a] < costs[b]; });
    per_element_.assign(sets.size(), 0.);
    for (std::size_t r : order) add_row(r, sets[r]);
  }

  // The `k` cheapest exact covers, cheapest first; `proven` tells whether the search
  // finished within `node_budget` nodes (0: no budget).
  std::vector<Cover> cheapest(std::size_t k, std::size_t node_budget, bool& proven, std::size_t& nodes)
  {
    k_ = std::max<std::size_t>(k, 1);
    budget_ = node_budget;
    nodes_ = 0;
    stopped_ = false;
    solved_.clear();
    solved_size_ = 0;
    std::vector<Cover> best = solve(std::numeric_limits<double>::infinity());
    for (Cover& cover : best) std::sort(cover.sets.begin(), cover.sets.end());
    std::sort(best.begin(), best.end(), cheaper_cover);
    proven = !stopped_;
    nodes = nodes_;
    return best;
  }

private:
  static constexpr std::size_t no_row = std::numeric_limits<std::size_t>::max();

  void add_row(std::size_t r, std::vector<std::size_t> elements)
  {
    sort_unique(elements);
    if (elements.empty()) return;
    per_element_[r] = costs_[r] / double(elements.size());
    std::size_t first = no_row;
    for (std::size_t c : elements) {
      const std::size_t n = left_.size();
      left_.push_back(n);
      right_.push_back(n);
      column_.push_back(c);
      row_.push_back(r);
      // Append at the bottom of column c.
      up_.push_back(up_[c]);
      down_.push_back(c);
      down_[up_[c]] = n;
      up_[c] = n;
      ++size_[c];
      if (first == no_row) first = n;
      else {
        left_[n] = left_[first];
        right_[n] = first;
        right_[left_[first]] = n;
        left_[first] = n;
      }
    }
  }

  void cover(std::size_t c)
  {
    right_[left_[c]] = right_[c];
    left_[right_[c]] = left_[c];
    for (std::size_t i = down_[c]; i != c; i = down_[i])
      for (std::size_t j = right_[i]; j != i; j = right_[j]) {
        down_[up_[j]] = down_[j];
        up_[down_[j]] = up_[j];
        --size_[column_[j]];
      }
  }

  void uncover(std::size_t c)
  {
    for (std::size_t i = up_[c]; i != c; i = up_[i])
      for (std::size_t j = left_[i]; j != i; j = left_[j]) {
        ++size_[column_[j]];
        down_[up_[j]] = j;
        up_[down_[j]] = j;
      }
    right_[left_[c]] = c;
    left_[right_[c]] = c;
  }

  double bound() const
  {
    double total = 0.;
    for (std::size_t c = right_[root_]; c != root_; c = right_[c]) {
      double least = std::numeric_limits<double>::infinity();
      for (std::size_t i = down_[c]; i != c; i = down_[i]) least = std::min(least, per_element_[row_[i]]);
      total += least;
    }
    return total;
  }

  // the uncovered columns, in order
  std::vector<std::size_t> uncovered() const
  {
    std::vector<std::size_t> columns;
    for (std::size_t c = right_[root_]; c != root_; c = right_[c]) columns.push_back(c);
    return columns;
  }

  // the uncovered columns in groups that no row left links, each group in order, the
  // groups in the order of their first column
  std::vector<std::vector<std::size_t>> groups(const std::vector<std::size_t>& columns)
  {
    for (std::size_t c : columns) group_parent_[c] = c;
    const auto find = [this](std::size_t c) {
      while (group_parent_[c] != c) c = group_parent_[c] = group_parent_[group_parent_[c]];
      return c;
    };
    for (std::size_t c : columns)
      for (std::size_t i = down_[c]; i != c; i = down_[i])
        for (std::size_t j = right_[i]; j != i; j = right_[j]) {
          const std::size_t a = find(c), b = find(column_[j]);
          if (a != b) group_parent_[std::max(a, b)] = std::min(a, b);
        }
    std::vector<std::vector<std::size_t>> result;
    for (std::size_t c : columns) {
      const std::size_t root = find(c);
      if (root == c) {
        group_index_[c] = result.size();
        result.emplace_back();
      }
      result[group_index_[root]].push_back(c);
    }
    return result;
  }

  // links the column headers of `columns`, in order, as the whole list
  void link_columns(const std::vector<std::size_t>& columns)
  {
    std::size_t previous = root_;
    for (std::size_t c : columns) {
      right_[previous] = c;
      left_[c] = previous;
      previous = c;
    }
    right_[previous] = root_;
    left_[root_] = previous;
  }

  // `more` kept in `covers` if it is among the k cheapest and costs less than `limit`
  void keep_cheapest(std::vector<Cover>& covers, Cover&& more, double limit) const
  {
    if (!(more.cost < limit)) return;
    if (covers.size() == k_ && !(more.cost < covers.back().cost)) return;
    const auto at = std::upper_bound(covers.begin(), covers.end(), more,
                                     [](const Cover& a, const Cover& b) { return a.cost < b.cost; });
    covers.insert(at, std::move(more));
    if (covers.size() > k_) covers.pop_back();
  }

  // what a further cover must cost less than to be kept
  double limit_of(const std::vector<Cover>& covers, double limit) const
  {
    return covers.size() == k_ ? std::min(limit, covers.back().cost) : limit;
  }

  // The k cheapest covers of the uncovered columns that cost less than `limit`, by cost,
  // their rows unsorted. Leaves the matrix as it found it.
  std::vector<Cover> solve(double limit)
  {
    if (stopped_) return {};
    if (budget_ != 0 && nodes_ >= budget_) {
      stopped_ = true;
      return {};
    }
    ++nodes_;
    if (right_[root_] == root_) return {Cover{{}, 0.}};
    if (!(bound() < limit)) return {};
    const std::vector<std::size_t> columns = uncovered();
    if (const Solved* known = solved(columns, limit)) {
      std::vector<Cover> covers;
      for (const Cover& cover : known->covers)
        if (cover.cost < limit) covers.push_back(cover);
      return covers;
    }
    const std::vector<std::vector<std::size_t>> parts = groups(columns);
    std::vector<Cover> covers = parts.size() > 1 ? solve_groups(columns, parts, limit) : solve_column(limit);
    remember(columns, covers, limit);
    return covers;
  }

  // each group searched on its own, and their covers combined
  std::vector<Cover> solve_groups(const std::vector<std::size_t>& columns,
                                  const std::vector<std::vector<std::size_t>>& parts, double limit)
  {
    std::vector<double> bounds;
    for (const auto& part : parts) {
      link_columns(part);
      bounds.push_back(bound());
    }
    double later_bounds = std::accumulate(bounds.begin(), bounds.end(), 0.);
    std::vector<Cover> combined{Cover{{}, 0.}};
    for (std::size_t g = 0; g < parts.size() && !combined.empty(); ++g) {
      later_bounds -= bounds[g];
      link_columns(parts[g]);
      const std::vector<Cover> part_covers = solve(limit - combined.front().cost - later_bounds);
      std::vector<Cover> next;
      for (const Cover& a : combined)
        for (const Cover& b : part_covers) {
          Cover both{a.sets, a.cost + b.cost};
          both.sets.insert(both.sets.end(), b.sets.begin(), b.sets.end());
          keep_cheapest(next, std::move(both), limit);
        }
      combined = std::move(next);
    }
    link_columns(columns);
    return combined;
  }

  // the column with the fewest rows covered, each of its rows tried, cheapest first
  std::vector<Cover> solve_column(double limit)
  {
    std::size_t column = right_[root_];
    for (std::size_t c = right_[root_]; c != root_; c = right_[c])
      if (size_[c] < size_[column]) column = c;
    std::vector<Cover> covers;
    if (size_[column] == 0) return covers;
    cover(column);
    for (std::size_t r = down_[column]; r != column && !stopped_; r = down_[r]) {
      const double cost = costs_[row_[r]];
      const double below = limit_of(covers, limit) - cost;
      if (!(below > 0.)) continue;
      for (std::size_t j = right_[r]; j != r; j = right_[j]) cover(column_[j]);
      for (Cover& rest : solve(below)) {
        rest.sets.push_back(row_[r]);
        rest.cost += cost;
        keep_cheapest(covers, std::move(rest), limit);
      }
      for (std::size_t j = left_[r]; j != r; j = left_[j]) uncover(column_[j]);
    }
    uncover(column);
    return covers;
  }

  // What a search of some uncovered columns found: every cover below `limit`, or the k
  // cheapest of all when there are k.
  struct Solved
  {
    std::vector<Cover> covers;
    double limit = 0.;
  };

  struct Columns_hash
  {
    std::size_t operator()(const std::vector<std::size_t>& columns) const
    {
      std::size_t h = 1469598103934665603ull;
      for (std::size_t c : columns) h = (h ^ c) * 1099511628211ull;
      return h;
    }
  };

  const Solved* solved(const std::vector<std::size_t>& columns, double limit) const
  {
    const auto found = solved_.find(columns);
    if (found == solved_.end()) return nullptr;
    const Solved& known = found->second;
    return known.covers.size() == k_ || limit <= known.limit ? &known : nullptr;
  }

  void remember(const std::vector<std::size_t>& columns, const std::vector<Cover>& covers, double limit)
  {
    if (stopped_) return;  // what a stopped search found is not all there is
    // A cap on the memory of the searches kept, counted in words: the key's columns, the
    // covers' rows, and about 16 words of each entry's and vector's own (64 MiB in all).
    constexpr std::size_t capacity = std::size_t(8) << 20;
    std::size_t words = columns.size() + 16;
    for (const Cover& cover : covers) words += cover.sets.size() + 4;
    if (solved_size_ + words > capacity) {
      solved_.clear();
      solved_size_ = 0;
    }
    if (solved_.insert_or_assign(columns, Solved{covers, limit}).second) solved_size_ += words;
  }

  std::vector<double> costs_, per_element_;
  std::vector<std::size_t> left_, right_, up_, down_, column_, row_, size_;
  std::size_t root_ = 0;
  std::size_t k_ = 1, budget_ = 0, nodes_ = 0;
  bool stopped_ = false;
  std::vector<std::size_t> group_parent_, group_index_;  // groups(), by column
  std::unordered_map<std::vector<std::size_t>, Solved, Columns_hash> solved_;
  std::size_t solved_size_ = 0;  // the words solved_ holds, as remember() counts them
};

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_8_COVER_DANCING_LINKS_H
