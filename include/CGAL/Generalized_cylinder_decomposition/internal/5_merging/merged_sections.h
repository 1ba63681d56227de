// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_MERGED_SECTIONS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_MERGED_SECTIONS_H

// Paper section 4, "Over-complete shape cover": the sections of a merged cylinder. A
// merged cylinder takes the sections of both its halves, in order along the axis, and
// cuts new ones only where a gap between them is left, along the cubic Hermite curve
// between the ends with the axis directions as tangents, as the paper's merged axis is.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/mesh_faces.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/polyline.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/axis_sections.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/5_merging/Measured_cylinder.h>

#include <boost/range/adaptor/transformed.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <limits>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// The arc lengths of the axis points of `sections`, a polyline in order.
template <class GeomTraits>
void arc_parameters_into(const std::vector<Dense_section<GeomTraits>>& sections, std::vector<double>& t)
{
  arc_lengths_into(sections.size(), [&](std::size_t i) { return section_point(sections[i]); }, t);
}

template <class GeomTraits>
std::vector<double> arc_parameters(const std::vector<Dense_section<GeomTraits>>& sections)
{
  std::vector<double> t;
  arc_parameters_into(sections, t);
  return t;
}

// The parameter of `p` along the polyline of `base`'s axis points, extended beyond both
// ends along the end tangents, so that points past an end get parameters past it.
// `off_axis` is how far `p` is from that extended polyline.
template <class GeomTraits>
double axis_parameter(const std::vector<Dense_section<GeomTraits>>& base, const std::vector<double>& t, const Vec3& p,
                      double& off_axis)
{
  const std::size_t n = base.size();
  if (n == 1) {
    const Vec3 d = sub(p, section_point(base[0]));
    const double u = dot(d, section_direction(base[0]));
    off_axis = norm(sub(d, scale(section_direction(base[0]), u)));
    return u;
  }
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
  off_axis = best_distance;
  return best;
}

// The mean distance of a section's profile points from its axis point.
template <class GeomTraits>
double profile_reach(const Dense_section<GeomTraits>& s)
{
  if (s.section.points.empty()) return 0.;
  double total = 0.;
  for (const auto& q : s.section.points) total += norm(sub(to_array(q), section_point(s)));
  return total / double(s.section.points.size());
}

// The buffers placed_parameters_into works in, reused from one call to the next.
struct Placement_buffers
{
  std::vector<double> projected, distance, arc_length;
};

// The parameters along `base`'s axis (arc lengths `t`) of the sections of `other`. A
// section that the base's axis passes through (nearer than its profile's reach) takes
// the parameter of its projection; one that it does not follows its neighbour on the way
// out from the section nearest the base, at its own arc length from it. Projecting every
// section would not do: past an end of a strongly bent base (a helix, a handle), the
// nearest point of the base's axis can be on another turn, and the sections of the two
// cylinders would then interleave out of order. Written into `placed`.
template <class GeomTraits>
void placed_parameters_into(const std::vector<Dense_section<GeomTraits>>& base, const std::vector<double>& t,
                            const std::vector<Dense_section<GeomTraits>>& other, Placement_buffers& buffers,
                            std::vector<double>& placed)
{
  const std::size_t n = other.size();
  std::vector<double>& projected = buffers.projected;
  std::vector<double>& distance = buffers.distance;
  projected.resize(n);
  distance.resize(n);
  for (std::size_t j = 0; j < n; ++j) projected[j] = axis_parameter(base, t, section_point(other[j]), distance[j]);
  if (n < 2) {
    placed.assign(projected.begin(), projected.end());
    return;
  }
  const std::size_t anchor = std::size_t(std::min_element(distance.begin(), distance.end()) - distance.begin());
  const double along = projected[std::min(anchor + 1, n - 1)] - projected[anchor == 0 ? 0 : anchor - 1];
  const double sense = along < 0. ? -1. : 1.;  // +1 when `other` runs the way `base` does
  arc_parameters_into(other, buffers.arc_length);
  const std::vector<double>& s = buffers.arc_length;
  placed.assign(n, 0.);
  placed[anchor] = projected[anchor];
  for (const int step : {-1, 1})  // backward from the anchor, then forward
    for (std::size_t j = anchor; step < 0 ? j > 0 : j + 1 < n;) {
      const std::size_t previous = j;
      j = step < 0 ? j - 1 : j + 1;
      const bool on_base = distance[j] <= profile_reach(other[j]);
      placed[j] = on_base ? projected[j] : placed[previous] + sense * (s[j] - s[previous]);
    }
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

// The section of `slicer`'s mesh by the plane through `p` orthogonal to `tangent`, of
// the wall `wall`, where `enclosing_profile` finds one, with what of its profile
// `take(profile, out)` writes into `out` (the profile's points, whether it is closed, its
// faces), centred on that; false when there is no profile or `take` returns false.
template <class Slicer, class GeomTraits, class Take>
bool cut_dense_section_taking(const Slicer& slicer, const Vec3& p, const Vec3& tangent, Dense_section<GeomTraits>& out,
                              const Take& take, std::size_t wall = 0)
{
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  const Point_3 point(p[0], p[1], p[2]);
  const Vector_3 normal(tangent[0], tangent[1], tangent[2]);
  // Cut in a buffer of the thread, then copied: what is kept holds no more storage than it
  // takes, and the profiles walked and dropped on the way allocate nothing.
  thread_local typename Slicer::Profile profile;
  if (!enclosing_profile(slicer, point, normal, profile, wall) || !take(profile, out)) return false;
  out.section.axis_point = point;
  out.section.axis_direction = normal;
  out.section.wall = wall;
  center_on_profile(out);
  return true;
}

// The section of `slicer`'s mesh by the plane through `p` orthogonal to `tangent`, of
// the wall `wall`, where `enclosing_profile` finds one, centred on its profile.
template <class Slicer, class GeomTraits>
bool cut_dense_section(const Slicer& slicer, const Vec3& p, const Vec3& tangent, Dense_section<GeomTraits>& out,
                       std::size_t wall = 0)
{
  return cut_dense_section_taking<Slicer, GeomTraits>(
      slicer, p, tangent, out, [&slicer](const typename Slicer::Profile& profile, Dense_section<GeomTraits>& section) {
        section.faces = face_indices(profile.faces, slicer.face_index_map());
        section.section.points = profile.points;
        section.section.closed = profile.closed;
        return true;
      },
      wall);
}

// The ends of the gap between two sections: their axis points, and their axis
// directions turned along the way from `a` to `b`.
struct Gap_ends
{
  Vec3 p0, t0, p1, t1;
  double length;
};

template <class GeomTraits>
Gap_ends gap_ends(const Dense_section<GeomTraits>& a, const Dense_section<GeomTraits>& b)
{
  Gap_ends ends{section_point(a), section_direction(a), section_point(b), section_direction(b), 0.};
  const Vec3 chord = sub(ends.p1, ends.p0);
  ends.length = norm(chord);
  if (dot(ends.t0, chord) < 0.) ends.t0 = scale(ends.t0, -1.);
  if (dot(ends.t1, chord) < 0.) ends.t1 = scale(ends.t1, -1.);
  return ends;
}

// Sections cut along the Hermite curve between the ends, `spacing` apart, each by
// `cut(point, tangent, section)`, which says whether it cut one there.
template <class GeomTraits, class Cut>
std::vector<Dense_section<GeomTraits>> sections_in_gap_cut_by(const Gap_ends& ends, double spacing, const Cut& cut)
{
  std::vector<Dense_section<GeomTraits>> cut_sections;
  const std::size_t count = std::min<std::size_t>(std::size_t(ends.length / spacing), 64);
  cut_sections.reserve(count > 1 ? count - 1 : 0);
  for (std::size_t k = 1; k < count; ++k) {
    const double s = double(k) / double(count);
    Dense_section<GeomTraits> section;
    const Vec3 point = hermite_point(ends.p0, ends.t0, ends.p1, ends.t1, s);
    if (cut(point, hermite_tangent(ends.p0, ends.t0, ends.p1, ends.t1, s), section))
      cut_sections.push_back(std::move(section));
  }
  return cut_sections;
}

// The cut of sections_in_gap_cut_by() that is cut_dense_section() by `slicer`, of the
// wall `wall`.
template <class Slicer, class GeomTraits>
auto dense_section_cut(const Slicer& slicer, std::size_t wall = 0)
{
  return [&slicer, wall](const Vec3& p, const Vec3& tangent, Dense_section<GeomTraits>& section) {
    return cut_dense_section<Slicer, GeomTraits>(slicer, p, tangent, section, wall);
  };
}

// Sections of the wall `wall` cut along the Hermite curve between the ends, `spacing` apart.
template <class Slicer, class GeomTraits>
std::vector<Dense_section<GeomTraits>> sections_in_gap(const Slicer& slicer, const Gap_ends& ends, double spacing,
                                                       std::size_t wall = 0)
{
  return sections_in_gap_cut_by<GeomTraits>(ends, spacing, dense_section_cut<Slicer, GeomTraits>(slicer, wall));
}

// Sections cut by `cut` (as sections_in_gap_cut_by) along the Hermite curve between `a`
// and `b` where they are farther apart than `spacing`, the tangents oriented along the way
// from `a` to `b`.
template <class GeomTraits, class Cut>
std::vector<Dense_section<GeomTraits>> gap_sections_cut_by(const Dense_section<GeomTraits>& a,
                                                           const Dense_section<GeomTraits>& b, double spacing,
                                                           const Cut& cut)
{
  const Gap_ends ends = gap_ends(a, b);
  if (!(ends.length > 1.5 * spacing)) return {};
  return sections_in_gap_cut_by<GeomTraits>(ends, spacing, cut);
}

// Sections cut along the Hermite curve between `a` and `b` where they are farther apart
// than `spacing`, the tangents oriented along the way from `a` to `b`, of the wall of `a`.
template <class Slicer, class GeomTraits>
std::vector<Dense_section<GeomTraits>> gap_sections(const Slicer& slicer, const Dense_section<GeomTraits>& a,
                                                    const Dense_section<GeomTraits>& b, double spacing)
{
  return gap_sections_cut_by(a, b, spacing, dense_section_cut<Slicer, GeomTraits>(slicer, a.section.wall));
}

// Turns the plane normals of `count` sections all one way along the axis, as the measure
// rectifies each profile in a frame carried from the previous one: `turn(i)` is called for
// each section i whose normal `direction(i)` points backward. Where the axis points
// `point(i)` do not say which way is forward (two sections at one point), the previous
// normal, as turned, does.
template <class PointOf, class DirectionOf, class Turn>
void orient_directions(std::size_t count, const PointOf& point, const DirectionOf& direction, const Turn& turn)
{
  Vec3 previous{0., 0., 0.};
  for (std::size_t i = 0; i < count; ++i) {
    Vec3 forward = sub(point(i + 1 == count ? i : i + 1), point(i == 0 ? 0 : i - 1));
    if (!(norm(forward) > 0.)) forward = previous;
    if (dot(direction(i), forward) < 0.) turn(i);
    previous = direction(i);
  }
}

// Turns the plane normals of `sections` all one way along the axis (see orient_directions).
template <class GeomTraits>
void orient_along_axis(std::vector<Dense_section<GeomTraits>>& sections)
{
  orient_directions(
      sections.size(), [&](std::size_t i) { return section_point(sections[i]); },
      [&](std::size_t i) { return to_array(sections[i].section.axis_direction); },
      [&](std::size_t i) { sections[i].section.axis_direction = -sections[i].section.axis_direction; });
}

template <class GeomTraits>
class Merged_sections;

// What a merge trial is assembled in (see Merged_sections): its buffers, the sections cut
// in gaps the cache does not keep and the profiles whose normal it turns, reused from one
// trial to the next, so that a merger that keeps one per thread allocates nothing here
// once it has grown to the largest trial. One trial at a time uses it.
template <class GeomTraits>
class Merge_workspace
{
  friend class Merged_sections<GeomTraits>;
  using Section = Dense_section<GeomTraits>;
  using Sections = std::vector<Section>;

  struct Placed
  {
    double t;
    std::size_t rank;  // its place before sorting, which breaks ties in t
    const Section* section;
  };
  struct Entry
  {
    const Section* source;                     // its faces, and its profile unless turned
    const Cross_section<GeomTraits>* section;  // the profile with its normal as measured
  };

  // the next slot of `slots`, which keeps its storage: deques, so that the slots in use
  // stay where they are
  template <class T>
  static T& next(std::deque<T>& slots, std::size_t& used)
  {
    if (used == slots.size()) slots.emplace_back();
    return slots[used++];
  }

  std::vector<double> base_t, other_t;
  Placement_buffers placement;
  std::vector<Placed> placed;
  std::vector<Entry> order;
  std::deque<Sections> cut;  // gaps cut for the trial alone; the first `cut_used` in use
  std::size_t cut_used = 0;
  std::deque<Cross_section<GeomTraits>> turned;  // profiles with their normal turned
  std::size_t turned_used = 0;
};

// The sections of a merge trial, `a`'s and `b`'s in one order along the axis with the
// sections of the gaps between them, referred to rather than copied: a trial that stops
// at its bound would copy every profile point of both halves for nothing. Only a merge
// that is made copies them (see materialized). What it refers to (the halves, the gaps
// the cache keeps, and its workspace, which holds the sections cut in gaps the cache does
// not keep and the profiles whose plane normal it turns, see turn_forward) must outlive
// it; a workspace serves one Merged_sections at a time.
template <class GeomTraits>
class Merged_sections
{
public:
  using Section = Dense_section<GeomTraits>;
  using Sections = std::vector<Section>;
  using Workspace = Merge_workspace<GeomTraits>;

  // The longer of `a` and `b` is the base, each section of the other is placed by its
  // parameter along the base's axis (see placed_parameters), and gaps are filled along
  // Hermite curves. Incompatible cylinders interleave sections of unlike shapes and
  // directions, which the measure then prices; no rule decides for it.
  //
  // `gaps(s, t, scratch)` gives the sections between consecutive sections s and t, as
  // gap_sections() cuts them: either sections it keeps, or `scratch` filled with them
  // (see Gap_section_cache).
  template <class Gaps>
  Merged_sections(const Sections& a, const Sections& b, Gaps&& gaps, Workspace& workspace) : w_(workspace)
  {
    assemble(a, b, gaps);
  }

  Merged_sections(const Merged_sections&) = delete;
  Merged_sections& operator=(const Merged_sections&) = delete;

  std::size_t size() const { return w_.order.size(); }

  // the cross-sections in order, a view for the measure
  auto cross_sections() const
  {
    return boost::adaptors::transform(
        w_.order, [](const Entry& e) -> const Cross_section<GeomTraits>& { return *e.section; });
  }

  // the sections in order, copied
  Sections materialized() const
  {
    Sections sections;
    sections.reserve(w_.order.size());
    for (const Entry& e : w_.order) sections.push_back(Section{*e.section, e.source->faces});
    return sections;
  }

private:
  using Entry = typename Workspace::Entry;

  template <class Gaps>
  void assemble(const Sections& a, const Sections& b, Gaps& gaps)
  {
    w_.cut_used = 0;
    w_.turned_used = 0;
    const Sections& base = a.size() >= b.size() ? a : b;
    const Sections& other = a.size() >= b.size() ? b : a;
    arc_parameters_into(base, w_.base_t);
    auto& placed = w_.placed;
    placed.clear();
    for (std::size_t i = 0; i < base.size(); ++i) placed.push_back({w_.base_t[i], placed.size(), &base[i]});
    placed_parameters_into(base, w_.base_t, other, w_.placement, w_.other_t);
    for (std::size_t j = 0; j < other.size(); ++j) placed.push_back({w_.other_t[j], placed.size(), &other[j]});
    // the order of a stable sort by t, without the buffer std::stable_sort allocates
    using Placed = typename Workspace::Placed;
    std::sort(placed.begin(), placed.end(),
              [](const Placed& x, const Placed& y) { return x.t < y.t || (!(y.t < x.t) && x.rank < y.rank); });
    w_.order.clear();
    for (std::size_t i = 0; i < placed.size(); ++i) {
      if (i > 0) {
        Sections& scratch = Workspace::next(w_.cut, w_.cut_used);
        scratch.clear();
        const Sections& between = gaps(*placed[i - 1].section, *placed[i].section, scratch);
        for (const Section& g : between) w_.order.push_back({&g, &g.section});
      }
      w_.order.push_back({placed[i].section, &placed[i].section->section});
    }
    turn_forward();
  }

  // orient_directions() of the sections in order, turning copies, not the originals
  void turn_forward()
  {
    auto& order = w_.order;
    orient_directions(
        order.size(), [&](std::size_t i) { return to_array(order[i].section->axis_point); },
        [&](std::size_t i) { return to_array(order[i].section->axis_direction); },
        [&](std::size_t i) {
          Cross_section<GeomTraits>& turned = Workspace::next(w_.turned, w_.turned_used);
          turned = *order[i].section;
          turned.axis_direction = -turned.axis_direction;
          order[i].section = &turned;
        });
  }

  Workspace& w_;
};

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

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_MERGED_SECTIONS_H
