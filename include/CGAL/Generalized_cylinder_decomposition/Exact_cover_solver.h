// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_EXACT_COVER_SOLVER_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_EXACT_COVER_SOLVER_H

#include <CGAL/Generalized_cylinder_decomposition/Invalid_input.h>
#include <CGAL/Generalized_cylinder_decomposition/Set_cover_result.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/8_cover/independent_parts.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

The default solver of the decomposition: the minimum-cost exact cover, in which every
element is in exactly one chosen set, by Knuth's Algorithm X on dancing links with
branch and bound. It can enumerate the `k` cheapest exact covers. The problem is first
cut into its independent parts (elements that no chain of sets links, such as the
components of a mesh), each searched on its own; so is, at every node of the search, each
group of the elements left that the sets left no longer link (once the chosen sets have
cut a shape in pieces), and what the search of a set of elements left found is reused
when another branch leaves the same elements. After `node_budget` search nodes in a
part, its search stops with the best covers found, flagged as not proven optimal.

\cgalModels `CoverSolver`
*/
class Exact_cover_solver
{
public:
  /*!
  \param k how many of the cheapest covers to return (1)
  \param node_budget the number of search nodes after which the search of an independent
         part stops; 0 for no limit
  */
  explicit Exact_cover_solver(std::size_t k = 1, std::size_t node_budget = 10000000) : k_(k), node_budget_(node_budget)
  {
    if (k == 0) throw Invalid_input("Exact_cover_solver: k must be at least 1");
  }

  /*!
  returns the `k` cheapest exact covers of the elements `0 .. number_of_elements - 1` by
  `sets` (each a list of elements), whose costs are `costs`, non-negative and finite.
  */
  Set_cover_result operator()(std::size_t number_of_elements, const std::vector<std::vector<std::size_t>>& sets,
                              const std::vector<double>& costs) const
  {
    check(number_of_elements, sets, costs);
    Set_cover_result result;
    for (internal::Cover& cover : internal::cheapest_exact_covers(number_of_elements, sets, costs, k_, node_budget_,
                                                                  result.proven_optimal, result.explored_nodes))
      result.covers.push_back(Set_cover{std::move(cover.sets), cover.cost});
    return result;
  }

  /*!
  the same; the weights of the elements do not change an exact cover's cost.
  */
  Set_cover_result operator()(std::size_t number_of_elements, const std::vector<std::vector<std::size_t>>& sets,
                              const std::vector<double>& costs, const std::vector<double>&) const
  {
    return (*this)(number_of_elements, sets, costs);
  }

  /// how many covers it returns at most
  std::size_t k() const { return k_; }
  /// the search nodes after which the search of an independent part stops; 0 for no limit
  std::size_t node_budget() const { return node_budget_; }

  /// \cond SKIP_IN_MANUAL
  static void check(std::size_t number_of_elements, const std::vector<std::vector<std::size_t>>& sets,
                    const std::vector<double>& costs)
  {
    if (sets.size() != costs.size()) throw Invalid_input("cover solver: one cost per set is needed");
    for (double c : costs)
      if (!(c >= 0.) || !std::isfinite(c)) throw Invalid_input("cover solver: costs must be finite and non-negative");
    for (const auto& set : sets)
      for (std::size_t e : set)
        if (e >= number_of_elements) throw Invalid_input("cover solver: a set has an element out of range");
  }
  /// \endcond

private:
  std::size_t k_;
  std::size_t node_budget_;
};

}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_EXACT_COVER_SOLVER_H
