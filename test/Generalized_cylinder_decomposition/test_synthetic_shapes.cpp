// Tests of the synthetic shapes: every one is a closed manifold mesh, and its ground
// truth covers every face and follows the parts through the unions.

#include "Synthetic_shapes.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <iostream>
#include <memory>
#include <vector>

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Synthetic_shapes::Kernel;
using Synthetic_shapes::Mesh;
using Point_3 = Kernel::Point_3;

class Catalogue : public ::testing::TestWithParam<std::size_t>
{
protected:
  static const std::vector<Synthetic_shapes::Labeled_shape>& shapes()
  {
    static const std::vector<Synthetic_shapes::Labeled_shape> catalogue = Synthetic_shapes::catalogue();
    return catalogue;
  }
};

TEST_P(Catalogue, IsAClosedOutwardManifoldWithoutSelfIntersection)
{
  const Synthetic_shapes::Labeled_shape& shape = shapes()[GetParam()];
  const Mesh& mesh = shape.mesh;
  SCOPED_TRACE(shape.name);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(mesh));
  EXPECT_TRUE(CGAL::is_triangle_mesh(mesh));
  EXPECT_TRUE(CGAL::is_closed(mesh));
  std::vector<Mesh::Halfedge_index> non_manifold;
  PMP::non_manifold_vertices(mesh, std::back_inserter(non_manifold));
  EXPECT_TRUE(non_manifold.empty());
  EXPECT_FALSE(PMP::does_self_intersect(mesh));
  EXPECT_TRUE(PMP::is_outward_oriented(mesh));
  EXPECT_GT(PMP::volume(mesh), 0.);
}

TEST_P(Catalogue, GroundTruthCoversEveryFace)
{
  const Synthetic_shapes::Labeled_shape& shape = shapes()[GetParam()];
  SCOPED_TRACE(shape.name);
  std::vector<std::size_t> faces_per_part(shape.part_names.size(), 0);
  for (auto f : shape.mesh.faces()) {
    const std::size_t part = shape.part_of(f);
    ASSERT_LT(part, shape.part_names.size());
    ++faces_per_part[part];
  }
  for (std::size_t i = 0; i < faces_per_part.size(); ++i)
    EXPECT_GT(faces_per_part[i], 0u) << shape.part_names[i] << " has no face";
  EXPECT_EQ(shape.part_names.size(), shape.expected_parts);
  std::cout << shape.name << ": " << shape.mesh.number_of_faces() << " faces, " << shape.part_names.size()
            << " parts\n";
}

INSTANTIATE_TEST_SUITE_P(Shapes, Catalogue, ::testing::Range<std::size_t>(0, Synthetic_shapes::catalogue_names().size()),
                         [](const ::testing::TestParamInfo<std::size_t>& parameter) {
                           return Synthetic_shapes::catalogue_names()[parameter.param];
                         });

TEST(Synthetic_shapes, CatalogueNamesMatchTheShapes)
{
  const std::vector<std::string> names = Synthetic_shapes::catalogue_names();
  const std::vector<Synthetic_shapes::Labeled_shape> shapes = Synthetic_shapes::catalogue();
  ASSERT_EQ(names.size(), shapes.size());
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(names[i], shapes[i].name);
}

// Every face of a union lies on the surface of the part it is labeled with.
TEST(Synthetic_shapes, UnionLabelsFollowTheParts)
{
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  std::vector<Mesh> parts = {
      Synthetic_shapes::sweep(Synthetic_shapes::circle(0.1),
                              Synthetic_shapes::straight_axis(Point_3(-0.6, 0, 0), Point_3(0.6, 0, 0))),
      Synthetic_shapes::sweep(Synthetic_shapes::star(5, 0.04, 0.08),
                              Synthetic_shapes::straight_axis(Point_3(0.05, 0, 0), Point_3(0.05, 0, -0.8))),
      Synthetic_shapes::sweep(Synthetic_shapes::circle(0.05),
                              Synthetic_shapes::straight_axis(Point_3(-0.3, 0, 0), Point_3(-0.3, 0.5, 0.3)))};
  const std::vector<Mesh> originals = parts;
  const Synthetic_shapes::Labeled_shape shape =
      Synthetic_shapes::union_of_parts("test_union", std::move(parts), {"bar", "star", "branch"});
  std::vector<std::unique_ptr<Tree>> trees;
  for (const Mesh& m : originals) trees.push_back(std::make_unique<Tree>(faces(m).first, faces(m).second, m));
  std::size_t checked = 0;
  for (auto f : shape.mesh.faces()) {
    const auto h = shape.mesh.halfedge(f);
    const Point_3 c = CGAL::centroid(shape.mesh.point(shape.mesh.source(h)), shape.mesh.point(shape.mesh.target(h)),
                                     shape.mesh.point(shape.mesh.target(shape.mesh.next(h))));
    const std::size_t part = shape.part_of(f);
    EXPECT_LT(trees[part]->squared_distance(c), 1e-16) << "face " << f << " is not on " << shape.part_names[part];
    ++checked;
  }
  EXPECT_EQ(checked, shape.mesh.number_of_faces());
}

TEST(Synthetic_shapes, SweepsAreDeterministic)
{
  const Synthetic_shapes::Labeled_shape a = Synthetic_shapes::four_legged_animal();
  const Synthetic_shapes::Labeled_shape b = Synthetic_shapes::four_legged_animal();
  ASSERT_EQ(a.mesh.number_of_faces(), b.mesh.number_of_faces());
  auto fa = a.mesh.faces().begin();
  for (auto f : b.mesh.faces()) EXPECT_EQ(a.part_of(*fa++), b.part_of(f));
  auto va = a.mesh.vertices().begin();
  for (auto v : b.mesh.vertices()) EXPECT_EQ(a.mesh.point(*va++), b.mesh.point(v));
}

}  // namespace
