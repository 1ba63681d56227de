// The parts of the paper's Figure 24 peer: a skeleton+profile approximation whose axes
// come from a skeleton made without the decomposition (CGAL's mean curvature flow
// skeleton, the successor of the contraction of Au et al. 2008 that the paper compared
// with), segmented as Au et al.'s skeleton-driven segmentation does: each branch of the
// skeleton is a part, its axis the branch's polyline, and a face goes to the branch its
// vertices were contracted to. `CGAL::approximate_shape()` then chooses the profile
// curves and control points along these axes exactly as along the decomposition's, so
// the two approximations differ only in the parts and axes they start from.
#ifndef GCD_BENCHMARK_SKELETON_DRIVEN_PARTS_H
#define GCD_BENCHMARK_SKELETON_DRIVEN_PARTS_H

#include <CGAL/Generalized_cylinder_decomposition/Curve_skeleton.h>
#include <CGAL/Generalized_cylinder_decomposition/Generalized_cylinder.h>
#include <CGAL/squared_distance_3.h>

#include <algorithm>
#include <limits>
#include <map>
#include <vector>

namespace gcd_benchmark {

// The branch each mesh vertex goes to, by vertex index: the branch of the skeleton vertex
// it was contracted to, or, for a junction, the branch whose first vertex past the
// junction is nearest to it. Vertices no skeleton vertex lists get no branch.
template <class Mesh, class Skeleton>
std::vector<std::size_t> branch_of_mesh_vertices(const Mesh& mesh, const Skeleton& skeleton,
                                                 const std::vector<std::vector<std::size_t>>& branches)
{
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  // For each skeleton vertex, (branch, the branch's neighbour of it) for every branch through it.
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> through(num_vertices(skeleton));
  for (std::size_t b = 0; b < branches.size(); ++b) {
    const auto& branch = branches[b];
    for (std::size_t i = 0; i < branch.size(); ++i) {
      const std::size_t neighbour = branch[i + 1 < branch.size() ? i + 1 : (i > 0 ? i - 1 : i)];
      through[branch[i]].emplace_back(b, neighbour);
    }
  }
  std::vector<std::size_t> branch_of(num_vertices(mesh), none);
  for (std::size_t s = 0; s < through.size(); ++s) {
    for (auto v : skeleton[s].vertices) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& [b, neighbour] : through[s]) {
        const double d = CGAL::to_double(CGAL::squared_distance(mesh.point(v), skeleton[neighbour].point));
        if (d < nearest) {
          nearest = d;
          branch_of[std::size_t(v)] = b;
        }
      }
    }
  }
  return branch_of;
}

// The parts of the skeleton-driven segmentation, one per branch of two or more vertices
// that takes a face: a face goes to the branch of most of its vertices (of its first
// vertex's branch when its three vertices have three), and the part's axis is the points
// of the branch's vertices in order.
template <class Mesh, class Kernel, class Skeleton>
std::vector<CGAL::Generalized_cylinder_decomposition::Generalized_cylinder<Mesh, Kernel>>
skeleton_driven_parts(const Mesh& mesh, const Skeleton& skeleton)
{
  using Cylinder = CGAL::Generalized_cylinder_decomposition::Generalized_cylinder<Mesh, Kernel>;
  std::vector<std::vector<std::size_t>> branches;
  for (const auto& branch : CGAL::Generalized_cylinder_decomposition::skeleton_branches(skeleton))
    branches.emplace_back(branch.begin(), branch.end());
  const std::vector<std::size_t> branch_of = branch_of_mesh_vertices(mesh, skeleton, branches);

  std::map<std::size_t, Cylinder> by_branch;  // ordered, so that parts come in branch order
  for (auto f : faces(mesh)) {
    std::vector<std::size_t> votes;
    for (auto v : vertices_around_face(halfedge(f, mesh), mesh)) votes.push_back(branch_of[std::size_t(v)]);
    std::size_t chosen = votes.front();
    for (std::size_t k = 1; k < votes.size(); ++k)
      if (std::count(votes.begin(), votes.end(), votes[k]) > std::count(votes.begin(), votes.end(), chosen))
        chosen = votes[k];
    if (chosen >= branches.size() || branches[chosen].size() < 2) continue;
    by_branch[chosen].faces.push_back(f);
  }
  std::vector<Cylinder> parts;
  for (auto& [b, part] : by_branch) {
    part.part = parts.size();
    for (std::size_t s : branches[b]) part.axis.push_back(skeleton[s].point);
    part.is_measured = true;
    parts.push_back(std::move(part));
  }
  return parts;
}

}  // namespace gcd_benchmark

#endif  // GCD_BENCHMARK_SKELETON_DRIVEN_PARTS_H
