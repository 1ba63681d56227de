// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_DECOMPOSITION_STATISTICS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_DECOMPOSITION_STATISTICS_H

#include <cstddef>

namespace CGAL {
namespace Generalized_cylinder_decomposition {

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

What a run of `CGAL::generalized_cylinder_decomposition()` did, as the paper's Table 1
reports it, with the time of each stage. Filled through the `statistics` named parameter.
*/
struct Decomposition_statistics
{
  /// \name Counts
  /// @{
  std::size_t samples = 0;              ///< |Omega|, the surface samples
  std::size_t local_cylinders = 0;      ///< \#lc, local GCs below the cylindricity threshold
  std::size_t merges_tried = 0;         ///< pairs of cylinders measured as merged, in both merge orders
  std::size_t non_local_cylinders = 0;  ///< \#nc, cylinders left after merging
  std::size_t building_blocks = 0;      ///< blocks of faces covered by the same cylinders
  std::size_t joints = 0;               ///< regions no cylinder covers, between cylinders
  std::size_t chains = 0;               ///< candidates joining cylinders through joints
  std::size_t candidate_cylinders = 0;  ///< \#cc, candidates given to the cover solver
  std::size_t parts = 0;                ///< \#G, parts of the decomposition
  /// @}

  /// \name The cover
  /// @{

  /// the cost of the cover the solver chose, the sum of `cylindricity + joint_cost` over
  /// its parts as solved, before `refine_boundaries()` cuts them at steps and waists, moves
  /// their boundaries (which may empty a part) and takes a hollow part's inner wall into
  /// the outer one as one of its `inner_walls`
  double objective = 0.;
  bool proven_optimal = false;  ///< whether the solver proved no cheaper cover exists
  std::size_t explored_nodes = 0;  ///< search nodes of the solver
  bool cancelled = false;       ///< whether the callback stopped the run
  /// @}

  /// \name Seconds per stage (wall clock)
  /// @{
  double sampling_seconds = 0.;        ///< the surface samples
  double local_cylinder_seconds = 0.;  ///< ROSA and the local cylinders
  double merging_seconds = 0.;         ///< both merge orders and the fresh descriptions
  double building_block_seconds = 0.;  ///< containment, blocks and joints
  double candidate_seconds = 0.;       ///< the candidates and their measures
  double cover_seconds = 0.;           ///< the cover solver
  double boundary_seconds = 0.;        ///< the parts and the refinement of their boundaries
  double total_seconds = 0.;           ///< the whole call
  /// @}
};

}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_DECOMPOSITION_STATISTICS_H
