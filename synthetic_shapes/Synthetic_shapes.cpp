#include "Synthetic_shapes.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>

namespace Synthetic_shapes {

namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

constexpr double pi = 3.14159265358979323846;

using Part_map = Mesh::Property_map<face_descriptor, std::size_t>;

// cos and sin of 2*pi*s, exact at multiples of a quarter turn, so that meshes with a
// multiple of four vertices around have vertices exactly on their symmetry planes.
Point_2 unit_circle_point(double s)
{
  const double quarters = 4. * (s - std::floor(s));
  const int quadrant = static_cast<int>(std::floor(quarters)) % 4;
  const double angle = (quarters - std::floor(quarters)) * pi / 2.;
  const double c = std::cos(angle);
  const double sn = std::sin(angle);
  switch (quadrant) {
    case 0: return Point_2(c, sn);
    case 1: return Point_2(-sn, c);
    case 2: return Point_2(-c, -sn);
    default: return Point_2(sn, -c);
  }
}

Vector_3 normalized(const Vector_3& v)
{
  return v / std::sqrt(v.squared_length());
}

Vector_3 any_orthogonal_unit_vector(const Vector_3& t)
{
  const double ax = std::abs(t.x()), ay = std::abs(t.y()), az = std::abs(t.z());
  const Vector_3 e = (ax <= ay && ax <= az) ? Vector_3(1, 0, 0)
                   : (ay <= az)             ? Vector_3(0, 1, 0)
                                            : Vector_3(0, 0, 1);
  return normalized(CGAL::cross_product(t, e));
}

Vector_3 tangent_at(const Axis_curve& axis, double t)
{
  const double h = 1e-6;
  const double t0 = std::max(0., t - h), t1 = std::min(1., t + h);
  return normalized(axis.point(t1) - axis.point(t0));
}

// Axis parameters of `count` points equally spaced in arc length, and the length.
std::pair<std::vector<double>, double> arc_length_parameters(const Axis_curve& axis,
                                                             std::size_t count)
{
  const std::size_t table_size = 4096;
  std::vector<double> length(table_size + 1, 0.);
  Point_3 previous = axis.point(0.);
  for (std::size_t i = 1; i <= table_size; ++i) {
    const Point_3 p = axis.point(double(i) / table_size);
    length[i] = length[i - 1] + std::sqrt(CGAL::squared_distance(previous, p));
    previous = p;
  }
  std::vector<double> parameters(count);
  for (std::size_t j = 0; j < count; ++j) {
    const double target = length.back() * double(j) / double(count - 1);
    const auto it = std::lower_bound(length.begin(), length.end(), target);
    const std::size_t i = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - length.begin(), 1),
                                                table_size);
    const double span = length[i] - length[i - 1];
    const double local = span > 0. ? (target - length[i - 1]) / span : 0.;
    parameters[j] = (double(i - 1) + std::clamp(local, 0., 1.)) / table_size;
  }
  parameters.front() = 0.;
  parameters.back() = 1.;
  return {parameters, length.back()};
}

struct Frame
{
  Point_3 origin;
  Vector_3 tangent, normal, binormal;
};

// Rotation-minimizing frames by the double reflection method (Wang et al. 2008),
// computed on a finer subdivision than the rings for accuracy.
std::vector<Frame> rotation_minimizing_frames(const Axis_curve& axis,
                                              const std::vector<double>& parameters)
{
  const std::size_t substeps = 8;
  std::vector<Frame> frames;
  frames.reserve(parameters.size());
  Frame current{axis.point(parameters[0]), tangent_at(axis, parameters[0]), {}, {}};
  current.normal = any_orthogonal_unit_vector(current.tangent);
  current.binormal = CGAL::cross_product(current.tangent, current.normal);
  frames.push_back(current);
  for (std::size_t j = 1; j < parameters.size(); ++j) {
    for (std::size_t k = 1; k <= substeps; ++k) {
      const double t = parameters[j - 1] + (parameters[j] - parameters[j - 1]) * double(k) / substeps;
      const Point_3 x = axis.point(t);
      const Vector_3 tangent = tangent_at(axis, t);
      const Vector_3 v1 = x - current.origin;
      const double c1 = v1 * v1;
      Vector_3 normal = current.normal;
      if (c1 > 0.) {
        const Vector_3 rl = current.normal - (2. / c1) * (v1 * current.normal) * v1;
        const Vector_3 tl = current.tangent - (2. / c1) * (v1 * current.tangent) * v1;
        const Vector_3 v2 = tangent - tl;
        const double c2 = v2 * v2;
        normal = c2 > 0. ? rl - (2. / c2) * (v2 * rl) * v2 : rl;
      }
      normal = normalized(normal - (normal * tangent) * tangent);
      current = Frame{x, tangent, normal, CGAL::cross_product(tangent, normal)};
    }
    frames.push_back(current);
  }
  return frames;
}

// Curve parameters of the vertices around a ring: every corner is a vertex, and the
// remaining vertices are spread over the pieces between corners by their length.
std::vector<double> ring_parameters(const Profile_curve& profile, std::size_t count)
{
  std::vector<double> parameters;
  if (profile.corners.empty()) {
    for (std::size_t k = 0; k < count; ++k) parameters.push_back(double(k) / double(count));
    return parameters;
  }
  const std::size_t pieces = profile.corners.size();
  if (count < pieces) throw std::invalid_argument("fewer vertices around than profile corners");
  std::vector<double> piece_length(pieces);
  double total = 0.;
  for (std::size_t i = 0; i < pieces; ++i) {
    const double a = profile.corners[i];
    const double b = i + 1 < pieces ? profile.corners[i + 1] : profile.corners[0] + 1.;
    piece_length[i] = std::sqrt(CGAL::squared_distance(profile.point(a, 0.5), profile.point(b, 0.5)));
    total += piece_length[i];
  }
  std::size_t assigned = 0;
  for (std::size_t i = 0; i < pieces; ++i) {
    const double a = profile.corners[i];
    const double b = i + 1 < pieces ? profile.corners[i + 1] : profile.corners[0] + 1.;
    const std::size_t remaining_pieces = pieces - i - 1;
    std::size_t n = std::max<std::size_t>(1, std::size_t(std::lround(count * piece_length[i] / total)));
    n = std::min(n, count - assigned - remaining_pieces);
    if (i + 1 == pieces) n = count - assigned;
    for (std::size_t k = 0; k < n; ++k) {
      const double s = a + (b - a) * double(k) / double(n);
      parameters.push_back(s - std::floor(s));
    }
    assigned += n;
  }
  return parameters;
}

double profile_perimeter(const Profile_curve& profile, double t)
{
  const std::size_t n = 512;
  double perimeter = 0.;
  for (std::size_t k = 0; k < n; ++k)
    perimeter += std::sqrt(CGAL::squared_distance(profile.point(double(k) / n, t),
                                                  profile.point(double(k + 1) / n, t)));
  return perimeter;
}

// Keeps the ground-truth part of every face through a corefinement: split faces inherit
// the part of the face they come from, copied faces that of their source.
class Part_keeping_visitor : public PMP::Corefinement::Default_visitor<Mesh>
{
public:
  void before_subface_creations(face_descriptor f_old, Mesh& tm)
  {
    split_part_ = part_map(tm)[f_old];
  }
  void after_subface_created(face_descriptor f_new, Mesh& tm)
  {
    part_map(tm)[f_new] = split_part_;
  }
  void after_face_copy(face_descriptor f_old, const Mesh& source, face_descriptor f_new,
                       Mesh& target)
  {
    part_map(target)[f_new] = part_map(source)[f_old];
  }

private:
  static Part_map part_map(const Mesh& tm)
  {
    auto map = tm.property_map<face_descriptor, std::size_t>(part_property_name());
    if (!map.second) throw std::logic_error("mesh without a part property in a union");
    return map.first;
  }

  std::size_t split_part_ = 0;
};

Part_map add_part_map(Mesh& mesh, std::size_t part)
{
  return mesh.add_property_map<face_descriptor, std::size_t>(part_property_name(), part).first;
}

// The mesh rebuilt with its vertices sorted by their points and its faces by their
// vertices. Corefinement does not output its elements in the same order from one run to
// the next; this order depends on the geometry and the connectivity alone.
Mesh in_canonical_order(const Mesh& mesh)
{
  using Vertex = Mesh::Vertex_index;
  std::vector<Vertex> vertices(mesh.vertices().begin(), mesh.vertices().end());
  std::sort(vertices.begin(), vertices.end(),
            [&](Vertex a, Vertex b) { return mesh.point(a) < mesh.point(b); });
  std::vector<std::size_t> rank(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  for (std::size_t i = 0; i < vertices.size(); ++i) rank[vertices[i]] = i;

  struct Face_record
  {
    std::array<std::size_t, 3> vertices;
    std::size_t part;
  };
  const Part_map parts = mesh.property_map<face_descriptor, std::size_t>(part_property_name()).first;
  std::vector<Face_record> records;
  for (face_descriptor f : mesh.faces()) {
    Face_record record{{}, parts[f]};
    std::size_t k = 0;
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) record.vertices[k++] = rank[v];
    std::rotate(record.vertices.begin(), std::min_element(record.vertices.begin(), record.vertices.end()),
                record.vertices.end());
    records.push_back(record);
  }
  std::sort(records.begin(), records.end(),
            [](const Face_record& a, const Face_record& b) { return a.vertices < b.vertices; });

  Mesh result;
  std::vector<Vertex> added;
  for (Vertex v : vertices) added.push_back(result.add_vertex(mesh.point(v)));
  Part_map result_parts = add_part_map(result, 0);
  for (const Face_record& record : records) {
    const face_descriptor f = result.add_face(added[record.vertices[0]], added[record.vertices[1]],
                                              added[record.vertices[2]]);
    result_parts[f] = record.part;
  }
  return result;
}

}  // namespace

// -- Motions ---------------------------------------------------------------------------

Transformation rigid_motion(const Vector_3& axis, double angle, const Vector_3& translation)
{
  const Vector_3 k = normalized(axis);
  const double c = std::cos(angle), s = std::sin(angle), t = 1. - c;
  return Transformation(c + k.x() * k.x() * t, k.x() * k.y() * t - k.z() * s, k.x() * k.z() * t + k.y() * s,
                        translation.x(), k.y() * k.x() * t + k.z() * s, c + k.y() * k.y() * t,
                        k.y() * k.z() * t - k.x() * s, translation.y(), k.z() * k.x() * t - k.y() * s,
                        k.z() * k.y() * t + k.x() * s, c + k.z() * k.z() * t, translation.z());
}

Transformation rotation_from_z(const Vector_3& direction)
{
  const Vector_3 d = normalized(direction);
  const Vector_3 normal = CGAL::cross_product(Vector_3(0, 0, 1), d);
  const double s = std::sqrt(normal.squared_length());
  if (s < 1e-15) return d.z() > 0 ? Transformation(CGAL::IDENTITY) : rigid_motion(Vector_3(1, 0, 0), pi);
  return rigid_motion(normal, std::atan2(s, d.z()));
}

// -- Profiles --------------------------------------------------------------------------

Profile_curve circle(double radius)
{
  return circle_with_radius([radius](double) { return radius; });
}

Profile_curve circle_with_radius(std::function<double(double)> radius)
{
  return Profile_curve{[radius](double s, double t) {
                         const Point_2 p = unit_circle_point(s);
                         const double r = radius(t);
                         return Point_2(r * p.x(), r * p.y());
                       },
                       {}};
}

Profile_curve ellipse(double semi_axis_u, double semi_axis_v)
{
  return Profile_curve{[=](double s, double) {
                         const Point_2 p = unit_circle_point(s);
                         return Point_2(semi_axis_u * p.x(), semi_axis_v * p.y());
                       },
                       {}};
}

Profile_curve star(std::size_t tips, double inner_radius, double outer_radius)
{
  const std::size_t corners = 2 * tips;
  auto corner_point = [=](std::size_t i) {
    const Point_2 p = unit_circle_point(double(i % corners) / double(corners));
    const double r = (i % 2 == 0) ? outer_radius : inner_radius;
    return Point_2(r * p.x(), r * p.y());
  };
  Profile_curve profile;
  profile.point = [=](double s, double) {
    const double x = (s - std::floor(s)) * double(corners);
    const std::size_t i = std::min<std::size_t>(std::size_t(x), corners - 1);
    const double local = x - double(i);
    const Point_2 a = corner_point(i), b = corner_point(i + 1);
    return Point_2(a.x() + local * (b.x() - a.x()), a.y() + local * (b.y() - a.y()));
  };
  for (std::size_t i = 0; i < corners; ++i) profile.corners.push_back(double(i) / double(corners));
  return profile;
}

Profile_curve rectangle(double width, double height)
{
  const double perimeter = 2. * (width + height);
  const std::array<double, 5> at = {0., height / perimeter, (height + width) / perimeter,
                                    (2. * height + width) / perimeter, 1.};
  const std::array<Point_2, 5> corner = {Point_2(width / 2, -height / 2), Point_2(width / 2, height / 2),
                                         Point_2(-width / 2, height / 2), Point_2(-width / 2, -height / 2),
                                         Point_2(width / 2, -height / 2)};
  Profile_curve profile;
  profile.point = [=](double s, double) {
    s -= std::floor(s);
    std::size_t i = 0;
    while (i < 3 && s >= at[i + 1]) ++i;
    const double local = (s - at[i]) / (at[i + 1] - at[i]);
    return Point_2(corner[i].x() + local * (corner[i + 1].x() - corner[i].x()),
                   corner[i].y() + local * (corner[i + 1].y() - corner[i].y()));
  };
  profile.corners.assign(at.begin(), at.begin() + 4);
  return profile;
}

// -- Axes ------------------------------------------------------------------------------

Axis_curve straight_axis(const Point_3& start, const Point_3& end)
{
  return Axis_curve{[=](double t) { return start + t * (end - start); }};
}

Axis_curve circular_arc_axis(const Point_3& center, double radius, const Vector_3& u,
                             const Vector_3& v, double start_angle, double end_angle)
{
  return Axis_curve{[=](double t) {
    const double angle = start_angle + t * (end_angle - start_angle);
    return center + radius * (std::cos(angle) * u + std::sin(angle) * v);
  }};
}

Axis_curve helix_axis(double radius, double pitch, double turns)
{
  return Axis_curve{[=](double t) {
    const double angle = 2. * pi * turns * t;
    return Point_3(radius * std::cos(angle), radius * std::sin(angle), pitch * turns * t);
  }};
}

Axis_curve spline_axis(const std::vector<Point_3>& control_points)
{
  if (control_points.size() < 2) throw std::invalid_argument("a spline needs two control points");
  std::vector<Point_3> p;
  p.push_back(control_points[0] + (control_points[0] - control_points[1]));
  p.insert(p.end(), control_points.begin(), control_points.end());
  const std::size_t n = control_points.size();
  p.push_back(control_points[n - 1] + (control_points[n - 1] - control_points[n - 2]));
  return Axis_curve{[p, n](double t) {
    const double x = std::clamp(t, 0., 1.) * double(n - 1);
    const std::size_t i = std::min<std::size_t>(std::size_t(x), n - 2);
    const double u = x - double(i);
    // Centripetal Catmull-Rom on p[i], p[i+1], p[i+2], p[i+3] (Barry-Goldman pyramid).
    const Point_3* q = &p[i];
    double knot[4] = {0., 0., 0., 0.};
    for (int k = 1; k < 4; ++k)
      knot[k] = knot[k - 1] + std::max(1e-12, std::pow(CGAL::squared_distance(q[k - 1], q[k]), 0.25));
    const double s = knot[1] + u * (knot[2] - knot[1]);
    auto lerp = [](const Point_3& a, const Point_3& b, double ta, double tb, double x0) {
      return a + ((x0 - ta) / (tb - ta)) * (b - a);
    };
    const Point_3 a1 = lerp(q[0], q[1], knot[0], knot[1], s);
    const Point_3 a2 = lerp(q[1], q[2], knot[1], knot[2], s);
    const Point_3 a3 = lerp(q[2], q[3], knot[2], knot[3], s);
    const Point_3 b1 = lerp(a1, a2, knot[0], knot[2], s);
    const Point_3 b2 = lerp(a2, a3, knot[1], knot[3], s);
    return lerp(b1, b2, knot[1], knot[2], s);
  }};
}

// -- Sweep -----------------------------------------------------------------------------

Mesh sweep(const Profile_curve& profile, const Axis_curve& axis, const Sweep_options& options)
{
  if (options.vertices_around < 3) throw std::invalid_argument("a ring needs three vertices");
  const std::vector<double> around = ring_parameters(profile, options.vertices_around);
  std::size_t rings = options.rings_along;
  if (rings == 0) {
    const double length = arc_length_parameters(axis, 2).second;
    const double spacing = profile_perimeter(profile, 0.5) / double(around.size());
    // Rings at the height of an equilateral triangle over the ring spacing.
    rings = std::max<std::size_t>(2, std::size_t(std::lround(length / (spacing * 0.866))) + 1);
  }
  const std::vector<double> along = arc_length_parameters(axis, rings).first;
  const std::vector<Frame> frames = rotation_minimizing_frames(axis, along);

  Mesh mesh;
  std::vector<std::vector<Mesh::Vertex_index>> ring(rings);
  for (std::size_t j = 0; j < rings; ++j) {
    const double t = along[j];
    const double twist = options.twist * t;
    const double c = std::cos(twist), s = std::sin(twist);
    for (double u : around) {
      const Point_2 p = profile.point(u, t);
      const double x = c * p.x() - s * p.y(), y = s * p.x() + c * p.y();
      ring[j].push_back(mesh.add_vertex(frames[j].origin + x * frames[j].normal + y * frames[j].binormal));
    }
  }
  const std::size_t n = around.size();
  for (std::size_t j = 0; j + 1 < rings; ++j)
    for (std::size_t k = 0; k < n; ++k) {
      const auto a = ring[j][k], b = ring[j][(k + 1) % n];
      const auto c = ring[j + 1][(k + 1) % n], d = ring[j + 1][k];
      mesh.add_face(a, b, c);
      mesh.add_face(a, c, d);
    }
  if (options.capped) {
    const auto start = mesh.add_vertex(frames.front().origin);
    const auto end = mesh.add_vertex(frames.back().origin);
    for (std::size_t k = 0; k < n; ++k) {
      mesh.add_face(start, ring.front()[(k + 1) % n], ring.front()[k]);
      mesh.add_face(end, ring.back()[k], ring.back()[(k + 1) % n]);
    }
    if (!PMP::is_outward_oriented(mesh)) PMP::reverse_face_orientations(mesh);
  }
  return mesh;
}

// -- Labeled shapes --------------------------------------------------------------------

std::size_t Labeled_shape::part_of(face_descriptor f) const
{
  const auto map = mesh.property_map<face_descriptor, std::size_t>(part_property_name());
  if (!map.second) throw std::logic_error("shape without ground truth");
  return map.first[f];
}

Labeled_shape single_part(const std::string& name, Mesh mesh)
{
  Labeled_shape shape;
  shape.name = name;
  shape.mesh = std::move(mesh);
  add_part_map(shape.mesh, 0);
  shape.part_names = {name};
  return shape;
}

Labeled_shape union_of_parts(const std::string& name, std::vector<Mesh> parts,
                             std::vector<std::string> part_names)
{
  if (parts.empty() || parts.size() != part_names.size())
    throw std::invalid_argument("union_of_parts: one name per part is needed");
  for (std::size_t i = 0; i < parts.size(); ++i) add_part_map(parts[i], i);

  Mesh accumulated = std::move(parts[0]);
  for (std::size_t i = 1; i < parts.size(); ++i) {
    Mesh result;
    add_part_map(result, 0);
    Part_keeping_visitor visitor;
    if (!PMP::corefine_and_compute_union(accumulated, parts[i], result,
                                         CGAL::parameters::visitor(visitor)))
      throw std::runtime_error("union_of_parts: corefinement failed for part " + part_names[i]);
    accumulated = std::move(result);
  }
  accumulated = in_canonical_order(accumulated);

  Labeled_shape shape;
  shape.name = name;
  shape.mesh = std::move(accumulated);
  shape.part_names = std::move(part_names);
  shape.expected_parts = shape.part_names.size();
  shape.expected_overlapping_parts = shape.expected_parts;
  return shape;
}

Mesh difference(Mesh solid, Mesh hole)
{
  Mesh result;
  // in_canonical_order reads the parts. Added after the corefinement instead, a few
  // faces of pipe_wall_020 came out triangulated otherwise: CGAL 5.5's corefinement of
  // these shapes depends on more than its input (cup_wall_060 changed with nothing but
  // the allocations made before it), which the canonical order cannot undo.
  add_part_map(result, 0);
  if (!PMP::corefine_and_compute_difference(solid, hole, result))
    throw std::runtime_error("difference: corefinement failed");
  Mesh ordered = in_canonical_order(result);
  // no part yet: union_of_parts gives it one
  Part_map parts = ordered.property_map<face_descriptor, std::size_t>(part_property_name()).first;
  ordered.remove_property_map(parts);
  return ordered;
}

Mesh box(const Point_3& center, double along_x, double along_y, double along_z)
{
  // Edges around of about a twentieth of the longer side, sixteen at least; a rectangle
  // swept along z has its width along y and its height along x.
  const double edge = std::max(along_x, along_y) / 20.;
  const double perimeter = 2. * (along_x + along_y);
  Sweep_options options;
  options.vertices_around = std::max<std::size_t>(16, std::size_t(std::lround(perimeter / edge)));
  const Vector_3 half(0, 0, along_z / 2.);
  return sweep(rectangle(along_y, along_x), straight_axis(center - half, center + half), options);
}

Mesh ellipsoid(const Point_3& center, double along_x, double along_y, double along_z)
{
  // an icosahedron refined by Loop subdivision, 5,120 faces of near equal size, pushed
  // out onto the ellipsoid
  Mesh mesh;
  CGAL::make_icosahedron(mesh, Point_3(0, 0, 0), 1.);
  CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(4));
  for (auto v : vertices(mesh)) {
    const Vector_3 d = mesh.point(v) - CGAL::ORIGIN;
    const Vector_3 u = d / std::sqrt(d.squared_length());
    mesh.point(v) = center + Vector_3(along_x * u.x(), along_y * u.y(), along_z * u.z());
  }
  return mesh;
}

// -- The catalogue ---------------------------------------------------------------------

namespace {

Sweep_options around(std::size_t vertices)
{
  Sweep_options options;
  options.vertices_around = vertices;
  return options;
}

Mesh tube(const Point_3& a, const Point_3& b, double radius, std::size_t vertices = 32)
{
  return sweep(circle(radius), straight_axis(a, b), around(vertices));
}

}  // namespace

Labeled_shape straight_tube(std::size_t vertices_around)
{
  Labeled_shape shape = single_part(
      "straight_tube", sweep(circle(0.1), straight_axis(Point_3(0, 0, 0), Point_3(0, 0, 1)), around(vertices_around)));
  shape.part_axes = {{Point_3(0, 0, 0), Point_3(0, 0, 1)}};
  return shape;
}

namespace {

std::vector<Point_3> sampled_axis(const Axis_curve& axis, std::size_t segments)
{
  std::vector<Point_3> points;
  for (std::size_t i = 0; i <= segments; ++i) points.push_back(axis.point(double(i) / double(segments)));
  return points;
}

}  // namespace

Labeled_shape bent_tube(double bend_angle, std::size_t vertices_around)
{
  const double length = 1.;
  if (bend_angle < 1e-9) {
    Labeled_shape shape = straight_tube(vertices_around);
    shape.name = "bent_tube";
    return shape;
  }
  const double radius = length / bend_angle;
  const Axis_curve axis = circular_arc_axis(Point_3(radius, 0, 0), radius, Vector_3(-1, 0, 0),
                                            Vector_3(0, 0, 1), 0., bend_angle);
  return single_part("bent_tube", sweep(circle(0.1), axis, around(vertices_around)));
}

Labeled_shape quarter_torus()
{
  const Axis_curve axis = circular_arc_axis(Point_3(0, 0, 0), 0.5, Vector_3(1, 0, 0),
                                            Vector_3(0, 1, 0), 0., pi / 2.);
  return single_part("quarter_torus", sweep(circle(0.1), axis, around(48)));
}

Labeled_shape helix_tube()
{
  return single_part("helix_tube", sweep(circle(0.08), helix_axis(0.3, 0.4, 1.5), around(32)));
}

Labeled_shape spline_tube()
{
  const Axis_curve axis = spline_axis({Point_3(0, 0, 0), Point_3(0.15, 0.05, 0.35), Point_3(0, 0.1, 0.7),
                                       Point_3(0.1, 0, 1.0)});
  return single_part("spline_tube", sweep(circle(0.07), axis, around(32)));
}

Labeled_shape cone()
{
  return single_part("cone", sweep(circle_with_radius([](double t) { return 0.15 - 0.1 * t; }),
                                   straight_axis(Point_3(0, 0, 0), Point_3(0, 0, 1)), around(48)));
}

Labeled_shape vase()
{
  const auto radius = [](double t) { return 0.14 + 0.06 * std::sin(1.5 * pi * t); };
  return single_part("vase", sweep(circle_with_radius(radius),
                                   straight_axis(Point_3(0, 0, 0), Point_3(0, 0, 1)), around(48)));
}

Labeled_shape ellipse_tube()
{
  return single_part("ellipse_tube", sweep(ellipse(0.15, 0.08),
                                           straight_axis(Point_3(0, 0, 0), Point_3(0, 0, 1)), around(48)));
}

Labeled_shape star_extrusion()
{
  return single_part("star_extrusion", sweep(star(5, 0.06, 0.15),
                                             straight_axis(Point_3(0, 0, 0), Point_3(0, 0, 1)), around(60)));
}

Labeled_shape flat_box()
{
  return single_part("flat_box", sweep(rectangle(1.0, 0.6),
                                       straight_axis(Point_3(0, 0, 0), Point_3(0, 0, 0.05)), around(64)));
}

Labeled_shape t_junction()
{
  Labeled_shape shape = union_of_parts(
      "t_junction",
      {tube(Point_3(-0.6, 0, 0), Point_3(0.6, 0, 0), 0.1), tube(Point_3(0, 0, 0), Point_3(0, 0, -0.8), 0.08)},
      {"bar", "stem"});
  shape.part_axes = {{Point_3(-0.6, 0, 0), Point_3(0.6, 0, 0)}, {Point_3(0, 0, 0), Point_3(0, 0, -0.8)}};
  return shape;
}

Labeled_shape x_junction()
{
  // The second tube is made of two halves, so that the ground truth is the exact cover
  // a decomposition should find; an overlapping cover may keep the second tube whole.
  Labeled_shape shape = union_of_parts(
      "x_junction",
      {tube(Point_3(-0.7, 0, 0), Point_3(0.7, 0, 0), 0.1), tube(Point_3(0, 0.02, 0), Point_3(0, 0.7, 0), 0.09),
       tube(Point_3(0, -0.02, 0), Point_3(0, -0.7, 0), 0.09)},
      {"first_tube", "second_tube_left", "second_tube_right"});
  shape.expected_overlapping_parts = 2;
  shape.part_axes = {{Point_3(-0.7, 0, 0), Point_3(0.7, 0, 0)},
                     {Point_3(0, 0.02, 0), Point_3(0, 0.7, 0)},
                     {Point_3(0, -0.02, 0), Point_3(0, -0.7, 0)}};
  return shape;
}

Labeled_shape y_junction()
{
  Labeled_shape shape = union_of_parts("y_junction",
                                       {tube(Point_3(0, 0, -0.8), Point_3(0, 0, 0), 0.1),
                                        tube(Point_3(0, 0, -0.12), Point_3(0.5, 0, 0.5), 0.07),
                                        tube(Point_3(0, 0, -0.12), Point_3(-0.5, 0, 0.5), 0.07)},
                                       {"stem", "right_branch", "left_branch"});
  shape.part_axes = {{Point_3(0, 0, -0.8), Point_3(0, 0, 0)},
                     {Point_3(0, 0, -0.12), Point_3(0.5, 0, 0.5)},
                     {Point_3(0, 0, -0.12), Point_3(-0.5, 0, 0.5)}};
  return shape;
}

Labeled_shape four_legged_animal()
{
  std::vector<Mesh> parts;
  std::vector<std::vector<Point_3>> axes;
  parts.push_back(tube(Point_3(-0.6, 0, 0), Point_3(0.6, 0, 0), 0.18, 48));
  axes.push_back({Point_3(-0.6, 0, 0), Point_3(0.6, 0, 0)});
  for (double x : {0.4, -0.4})
    for (double y : {0.09, -0.09}) {
      parts.push_back(tube(Point_3(x, y, 0), Point_3(x, y, -0.7), 0.06, 24));
      axes.push_back({Point_3(x, y, 0), Point_3(x, y, -0.7)});
    }
  const Axis_curve tail = spline_axis({Point_3(-0.5, 0, 0.05), Point_3(-0.8, 0, 0.15), Point_3(-1.0, 0, 0.35)});
  parts.push_back(sweep(circle(0.04), tail, around(16)));
  axes.push_back(sampled_axis(tail, 32));
  parts.push_back(tube(Point_3(0.5, 0, 0.05), Point_3(0.85, 0, 0.5), 0.07, 24));
  axes.push_back({Point_3(0.5, 0, 0.05), Point_3(0.85, 0, 0.5)});
  Labeled_shape shape = union_of_parts("four_legged_animal", std::move(parts),
                                       {"body", "front_left_leg", "front_right_leg", "back_left_leg",
                                        "back_right_leg", "tail", "neck"});
  shape.part_axes = std::move(axes);
  return shape;
}

Labeled_shape table()
{
  std::vector<Mesh> parts;
  std::vector<std::vector<Point_3>> axes;
  parts.push_back(sweep(rectangle(1.2, 0.8), straight_axis(Point_3(0, 0, 0.7), Point_3(0, 0, 0.76)),
                        around(96)));
  // the top as a cylinder along its length, its profile the 0.8 x 0.06 rectangle: the
  // description with the longest axis, which the description length C favours. The
  // rectangle's width runs along y (the frame of a vertical axis), so the length does.
  axes.push_back({Point_3(0, -0.6, 0.73), Point_3(0, 0.6, 0.73)});
  for (double x : {0.5, -0.5})
    for (double y : {0.3, -0.3}) {
      parts.push_back(tube(Point_3(x, y, 0), Point_3(x, y, 0.73), 0.04, 16));
      axes.push_back({Point_3(x, y, 0), Point_3(x, y, 0.73)});
    }
  Labeled_shape shape = union_of_parts("table", std::move(parts), {"top", "leg_1", "leg_2", "leg_3", "leg_4"});
  shape.part_axes = std::move(axes);
  return shape;
}

const std::vector<Catalogue_entry>& catalogue_entries()
{
  static const std::vector<Catalogue_entry> entries = {
      {"straight_tube", [] { return straight_tube(); }},
      {"bent_tube", [] { return bent_tube(pi / 2.); }},
      {"quarter_torus", quarter_torus},
      {"helix_tube", helix_tube},
      {"spline_tube", spline_tube},
      {"cone", cone},
      {"vase", vase},
      {"ellipse_tube", ellipse_tube},
      {"star_extrusion", star_extrusion},
      {"flat_box", flat_box},
      {"t_junction", t_junction},
      {"x_junction", x_junction},
      {"y_junction", y_junction},
      {"four_legged_animal", four_legged_animal},
      {"table", table},
  };
  return entries;
}

// -- The catalogue of proportions -------------------------------------------------------

namespace {

// Every shape of `entries`, made.
std::vector<Labeled_shape> made(const std::vector<Catalogue_entry>& entries)
{
  std::vector<Labeled_shape> shapes;
  for (const Catalogue_entry& entry : entries) shapes.push_back(entry.make());
  return shapes;
}

// `prefix` and the dimensions in thousandths of the unit, three digits each.
std::string named(const std::string& prefix, std::initializer_list<double> dimensions)
{
  std::string name = prefix;
  for (double dimension : dimensions) {
    const std::string digits = std::to_string(std::lround(dimension * 1000.));
    name += "_" + std::string(digits.size() < 3 ? 3 - digits.size() : 0, '0') + digits;
  }
  return name;
}

// A cup of outer radius 0.2 and height 0.6 whose wall and bottom are `wall` thick, with
// a handle whose ends sit in the middle of the wall.
Labeled_shape cup(const std::string& name, double wall)
{
  const double outer = 0.2, handle_radius = 0.15;
  Mesh body = difference(tube(Point_3(0, 0, 0), Point_3(0, 0, 0.6), outer, 48),
                         tube(Point_3(0, 0, wall), Point_3(0, 0, 0.7), outer - wall, 48));
  const double end_angle = std::acos(-(wall / 2.) / handle_radius);
  Mesh handle = sweep(circle(0.03),
                      circular_arc_axis(Point_3(outer, 0, 0.3), handle_radius, Vector_3(1, 0, 0),
                                        Vector_3(0, 0, 1), -end_angle, end_angle),
                      around(24));
  return union_of_parts(name, {std::move(body), std::move(handle)}, {"body", "handle"});
}

// A pipe of outer radius 0.15 and length 1, open at both ends.
Labeled_shape pipe(const std::string& name, double wall)
{
  const double outer = 0.15;
  Labeled_shape shape = single_part(name,
                                    difference(tube(Point_3(0, 0, 0), Point_3(0, 0, 1), outer, 48),
                                               tube(Point_3(0, 0, -0.1), Point_3(0, 0, 1.1), outer - wall, 48)));
  shape.part_axes = {{Point_3(0, 0, 0), Point_3(0, 0, 1)}};
  return shape;
}

// A rod of radius `radius` standing 0.5 high on a drum of radius 0.35 and height 0.25.
Labeled_shape rod_on_drum(const std::string& name, double radius)
{
  return union_of_parts(name,
                        {tube(Point_3(0, 0, 0), Point_3(0, 0, 0.25), 0.35, 96),
                         tube(Point_3(0, 0, 0.15), Point_3(0, 0, 0.75), radius, 24)},
                        {"drum", "rod"});
}

// A peg of radius `radius` standing 0.3 high, off centre, on a 1 x 0.6 x 0.04 plate.
Labeled_shape peg_on_plate(const std::string& name, double radius)
{
  return union_of_parts(name,
                        {box(Point_3(0, 0, 0.02), 1.0, 0.6, 0.04),
                         tube(Point_3(0.2, 0.1, 0.01), Point_3(0.2, 0.1, 0.35), radius, 24)},
                        {"plate", "peg"});
}

// A 0.5 x 0.4 blade `thickness` thick with a handle of radius 0.04 in its plane.
Labeled_shape paddle(const std::string& name, double thickness)
{
  return union_of_parts(name,
                        {box(Point_3(0, 0, 0), 0.5, 0.4, thickness),
                         tube(Point_3(0.2, 0, 0), Point_3(0.65, 0, 0), 0.04, 24)},
                        {"blade", "handle"});
}

// A body along x (an elliptic tube 0.3 high and 0.16 wide, length 1) with a dorsal fin
// and two side fins `thickness` thick, reaching `span` out of the body.
Labeled_shape finned_body(const std::string& name, double thickness, double span)
{
  const double half_height = 0.15, half_width = 0.08, sunk = 0.05;
  std::vector<Mesh> parts;
  parts.push_back(sweep(ellipse(half_height, half_width), straight_axis(Point_3(-0.5, 0, 0), Point_3(0.5, 0, 0)),
                        around(48)));
  const double dorsal_bottom = half_height - sunk, dorsal_top = half_height + span;
  parts.push_back(box(Point_3(0, 0, (dorsal_bottom + dorsal_top) / 2.), 0.3, thickness, dorsal_top - dorsal_bottom));
  const double side_inner = half_width - sunk / 2., side_outer = half_width + span;
  for (double sign : {1., -1.})
    parts.push_back(box(Point_3(0.15, sign * (side_inner + side_outer) / 2., 0), 0.2, side_outer - side_inner,
                        thickness));
  return union_of_parts(name, std::move(parts),
                        {"body", "dorsal_fin", "left_fin", "right_fin"});
}

// An ellipsoid body, 0.8 long along x and 0.8 / `elongation` across, with four limbs of
// radius `limb_radius` leaving it downwards and sideways, like a teddy bear's.
Labeled_shape limbed_body(const std::string& name, double elongation, double limb_radius)
{
  const double half_length = 0.4, half_width = half_length / elongation;
  std::vector<Mesh> parts;
  parts.push_back(ellipsoid(Point_3(0, 0, 0), half_length, half_width, half_width));
  for (double x : {0.6 * half_length, -0.6 * half_length})
    for (double y : {1., -1.}) {
      const Vector_3 out = Vector_3(0.3 * x / half_length, 0.7 * y, -0.65);
      const Point_3 inner(x, 0.4 * y * half_width, -0.4 * half_width);
      parts.push_back(tube(inner, inner + out * ((0.6 * half_width + 0.45) / std::sqrt(out.squared_length())),
                           limb_radius, 24));
    }
  return union_of_parts(name, std::move(parts),
                        {"body", "front_left_limb", "front_right_limb", "back_left_limb", "back_right_limb"});
}

}  // namespace

const std::vector<Catalogue_entry>& proportions_catalogue_entries()
{
  static const std::vector<Catalogue_entry> entries = [] {
    std::vector<Catalogue_entry> all;
    for (double wall : {0.02, 0.06, 0.12})
      all.push_back({named("cup_wall", {wall}), [wall] { return cup(named("cup_wall", {wall}), wall); }});
    for (double wall : {0.02, 0.06})
      all.push_back({named("pipe_wall", {wall}), [wall] { return pipe(named("pipe_wall", {wall}), wall); }});
    for (double radius : {0.02, 0.04, 0.08})
      all.push_back({named("rod_on_drum", {radius}),
                     [radius] { return rod_on_drum(named("rod_on_drum", {radius}), radius); }});
    for (double radius : {0.02, 0.05})
      all.push_back({named("peg_on_plate", {radius}),
                     [radius] { return peg_on_plate(named("peg_on_plate", {radius}), radius); }});
    for (double thickness : {0.03, 0.08})
      all.push_back({named("paddle", {thickness}), [thickness] { return paddle(named("paddle", {thickness}), thickness); }});
    for (const auto& [thickness, span] : std::vector<std::pair<double, double>>{{0.015, 0.15}, {0.015, 0.3}, {0.04, 0.2}}) {
      const std::string name = named("finned_body", {thickness, span});
      all.push_back({name, [name, thickness = thickness, span = span] { return finned_body(name, thickness, span); }});
    }
    const std::vector<std::pair<double, double>> limbed = {{1., 0.06}, {1.3, 0.08}, {1.6, 0.1}};
    for (const auto& [elongation, radius] : limbed) {
      const std::string name = named("limbed_body", {elongation, radius});
      all.push_back({name, [name, elongation = elongation, radius = radius] {
                       return limbed_body(name, elongation, radius);
                     }});
    }
    return all;
  }();
  return entries;
}

std::vector<Labeled_shape> proportions_catalogue() { return made(proportions_catalogue_entries()); }

std::vector<std::string> catalogue_names()
{
  std::vector<std::string> names;
  for (const Catalogue_entry& entry : catalogue_entries()) names.push_back(entry.name);
  return names;
}

std::vector<Labeled_shape> catalogue() { return made(catalogue_entries()); }

}  // namespace Synthetic_shapes
