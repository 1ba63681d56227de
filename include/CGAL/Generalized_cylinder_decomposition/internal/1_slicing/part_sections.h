// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_PART_SECTIONS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_PART_SECTIONS_H

// The cross-sections of one part of a decomposition along its axis, for what is built
// from the parts afterwards (the skeleton, the approximation): a plane across the axis
// near a junction also cuts the neighbouring part, and such a profile is not this part's.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/axis_sections.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/2_cylindricity/profile_variation.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// The dense sections of a part along its axis with at least the fraction `fraction` of
// their length on faces `counts(face, axis_direction)` accepts (the part's own faces, say:
// near a junction, a plane across the axis also cuts the neighbouring part, and that
// profile is not this part's). Of the remaining sections, those of the more common kind
// (closed or open) are kept.
template <class Slicer, class PointRange, class SegmentCounts>
std::vector<Section_points> part_sections(const Slicer& slicer, const PointRange& axis, double spacing,
                                          const SegmentCounts& counts, double fraction)
{
  std::vector<Vec3> polyline;
  for (const auto& p : axis) polyline.push_back(to_array(p));
  std::vector<Section_points> sections;
  std::size_t closed = 0;
  for (const Axis_sample& sample : resample_axis(polyline, spacing, 2, 512, Axis_ends::on_the_ends)) {
    const auto profile = enclosing_profile(slicer, sample.point, sample.tangent);
    if (!profile || profile->points.size() < 2) continue;
    double counted = 0., total = 0.;
    for (std::size_t i = 0; i < profile->number_of_segments(); ++i) {
      const double length = norm(sub(to_array(profile->segment_target(i)), to_array(profile->points[i])));
      total += length;
      if (counts(profile->faces[i], sample.tangent)) counted += length;
    }
    if (!(counted >= fraction * total)) continue;
    Section_points section{sample.point, sample.tangent, {}, profile->closed};
    for (const auto& p : profile->points) section.points.push_back(to_array(p));
    closed += section.closed ? 1 : 0;
    sections.push_back(std::move(section));
  }
  const bool keep_closed = 2 * closed >= sections.size();
  sections.erase(std::remove_if(sections.begin(), sections.end(),
                                [&](const Section_points& s) { return s.closed != keep_closed; }),
                 sections.end());
  return sections;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_PART_SECTIONS_H
