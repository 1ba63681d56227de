// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_MEASURED_CYLINDER_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_MEASURED_CYLINDER_H

// Paper section 4, "Over-complete shape cover": the generalized cylinder as the stages
// after the local one handle it. Its cross-sections in order along the axis, each with
// the faces its profile crosses, the faces it covers, and its cylindricity measured on
// those sections. Merging, the building blocks and the candidates all take sections
// from it and measure them again, so that no stage cuts a profile another already cut.

#include <CGAL/Generalized_cylinder_decomposition/Cross_section.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/mesh_faces.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/polyline.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>

#include <boost/range/adaptor/transformed.hpp>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <limits>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

template <class GeomTraits>
struct Dense_section
{
  Cross_section<GeomTraits> section;
  std::vector<std::size_t> faces;  // indices of the faces the profile crosses, sorted, unique
};

template <class GeomTraits, class Evaluation>
struct Measured_cylinder
{
  std::vector<Dense_section<GeomTraits>> sections;  // along the axis
  std::vector<std::size_t> faces;                   // covered face indices, sorted
  Evaluation evaluation;                            // without its sections (see kept_evaluation)

  double cylindricity() const { return evaluation.is_valid ? evaluation.cylindricity : std::numeric_limits<double>::infinity(); }
};

template <class GeomTraits>
Vec3 section_point(const Dense_section<GeomTraits>& s)
{
  return to_array(s.section.axis_point);
}

template <class GeomTraits>
Vec3 section_direction(const Dense_section<GeomTraits>& s)
{
  return normalized(to_array(s.section.axis_direction));
}

// The wall its sections are of (see Cross_section::wall).
template <class Cylinder>
std::size_t wall_of(const Cylinder& cylinder)
{
  return cylinder.sections.empty() ? 0 : cylinder.sections.front().section.wall;
}

// Whether `Measure` can stop at a bound (the optional overload of the concept
// CylindricityMeasure).
template <class Measure, class SectionRange, class = void>
struct Measures_within_a_bound : std::false_type
{
};

template <class Measure, class SectionRange>
struct Measures_within_a_bound<Measure, SectionRange,
                               std::void_t<decltype(std::declval<const Measure&>()(
                                   std::declval<const SectionRange&>(), 1., 1.))>> : std::true_type
{
};

// Measures `sections`, a range of `Cross_section` in order along the axis, with
// `measure`. With a finite `bound`, the evaluation may be not valid where the
// cylindricity is at least `bound`, if the measure can stop there.
template <class Measure, class CrossSectionRange>
typename Measure::Evaluation measure_cross_sections(const Measure& measure, const CrossSectionRange& sections,
                                                    double normalization_length,
                                                    double bound = std::numeric_limits<double>::infinity())
{
  if (std::distance(sections.begin(), sections.end()) < 2) return typename Measure::Evaluation();
  if constexpr (Measures_within_a_bound<Measure, CrossSectionRange>::value)
    if (bound < std::numeric_limits<double>::infinity()) return measure(sections, normalization_length, bound);
  return measure(sections, normalization_length);
}

// Measures the profiles of `sections` (see measure_cross_sections).
template <class Measure, class GeomTraits>
typename Measure::Evaluation measure_sections(const Measure& measure,
                                              const std::vector<Dense_section<GeomTraits>>& sections,
                                              double normalization_length,
                                              double bound = std::numeric_limits<double>::infinity())
{
  // a view, not a copy: the measure copies what it keeps
  const auto plain = boost::adaptors::transform(
      sections, [](const Dense_section<GeomTraits>& s) -> const Cross_section<GeomTraits>& { return s.section; });
  return measure_cross_sections(measure, plain, normalization_length, bound);
}

// What a cylinder keeps of the evaluation of its sections: all of it but the measure's
// copy of the sections, which the cylinder holds itself (and thins after a merge, when the
// copy would no longer match). On a fine mesh that copy was most of what merging held.
template <class Evaluation>
Evaluation kept_evaluation(Evaluation evaluation)
{
  evaluation.sections = {};
  return evaluation;
}

// The sections of `sections` whose profiles lie mostly on faces for which `inside` holds.
template <class GeomTraits, class Inside>
std::vector<Dense_section<GeomTraits>> sections_on(const std::vector<Dense_section<GeomTraits>>& sections,
                                                   const Inside& inside)
{
  std::vector<Dense_section<GeomTraits>> kept;
  for (const auto& s : sections) {
    std::size_t count = 0;
    for (std::size_t f : s.faces) count += inside(f) ? 1 : 0;
    if (2 * count > s.faces.size()) kept.push_back(s);
  }
  return kept;
}

// Moves the axis point of a closed section to the centroid of its profile (weighted by
// segment length), in its plane. The axis of a merged cylinder is the polyline of its
// sections' axis points: on a bent part, the straight axis of each local cylinder runs
// off the true axis near its ends, and sections of overlapping local cylinders would
// zigzag between their axes, a straightness cost the shape does not have.
template <class GeomTraits>
void center_on_profile(Dense_section<GeomTraits>& s)
{
  auto& section = s.section;
  if (!section.closed || section.points.size() < 3) return;
  if (const std::optional<Vec3> c = length_weighted_centroid(section.points, true))
    section.axis_point = typename GeomTraits::Point_3((*c)[0], (*c)[1], (*c)[2]);
}

// The cylinder of a local one: its sections, centred on their profiles, with the faces
// they cross, measured again as every merged cylinder will be.
template <class Measure, class LocalCylinder, class FaceIndexMap>
Measured_cylinder<typename Measure::Geom_traits, typename Measure::Evaluation>
measured_local_cylinder(const Measure& measure, const LocalCylinder& local, FaceIndexMap face_index,
                        double normalization_length)
{
  using Geom_traits = typename Measure::Geom_traits;
  Measured_cylinder<Geom_traits, typename Measure::Evaluation> cylinder;
  for (std::size_t i = 0; i < local.evaluation.sections.size(); ++i) {
    cylinder.sections.push_back(Dense_section<Geom_traits>{local.evaluation.sections[i], local.section_faces[i]});
    center_on_profile(cylinder.sections.back());
  }
  cylinder.faces = face_indices(local.faces, face_index);
  cylinder.evaluation = kept_evaluation(measure_sections(measure, cylinder.sections, normalization_length));
  return cylinder;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_MEASURED_CYLINDER_H
