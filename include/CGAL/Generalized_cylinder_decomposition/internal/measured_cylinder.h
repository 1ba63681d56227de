// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_MEASURED_CYLINDER_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_MEASURED_CYLINDER_H

// The generalized cylinder as the decomposition handles it after the local stage: its
// cross-sections in order along the axis, each with the faces its profile crosses, the
// faces it covers, and its cylindricity measured on those sections.
//
// Merging and the candidates reuse the sections already cut: a merged cylinder takes the
// sections of both, in order along the axis, and cuts new ones only where a gap between
// them is left, along the cubic Hermite curve between the ends with the axis directions
// as tangents. A cylinder restricted to part of its faces keeps the sections whose
// profiles lie mostly on that part.

#include <CGAL/Generalized_cylinder_decomposition/Cross_section.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/vector_math.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

template <class GeomTraits>
struct Dense_section
{
  Cross_section<GeomTraits> section;
  std::vector<std::size_t> faces;  // indices of the faces the profile crosses, sorted, unique
};

template <class GeomTraits, class Evaluation>
struct Measured_cylinder
{
  std::vector<Dense_section<GeomTraits>> sections;  // along the axis
  std::vector<std::size_t> faces;                   // covered face indices, sorted
  Evaluation evaluation;

  double cylindricity() const { return evaluation.is_valid ? evaluation.cylindricity : std::numeric_limits<double>::infinity(); }
};

template <class GeomTraits>
Vec3 section_point(const Dense_section<GeomTraits>& s)
{
  return to_array(s.section.axis_point);
}

template <class GeomTraits>
Vec3 section_direction(const Dense_section<GeomTraits>& s)
{
  return normalized(to_array(s.section.axis_direction));
}

inline void sort_unique(std::vector<std::size_t>& v)
{
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// The indices of `faces`, sorted, each once.
template <class FaceRange, class FaceIndexMap>
std::vector<std::size_t> face_indices(const FaceRange& faces, FaceIndexMap face_index)
{
  std::vector<std::size_t> indices;
  for (auto f : faces) indices.push_back(get(face_index, f));
  sort_unique(indices);
  return indices;
}

// For every face, the cylinders that cover it, in increasing order.
template <class Cylinder>
std::vector<std::vector<std::uint32_t>> face_incidence(const std::vector<Cylinder>& cylinders, std::size_t face_count)
{
  std::vector<std::vector<std::uint32_t>> covering(face_count);
  for (std::size_t c = 0; c < cylinders.size(); ++c)
    for (std::size_t f : cylinders[c].faces) covering[f].push_back(std::uint32_t(c));
  return covering;
}

inline double faces_area(const std::vector<std::size_t>& faces, const std::vector<double>& area)
{
  double total = 0.;
  for (std::size_t f : faces) total += area[f];
  return total;
}

// The area that `faces` share with each cylinder of `covering` (see face_incidence), by
// cylinder index.
inline std::map<std::uint32_t, double> shared_areas(const std::vector<std::size_t>& faces,
                                                    const std::vector<std::vector<std::uint32_t>>& covering,
                                                    const std::vector<double>& area)
{
  std::map<std::uint32_t, double> shared;
  for (std::size_t f : faces)
    for (std::uint32_t c : covering[f]) shared[c] += area[f];
  return shared;
}

inline std::vector<std::size_t> sorted_union(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b)
{
  std::vector<std::size_t> result;
  result.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(result));
  return result;
}

inline std::size_t sorted_intersection_size(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b)
{
  std::size_t count = 0;
  for (auto i = a.begin(), j = b.begin(); i != a.end() && j != b.end();) {
    if (*i < *j) ++i;
    else if (*j < *i) ++j;
    else { ++count; ++i; ++j; }
  }
  return count;
}

// The arc-length parameters of the axis points of `sections`, a polyline in order.
template <class GeomTraits>
std::vector<double> arc_parameters(const std::vector<Dense_section<GeomTraits>>& sections)
{
  std::vector<double> t(sections.size(), 0.);
  for (std::size_t i = 1; i < sections.size(); ++i)
    t[i] = t[i - 1] + norm(sub(section_point(sections[i]), section_point(sections[i - 1])));
  return t;
}

// The parameter of `p` along the polyline of `base`'s axis points, extended beyond both
// ends along the end tangents, so that points past an end get parameters past it.
template <class GeomTraits>
double axis_parameter(const std::vector<Dense_section<GeomTraits>>& base, const std::vector<double>& t, const Vec3& p)
{
  const std::size_t n = base.size();
  if (n == 1) return dot(sub(p, section_point(base[0])), section_direction(base[0]));
  double best_distance = std::numeric_limits<double>::infinity(), best = 0.;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vec3 a = section_point(base[i]), b = section_point(base[i + 1]);
    const Vec3 ab = sub(b, a);
    const double length2 = dot(ab, ab);
    // the first and last segments extend beyond the ends, the others are clamped
    const double low = i == 0 ? -std::numeric_limits<double>::infinity() : 0.;
    const double high = i + 2 == n ? std::numeric_limits<double>::infinity() : 1.;
    const double u = std::clamp(length2 > 0. ? dot(sub(p, a), ab) / length2 : 0., low, high);
    const double distance = norm(sub(p, add(a, scale(ab, u))));
    if (distance < best_distance) {
      best_distance = distance;
      best = t[i] + u * std::sqrt(length2);
    }
  }
  return best;
}

// The point at `s` in [0, 1] of the cubic Hermite curve from `p0` to `p1` with unit
// tangents `t0`, `t1`, scaled by the chord length.
inline Vec3 hermite_point(const Vec3& p0, const Vec3& t0, const Vec3& p1, const Vec3& t1, double s)
{
  const double chord = norm(sub(p1, p0));
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  return add(add(scale(p0, h00), scale(t0, h10 * chord)), add(scale(p1, h01), scale(t1, h11 * chord)));
}

inline Vec3 hermite_tangent(const Vec3& p0, const Vec3& t0, const Vec3& p1, const Vec3& t1, double s)
{
  const double chord = norm(sub(p1, p0));
  const double s2 = s * s;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  return normalized(add(add(scale(p0, d00), scale(t0, d10 * chord)), add(scale(p1, d01), scale(t1, d11 * chord))));
}

// Moves the axis point of a closed section to the centroid of its profile (weighted by
// segment length), in its plane. The axis of a merged cylinder is the polyline of its
// sections' axis points: on a bent part, the straight axis of each local cylinder runs
// off the true axis near its ends, and sections of overlapping local cylinders would
// zigzag between their axes, a straightness cost the shape does not have.
template <class GeomTraits>
void center_on_profile(Dense_section<GeomTraits>& s)
{
  auto& section = s.section;
  if (!section.closed || section.points.size() < 3) return;
  Vec3 sum{0., 0., 0.};
  double length = 0.;
  for (std::size_t i = 0; i < section.points.size(); ++i) {
    const Vec3 a = to_array(section.points[i]);
    const Vec3 b = to_array(section.points[(i + 1) % section.points.size()]);
    const double l = norm(sub(b, a));
    sum = add(sum, scale(add(a, b), 0.5 * l));
    length += l;
  }
  if (!(length > 0.)) return;
  const Vec3 c = scale(sum, 1. / length);
  section.axis_point = typename GeomTraits::Point_3(c[0], c[1], c[2]);
}

// The section of `slicer`'s mesh by the plane through `p` orthogonal to `tangent`, if
// its profile encloses `p` or is open.
template <class Slicer, class GeomTraits>
bool cut_dense_section(const Slicer& slicer, const Vec3& p, const Vec3& tangent, Dense_section<GeomTraits>& out)
{
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  using Plane_3 = typename GeomTraits::Plane_3;
  const Point_3 point(p[0], p[1], p[2]);
  const Vector_3 normal(tangent[0], tangent[1], tangent[2]);
  bool encloses = false;
  const auto profile = slicer.profile_around(Plane_3(point, normal), point, &encloses);
  if (!profile || (profile->closed && !encloses)) return false;
  out.section = Cross_section<GeomTraits>{point, normal, profile->points, profile->closed};
  out.faces = face_indices(profile->faces, slicer.face_index_map());
  center_on_profile(out);
  return true;
}

// Sections cut along the Hermite curve between `a` and `b` where they are farther apart
// than `spacing`, the tangents oriented along the way from `a` to `b`.
template <class Slicer, class GeomTraits>
std::vector<Dense_section<GeomTraits>> gap_sections(const Slicer& slicer, const Dense_section<GeomTraits>& a,
                                                    const Dense_section<GeomTraits>& b, double spacing)
{
  const Vec3 p0 = section_point(a), p1 = section_point(b);
  const Vec3 chord = sub(p1, p0);
  const double gap = norm(chord);
  std::vector<Dense_section<GeomTraits>> cut;
  if (!(gap > 1.5 * spacing)) return cut;
  Vec3 t0 = section_direction(a), t1 = section_direction(b);
  if (dot(t0, chord) < 0.) t0 = scale(t0, -1.);
  if (dot(t1, chord) < 0.) t1 = scale(t1, -1.);
  const std::size_t count = std::min<std::size_t>(std::size_t(gap / spacing), 64);
  for (std::size_t k = 1; k < count; ++k) {
    const double s = double(k) / double(count);
    Dense_section<GeomTraits> section;
    if (cut_dense_section<Slicer, GeomTraits>(slicer, hermite_point(p0, t0, p1, t1, s),
                                              hermite_tangent(p0, t0, p1, t1, s), section))
      cut.push_back(std::move(section));
  }
  return cut;
}

// The sections of `a` and `b` in one order along the axis: the longer one is the base,
// each section of the other is placed by its parameter along the base's axis, and gaps
// are filled along Hermite curves. Incompatible cylinders interleave sections of unlike
// shapes and directions, which the measure then prices; no rule decides for it.
template <class Slicer, class GeomTraits>
std::vector<Dense_section<GeomTraits>> merged_sections(const Slicer& slicer,
                                                       const std::vector<Dense_section<GeomTraits>>& a,
                                                       const std::vector<Dense_section<GeomTraits>>& b,
                                                       double spacing)
{
  const auto& base = a.size() >= b.size() ? a : b;
  const auto& other = a.size() >= b.size() ? b : a;
  const std::vector<double> t = arc_parameters(base);
  struct Placed { double t; const Dense_section<GeomTraits>* section; };
  std::vector<Placed> placed;
  for (std::size_t i = 0; i < base.size(); ++i) placed.push_back({t[i], &base[i]});
  for (const auto& s : other) placed.push_back({axis_parameter(base, t, section_point(s)), &s});
  std::stable_sort(placed.begin(), placed.end(), [](const Placed& x, const Placed& y) { return x.t < y.t; });
  std::vector<Dense_section<GeomTraits>> merged;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    if (i > 0)
      for (auto& g : gap_sections(slicer, *placed[i - 1].section, *placed[i].section, spacing))
        merged.push_back(std::move(g));
    merged.push_back(*placed[i].section);
  }
  orient_along_axis(merged);
  return merged;
}

// Turns the plane normals of `sections` all one way along the axis, as the measure
// rectifies each profile in a frame carried from the previous one. Where the axis points
// do not say which way is forward (two sections at one point), the previous normal does.
template <class GeomTraits>
void orient_along_axis(std::vector<Dense_section<GeomTraits>>& sections)
{
  Vec3 previous{0., 0., 0.};
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const Vec3 before = section_point(sections[i == 0 ? 0 : i - 1]);
    const Vec3 after = section_point(sections[i + 1 == sections.size() ? i : i + 1]);
    Vec3 forward = sub(after, before);
    if (!(norm(forward) > 0.)) forward = previous;
    auto& direction = sections[i].section.axis_direction;
    if (dot(to_array(direction), forward) < 0.) direction = -direction;
    previous = to_array(direction);
  }
}

// Keeps sections at least `spacing` apart along the axis, the two ends included, and at
// most `maximum_count` of them, so that a cylinder merged many times is described as
// densely as one cut at once, and measuring it costs what a long cylinder costs.
template <class GeomTraits>
void thin_sections(std::vector<Dense_section<GeomTraits>>& sections, double spacing, std::size_t maximum_count = 64)
{
  if (sections.size() < 3) return;
  const std::vector<double> t = arc_parameters(sections);
  spacing = std::max(spacing, t.back() / double(std::max<std::size_t>(maximum_count, 2) - 1));
  std::vector<Dense_section<GeomTraits>> kept;
  double last = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < sections.size(); ++i)
    if (t[i] - last >= 0.75 * spacing && t.back() - t[i] >= 0.75 * spacing) {
      kept.push_back(std::move(sections[i]));
      last = t[i];
    }
  if (kept.empty()) kept.push_back(std::move(sections.front()));
  kept.push_back(std::move(sections.back()));
  sections = std::move(kept);
}

// Measures `sections` with `measure`.
template <class Measure, class GeomTraits>
typename Measure::Evaluation measure_sections(const Measure& measure,
                                              const std::vector<Dense_section<GeomTraits>>& sections,
                                              double normalization_length)
{
  std::vector<Cross_section<GeomTraits>> plain;
  plain.reserve(sections.size());
  for (const auto& s : sections) plain.push_back(s.section);
  if (plain.size() < 2) return typename Measure::Evaluation();
  return measure(plain, normalization_length);
}

// The sections of `sections` whose profiles lie mostly on faces for which `inside` holds.
template <class GeomTraits, class Inside>
std::vector<Dense_section<GeomTraits>> sections_on(const std::vector<Dense_section<GeomTraits>>& sections,
                                                   const Inside& inside)
{
  std::vector<Dense_section<GeomTraits>> kept;
  for (const auto& s : sections) {
    std::size_t count = 0;
    for (std::size_t f : s.faces) count += inside(f) ? 1 : 0;
    if (2 * count > s.faces.size()) kept.push_back(s);
  }
  return kept;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_MEASURED_CYLINDER_H
