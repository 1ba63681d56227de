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

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/sorted_sets.h>

#include <algorithm>
#include <cstddef>
#include <limits>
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
    best_.clear();
    chosen_.clear();
    search(0.);
    proven = !stopped_;
    nodes = nodes_;
    std::sort(best_.begin(), best_.end(), cheaper_cover);
    return best_;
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

  double threshold() const
  {
    if (best_.size() < k_) return std::numeric_limits<double>::infinity();
    double worst = 0.;
    for (const Cover& c : best_) worst = std::max(worst, c.cost);
    return worst;
  }

  void record(double cost)
  {
    Cover found{chosen_, cost};
    std::sort(found.sets.begin(), found.sets.end());
    if (best_.size() < k_) {
      best_.push_back(std::move(found));
      return;
    }
    auto worst = std::max_element(best_.begin(), best_.end(),
                                  [](const Cover& a, const Cover& b) { return a.cost < b.cost; });
    if (cost < worst->cost) *worst = std::move(found);
  }

  void search(double cost)
  {
    if (stopped_) return;
    if (budget_ != 0 && nodes_ >= budget_) {
      stopped_ = true;
      return;
    }
    ++nodes_;
    if (right_[root_] == root_) {
      record(cost);
      return;
    }
    if (cost + bound() >= threshold()) return;
    std::size_t column = right_[root_];
    for (std::size_t c = right_[root_]; c != root_; c = right_[c])
      if (size_[c] < size_[column]) column = c;
    if (size_[column] == 0) return;
    cover(column);
    for (std::size_t r = down_[column]; r != column && !stopped_; r = down_[r]) {
      const double next = cost + costs_[row_[r]];
      if (next < threshold()) {
        chosen_.push_back(row_[r]);
        for (std::size_t j = right_[r]; j != r; j = right_[j]) cover(column_[j]);
        search(next);
        for (std::size_t j = left_[r]; j != r; j = left_[j]) uncover(column_[j]);
        chosen_.pop_back();
      }
    }
    uncover(column);
  }

  std::vector<double> costs_, per_element_;
  std::vector<std::size_t> left_, right_, up_, down_, column_, row_, size_;
  std::size_t root_ = 0;
  std::size_t k_ = 1, budget_ = 0, nodes_ = 0;
  bool stopped_ = false;
  std::vector<std::size_t> chosen_;
  std::vector<Cover> best_;
};

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_8_COVER_DANCING_LINKS_H
