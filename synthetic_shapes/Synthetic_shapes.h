// Synthetic shapes with ground truth, shared by the tests, the benchmarks and the
// examples of the Generalized_cylinder_decomposition package.
//
// Every shape is a closed, outward-oriented, manifold triangle mesh made of one or more
// generalized cylinders: a 2D profile swept along a 3D axis. Shapes of several parts are
// joined by CGAL's corefinement, and each face of the result keeps the index of the part
// whose surface it lies on, in the face property map "f:part".
//
// This library is a test fixture, not part of the package's API.

#ifndef GCD_SYNTHETIC_SHAPES_H
#define GCD_SYNTHETIC_SHAPES_H

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace Synthetic_shapes {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_2 = Kernel::Point_2;
using Point_3 = Kernel::Point_3;
using Vector_3 = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point_3>;
using face_descriptor = Mesh::Face_index;
using Transformation = CGAL::Aff_transformation_3<Kernel>;

/// The rotation by `angle` radians about the line through the origin along `axis`
/// (Rodrigues' formula), then the translation by `translation`.
Transformation rigid_motion(const Vector_3& axis, double angle, const Vector_3& translation = Vector_3(0, 0, 0));

/// The rotation that takes +z to the direction of `direction`, about their common normal.
Transformation rotation_from_z(const Vector_3& direction);

/// Name of the face property that holds the ground-truth part of a face.
inline const std::string& part_property_name()
{
  static const std::string name = "f:part";
  return name;
}

/// A closed planar curve around the origin, as a function of the curve parameter
/// `s` in [0, 1) and of the axis parameter `t` in [0, 1] (so that it may vary along the
/// axis). It must be star-shaped with respect to the origin: caps are fans from there.
struct Profile_curve
{
  std::function<Point_2(double s, double t)> point;
  /// Parameters that must be vertices of the swept mesh (corners of a polygon), sorted.
  std::vector<double> corners;
};

Profile_curve circle(double radius);
Profile_curve ellipse(double semi_axis_u, double semi_axis_v);
/// Non-convex star with `tips` points, alternating between the two radii.
Profile_curve star(std::size_t tips, double inner_radius, double outer_radius);
/// Axis-aligned rectangle centred on the origin.
Profile_curve rectangle(double width, double height);
/// A circle whose radius is `radius(t)` along the axis.
Profile_curve circle_with_radius(std::function<double(double)> radius);

/// A regular 3D curve, as a function of its parameter `t` in [0, 1].
struct Axis_curve
{
  std::function<Point_3(double t)> point;
};

Axis_curve straight_axis(const Point_3& start, const Point_3& end);
/// Arc of the circle of centre `center` in the plane spanned by the orthonormal
/// `u`, `v`, from angle `start_angle` to `end_angle` (radians).
Axis_curve circular_arc_axis(const Point_3& center, double radius, const Vector_3& u,
                             const Vector_3& v, double start_angle, double end_angle);
/// Helix around the z axis through the origin.
Axis_curve helix_axis(double radius, double pitch, double turns);
/// Centripetal Catmull-Rom spline through the control points (at least two).
Axis_curve spline_axis(const std::vector<Point_3>& control_points);

struct Sweep_options
{
  /// Number of vertices around every ring.
  std::size_t vertices_around = 48;
  /// Number of rings along the axis; 0 chooses it so that triangles are close to
  /// equilateral.
  std::size_t rings_along = 0;
  /// Close both ends with a fan of triangles.
  bool capped = true;
  /// Rotation of the profile about the axis from start to end (radians).
  double twist = 0.;
};

/// The profile swept along the axis with rotation-minimizing frames. The result is
/// outward oriented. With `capped`, it is closed.
Mesh sweep(const Profile_curve& profile, const Axis_curve& axis,
           const Sweep_options& options = Sweep_options());

/// A mesh with the ground-truth part of each face in the property "f:part".
struct Labeled_shape
{
  std::string name;
  Mesh mesh;
  std::vector<std::string> part_names;
  /// Number of parts a generalized cylinder decomposition is expected to find; for an
  /// overlapping cover, see `expected_overlapping_parts`.
  std::size_t expected_parts = 1;
  std::size_t expected_overlapping_parts = 1;
  /// The axis each part was swept along, as a polyline, in part order; empty for the
  /// shapes whose parts are not all sweeps.
  std::vector<std::vector<Point_3>> part_axes;

  std::size_t part_of(face_descriptor f) const;
};

/// A single part.
Labeled_shape single_part(const std::string& name, Mesh mesh);

/// Union of closed parts by corefinement; every face of the result keeps the index of
/// the part it comes from. Throws `std::runtime_error` if CGAL cannot compute a union.
Labeled_shape union_of_parts(const std::string& name, std::vector<Mesh> parts,
                             std::vector<std::string> part_names);

/// The closed mesh `solid` with the closed mesh `hole` taken away, by corefinement.
/// Throws `std::runtime_error` if CGAL cannot compute the difference.
Mesh difference(Mesh solid, Mesh hole);

/// A box of the given extents along x, y and z centred on `center`, its faces
/// triangulated finely enough to be sliced (a rectangle swept along z).
Mesh box(const Point_3& center, double along_x, double along_y, double along_z);

/// The ellipsoid of the given semi-axes along x, y and z centred on `center`, closed,
/// triangulated evenly (a subdivided icosahedron).
Mesh ellipsoid(const Point_3& center, double along_x, double along_y, double along_z);

// -- The catalogue -------------------------------------------------------------------
// Sizes: every shape fits in a box of diagonal about 1 to 3; none is normalized.

Labeled_shape straight_tube(std::size_t vertices_around = 48);
/// A tube of fixed length whose axis is a circular arc of `bend_angle` radians.
Labeled_shape bent_tube(double bend_angle, std::size_t vertices_around = 48);
Labeled_shape quarter_torus();
Labeled_shape helix_tube();
Labeled_shape spline_tube();
Labeled_shape cone();
Labeled_shape vase();
Labeled_shape ellipse_tube();
Labeled_shape star_extrusion();
Labeled_shape flat_box();
Labeled_shape t_junction();
Labeled_shape x_junction();
Labeled_shape y_junction();
Labeled_shape four_legged_animal();
Labeled_shape table();

/// A shape of the catalogue, by name, and how to make it.
struct Catalogue_entry
{
  std::string name;
  std::function<Labeled_shape()> make;
};

/// The catalogue, in the order above (the bent tube at 90 degrees).
const std::vector<Catalogue_entry>& catalogue_entries();
/// The shapes of the cases the catalogue lacks, each at several sizes and proportions, so
/// that a mechanism tuned to one of them shows up as failing on its neighbours:
/// - `cup_wall_*`: a hollow cup with a handle, walls from thin to thick (2 parts);
/// - `pipe_wall_*`: a hollow pipe open at both ends (1 part: both walls are one cylinder);
/// - `rod_on_drum_*`: a thin rod standing on a wide, short drum (2 parts);
/// - `peg_on_plate_*`: a thin peg standing on a flat plate (2 parts);
/// - `paddle_*`: a flat blade with a handle in its plane (2 parts);
/// - `finned_body_*`: an elongated body with a dorsal fin and two side fins (4 parts);
/// - `limbed_body_*`: an ellipsoid body, from round to elongated, with four limbs (5
///   parts: a body that no cylinder describes is a part of its own).
/// Their names end with the varied dimension in thousandths of the unit.
const std::vector<Catalogue_entry>& proportions_catalogue_entries();
/// Every shape of `proportions_catalogue_entries()`, made.
std::vector<Labeled_shape> proportions_catalogue();

/// The names of the catalogue's shapes, in order.
std::vector<std::string> catalogue_names();
/// Every shape of the catalogue, made.
std::vector<Labeled_shape> catalogue();

}  // namespace Synthetic_shapes

#endif  // GCD_SYNTHETIC_SHAPES_H
