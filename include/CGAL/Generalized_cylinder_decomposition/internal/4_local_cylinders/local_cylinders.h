// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_4_LOCAL_CYLINDERS_LOCAL_CYLINDERS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_4_LOCAL_CYLINDERS_LOCAL_CYLINDERS_H

// Paper section 4, "Overlapping local GCs": local generalized cylinders. At every
// sample, one short cylinder for each of its rotational symmetry axes, kept when its
// cylindricity is below the threshold tau.
//
// A local cylinder is as long as the profile of its axis is wide (twice its mean radius
// by default), so that the stage is scale-free: a thin limb gets a short one, a torso a
// long one. Its profiles are cut by planes orthogonal to the axis, around the axis
// points, on the wall its sample lies on (the outer one of a hollow part, from a sample
// there: the paper's Figure 15); the run of profiles that enclose their axis point,
// around the middle one, is kept. The faces it covers are those its profiles cross and
// those between its first and last profiles, reached from them across edges, on the sheet
// between consecutive profiles (see Cover_region).
//
// The stage runs in parallel over the samples when TBB is available and asked for: each
// sample's cylinders depend on that sample alone, and are listed in sample order, so the
// result does not depend on the number of threads.

#include <CGAL/Generalized_cylinder_decomposition/Cross_section.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/mesh_faces.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/parallel_loop.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/axis_sections.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/3_sampling/surface_samples.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/4_local_cylinders/rosa.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Local_cylinder_parameters
{
  Rosa_parameters rosa;
  /// tau: local cylinders at or above it are dropped
  double cylindricity_threshold = 0.15;
  /// the number of profiles cut along a local cylinder
  std::size_t profiles = 7;
  /// the half length of a local cylinder, in units of its profile's mean radius
  double half_length_factor = 1.;
  /// whether the covered faces are those on the sheet between consecutive profiles (see
  /// Cover_region); if not, those within `cover_radius_factor` times the largest profile
  /// radius of the axis
  bool covers_follow_profiles = true;
  /// how far from its profiles the sheet between them reaches, in plane spacings
  double sheet_distance = 1.;
  double cover_radius_factor = 1.5;
  /// whether a local cylinder follows the wall its sample lies on (the outer wall of a
  /// hollow part from a sample there); if not, every one follows the innermost wall
  bool follow_walls = true;
};

template <class Evaluation, class FaceDescriptor>
struct Local_cylinder
{
  std::size_t sample = 0;
  Vec3 direction;   // unit axis direction
  Vec3 axis_point;  // the ROSA centre at the sample
  double radius = 0.;
  Evaluation evaluation;  // cylindricity, Es, Ev, the profiles and the axis
  std::vector<FaceDescriptor> faces;  // covered faces, sorted by face index
  // the indices of the faces each profile of `evaluation.sections` crosses, sorted, unique
  std::vector<std::vector<std::size_t>> section_faces;
};

// The profiles of the wall `wall` along the axis through `center` with `direction`, each
// with its faces: the contiguous run of valid ones around the middle. Profiles are cut
// from the middle outwards, and each side stops at its first invalid one, since nothing
// past it is kept.
template <class Slicer>
std::vector<typename Slicer::Profile> profiles_along(const Slicer& slicer, const Vec3& center, const Vec3& direction,
                                                     double half_length, std::size_t count, std::size_t wall,
                                                     std::vector<Vec3>& axis_points)
{
  using Point_3 = typename Slicer::Point_3;
  using Vector_3 = typename Slicer::Vector_3;
  std::vector<std::optional<typename Slicer::Profile>> cut(count);
  std::vector<Vec3> points(count);
  const Vector_3 normal(direction[0], direction[1], direction[2]);
  const auto cut_at = [&](std::size_t j) {
    const double s = -half_length + 2. * half_length * double(j) / double(count - 1);
    points[j] = add(center, scale(direction, s));
    cut[j] = enclosing_profile(slicer, Point_3(points[j][0], points[j][1], points[j][2]), normal, wall);
    return bool(cut[j]);
  };
  const std::size_t middle = count / 2;
  if (!cut_at(middle)) return {};
  std::size_t first = middle, last = middle;
  while (first > 0 && cut_at(first - 1)) --first;
  while (last + 1 < count && cut_at(last + 1)) ++last;
  std::vector<typename Slicer::Profile> profiles;
  axis_points.clear();
  for (std::size_t j = first; j <= last; ++j) {
    profiles.push_back(std::move(*cut[j]));
    axis_points.push_back(points[j]);
  }
  return profiles;
}

// Where the faces a local cylinder covers may lie, besides those its profiles cross.
// With `follow_profiles`, on the sheet between two consecutive profiles: the centroid
// between their planes, and within `sheet_distance` plane spacings of a point of either
// profile. A part attached beside the cylinder (a handle, a leg under a table top) is
// crossed by the same planes but lies off the sheet, and is left to its own cylinders.
// Without it, anywhere between the first and last planes within `radius` of the axis.
template <class Profile>
class Cover_region
{
public:
  Cover_region(const std::vector<Profile>& profiles, const std::vector<Vec3>& axis_points, double radius,
               bool follow_profiles, double sheet_distance)
    : start_(axis_points.front()), radius_(radius), follow_profiles_(follow_profiles), sheet_distance_(sheet_distance)
  {
    const Vec3 axis = sub(axis_points.back(), start_);
    length_ = norm(axis);
    direction_ = scale(axis, 1. / length_);
    for (std::size_t j = 0; j < profiles.size(); ++j) {
      plane_parameters_.push_back(dot(sub(axis_points[j], start_), direction_));
      Profile_points points;
      for (const auto& p : profiles[j].points) points.points.push_back(to_array(p));
      points.boxes = chunk_boxes(points.points);
      profile_points_.push_back(std::move(points));
    }
  }

  bool contains(const Vec3& c) const
  {
    const Vec3 d = sub(c, start_);
    const double t = dot(d, direction_);
    if (!(t >= 0. && t <= length_)) return false;
    if (!follow_profiles_) return norm(sub(d, scale(direction_, t))) <= radius_;
    std::size_t j = 0;
    while (j + 2 < plane_parameters_.size() && plane_parameters_[j + 1] < t) ++j;
    const double reach = sheet_distance_ * (plane_parameters_[j + 1] - plane_parameters_[j]);
    return near_profile(c, j, reach) || near_profile(c, j + 1, reach);
  }

private:
  // A profile's points, and the bounding box of each run of `chunk` consecutive ones: a
  // run whose box is out of reach is skipped, since most faces a cover looks at are near
  // a few points of a profile and far from the rest.
  static constexpr std::size_t chunk = 16;
  struct Box { Vec3 low, high; };
  struct Profile_points
  {
    std::vector<Vec3> points;
    std::vector<Box> boxes;
  };

  static std::vector<Box> chunk_boxes(const std::vector<Vec3>& points)
  {
    std::vector<Box> boxes;
    for (std::size_t first = 0; first < points.size(); first += chunk) {
      Box box{points[first], points[first]};
      for (std::size_t i = first; i < std::min(points.size(), first + chunk); ++i)
        for (int k = 0; k < 3; ++k) {
          box.low[k] = std::min(box.low[k], points[i][k]);
          box.high[k] = std::max(box.high[k], points[i][k]);
        }
      boxes.push_back(box);
    }
    return boxes;
  }

  // Whether some point of profile j is within `reach` of c, decided by the points' own
  // test; a box is passed over only when it is out of reach by more than rounding could
  // make up, so the answer is the one a test of every point gives.
  bool near_profile(const Vec3& c, std::size_t j, double reach) const
  {
    const Profile_points& profile = profile_points_[j];
    const double skipped_beyond = reach * reach * (1. + 1e-9);
    for (std::size_t b = 0; b < profile.boxes.size(); ++b) {
      const Box& box = profile.boxes[b];
      double outside = 0.;
      for (int k = 0; k < 3; ++k) {
        const double excess = std::max({0., box.low[k] - c[k], c[k] - box.high[k]});
        outside += excess * excess;
      }
      if (outside > skipped_beyond) continue;
      const std::size_t end = std::min(profile.points.size(), (b + 1) * chunk);
      for (std::size_t i = b * chunk; i < end; ++i) {
        const Vec3 d = sub(c, profile.points[i]);
        if (dot(d, d) <= reach * reach) return true;
      }
    }
    return false;
  }

  Vec3 start_, direction_;
  double length_ = 0., radius_;
  bool follow_profiles_;
  double sheet_distance_;
  std::vector<double> plane_parameters_;
  std::vector<Profile_points> profile_points_;
};

// The faces the profiles cross, and those reached from them across edges whose centroid
// lies in `region`.
template <class Slicer, class Profile>
std::vector<typename Slicer::face_descriptor> covered_faces(const Slicer& slicer, const std::vector<Profile>& profiles,
                                                            const Cover_region<Profile>& region)
{
  using face_descriptor = typename Slicer::face_descriptor;
  const auto& tm = slicer.mesh();
  const auto face_index = slicer.face_index_map();
  const auto inside = [&](face_descriptor f) {
    const std::array<Vec3, 3> p = face_points(f, tm, slicer.vertex_point_map());
    return region.contains(triangle_centroid(p));
  };
  // a mark per face of the mesh: clearing it costs a bit per face, far less than the
  // hashing of the faces looked at
  std::vector<bool> seen(num_faces(tm), false);
  const auto first_sight = [&](face_descriptor f) {
    const std::size_t i = get(face_index, f);
    if (seen[i]) return false;
    seen[i] = true;
    return true;
  };
  std::vector<face_descriptor> covered, pending;
  for (const Profile& profile : profiles)
    for (face_descriptor f : profile.faces)
      if (first_sight(f)) {
        covered.push_back(f);
        pending.push_back(f);
      }
  while (!pending.empty()) {
    const face_descriptor f = pending.back();
    pending.pop_back();
    for (auto h : halfedges_around_face(halfedge(f, tm), tm)) {
      const face_descriptor g = face(opposite(h, tm), tm);
      if (g == boost::graph_traits<std::decay_t<decltype(tm)>>::null_face()) continue;
      // a face found outside stays outside: it is looked at once, from whichever side
      if (!first_sight(g) || !inside(g)) continue;
      covered.push_back(g);
      pending.push_back(g);
    }
  }
  std::sort(covered.begin(), covered.end(),
            [&](face_descriptor a, face_descriptor b) { return get(face_index, a) < get(face_index, b); });
  return covered;
}

// The wall around the axis that the sample at `sample_point` lies on (0 unless
// `parameters.follow_walls`): the middle plane of the local cylinder passes through it.
template <class Slicer>
std::size_t wall_of_sample(const Slicer& slicer, const Rosa_axis& axis, const Vec3& sample_point,
                           const Local_cylinder_parameters& parameters)
{
  using Point_3 = typename Slicer::Point_3;
  if (!parameters.follow_walls) return 0;
  const Point_3 center(axis.axis_point[0], axis.axis_point[1], axis.axis_point[2]);
  const typename Slicer::Plane_3 plane(
      center, typename Slicer::Vector_3(axis.direction[0], axis.direction[1], axis.direction[2]));
  return slicer.wall_through(plane, center, Point_3(sample_point[0], sample_point[1], sample_point[2]));
}

// The local cylinder along `axis` at the sample `sample_index`, at `sample_point`, if its
// profiles can be cut and its cylindricity is below the threshold.
template <class Slicer, class Measure>
std::optional<Local_cylinder<typename Measure::Evaluation, typename Slicer::face_descriptor>>
local_cylinder(const Slicer& slicer, const Measure& measure, std::size_t sample_index, const Vec3& sample_point,
               const Rosa_axis& axis, double normalization_length, const Local_cylinder_parameters& parameters)
{
  using Geom_traits = typename Measure::Geom_traits;
  using Point_3 = typename Geom_traits::Point_3;
  using Vector_3 = typename Geom_traits::Vector_3;
  const double half_length = parameters.half_length_factor * axis.radius;
  if (!(half_length > 0.)) return std::nullopt;
  const std::size_t wall = wall_of_sample(slicer, axis, sample_point, parameters);
  std::vector<Vec3> axis_points;
  const auto profiles =
      profiles_along(slicer, axis.axis_point, axis.direction, half_length, parameters.profiles, wall, axis_points);
  if (profiles.size() < 3) return std::nullopt;

  std::vector<Cross_section<Geom_traits>> sections;
  double largest_radius = 0.;
  for (std::size_t j = 0; j < profiles.size(); ++j) {
    const Vec3& c = axis_points[j];
    for (const auto& p : profiles[j].points) largest_radius = std::max(largest_radius, norm(sub(to_array(p), c)));
    sections.push_back(Cross_section<Geom_traits>{Point_3(c[0], c[1], c[2]),
                                                  Vector_3(axis.direction[0], axis.direction[1], axis.direction[2]),
                                                  profiles[j].points, profiles[j].closed, wall});
  }
  Local_cylinder<typename Measure::Evaluation, typename Slicer::face_descriptor> cylinder;
  cylinder.evaluation = measure(sections, normalization_length);
  if (!cylinder.evaluation.is_valid || !(cylinder.evaluation.cylindricity < parameters.cylindricity_threshold))
    return std::nullopt;
  cylinder.sample = sample_index;
  cylinder.direction = axis.direction;
  cylinder.axis_point = axis.axis_point;
  cylinder.radius = axis.radius;
  const Cover_region<typename Slicer::Profile> region(profiles, axis_points,
                                                      parameters.cover_radius_factor * largest_radius,
                                                      parameters.covers_follow_profiles, parameters.sheet_distance);
  cylinder.faces = covered_faces(slicer, profiles, region);
  for (const auto& profile : profiles)
    cylinder.section_faces.push_back(face_indices(profile.faces, slicer.face_index_map()));
  return cylinder;
}

// Every local cylinder of every sample, in sample order, then ROSA order; each sample
// done polls `progress`, if any.
template <class ConcurrencyTag, class Slicer, class Measure, class FaceDescriptor>
std::vector<Local_cylinder<typename Measure::Evaluation, FaceDescriptor>>
local_cylinders(const Slicer& slicer, const Measure& measure, const std::vector<Surface_sample<FaceDescriptor>>& samples,
                double normalization_length, const Local_cylinder_parameters& parameters,
                Progress* progress = nullptr)
{
  using Cylinder = Local_cylinder<typename Measure::Evaluation, FaceDescriptor>;
  std::vector<std::vector<Cylinder>> per_sample(samples.size());
  const std::vector<Vec3> normals = face_normals(slicer);
  const auto process = [&](std::size_t i) {
    for (const Rosa_axis& axis : rosa_axes(slicer, samples[i], normals, parameters.rosa))
      if (auto cylinder = local_cylinder(slicer, measure, i, samples[i].point, axis, normalization_length, parameters))
        per_sample[i].push_back(std::move(*cylinder));
  };
  parallel_loop<ConcurrencyTag>(samples.size(), process, progress);
  std::vector<Cylinder> cylinders;
  for (auto& list : per_sample)
    for (auto& cylinder : list) cylinders.push_back(std::move(cylinder));
  return cylinders;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_4_LOCAL_CYLINDERS_LOCAL_CYLINDERS_H
