// Tests of Profile_slicer: closed, open and degenerate cross-sections.

#include "Synthetic_shapes.h"

#include <CGAL/Generalized_cylinder_decomposition/Profile_slicer.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/Plane_section_walker.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/first_ray_hit.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Random.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>
#include <tuple>
#include <vector>

namespace {

namespace GCD = CGAL::Generalized_cylinder_decomposition;
using Synthetic_shapes::Kernel;
using Synthetic_shapes::Mesh;
using Point_3 = Kernel::Point_3;
using Plane_3 = Kernel::Plane_3;
using Slicer = GCD::Profile_slicer<Mesh>;
using Profile = Slicer::Profile;

constexpr double pi = 3.14159265358979323846;

// Checks what every profile must satisfy: one face per segment, consecutive points
// distinct, no point repeated, every point on the plane and every segment in its face.
void expect_well_formed(const Profile& profile, const Mesh& mesh, const Plane_3& plane)
{
  ASSERT_FALSE(profile.points.empty());
  EXPECT_EQ(profile.number_of_segments(), profile.closed ? profile.points.size() : profile.points.size() - 1);
  std::set<std::tuple<double, double, double>> distinct;
  for (const Point_3& p : profile.points) distinct.emplace(p.x(), p.y(), p.z());
  EXPECT_EQ(distinct.size(), profile.points.size()) << "a point is repeated";
  const double normal_length = std::sqrt(plane.orthogonal_vector().squared_length());
  for (std::size_t i = 0; i < profile.number_of_segments(); ++i) {
    const Point_3& a = profile.points[i];
    const Point_3& b = profile.segment_target(i);
    EXPECT_NE(a, b);
    const double distance_to_plane = std::abs(plane.a() * a.x() + plane.b() * a.y() + plane.c() * a.z() + plane.d());
    EXPECT_LT(distance_to_plane / normal_length, 1e-12);
    const auto h = mesh.halfedge(profile.faces[i]);
    const Kernel::Triangle_3 triangle(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                                      mesh.point(mesh.target(mesh.next(h))));
    EXPECT_LT(CGAL::squared_distance(CGAL::midpoint(a, b), triangle), 1e-24) << "segment " << i << " off its face";
  }
}

std::vector<Profile> all_profiles(const Slicer& slicer, const Plane_3& plane)
{
  std::vector<Profile> profiles;
  slicer.all_profiles(plane, std::back_inserter(profiles));
  return profiles;
}

double regular_polygon_perimeter(double radius, std::size_t sides)
{
  return 2. * double(sides) * radius * std::sin(pi / double(sides));
}

double signed_area_about_z(const Profile& profile)
{
  double area = 0.;
  for (std::size_t i = 0; i < profile.points.size(); ++i) {
    const Point_3& a = profile.points[i];
    const Point_3& b = profile.points[(i + 1) % profile.points.size()];
    area += 0.5 * (a.x() * b.y() - b.x() * a.y());
  }
  return area;
}

class Cylinder_slicing : public ::testing::Test
{
protected:
  Synthetic_shapes::Labeled_shape shape = Synthetic_shapes::straight_tube(64);
  Slicer slicer{shape.mesh};
};

TEST_F(Cylinder_slicing, GenericPlaneGivesOneClosedPolygon)
{
  const Plane_3 plane(0, 0, 1, -0.4321);
  const std::vector<Profile> profiles = all_profiles(slicer, plane);
  ASSERT_EQ(profiles.size(), 1u);
  const Profile& profile = profiles[0];
  EXPECT_TRUE(profile.closed);
  expect_well_formed(profile, shape.mesh, plane);
  const double polygon = regular_polygon_perimeter(0.1, 64);
  std::cout << "profile of the 64-segment cylinder: " << profile.points.size() << " points, length "
            << profile.length() << ", polygon " << polygon << ", relative difference "
            << std::abs(profile.length() - polygon) / polygon << "\n";
  EXPECT_NEAR(profile.length(), polygon, 0.005 * polygon);
  EXPECT_GT(signed_area_about_z(profile), 0.) << "profiles turn counterclockwise about the plane normal";
}

TEST_F(Cylinder_slicing, PlaneThroughARingOfVertices)
{
  // A ring of vertices lies exactly on a horizontal plane: the profile is made of the
  // ring's edges, one point per vertex.
  const double z = shape.mesh.point(*std::next(shape.mesh.vertices().begin(), 64 * 5)).z();
  const Plane_3 plane(0, 0, 1, -z);
  const std::vector<Profile> profiles = all_profiles(slicer, plane);
  ASSERT_EQ(profiles.size(), 1u);
  EXPECT_TRUE(profiles[0].closed);
  EXPECT_EQ(profiles[0].points.size(), 64u);
  expect_well_formed(profiles[0], shape.mesh, plane);
  EXPECT_NEAR(profiles[0].length(), regular_polygon_perimeter(0.1, 64), 1e-12);
}

TEST_F(Cylinder_slicing, PlaneAlongEdges)
{
  // y = 0 contains two lines of vertical edges and the cap edges from the centres: the
  // profile is the rectangle of the tube's outline, through both caps.
  const Plane_3 plane(0, 1, 0, 0);
  const std::vector<Profile> profiles = all_profiles(slicer, plane);
  ASSERT_EQ(profiles.size(), 1u);
  EXPECT_TRUE(profiles[0].closed);
  expect_well_formed(profiles[0], shape.mesh, plane);
  EXPECT_NEAR(profiles[0].length(), 2. * 1. + 4. * 0.1, 1e-9);
}

TEST_F(Cylinder_slicing, PlaneContainingTheCapFaces)
{
  // The top cap lies in z = 1: the profile is the boundary of the cap, its rim.
  const Plane_3 plane(0, 0, 1, -1);
  const std::vector<Profile> profiles = all_profiles(slicer, plane);
  ASSERT_EQ(profiles.size(), 1u);
  EXPECT_TRUE(profiles[0].closed);
  EXPECT_EQ(profiles[0].points.size(), 64u);
  expect_well_formed(profiles[0], shape.mesh, plane);
}

TEST_F(Cylinder_slicing, PlaneThroughOneVertexAtAnAngle)
{
  // A tilted plane through one vertex only.
  const Point_3 v = shape.mesh.point(*std::next(shape.mesh.vertices().begin(), 64 * 7 + 3));
  const Plane_3 plane(v, Kernel::Vector_3(0.3, -0.2, 1.));
  const std::vector<Profile> profiles = all_profiles(slicer, plane);
  ASSERT_EQ(profiles.size(), 1u);
  EXPECT_TRUE(profiles[0].closed);
  expect_well_formed(profiles[0], shape.mesh, plane);
}

TEST_F(Cylinder_slicing, ProfileThroughAPointOnTheSurface)
{
  const Plane_3 plane(0, 0, 1, -0.25);
  const std::optional<Profile> profile = slicer.profile_through(plane, Point_3(0.1, 0., 0.25));
  ASSERT_TRUE(profile);
  EXPECT_TRUE(profile->closed);
  EXPECT_NEAR(profile->length(), regular_polygon_perimeter(0.1, 64), 0.005 * regular_polygon_perimeter(0.1, 64));
}

TEST_F(Cylinder_slicing, ProfileAroundAnAxisPoint)
{
  bool encloses = false;
  const std::optional<Profile> profile =
      slicer.profile_around(Plane_3(0, 0, 1, -0.6), Point_3(0.01, -0.02, 0.6), &encloses);
  ASSERT_TRUE(profile);
  EXPECT_TRUE(encloses);
  EXPECT_TRUE(profile->closed);
}

TEST_F(Cylinder_slicing, PlaneMissingTheMesh)
{
  EXPECT_TRUE(all_profiles(slicer, Plane_3(0, 0, 1, -2)).empty());
  EXPECT_FALSE(slicer.profile_through(Plane_3(0, 0, 1, -2), Point_3(0.1, 0, 0.5)));
}

TEST(Profile_slicer, OpenTubeGivesOpenProfiles)
{
  Synthetic_shapes::Sweep_options options;
  options.vertices_around = 64;
  options.capped = false;
  const Mesh tube = Synthetic_shapes::sweep(Synthetic_shapes::circle(0.1),
                                            Synthetic_shapes::straight_axis(Point_3(0, 0, 0), Point_3(0, 0, 1)),
                                            options);
  const Slicer slicer(tube);
  // A plane across the tube, perpendicular to it, still closes.
  const std::vector<Profile> across = all_profiles(slicer, Plane_3(0, 0, 1, -0.5));
  ASSERT_EQ(across.size(), 1u);
  EXPECT_TRUE(across[0].closed);
  // A plane along the tube meets its two borders: two open profiles from rim to rim.
  const Plane_3 along(0, 1, 0, -0.0123);
  const std::vector<Profile> profiles = all_profiles(slicer, along);
  ASSERT_EQ(profiles.size(), 2u);
  for (const Profile& profile : profiles) {
    EXPECT_FALSE(profile.closed);
    expect_well_formed(profile, tube, along);
    const double z0 = profile.points.front().z(), z1 = profile.points.back().z();
    EXPECT_NEAR(std::min(z0, z1), 0., 1e-12);
    EXPECT_NEAR(std::max(z0, z1), 1., 1e-12);
  }
  // The same from a point on the surface.
  const std::optional<Profile> through = slicer.profile_through(along, profiles[0].points[3]);
  ASSERT_TRUE(through);
  EXPECT_FALSE(through->closed);
  EXPECT_NEAR(through->length(), profiles[0].length(), 1e-12);
}

TEST(Profile_slicer, AroundPicksTheLoopEnclosingTheAxisPoint)
{
  // A tube bent into a half torus: the plane x = 0 cuts both arms.
  const Synthetic_shapes::Labeled_shape u_shape = Synthetic_shapes::bent_tube(pi);
  const Slicer slicer(u_shape.mesh);
  const double bend_radius = 1. / pi;
  const Plane_3 plane(0, 0, 1, -bend_radius / 2);  // across both arms of the U
  const std::vector<Profile> loops = all_profiles(slicer, plane);
  ASSERT_EQ(loops.size(), 2u);
  // The arms cross the plane where the axis angle is 30 and 150 degrees.
  const double near_arm = bend_radius * (1. - std::cos(pi / 6.));
  const double far_arm = bend_radius * (1. + std::cos(pi / 6.));
  for (double arm_x : {near_arm, far_arm}) {
    const Point_3 axis_point(arm_x, 0.0, bend_radius / 2);
    bool encloses = false;
    const std::optional<Profile> profile = slicer.profile_around(plane, axis_point, &encloses);
    ASSERT_TRUE(profile);
    EXPECT_TRUE(encloses);
    double mean_x = 0.;
    for (const Point_3& p : profile->points) mean_x += p.x() / double(profile->points.size());
    EXPECT_NEAR(mean_x, arm_x, 0.02);
  }
  // An axis point between the arms is enclosed by neither: the nearest loop is given.
  bool encloses = true;
  const std::optional<Profile> nearest =
      slicer.profile_around(plane, Point_3(0.7 * bend_radius, 0, bend_radius / 2), &encloses);
  ASSERT_TRUE(nearest);
  EXPECT_FALSE(encloses);
  double mean_x = 0.;
  for (const Point_3& p : nearest->points) mean_x += p.x() / double(nearest->points.size());
  EXPECT_NEAR(mean_x, near_arm, 0.02);
}

// A pipe cut across: two closed profiles enclose its axis, the inner wall (radius
// 0.15 - wall) and the outer one (0.15). Walls are counted from the innermost; a wall past
// the outermost is the outermost; and the wall through a point of the surface is the one it
// lies on.
TEST(Profile_slicer, WallsAreCountedFromTheInnermost)
{
  const double wall = 0.06;
  const auto& entries = Synthetic_shapes::proportions_catalogue_entries();
  const auto entry = std::find_if(entries.begin(), entries.end(), [](const auto& e) { return e.name == "pipe_wall_060"; });
  ASSERT_NE(entry, entries.end());
  const Synthetic_shapes::Labeled_shape pipe = entry->make();
  const Slicer slicer(pipe.mesh);
  const Plane_3 plane(Point_3(0, 0, 0.43), Kernel::Vector_3(0.1, 0, 1));  // tilted a little
  const Point_3 axis_point(0, 0, 0.43);
  const auto mean_radius = [&](const Profile& profile) {
    double sum = 0.;
    for (const Point_3& p : profile.points) sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(p, axis_point)));
    return sum / double(profile.points.size());
  };
  Profile profile;
  bool encloses = false;
  // the tilt stretches each circle into an ellipse, up to 1 / cos(atan(0.1)) = 1.005 times
  ASSERT_TRUE(slicer.profile_of_wall(plane, axis_point, 0, profile, &encloses));
  EXPECT_TRUE(encloses);
  EXPECT_NEAR(mean_radius(profile), 0.15 - wall, 0.002);
  ASSERT_TRUE(slicer.profile_of_wall(plane, axis_point, 1, profile, &encloses));
  EXPECT_TRUE(encloses);
  EXPECT_NEAR(mean_radius(profile), 0.15, 0.002);
  ASSERT_TRUE(slicer.profile_of_wall(plane, axis_point, 5, profile, &encloses));
  EXPECT_NEAR(mean_radius(profile), 0.15, 0.002);
  // wall 0 is what profile_around gives
  const std::optional<Profile> around = slicer.profile_around(plane, axis_point);
  ASSERT_TRUE(slicer.profile_of_wall(plane, axis_point, 0, profile));
  ASSERT_TRUE(around);
  EXPECT_EQ(around->points, profile.points);
  // points on either wall, in the plane: x = 0 at the axis, z from the tilt
  const auto on_plane = [](double x, double y) { return Point_3(x, y, 0.43 - 0.1 * x); };
  EXPECT_EQ(slicer.wall_through(plane, axis_point, on_plane(0, 0.15 - wall)), 0u);
  EXPECT_EQ(slicer.wall_through(plane, axis_point, on_plane(0, -0.15)), 1u);
  EXPECT_EQ(slicer.wall_through(plane, axis_point, on_plane(-0.15 + wall, 0)), 0u);
  // a point inside the wall itself is enclosed by the outer profile alone: every wall is it
  for (std::size_t w : {0u, 1u}) {
    ASSERT_TRUE(slicer.profile_of_wall(plane, Point_3(0.15 - wall / 2, 0, 0.43), w, profile, &encloses));
    EXPECT_TRUE(encloses);
    EXPECT_NEAR(mean_radius(profile), 0.15, 0.002);
  }
}

TEST(Profile_slicer, WorksOnPolyhedron)
{
  using Polyhedron = CGAL::Polyhedron_3<Kernel>;
  const Synthetic_shapes::Labeled_shape shape = Synthetic_shapes::quarter_torus();
  Polyhedron polyhedron;
  CGAL::copy_face_graph(shape.mesh, polyhedron);
  const GCD::Profile_slicer<Polyhedron> polyhedron_slicer(polyhedron);
  const Slicer mesh_slicer(shape.mesh);
  const Plane_3 plane(Point_3(0.5 * std::cos(0.3), 0.5 * std::sin(0.3), 0.),
                      Kernel::Vector_3(-std::sin(0.3), std::cos(0.3), 0.));
  const Point_3 axis_point(0.5 * std::cos(0.3), 0.5 * std::sin(0.3), 0.);
  bool encloses = false;
  const auto a = polyhedron_slicer.profile_around(plane, axis_point, &encloses);
  ASSERT_TRUE(a);
  EXPECT_TRUE(encloses);
  const auto b = mesh_slicer.profile_around(plane, axis_point);
  ASSERT_TRUE(b);
  EXPECT_EQ(a->points.size(), b->points.size());
  EXPECT_NEAR(a->length(), b->length(), 1e-12);
  EXPECT_NEAR(a->length(), 2 * pi * 0.1, 0.01 * 2 * pi * 0.1);
}

TEST(Profile_slicer, SameQueryGivesTheSameProfile)
{
  const Synthetic_shapes::Labeled_shape shape = Synthetic_shapes::four_legged_animal();
  const Slicer slicer(shape.mesh);
  const Plane_3 plane(Point_3(0.1, 0.05, 0.), Kernel::Vector_3(1., 0.2, 0.1));
  const auto first = slicer.profile_around(plane, Point_3(0.1, 0.05, 0.));
  const auto second = slicer.profile_around(plane, Point_3(0.1, 0.05, 0.));
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->points, second->points);
  EXPECT_EQ(first->faces, second->faces);
}

// The first hit of a ray, found without a queue, is as near as CGAL's first_intersection
// on every ray, by the parameter both order hits by, and the same face but where another
// is hit as near up to rounding: at the very same parameter, the one of the smaller
// index; a hair nearer, one CGAL's rounded box entries skipped. Rays are cast from inside
// the shape in random directions, and through vertices, where several faces are hit.
TEST(Profile_slicer, FirstRayHitIsTheNearestIntersection)
{
  const Synthetic_shapes::Labeled_shape shape = Synthetic_shapes::four_legged_animal();
  const Slicer slicer(shape.mesh);
  const Slicer::AABB_tree& tree = slicer.aabb_tree();
  using Ray_3 = Kernel::Ray_3;
  using Vector_3 = Kernel::Vector_3;
  // the parameter along the ray of a hit's point (of a segment's nearer end), computed
  // from the largest coordinate of the direction, as first_intersection orders them
  const auto parameter = [](const Ray_3& ray, const auto& hit) {
    int axis = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(ray.to_vector()[i]) > std::abs(ray.to_vector()[axis])) axis = i;
    const auto along = [&](const Point_3& p) { return (p[axis] - ray.source()[axis]) / ray.to_vector()[axis]; };
    if (const Point_3* p = boost::get<Point_3>(&hit.first)) return along(*p);
    const Kernel::Segment_3& s = boost::get<Kernel::Segment_3>(hit.first);
    return std::min(along(s.source()), along(s.target()));
  };
  std::vector<Ray_3> rays;
  CGAL::Random random(7);
  const Point_3 inside(0., 0., 0.);
  for (int i = 0; i < 500; ++i)
    rays.emplace_back(inside, Vector_3(random.get_double(-1, 1), random.get_double(-1, 1), random.get_double(-1, 1)));
  std::size_t k = 0;
  for (auto v : vertices(shape.mesh))
    if (k++ % 7 == 0) rays.emplace_back(inside, shape.mesh.point(v));
  std::size_t hits = 0, ties = 0, nearer = 0;
  for (const Ray_3& ray : rays) {
    const auto expected = tree.first_intersection(ray);
    const auto found = GCD::internal::first_ray_hit(tree, ray, slicer.face_index_map());
    ASSERT_EQ(bool(expected), bool(found));
    if (!found) continue;
    ++hits;
    const double t = parameter(ray, *found), t_expected = parameter(ray, *expected);
    EXPECT_LE(t, t_expected);
    if (found->second == expected->second) continue;
    // another face, hit as near up to rounding: at the very same parameter, ours has the
    // smaller index; nearer by a hair, it is one CGAL's rounded box entries skipped
    EXPECT_LE(t_expected - t, 1e-12 * std::abs(t));
    if (t == t_expected) {
      ++ties;
      EXPECT_LT(get(slicer.face_index_map(), found->second), get(slicer.face_index_map(), expected->second));
    } else {
      ++nearer;
    }
  }
  EXPECT_GT(hits, rays.size() / 2);
  std::cout << hits << " hits; another face than CGAL's at the same parameter " << ties << ", a hair nearer "
            << nearer << "\n";
}

TEST(Profile_slicer, EveryProfileOfJunctionsIsWellFormed)
{
  // Planes at many positions and angles across shapes made by corefinement, whose
  // triangles are far from regular.
  for (const auto& shape : {Synthetic_shapes::t_junction(), Synthetic_shapes::table()}) {
    const Slicer slicer(shape.mesh);
    for (int i = 0; i < 20; ++i) {
      const double angle = 0.37 * i;
      const Plane_3 plane(Point_3(0.03 * i - 0.3, 0.01 * i, 0.02 * i - 0.2),
                          Kernel::Vector_3(std::cos(angle), std::sin(angle), 0.5 - 0.05 * i));
      for (const Profile& profile : all_profiles(slicer, plane)) {
        EXPECT_TRUE(profile.closed) << shape.name << " plane " << i;
        expect_well_formed(profile, shape.mesh, plane);
      }
    }
  }
}

// The walker steps across an edge evaluating only the side of the apex it meets; the
// segment it steps to must be the one face_segment() finds with all three sides, in
// both directions, on planes through vertices (a plane z = k through a ring of them) and
// at random angles.
TEST(Plane_section_walker, SteppingAcrossAnEdgeFindsTheFacesOwnSegment)
{
  using Walker =
      GCD::internal::Plane_section_walker<Mesh, Slicer::Vertex_point_map, Kernel, Slicer::Face_index_map>;
  const auto same_node = [](const Walker::Node& a, const Walker::Node& b) {
    return a.vertex == b.vertex && a.halfedge == b.halfedge;
  };
  std::size_t steps = 0;
  for (const auto& shape : {Synthetic_shapes::t_junction(), Synthetic_shapes::straight_tube(64)}) {
    const Slicer slicer(shape.mesh);
    for (int i = 0; i < 12; ++i) {
      const double angle = 0.53 * i;
      const Plane_3 plane = i == 0 ? Plane_3(0., 0., 1., -shape.mesh.point(*shape.mesh.vertices().begin()).z())
                                   : Plane_3(Point_3(0.02 * i - 0.1, 0.01 * i, 0.03 * i - 0.15),
                                             Kernel::Vector_3(std::cos(angle), std::sin(angle), 0.4 - 0.07 * i));
      const Kernel kernel;
      const Walker walker(shape.mesh, slicer.vertex_point_map(), kernel, plane, slicer.face_index_map());
      for (auto f : faces(shape.mesh)) {
        const auto segment = walker.face_segment(f);
        if (!segment) continue;
        for (const bool forward : {true, false}) {
          const Walker::Node& node = forward ? segment->target : segment->source;
          if (node.is_vertex()) continue;
          const auto stepped = walker.adjacent(*segment, forward);
          const auto found = walker.face_segment(shape.mesh.face(shape.mesh.opposite(node.halfedge)));
          ASSERT_EQ(bool(stepped), bool(found)) << shape.name << " plane " << i;
          if (!found) continue;
          ++steps;
          EXPECT_EQ(stepped->face, found->face);
          EXPECT_TRUE(same_node(stepped->source, found->source)) << shape.name << " plane " << i;
          EXPECT_TRUE(same_node(stepped->target, found->target)) << shape.name << " plane " << i;
        }
      }
    }
  }
  EXPECT_GT(steps, 1000u);
}

TEST(Profile_slicer, RefusesWhatItCannotTake)
{
  Mesh quad;
  const auto a = quad.add_vertex(Point_3(0, 0, 0)), b = quad.add_vertex(Point_3(1, 0, 0));
  const auto c = quad.add_vertex(Point_3(1, 1, 0)), d = quad.add_vertex(Point_3(0, 1, 0));
  quad.add_face(a, b, c, d);
  EXPECT_THROW(Slicer{quad}, GCD::Invalid_input);

  Mesh not_finite = Synthetic_shapes::straight_tube().mesh;
  not_finite.point(*not_finite.vertices().begin()) = Point_3(std::nan(""), 0, 0);
  EXPECT_THROW(Slicer{not_finite}, GCD::Invalid_input);

  const Mesh empty;
  const Slicer slicer(empty);
  EXPECT_FALSE(slicer.profile_through(Plane_3(0, 0, 1, 0), Point_3(0, 0, 0)));
  EXPECT_FALSE(slicer.profile_around(Plane_3(0, 0, 1, 0), Point_3(0, 0, 0)));
  EXPECT_TRUE(all_profiles(slicer, Plane_3(0, 0, 1, 0)).empty());
}

}  // namespace
