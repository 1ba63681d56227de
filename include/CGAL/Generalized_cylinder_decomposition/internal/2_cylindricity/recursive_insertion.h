// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_2_CYLINDRICITY_RECURSIVE_INSERTION_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_2_CYLINDRICITY_RECURSIVE_INSERTION_H

// Paper section 3: the Douglas-Peucker scheme that both terms of the cylindricity
// follow: between two control indices, find the worst-approximated index; while its
// error exceeds the tolerance, make it a control index and go on in both halves. The
// description length added is the sum of the errors of the inserted indices.
//
// The sum only grows, so a caller that needs to know only whether it reaches a bound can
// stop there: `reached(sum)`, called after each insertion, stops the insertion when it
// returns true (a merge that cannot gain need not be measured to the end).

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/sorted_sets.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Insertion
{
  std::vector<std::size_t> control;  // sorted, `first` and `last` included
  double inserted_error = 0.;        // the sum of the errors of the inserted indices
  bool stopped = false;              // `reached` stopped it: `control` is incomplete
};

// never stops the insertion
struct Unbounded
{
  bool operator()(double) const { return false; }
};

// `worst_between(a, b)` returns the index strictly between a and b that is worst
// approximated from a and b, with its error (an error of 0 when there is none). Only an
// error above `tolerance` is taken, so where none is, any error up to it may be returned.
// Into `result`, with `pending` as the stack of spans still to test, both reused from one
// call to the next (a merge trial measures with no allocation).
template <class WorstBetween, class Reached = Unbounded>
void recursive_insertion_into(std::size_t first, std::size_t last, double tolerance, WorstBetween worst_between,
                              Reached reached, Insertion& result,
                              std::vector<std::pair<std::size_t, std::size_t>>& pending)
{
  result.control.clear();
  result.control.push_back(first);
  result.control.push_back(last);
  result.inserted_error = 0.;
  result.stopped = false;
  pending.clear();
  pending.emplace_back(first, last);
  while (!pending.empty()) {
    const auto [a, b] = pending.back();
    pending.pop_back();
    if (b <= a + 1) continue;
    const std::pair<std::size_t, double> worst = worst_between(a, b);
    if (worst.second <= tolerance) continue;
    result.inserted_error += worst.second;
    result.control.push_back(worst.first);
    if (reached(result.inserted_error)) {
      result.stopped = true;
      break;
    }
    pending.emplace_back(a, worst.first);
    pending.emplace_back(worst.first, b);
  }
  sort_unique(result.control);
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_2_CYLINDRICITY_RECURSIVE_INSERTION_H
