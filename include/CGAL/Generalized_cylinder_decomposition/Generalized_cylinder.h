// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_GENERALIZED_CYLINDER_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_GENERALIZED_CYLINDER_H

#include <CGAL/Generalized_cylinder_decomposition/Cross_section.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

One part of a decomposition, as `CGAL::generalized_cylinder_decomposition()` writes it
to its `generalized_cylinders` output iterator: the faces of the part, and the
skeleton+profile description the cylindricity measure chose for it.

Points are in the input's coordinates; the measure's values are in units of the
normalized shape (bounding-box diagonal 1).

\tparam TriangleMesh the mesh type of the decomposition
\tparam GeomTraits a model of `GeneralizedCylinderDecompositionTraits`
*/
template <class TriangleMesh, class GeomTraits>
struct Generalized_cylinder
{
  /// \name Types
  /// @{

  /// the face descriptor of the mesh
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// the point type
  using Point_3 = typename GeomTraits::Point_3;
  /// a cross-section of the mesh
  using Section = Cross_section<GeomTraits>;
  /// a profile rectified into its plane: 2D points about its centroid
  using Rectified_profile = std::vector<std::array<double, 2>>;
  /// @}

  /// the part id, the value of the face-part map on `faces`
  std::size_t part = 0;
  /// the faces of the part; in an overlapping cover, those it covers (they may be in other parts too)
  std::vector<face_descriptor> faces;
  /// the axis polyline, through the points of its dense cross-sections
  std::vector<Point_3> axis;
  /// indices in `axis` of the axis control points the straightness inserted, ends included
  std::vector<std::size_t> axis_control_points;
  /// the control profiles, as 3D cross-sections of the mesh, along the axis
  std::vector<Section> control_sections;
  /// the same control profiles rectified and resampled, as the profile variation compares them
  std::vector<Rectified_profile> control_profiles;
  /// the cylindricity `straightness + alpha * profile_variation`; the part's cost in the
  /// cover is `cylindricity + joint_cost`. For a part that is a joint alone
  /// (`chained_cylinders` 0), the price of the simplest cylinder with its profile, while
  /// `straightness` and `profile_variation` are what the measure found on its sections
  double cylindricity = std::numeric_limits<double>::infinity();
  /// what the joints the part took cost it: the area of theirs that its profiles do not
  /// describe, as a share of the mesh's area, times the cost of a part the measure cannot
  /// describe (0 when it took none, or only joints its profiles pass through)
  double joint_cost = 0.;
  /// the straightness term `Es`
  double straightness = std::numeric_limits<double>::infinity();
  /// the profile variation term `Ev`
  double profile_variation = std::numeric_limits<double>::infinity();
  /// false for a part the measure could not describe (a region with no cylinder on it);
  /// its axis and profiles are then empty and `cylindricity` is the cost it was given
  bool is_measured = false;
  /// how many cylinders were chained into this part through joints (1 for a single one,
  /// 0 for a part that is a joint alone)
  std::size_t chained_cylinders = 0;
  /// for a hollow part (a cup, a pipe), whose description follows its outer wall: the
  /// description of each wall inside it (paper, Figure 15), whose faces are among `faces`
  /// and whose `part` is this part's; empty otherwise
  std::vector<Generalized_cylinder> inner_walls;
};

}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_GENERALIZED_CYLINDER_H
