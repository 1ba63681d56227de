// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_NAMED_PARAMETERS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_NAMED_PARAMETERS_H

// CGAL 5.5 generates the members of `Named_function_parameters` from a fixed list, so a
// package outside CGAL cannot add its own to it. This header defines a chain type derived
// from it that has every CGAL parameter and the decomposition's own, each returning the
// derived chain again; `get_parameter()` sees it as a `Named_function_parameters`.

#include <CGAL/Named_function_parameters.h>

// the package's parameters: (tag, name), once for the members and once for the free
// functions; `exact_cover_solver` is the deprecated name of `cover_solver`, which takes
// the overlapping cover's solver as well
#define CGAL_GCD_PARAMETERS                                              \
  CGAL_GCD_PARAMETER(gcd_description_length_t, description_length)       \
  CGAL_GCD_PARAMETER(gcd_profile_weight_t, profile_weight)               \
  CGAL_GCD_PARAMETER(gcd_tolerance_t, tolerance)                         \
  CGAL_GCD_PARAMETER(gcd_cylindricity_threshold_t, cylindricity_threshold) \
  CGAL_GCD_PARAMETER(gcd_cylindricity_measure_t, cylindricity_measure)   \
  CGAL_GCD_PARAMETER(gcd_cover_solver_t, cover_solver)                   \
  CGAL_GCD_PARAMETER(gcd_cover_solver_t, exact_cover_solver)             \
  CGAL_GCD_PARAMETER(gcd_overlapping_cover_t, overlapping_cover)         \
  CGAL_GCD_PARAMETER(gcd_boundary_refinement_t, boundary_refinement)     \
  CGAL_GCD_PARAMETER(gcd_joint_pricing_t, joint_pricing)                 \
  CGAL_GCD_PARAMETER(gcd_joint_measurement_t, joint_measurement)         \
  CGAL_GCD_PARAMETER(gcd_joint_parts_t, joint_parts)                     \
  CGAL_GCD_PARAMETER(gcd_step_splitting_t, step_splitting)               \
  CGAL_GCD_PARAMETER(gcd_waist_splitting_t, waist_splitting)             \
  CGAL_GCD_PARAMETER(gcd_inner_and_outer_walls_t, inner_and_outer_walls) \
  CGAL_GCD_PARAMETER(gcd_generalized_cylinders_t, generalized_cylinders) \
  CGAL_GCD_PARAMETER(gcd_statistics_t, statistics)                       \
  CGAL_GCD_PARAMETER(gcd_number_of_profiles_t, number_of_profiles)       \
  CGAL_GCD_PARAMETER(gcd_number_of_control_points_t, number_of_control_points)

namespace CGAL {
namespace internal_np {

enum gcd_description_length_t { gcd_description_length };
enum gcd_profile_weight_t { gcd_profile_weight };
enum gcd_tolerance_t { gcd_tolerance };
enum gcd_cylindricity_threshold_t { gcd_cylindricity_threshold };
enum gcd_cylindricity_measure_t { gcd_cylindricity_measure };
enum gcd_cover_solver_t { gcd_cover_solver };
enum gcd_overlapping_cover_t { gcd_overlapping_cover };
enum gcd_boundary_refinement_t { gcd_boundary_refinement };
enum gcd_joint_pricing_t { gcd_joint_pricing };
enum gcd_joint_measurement_t { gcd_joint_measurement };
enum gcd_joint_parts_t { gcd_joint_parts };
enum gcd_step_splitting_t { gcd_step_splitting };
enum gcd_waist_splitting_t { gcd_waist_splitting };
enum gcd_inner_and_outer_walls_t { gcd_inner_and_outer_walls };
enum gcd_generalized_cylinders_t { gcd_generalized_cylinders };
enum gcd_statistics_t { gcd_statistics };
enum gcd_number_of_profiles_t { gcd_number_of_profiles };
enum gcd_number_of_control_points_t { gcd_number_of_control_points };

}  // namespace internal_np

namespace Generalized_cylinder_decomposition {

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

The named-parameter chain of the decomposition: CGAL's `Named_function_parameters`
with the package's own parameters added, so that they chain in any order with CGAL's.

A chain that begins with one of the package's parameters, for example
`CGAL::parameters::cylindricity_threshold(0.15).number_of_samples(500)`, has them all;
a chain of CGAL's usual parameters alone (`CGAL::parameters::number_of_samples(500)`)
is accepted too, with the package's parameters at their defaults. Users do not name
this type.
*/
template <typename T, typename Tag, typename Base = internal_np::No_property>
struct Decomposition_parameters : Named_function_parameters<T, Tag, Base>
{
  /// \cond SKIP_IN_MANUAL
  using Named = Named_function_parameters<T, Tag, Base>;
  using self = Decomposition_parameters<T, Tag, Base>;
  using Named::Named;

#define CGAL_add_named_parameter(X, Y, Z)                               \
  template <typename K>                                                 \
  Decomposition_parameters<K, internal_np::X, self> Z(const K& k) const \
  {                                                                     \
    return Decomposition_parameters<K, internal_np::X, self>(k, *this); \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

#define CGAL_GCD_PARAMETER(TAG, NAME)                                     \
  template <typename K>                                                   \
  Decomposition_parameters<K, internal_np::TAG, self> NAME(const K& k) const \
  {                                                                       \
    return Decomposition_parameters<K, internal_np::TAG, self>(k, *this); \
  }
  CGAL_GCD_PARAMETERS
#undef CGAL_GCD_PARAMETER
  /// \endcond
};

}  // namespace Generalized_cylinder_decomposition

namespace parameters {

/// \cond SKIP_IN_MANUAL
#define CGAL_GCD_PARAMETER(TAG, NAME)                                                                   \
  template <typename K>                                                                                 \
  Generalized_cylinder_decomposition::Decomposition_parameters<K, internal_np::TAG> NAME(const K& k)     \
  {                                                                                                     \
    return Generalized_cylinder_decomposition::Decomposition_parameters<K, internal_np::TAG>(k);         \
  }
CGAL_GCD_PARAMETERS
#undef CGAL_GCD_PARAMETER
/// \endcond

}  // namespace parameters
}  // namespace CGAL

#undef CGAL_GCD_PARAMETERS

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_NAMED_PARAMETERS_H
