// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_CYLINDRICITY_MEASURE_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_CYLINDRICITY_MEASURE_H

#include <CGAL/Generalized_cylinder_decomposition/Cross_section.h>
#include <CGAL/Generalized_cylinder_decomposition/Cylindricity_evaluation.h>
#include <CGAL/Generalized_cylinder_decomposition/Invalid_input.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/axis_sections.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/2_cylindricity/profile_variation.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/2_cylindricity/straightness.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <boost/range/adaptor/transformed.hpp>

#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

The package's cylindricity measure, the paper's equation (1):
`cylindricity = Es + alpha * Ev`.

- The straightness `Es = C + sum d_i` is measured by Douglas-Peucker on the axis
  polyline: while a point of the axis is farther than the tolerance `epsilon` from the
  current approximation, the farthest is inserted as a control point and its distance
  `d_i` is added to the description length `C`.
- The profile variation `Ev = D(c_s, c_e) + sum D(f_i, f'_i)` is measured on dense,
  uniformly spaced profiles rectified to parallel planes about their centroids, resampled
  with equal counts: while some profile `f_i` is farther than `epsilon` (Hausdorff
  distance) from the linear interpolation `f'_i` of the two control profiles around it,
  matched with the best cyclic index offset, the farthest becomes a control profile.

Lengths are divided by a normalization length (the decomposition uses the bounding-box
diagonal of the input), so that `C` and `epsilon` are in units of the normalized shape
and the measure does not depend on the size of the shape, nor on its position or
orientation.

\cgalModels `CylindricityMeasure`

\tparam GeomTraits a model of `GeneralizedCylinderDecompositionTraits`
*/
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
class Cylindricity_measure
{
public:
  /// \name Types
  /// @{

  /// the geometric traits
  using Geom_traits = GeomTraits;
  /// the point type
  using Point_3 = typename GeomTraits::Point_3;
  /// a cross-section, as the measure takes it
  using Section = Cross_section<GeomTraits>;
  /// what the measure returns
  using Evaluation = Cylindricity_evaluation<GeomTraits>;
  /// @}

  /// \name Creation
  /// @{

  /*!
  \param description_length `C`, the cost of an axis with its two end points (0.1)
  \param profile_weight `alpha`, the weight of the profile variation (1)
  \param tolerance `epsilon`, under which a distance needs no control point or profile (0.005)
  \param samples_per_profile the number of points each rectified profile is resampled with (64)
  \param profile_spacing the distance between dense profiles along the axis, in
         normalized units (0.01); an axis gets at least 3 and at most 512 profiles.
  \throws Invalid_input if a parameter is negative, or the tolerance or spacing not positive.
  */
  explicit Cylindricity_measure(double description_length = 0.1, double profile_weight = 1.,
                                double tolerance = 0.005, std::size_t samples_per_profile = 64,
                                double profile_spacing = 0.01)
    : description_length_(description_length), profile_weight_(profile_weight), tolerance_(tolerance),
      samples_per_profile_(samples_per_profile), profile_spacing_(profile_spacing)
  {
    if (!(description_length >= 0.) || !(profile_weight >= 0.) || !(tolerance > 0.) || samples_per_profile < 3 ||
        !(profile_spacing > 0.))
      throw Invalid_input("Cylindricity_measure: a parameter is out of its range");
  }
  /// @}

  /// \name Evaluation
  /// @{

  /*!
  measures the generalized cylinder of `slicer`'s mesh around the polyline `axis`, a
  range of `Point_3` with at least two distinct points: the dense profiles are cut by
  planes orthogonal to the axis, each around its axis point. Planes whose profile does not
  enclose the axis point are skipped; with fewer than two profiles left, the evaluation is
  not valid and its cylindricity is infinite.

  \tparam Slicer a `Profile_slicer` over a mesh with points of type `Point_3`
  */
  template <class Slicer, class PointRange>
  Evaluation operator()(const Slicer& slicer, const PointRange& axis, double normalization_length) const
  {
    check_normalization(normalization_length);
    std::vector<internal::Vec3> polyline;
    polyline.reserve(std::size_t(std::distance(axis.begin(), axis.end())));
    for (const Point_3& p : axis) polyline.push_back(internal::to_array(p));
    const std::vector<internal::Axis_sample> samples =
        internal::resample_axis(polyline, profile_spacing_ * normalization_length, 3, 512);
    std::vector<Section> sections = internal::sections_along<Slicer, GeomTraits>(slicer, samples);
    Evaluation evaluation = evaluate_sections(sections, normalization_length);
    evaluation.sections = std::move(sections);
    evaluation.axis.assign(axis.begin(), axis.end());
    finish_straightness(evaluation, normalization_length);
    return evaluation;
  }

  /*!
  measures the generalized cylinder described by `sections`, a range of `Section`
  ordered along the axis; the axis is the polyline through their axis points.
  */
  template <class SectionRange>
  Evaluation operator()(const SectionRange& sections, double normalization_length = 1.) const
  {
    check_normalization(normalization_length);
    Evaluation evaluation = evaluate_sections(sections, normalization_length);
    evaluation.sections.assign(sections.begin(), sections.end());
    const auto axis = axis_points(sections);
    evaluation.axis.assign(axis.begin(), axis.end());
    finish_straightness(evaluation, normalization_length);
    return evaluation;
  }

  /*!
  measures the generalized cylinder described by `sections`, as the overload without
  `bound` does, but stops as soon as its cylindricity is known to be at least `bound`
  (`Es` is measured first, then `Ev` grows with each control profile inserted): the
  evaluation returned is then not valid, its cylindricity infinite. A valid one is the
  same, to the last bit, as the overload without `bound` returns. The decomposition
  measures so the merges it tries, since a merge that costs at least its two parts
  together is not made, whatever it costs. An evaluation that is not valid holds no
  sections, no axis and no control points, only its straightness `Es`: a merge tried and
  stopped would copy every point of its profiles for nothing.
  */
  template <class SectionRange>
  Evaluation operator()(const SectionRange& sections, double normalization_length, double bound) const
  {
    check_normalization(normalization_length);
    const auto axis = axis_points(sections);
    // Es first, once: it decides whether Ev is measured at all, then completes the total
    const Axis_straightness es = axis_straightness(axis, normalization_length);
    Evaluation evaluation;
    if (es.value < bound)
      evaluation = evaluate_sections(sections, normalization_length,
                                     [&](double ev) { return es.value + profile_weight_ * ev >= bound; });
    if (!evaluation.is_valid) {
      set_total(evaluation, es.value);
      return evaluation;
    }
    evaluation.sections.assign(sections.begin(), sections.end());
    evaluation.axis.assign(axis.begin(), axis.end());
    set_straightness(evaluation, es);
    return evaluation;
  }

  /*!
  returns the straightness `Es` of the polyline `axis` alone, a range of `Point_3`.
  */
  template <class PointRange>
  double straightness(const PointRange& axis, double normalization_length = 1.) const
  {
    check_normalization(normalization_length);
    return axis_straightness(axis, normalization_length).value;
  }
  /// @}

  /// \name Parameters
  /// @{

  /// `C`
  double description_length() const { return description_length_; }
  /// `alpha`
  double profile_weight() const { return profile_weight_; }
  /// `epsilon`
  double tolerance() const { return tolerance_; }
  /// the number of points of each rectified profile
  std::size_t samples_per_profile() const { return samples_per_profile_; }
  /// the distance between dense profiles, in normalized units
  double profile_spacing() const { return profile_spacing_; }
  /// @}

private:
  static void check_normalization(double length)
  {
    if (!(length > 0.) || !std::isfinite(length))
      throw Invalid_input("Cylindricity_measure: the normalization length must be positive and finite");
  }

  // Ev and the control profiles of `sections`; the sections themselves, Es and the total
  // are set afterwards. Not valid if `reached(Ev so far)` stopped the measure (see
  // internal::profile_variation_in).
  template <class SectionRange, class Reached = internal::Unbounded>
  Evaluation evaluate_sections(const SectionRange& sections, double normalization_length,
                               Reached reached = Reached()) const
  {
    Evaluation evaluation;
    // The buffers of the measure, one set per thread: a merge trial that stops allocates
    // nothing here once they have grown to the largest trial.
    thread_local std::vector<const Section*> in_order;
    thread_local internal::Profile_variation_workspace workspace;
    // the profile variation reads the sections where they are, by index
    in_order.clear();
    for (const Section& s : sections) {
      if (s.points.empty()) return evaluation;
      in_order.push_back(&s);
    }
    if (in_order.size() < 2) return evaluation;
    const internal::Profile_variation_value variation =
        internal::profile_variation_in(internal::Dereferenced<const Section*>{in_order}, samples_per_profile_,
                                       tolerance_, normalization_length, reached, workspace);
    if (variation.stopped) return evaluation;
    evaluation.profile_variation = variation.value;
    evaluation.control_profile_indices = workspace.insertion.control;
    evaluation.rectified_control_profiles.reserve(workspace.insertion.control.size());
    for (std::size_t i : workspace.insertion.control) {
      typename Evaluation::Rectified_profile profile;
      profile.reserve(workspace.curves[i].samples.size());
      for (const internal::Vec2& q : workspace.curves[i].samples) profile.push_back({q[0], q[1]});
      evaluation.rectified_control_profiles.push_back(std::move(profile));
    }
    evaluation.is_valid = true;
    return evaluation;
  }

  // the axis points of `sections`, a view
  template <class SectionRange>
  static auto axis_points(const SectionRange& sections)
  {
    return boost::adaptors::transform(sections, [](const Section& s) -> const Point_3& { return s.axis_point; });
  }

  // Es of `axis` and its control points, in buffers of the thread, valid until its next
  // measure: the merge trials measure Es with no allocation.
  struct Axis_straightness
  {
    double value;
    const std::vector<std::size_t>& control_points;
  };

  template <class PointRange>
  Axis_straightness axis_straightness(const PointRange& axis, double normalization_length) const
  {
    thread_local std::vector<internal::Vec3> polyline;
    thread_local internal::Insertion insertion;
    thread_local std::vector<std::pair<std::size_t, std::size_t>> pending;
    polyline.clear();
    for (const Point_3& p : axis) polyline.push_back(internal::scale(internal::to_array(p), 1. / normalization_length));
    const double value = internal::straightness_in(polyline, description_length_, tolerance_, insertion, pending);
    return {value, insertion.control};
  }

  void finish_straightness(Evaluation& evaluation, double normalization_length) const
  {
    set_straightness(evaluation, axis_straightness(evaluation.axis, normalization_length));
  }

  // Es of the evaluation's axis with its control points, and the total
  void set_straightness(Evaluation& evaluation, const Axis_straightness& es) const
  {
    evaluation.axis_control_points = es.control_points;
    set_total(evaluation, es.value);
  }

  // Es and the total
  void set_total(Evaluation& evaluation, double straightness) const
  {
    evaluation.straightness = straightness;
    evaluation.cylindricity = evaluation.is_valid
                                  ? evaluation.straightness + profile_weight_ * evaluation.profile_variation
                                  : std::numeric_limits<double>::infinity();
  }

  double description_length_;
  double profile_weight_;
  double tolerance_;
  std::size_t samples_per_profile_;
  double profile_spacing_;
};

}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_CYLINDRICITY_MEASURE_H
