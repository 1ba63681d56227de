// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_PART_SECTIONS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_PART_SECTIONS_H

// The cross-sections of one part of a decomposition along its axis, for what is built
// from the parts afterwards (the skeleton, the approximation): a plane across the axis
// near a junction also cuts the neighbouring part, and such a profile is not this part's.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/mesh_faces.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/axis_sections.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/2_cylindricity/profile_variation.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// A dense section of a part along its axis, with how much of its length lies on the
// part's own faces, and on those of them that are walls along the axis (a normal at least
// 60 degrees from it; not caps across it), and its stretches on the part's own faces
// alone, joined across the others' faces by straight lines.
struct Part_section
{
  Section_points section;
  double length = 0.;
  double own_length = 0.;
  double wall_length = 0.;
  Section_points own_stretches;
};

// Adds the segment from `from` to `to` to the points of `stretches`, joined to the
// previous one by a straight line where they do not meet.
inline void add_own_segment(Section_points& stretches, const Vec3& from, const Vec3& to)
{
  if (stretches.points.empty() || norm(sub(stretches.points.back(), from)) > 0.) stretches.points.push_back(from);
  stretches.points.push_back(to);
}

// The faces of `part_faces` by face index.
template <class Slicer, class TriangleMesh, class FaceRange>
std::vector<bool> own_faces(const Slicer& slicer, const TriangleMesh& tm, const FaceRange& part_faces)
{
  std::vector<bool> own(num_faces(tm), false);
  for (auto f : part_faces) own[get(slicer.face_index_map(), f)] = true;
  return own;
}

// The dense sections of the part made of `part_faces` along its axis, each cut once, of
// the wall `wall` (see Cross_section::wall); `sections_with` keeps those of them that lie
// mostly on the part.
template <class Slicer, class TriangleMesh, class VertexPointMap, class FaceRange, class PointRange>
std::vector<Part_section> part_sections(const Slicer& slicer, const TriangleMesh& tm, const VertexPointMap& vpm,
                                        const FaceRange& part_faces, const PointRange& axis, double spacing,
                                        std::size_t wall = 0)
{
  const std::vector<bool> own = own_faces(slicer, tm, part_faces);
  std::vector<Vec3> polyline;
  for (const auto& p : axis) polyline.push_back(to_array(p));
  std::vector<Part_section> sections;
  for (const Axis_sample& sample : resample_axis(polyline, spacing, 2, 512, Axis_ends::on_the_ends)) {
    const auto profile = enclosing_profile(slicer, sample.point, sample.tangent, wall);
    if (!profile || profile->points.size() < 2) continue;
    Part_section s;
    s.section = Section_points{sample.point, sample.tangent, {}, profile->closed};
    s.own_stretches = s.section;
    for (std::size_t i = 0; i < profile->number_of_segments(); ++i) {
      const double length = norm(sub(to_array(profile->segment_target(i)), to_array(profile->points[i])));
      s.length += length;
      const auto f = profile->faces[i];
      if (!own[get(slicer.face_index_map(), f)]) continue;
      s.own_length += length;
      add_own_segment(s.own_stretches, to_array(profile->points[i]), to_array(profile->segment_target(i)));
      if (std::abs(dot(triangle_normal(face_points(f, tm, vpm)), normalized(sample.tangent))) <= 0.5)
        s.wall_length += length;
    }
    for (const auto& p : profile->points) s.section.points.push_back(to_array(p));
    std::vector<Vec3>& stretches = s.own_stretches.points;
    if (s.section.closed && stretches.size() > 1 && norm(sub(stretches.front(), stretches.back())) == 0.)
      stretches.pop_back();
    sections.push_back(std::move(s));
  }
  return sections;
}

// The sections with at least the fraction `fraction` of their length counted by
// `counted` (`&Part_section::own_length` or `&Part_section::wall_length`: near a junction,
// a plane across the axis also cuts the neighbouring part, and that profile is not this
// part's). Of them, those of the more common kind (closed or open) are kept.
inline std::vector<Section_points> sections_with(const std::vector<Part_section>& sections,
                                                 double Part_section::*counted, double fraction)
{
  std::vector<Section_points> kept;
  std::size_t closed = 0;
  for (const Part_section& s : sections) {
    if (!(s.*counted >= fraction * s.length)) continue;
    closed += s.section.closed ? 1 : 0;
    kept.push_back(s.section);
  }
  const bool keep_closed = 2 * closed >= kept.size();
  kept.erase(std::remove_if(kept.begin(), kept.end(), [&](const Section_points& s) { return s.closed != keep_closed; }),
             kept.end());
  return kept;
}

// The sections with at least the fraction `fraction` of their length on the part's own
// faces, each cut down to its stretches on them: near a junction, a plane across the axis
// also cuts the neighbouring part, and what it cuts there is not this part's; of them,
// those of the more common kind (closed or open), as `sections_with` keeps them.
inline std::vector<Section_points> own_stretches_of(const std::vector<Part_section>& sections, double fraction)
{
  std::vector<Part_section> cut_down;
  for (const Part_section& s : sections) {
    if (s.own_stretches.points.size() >= 3)
      cut_down.push_back({s.own_stretches, s.length, s.own_length, s.wall_length, {}});
  }
  return sections_with(cut_down, &Part_section::own_length, fraction);
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_PART_SECTIONS_H
