// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_4_LOCAL_CYLINDERS_ROSA_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_4_LOCAL_CYLINDERS_ROSA_H

// Paper section 4, "Overlapping local GCs": the rotational symmetry axes (ROSA,
// Tagliasacchi et al. 2009) at a surface sample.
//
// From each of a fair set of initial cutting planes through the sample, iterate: cut the
// profile through the sample, and turn the plane's normal to the direction that
// minimizes the variance of its dot product with the surface normals along the profile
// (weighted by segment length), that is the eigenvector of the smallest eigenvalue of
// the normals' covariance. The iteration stops when the direction stops moving. Starts
// that end at the same direction are merged: several distinct directions are kept, the
// ambiguity of a flat or junction region is not resolved here.
//
// Each profile is followed from the sample's own face, so no AABB query is made.

#include <CGAL/Generalized_cylinder_decomposition/internal/3_sampling/surface_samples.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Rosa_parameters
{
  std::size_t initial_planes = 24;
  std::size_t maximum_iterations = 12;
  /// the iteration has converged when the direction moves by less than this (radians)
  double convergence_angle = 0.5 * 3.14159265358979323846 / 180.;
  /// directions closer than this (radians) are the same axis
  double merge_angle = 10. * 3.14159265358979323846 / 180.;
};

struct Rosa_axis
{
  Vec3 direction;          // unit, the normal of the converged cutting plane
  Vec3 axis_point;         // the centre of the converged profile
  double radius = 0.;      // mean distance of the profile to the axis point
  std::size_t starts = 0;  // how many initial planes converged to this axis
};

// `count` unit vectors spread over the hemisphere around `pole` by a Fibonacci spiral:
// planes are unoriented, so a hemisphere of normals gives every plane once.
inline std::vector<Vec3> hemisphere_directions(std::size_t count, const Vec3& pole)
{
  const Plane_frame frame(pole);
  const double golden_angle = 3.14159265358979323846 * (3. - std::sqrt(5.));
  std::vector<Vec3> directions;
  for (std::size_t i = 0; i < count; ++i) {
    const double z = 1. - (double(i) + 0.5) / double(count);  // cos of the angle to the pole
    const double r = std::sqrt(std::max(0., 1. - z * z));
    const double phi = golden_angle * double(i);
    directions.push_back(add(scale(frame.n, z), add(scale(frame.u, r * std::cos(phi)), scale(frame.v, r * std::sin(phi)))));
  }
  return directions;
}

// What ROSA needs of a profile: its segments' midpoints, lengths and face normals (from
// a table made once, `face_normals`).
struct Profile_normals
{
  std::vector<Vec3> midpoints, normals;
  std::vector<double> lengths;
};

// The unit normal of every face, by face index.
template <class Slicer>
std::vector<Vec3> face_normals(const Slicer& slicer)
{
  std::vector<Vec3> normals(num_faces(slicer.mesh()));
  for (auto f : faces(slicer.mesh()))
    normals[get(slicer.face_index_map(), f)] = triangle_normal(face_points(f, slicer.mesh(), slicer.vertex_point_map()));
  return normals;
}

template <class Slicer, class Profile>
Profile_normals profile_normals(const Slicer& slicer, const Profile& profile, const std::vector<Vec3>& normals)
{
  Profile_normals result;
  const std::size_t n = profile.number_of_segments();
  result.midpoints.reserve(n);
  result.normals.reserve(n);
  result.lengths.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 a = to_array(profile.points[i]), b = to_array(profile.segment_target(i));
    result.midpoints.push_back(scale(add(a, b), 0.5));
    result.lengths.push_back(norm(sub(b, a)));
    result.normals.push_back(normals[get(slicer.face_index_map(), profile.faces[i])]);
  }
  return result;
}

// The length-weighted moments of the surface normals along a profile: all that the
// direction of least variance needs, accumulated while the profile is followed, so that
// the iterations build no profile.
struct Normal_moments
{
  double weight = 0.;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // its lower triangle; the rest stays zero
  std::size_t segments = 0;
};

template <class Slicer>
std::optional<Normal_moments> normal_moments(const Slicer& slicer, const typename Slicer::Plane_3& plane,
                                             const typename Slicer::Point_3& point,
                                             typename Slicer::face_descriptor face, const std::vector<Vec3>& normals)
{
  Normal_moments moments;
  const auto found = slicer.visit_profile_through(
      plane, point, face,
      [&](const typename Slicer::Point_3& a, const typename Slicer::Point_3& b, typename Slicer::face_descriptor f) {
        const double length = norm(sub(to_array(b), to_array(a)));
        // a copy: the sums below are then not taken to alias the table, which would
        // reload the normal after each of them
        const Vec3 n = normals[get(slicer.face_index_map(), f)];
        moments.weight += length;
        // written out: the products of Eigen's length * e * e.transpose(), in its order,
        // without the temporary matrix it evaluates the outer product into per segment;
        // the lower triangle alone, the only part the self-adjoint solver reads
        const double w0 = length * n[0], w1 = length * n[1], w2 = length * n[2];
        moments.first(0) += w0;
        moments.first(1) += w1;
        moments.first(2) += w2;
        moments.second(0, 0) += w0 * n[0];
        moments.second(1, 0) += w1 * n[0];
        moments.second(1, 1) += w1 * n[1];
        moments.second(2, 0) += w2 * n[0];
        moments.second(2, 1) += w2 * n[1];
        moments.second(2, 2) += w2 * n[2];
        ++moments.segments;
      });
  if (!found) return std::nullopt;
  return moments;
}

// The eigenvector of the smallest eigenvalue of the length-weighted covariance of the
// normals, on the side of `previous`.
inline std::optional<Vec3> least_variance_direction(const Normal_moments& moments, const Vec3& previous)
{
  if (!(moments.weight > 0.)) return std::nullopt;
  const Eigen::Vector3d mean = moments.first / moments.weight;
  const Eigen::Matrix3d covariance = moments.second - moments.weight * mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  if (solver.info() != Eigen::Success) return std::nullopt;
  const Eigen::Vector3d e = solver.eigenvectors().col(0);
  Vec3 direction = normalized(Vec3{e(0), e(1), e(2)});
  if (dot(direction, previous) < 0.) direction = scale(direction, -1.);
  return direction;
}

// The point of the plane nearest, in the least-squares sense, to the lines through the
// profile's points along their normals (where the normals of a circle meet: its
// centre); a little pull towards the centroid keeps it defined where all normals are
// parallel.
inline Vec3 rosa_axis_point(const Profile_normals& profile, const Vec3& plane_point, const Vec3& plane_normal)
{
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero(), centroid = Eigen::Vector3d::Zero();
  double total = 0.;
  const Eigen::Vector3d n(plane_normal[0], plane_normal[1], plane_normal[2]);
  for (std::size_t i = 0; i < profile.normals.size(); ++i) {
    const Eigen::Vector3d p(profile.midpoints[i][0], profile.midpoints[i][1], profile.midpoints[i][2]);
    Eigen::Vector3d m(profile.normals[i][0], profile.normals[i][1], profile.normals[i][2]);
    m -= m.dot(n) * n;
    if (m.norm() < 1e-12) continue;
    m.normalize();
    const Eigen::Matrix3d projector = Eigen::Matrix3d::Identity() - m * m.transpose();
    a += profile.lengths[i] * projector;
    b += profile.lengths[i] * projector * p;
    centroid += profile.lengths[i] * p;
    total += profile.lengths[i];
  }
  if (!(total > 0.)) return plane_point;
  centroid /= total;
  const double pull = 1e-6 * total;
  const Eigen::Vector3d q(plane_point[0], plane_point[1], plane_point[2]);
  a += pull * Eigen::Matrix3d::Identity() + total * n * n.transpose();
  b += pull * centroid + total * n * n.dot(q);
  const Eigen::Vector3d x = a.ldlt().solve(b);
  return {x(0), x(1), x(2)};
}

inline double mean_distance(const Profile_normals& profile, const Vec3& center)
{
  double sum = 0., total = 0.;
  for (std::size_t i = 0; i < profile.midpoints.size(); ++i) {
    sum += profile.lengths[i] * norm(sub(profile.midpoints[i], center));
    total += profile.lengths[i];
  }
  return total > 0. ? sum / total : 0.;
}

// The first of `axes` within the merge angle of `direction` (whose cosine is `merge_cosine`).
inline std::optional<std::size_t> known_axis(const std::vector<Rosa_axis>& axes, const Vec3& direction,
                                             double merge_cosine)
{
  for (std::size_t k = 0; k < axes.size(); ++k)
    if (std::abs(dot(direction, axes[k].direction)) >= merge_cosine) return k;
  return std::nullopt;
}

// Where the iteration from one start ends: the direction it converged to, or the index
// of an axis already found that it came within the merge angle of, or neither (the
// profile vanished, or the plane swings between two directions and will not settle).
struct Rosa_iteration
{
  std::optional<Vec3> converged;
  std::optional<std::size_t> known;
};

template <class Slicer, class FaceDescriptor>
Rosa_iteration iterate_from(const Slicer& slicer, const Surface_sample<FaceDescriptor>& sample, const Vec3& start,
                            const std::vector<Rosa_axis>& axes, const std::vector<Vec3>& normals,
                            const Rosa_parameters& parameters)
{
  using Point_3 = typename Slicer::Point_3;
  using Vector_3 = typename Slicer::Vector_3;
  const Point_3 point(sample.point[0], sample.point[1], sample.point[2]);
  const double converged_cosine = std::cos(parameters.convergence_angle);
  const double merge_cosine = std::cos(parameters.merge_angle);
  Vec3 direction = start, before_previous = start, previous = start;
  for (std::size_t iteration = 0; iteration < parameters.maximum_iterations; ++iteration) {
    const auto moments = normal_moments(
        slicer, typename Slicer::Plane_3(point, Vector_3(direction[0], direction[1], direction[2])), point,
        sample.face, normals);
    if (!moments || moments->segments < 3) break;
    const std::optional<Vec3> next = least_variance_direction(*moments, direction);
    if (!next) break;
    const bool still = dot(*next, direction) >= converged_cosine;
    before_previous = previous;
    previous = direction;
    direction = *next;
    if (still) return Rosa_iteration{direction, known_axis(axes, direction, merge_cosine)};
    if (iteration >= 2 && std::abs(dot(direction, before_previous)) >= converged_cosine) break;
    if (const auto known = known_axis(axes, direction, merge_cosine)) return Rosa_iteration{std::nullopt, known};
  }
  return Rosa_iteration{};
}

// The axis of the converged plane with normal `direction`: its profile, built this once,
// gives the axis point and the radius.
template <class Slicer, class FaceDescriptor>
std::optional<Rosa_axis> converged_axis(const Slicer& slicer, const Surface_sample<FaceDescriptor>& sample,
                                        const Vec3& direction, const std::vector<Vec3>& normals)
{
  using Point_3 = typename Slicer::Point_3;
  using Vector_3 = typename Slicer::Vector_3;
  const Point_3 point(sample.point[0], sample.point[1], sample.point[2]);
  const auto cut = slicer.profile_through(
      typename Slicer::Plane_3(point, Vector_3(direction[0], direction[1], direction[2])), point, sample.face);
  if (!cut || cut->number_of_segments() < 3) return std::nullopt;
  const Profile_normals profile = profile_normals(slicer, *cut, normals);
  Rosa_axis axis;
  axis.direction = direction;
  axis.axis_point = rosa_axis_point(profile, sample.point, direction);
  axis.radius = mean_distance(profile, axis.axis_point);
  axis.starts = 1;
  return axis;
}

// The distinct rotational symmetry axes at `sample`, in the order of the starts that
// found them. A start that comes within the merge angle of an axis already found at this
// sample stops there: it would be merged with it anyway.
template <class Slicer, class FaceDescriptor>
std::vector<Rosa_axis> rosa_axes(const Slicer& slicer, const Surface_sample<FaceDescriptor>& sample,
                                 const std::vector<Vec3>& normals, const Rosa_parameters& parameters)
{
  std::vector<Rosa_axis> axes;
  for (const Vec3& start : hemisphere_directions(parameters.initial_planes, sample.normal)) {
    const Rosa_iteration end = iterate_from(slicer, sample, start, axes, normals, parameters);
    if (end.known) {
      ++axes[*end.known].starts;
    } else if (end.converged) {
      if (auto axis = converged_axis(slicer, sample, *end.converged, normals)) axes.push_back(*axis);
    }
  }
  return axes;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_4_LOCAL_CYLINDERS_ROSA_H
