// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_NON_CROSSING_SECTIONS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_NON_CROSSING_SECTIONS_H

// The sections a part can be swept through. A surface swept through two sections whose
// planes cross inside them folds over itself there: where the axis bends more sharply
// than the profile is wide, or where it runs at a slant to the part, the planes across it
// cut the part lengthwise, and their profiles cross their neighbours'. Of a part's
// sections, ordered along its axis, the longest run in which each section lies wholly
// ahead of the plane of the one before it, and that one wholly behind its own plane, is
// kept.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/2_cylindricity/profile_variation.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// Whether every point of `section` is on the side of the plane of `other` that `side`
// (+1 ahead along its axis direction, -1 behind) says.
inline bool lies_on_side_of(const Section_points& section, const Section_points& other, double side)
{
  for (const Vec3& p : section.points)
    if (side * dot(sub(p, other.axis_point), other.axis_direction) < 0.) return false;
  return true;
}

// Whether a surface swept from `earlier` to `later` is free of folds between them.
inline bool can_sweep_between(const Section_points& earlier, const Section_points& later)
{
  return lies_on_side_of(later, earlier, 1.) && lies_on_side_of(earlier, later, -1.);
}

// The longest subsequence of `sections` (ordered along the axis) in which consecutive
// sections can be swept between; of runs equally long, the one that ends first.
inline std::vector<Section_points> non_crossing_sections(const std::vector<Section_points>& sections)
{
  const std::size_t n = sections.size();
  if (n < 2) return sections;
  std::vector<std::size_t> length(n, 1), previous(n, n);
  std::size_t best = 0;
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = j; i-- > 0;)
      if (length[i] + 1 > length[j] && can_sweep_between(sections[i], sections[j])) {
        length[j] = length[i] + 1;
        previous[j] = i;
      }
    if (length[j] > length[best]) best = j;
  }
  std::vector<Section_points> kept;
  for (std::size_t k = best; k != n; k = previous[k]) kept.push_back(sections[k]);
  std::reverse(kept.begin(), kept.end());
  return kept;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_11_APPROXIMATION_NON_CROSSING_SECTIONS_H
