// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_FIRST_RAY_HIT_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_FIRST_RAY_HIT_H

// The first face a ray hits, for the rays that find where a profile around an axis point
// starts (paper section 3): eight per section, several sections per merge trial.
//
// `AABB_tree::first_intersection` keeps its queue of nodes in a heap container made for
// each ray, about seven allocations a ray as it grows. This search goes down the tree
// with `traversal_with_priority`, the nearer child first, and skips a node whose box the
// ray enters beyond the nearest hit found so far: it allocates nothing. The hit is the
// nearest along the ray, by the parameter first_intersection orders hits by; where two
// faces are hit at the same parameter (the ray through an edge or a vertex), the face of
// the smaller index is taken, so that the hit does not depend on the order of the tree.
// first_intersection keeps the first it pops of such faces, and skips a box entered at
// the nearest parameter so far, whose rounding can hide a face hit a hair nearer: there
// the two differ, by rounding only (Profile_slicer.FirstRayHitIsTheNearestIntersection).

#include <boost/optional.hpp>
#include <boost/variant/apply_visitor.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

template <class AABBTree, class FaceIndexMap>
class First_ray_hit_traits
{
public:
  using AABB_traits = typename AABBTree::AABB_traits;
  using Ray_3 = typename AABB_traits::Ray_3;
  using Primitive = typename AABB_traits::Primitive;
  using Hit = typename AABBTree::template Intersection_and_primitive_id<Ray_3>::Type;
  // Nearer children have higher priority.
  using Priority = double;

  First_ray_hit_traits(const AABBTree& tree, const Ray_3& ray, const FaceIndexMap& face_index)
    : traits_(tree.traits()), face_index_(face_index), source_(ray.source()), direction_(ray.to_vector())
  {
    for (int i = 1; i < 3; ++i)
      if (std::abs(CGAL::to_double(direction_[i])) > std::abs(CGAL::to_double(direction_[main_axis_])))
        main_axis_ = i;
  }

  bool go_further() const { return true; }

  void intersection(const Ray_3& ray, const Primitive& primitive)
  {
    boost::optional<Hit> hit = traits_.intersection_object()(ray, primitive);
    if (!hit) return;
    const double t = boost::apply_visitor(Ray_parameter{*this}, hit->first);
    const std::size_t face = get(face_index_, hit->second);
    if (t < distance_ || (t == distance_ && face < face_)) {
      distance_ = t;
      face_ = face;
      hit_ = std::move(hit);
    }
  }

  template <class Node>
  std::pair<bool, Priority> do_intersect_with_priority(const Ray_3& ray, const Node& node) const
  {
    const auto entry = traits_.intersection_distance_object()(ray, node.bbox());
    // A box entered at the nearest hit's distance may hold a face hit at that distance
    // too, of a smaller index; the entry is rounded otherwise than the hits are, so a
    // box entered a hair beyond is searched as well.
    if (!entry || CGAL::to_double(*entry) > distance_ + 1e-12 * std::abs(distance_)) return {false, 0.};
    return {true, -CGAL::to_double(*entry)};
  }

  template <class Node>
  bool do_intersect(const Ray_3& ray, const Node& node) const
  {
    return do_intersect_with_priority(ray, node).first;
  }

  boost::optional<Hit>& hit() { return hit_; }

private:
  // The parameter of a point along the ray, from its largest coordinate of direction (the
  // least rounded ratio); of a segment (the ray in the face's plane), its nearer end.
  struct Ray_parameter
  {
    using result_type = double;
    const First_ray_hit_traits& hit;
    template <class Segment>
    double operator()(const Segment& s) const
    {
      return std::min((*this)(s.source()), (*this)(s.target()));
    }
    double operator()(const typename AABB_traits::Point_3& p) const
    {
      const int i = hit.main_axis_;
      return CGAL::to_double((p[i] - hit.source_[i]) / hit.direction_[i]);
    }
  };

  const AABB_traits& traits_;
  const FaceIndexMap& face_index_;
  typename AABB_traits::Point_3 source_;
  typename AABB_traits::Geom_traits::Vector_3 direction_;
  int main_axis_ = 0;
  double distance_ = std::numeric_limits<double>::infinity();
  std::size_t face_ = 0;
  boost::optional<Hit> hit_;
};

// The first intersection of `ray` with the faces of `tree`, as
// `tree.first_intersection(ray)` gives it up to rounding (ties broken by face index; see
// the head of this file); none if it misses.
template <class AABBTree, class FaceIndexMap>
boost::optional<typename AABBTree::template Intersection_and_primitive_id<typename AABBTree::AABB_traits::Ray_3>::Type>
first_ray_hit(const AABBTree& tree, const typename AABBTree::AABB_traits::Ray_3& ray, const FaceIndexMap& face_index)
{
  First_ray_hit_traits<AABBTree, FaceIndexMap> traits(tree, ray, face_index);
  if (tree.empty() || !tree.traits().do_intersect_object()(ray, tree.bbox())) return boost::none;
  tree.traversal_with_priority(ray, traits);
  return std::move(traits.hit());
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_FIRST_RAY_HIT_H
