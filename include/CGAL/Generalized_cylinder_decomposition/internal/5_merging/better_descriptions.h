// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_BETTER_DESCRIPTIONS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_BETTER_DESCRIPTIONS_H

// Paper section 4, "Over-complete shape cover", after merging: a merged cylinder is one
// description of its part among several, and the measure prices a description, not the
// part. Two are tried beside it, and the simpler kept: the description the other merge
// order (the greedy growth) found for the same cover, and one cut afresh along its axis.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/mesh_faces.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/axis_sections.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/5_merging/Measured_cylinder.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/5_merging/merged_sections.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// Each of `cylinders` replaced by the cheapest of `alternatives` that covers the same
// faces (each of the two overlaps the other on at least `same_cover` of its own area) and
// costs less. Two merge orders of the same local cylinders give the same cylinder
// described through different sections, and the measure tells the two descriptions
// apart by a few percent: the cover keeps the simpler.
template <class Cylinder>
void take_cheaper_of_same_cover(std::vector<Cylinder>& cylinders, const std::vector<Cylinder>& alternatives,
                                const std::vector<double>& area, double same_cover)
{
  const auto covering = face_incidence(alternatives, area.size());
  std::vector<double> alternative_area(alternatives.size());
  for (std::size_t a = 0; a < alternatives.size(); ++a) alternative_area[a] = faces_area(alternatives[a].faces, area);
  for (Cylinder& cylinder : cylinders) {
    const double own = faces_area(cylinder.faces, area);
    const Cylinder* cheapest = nullptr;
    for (const auto& [a, shared] : shared_areas(cylinder.faces, covering, area)) {
      const bool same = shared >= same_cover * own && shared >= same_cover * alternative_area[a];
      const double best = cheapest ? cheapest->cylindricity() : cylinder.cylindricity();
      if (same && alternatives[a].cylindricity() < best) cheapest = &alternatives[a];
    }
    if (cheapest) cylinder = *cheapest;
  }
}

// The distance between the axis points of the first and the last of `sections`.
template <class GeomTraits>
double end_to_end(const std::vector<Dense_section<GeomTraits>>& sections)
{
  return sections.empty() ? 0. : norm(sub(section_point(sections.back()), section_point(sections.front())));
}

// `cylinder` described afresh: sections cut orthogonal to the polyline of its axis
// points, from its first to its last, at `spacing`, kept where they lie on its cover,
// measured; the fresh description replaces the merged one when it is simpler and spans
// the cylinder as far (90% of its end-to-end length: a description that drops sections
// describes less of the cylinder, and costs less only for that). A merged cylinder keeps
// the cutting planes of the cylinders it came from, tilted a little against each other;
// the measure prices that tilt although the shape does not have it. The axis followed
// skips the points nearer than `spacing` to the last one kept and those that turn back
// from it: where local cylinders of a rounded cap, each with its own direction, were
// merged into a part, their sections' points zigzag at the cap, and resampling through
// the zigzag would cut tilted sections again.
template <class Slicer, class Measure, class Cylinder>
void describe_afresh(const Slicer& slicer, const Measure& measure, Cylinder& cylinder, double spacing,
                     double normalization_length)
{
  using Geom_traits = typename Measure::Geom_traits;
  constexpr double minimum_span = 0.9;
  std::vector<Vec3> axis;
  for (const auto& s : cylinder.sections) {
    const Vec3 p = section_point(s);
    if (!axis.empty() && norm(sub(p, axis.back())) < spacing) continue;
    if (axis.size() >= 2 && dot(sub(p, axis.back()), sub(axis.back(), axis[axis.size() - 2])) <= 0.) continue;
    axis.push_back(p);
  }
  if (axis.size() < 2) return;
  const std::size_t wall = wall_of(cylinder);
  std::vector<Dense_section<Geom_traits>> sections;
  for (const Axis_sample& sample : resample_axis(axis, spacing, 3, 512, Axis_ends::on_the_ends)) {
    Dense_section<Geom_traits> section;
    if (cut_dense_section<Slicer, Geom_traits>(slicer, sample.point, sample.tangent, section, wall))
      sections.push_back(std::move(section));
  }
  sections = sections_on(sections, [&](std::size_t f) {
    return std::binary_search(cylinder.faces.begin(), cylinder.faces.end(), f);
  });
  orient_along_axis(sections);
  auto evaluation = measure_sections(measure, sections, normalization_length);
  if (!(evaluation.is_valid && evaluation.cylindricity < cylinder.cylindricity())) return;
  if (end_to_end(sections) < minimum_span * end_to_end(cylinder.sections)) return;
  cylinder.sections = std::move(sections);
  cylinder.evaluation = kept_evaluation(std::move(evaluation));
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_BETTER_DESCRIPTIONS_H
