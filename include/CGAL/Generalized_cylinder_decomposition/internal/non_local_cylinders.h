// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_NON_LOCAL_CYLINDERS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_NON_LOCAL_CYLINDERS_H

// Merging local generalized cylinders into non-local ones (paper section 4, "Over-complete
// shape cover"): A and B are merged while cyl(A + B) < cyl(A) + cyl(B), equation (5).
//
// Pairs worth trying are cylinders whose covers overlap or touch; the pair with the
// largest gain is merged first (lazily, see merge_cylinders). A merged cylinder takes
// the sections of both (see measured_cylinder.h), so a merge cuts new profiles only in
// the gap between them.

#include <CGAL/Generalized_cylinder_decomposition/internal/axis_sections.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/measured_cylinder.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// The cylinder of a local one: its sections, centred on their profiles, with the faces
// they cross, measured again as every merged cylinder will be.
template <class Measure, class LocalCylinder, class FaceIndexMap>
Measured_cylinder<typename Measure::Geom_traits, typename Measure::Evaluation>
measured_local_cylinder(const Measure& measure, const LocalCylinder& local, FaceIndexMap face_index,
                        double normalization_length)
{
  using Geom_traits = typename Measure::Geom_traits;
  Measured_cylinder<Geom_traits, typename Measure::Evaluation> cylinder;
  for (std::size_t i = 0; i < local.evaluation.sections.size(); ++i) {
    cylinder.sections.push_back(Dense_section<Geom_traits>{local.evaluation.sections[i], local.section_faces[i]});
    center_on_profile(cylinder.sections.back());
  }
  for (auto f : local.faces) cylinder.faces.push_back(get(face_index, f));
  std::sort(cylinder.faces.begin(), cylinder.faces.end());
  cylinder.evaluation = measure_sections(measure, cylinder.sections, normalization_length);
  return cylinder;
}

// A + B: the sections of both in order along the axis, the faces of both and of the
// profiles cut in the gaps, measured.
template <class Slicer, class Measure, class Cylinder>
Cylinder merged_cylinder(const Slicer& slicer, const Measure& measure, const Cylinder& a, const Cylinder& b,
                         double spacing, double normalization_length)
{
  Cylinder merged;
  merged.sections = merged_sections(slicer, a.sections, b.sections, spacing);
  merged.faces = sorted_union(a.faces, b.faces);
  std::vector<std::size_t> crossed;
  for (const auto& s : merged.sections) crossed.insert(crossed.end(), s.faces.begin(), s.faces.end());
  sort_unique(crossed);
  merged.faces = sorted_union(merged.faces, crossed);
  merged.evaluation = measure_sections(measure, merged.sections, normalization_length);
  return merged;
}

// The pairs (i < j) of cylinders whose covers share a face or an edge.
template <class Cylinder, class FaceNeighbours>
std::vector<std::pair<std::uint32_t, std::uint32_t>>
overlapping_or_touching_pairs(const std::vector<Cylinder>& cylinders,
                              const std::vector<std::vector<std::uint32_t>>& covering,
                              const FaceNeighbours& neighbours)
{
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  std::vector<std::uint32_t> stamp(cylinders.size(), std::uint32_t(-1));
  for (std::uint32_t c = 0; c < cylinders.size(); ++c) {
    const auto visit = [&](std::size_t f) {
      for (std::uint32_t d : covering[f])
        if (d > c && stamp[d] != c) {
          stamp[d] = c;
          pairs.emplace_back(c, d);
        }
    };
    for (std::size_t f : cylinders[c].faces) {
      visit(f);
      for (std::size_t g : neighbours[f]) visit(g);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

// Merges `cylinders` while some pair of neighbours gains, the largest gain first; returns
// the cylinders left, in the order of their creation, and counts the merges measured.
//
// Measuring every pair again after each merge would cost the number of neighbours times
// the length of the growing cylinder, at every merge. The queue is lazy instead: pairs
// are ordered by an estimate of their gain, and the pair at the top is measured and
// merged if it gains, so that each merge costs one measure of the merged cylinder. A
// merged cylinder inherits, for each neighbour, the best gain its two parts had with it
// (a pair that lost stays lost); a pair never measured is estimated at the smaller
// cylindricity of the two, which is what merging two cylinders of one part gains when
// the merged one is as simple as the larger.
template <class Slicer, class Measure, class Cylinder>
std::vector<Cylinder> merge_cylinders(const Slicer& slicer, const Measure& measure, std::vector<Cylinder> cylinders,
                                      const std::vector<std::vector<std::size_t>>& face_neighbours, double spacing,
                                      double normalization_length, std::size_t& measured)
{
  const auto covering = face_incidence(cylinders, face_neighbours.size());
  const auto pairs = overlapping_or_touching_pairs(cylinders, covering, face_neighbours);
  std::vector<std::vector<std::uint32_t>> adjacent(cylinders.size());
  for (const auto& [i, j] : pairs) {
    adjacent[i].push_back(j);
    adjacent[j].push_back(i);
  }
  std::vector<bool> alive(cylinders.size(), true);
  const auto key = [](std::uint32_t i, std::uint32_t j) {
    return i < j ? (std::uint64_t(i) << 32) | j : (std::uint64_t(j) << 32) | i;
  };
  std::unordered_map<std::uint64_t, double> known_gain;

  struct Trial { double gain; std::uint32_t a, b; };
  const auto before = [](const Trial& x, const Trial& y) {
    return std::make_tuple(x.gain, y.a, y.b) < std::make_tuple(y.gain, x.a, x.b);
  };
  std::priority_queue<Trial, std::vector<Trial>, decltype(before)> queue(before);
  const auto estimate = [&](std::uint32_t i, std::uint32_t j) {
    return std::min(cylinders[i].cylindricity(), cylinders[j].cylindricity());
  };
  for (const auto& [i, j] : pairs) {
    known_gain[key(i, j)] = estimate(i, j);
    queue.push(Trial{estimate(i, j), i, j});
  }

  while (!queue.empty()) {
    const Trial trial = queue.top();
    queue.pop();
    if (!alive[trial.a] || !alive[trial.b]) continue;
    Cylinder merged =
        merged_cylinder(slicer, measure, cylinders[trial.a], cylinders[trial.b], spacing, normalization_length);
    ++measured;
    const double gain = cylinders[trial.a].cylindricity() + cylinders[trial.b].cylindricity() - merged.cylindricity();
    known_gain[key(trial.a, trial.b)] = gain;
    if (!(gain > 0.)) continue;
    alive[trial.a] = alive[trial.b] = false;
    thin_sections(merged.sections, spacing);
    const std::uint32_t id = std::uint32_t(cylinders.size());
    cylinders.push_back(std::move(merged));
    alive.push_back(true);
    std::vector<std::uint32_t> neighbours;
    for (std::uint32_t n : adjacent[trial.a]) if (alive[n]) neighbours.push_back(n);
    for (std::uint32_t n : adjacent[trial.b]) if (alive[n]) neighbours.push_back(n);
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
    adjacent.push_back(neighbours);
    for (std::uint32_t n : neighbours) {
      adjacent[n].push_back(id);
      double inherited = -std::numeric_limits<double>::infinity();
      for (std::uint32_t parent : {trial.a, trial.b}) {
        const auto found = known_gain.find(key(parent, n));
        if (found != known_gain.end()) inherited = std::max(inherited, found->second);
      }
      if (!(inherited > 0.)) continue;
      const double guess = std::min(inherited, estimate(id, n));
      known_gain[key(id, n)] = guess;
      queue.push(Trial{guess, n, id});
    }
  }
  std::vector<Cylinder> left;
  for (std::size_t c = 0; c < cylinders.size(); ++c)
    if (alive[c]) left.push_back(std::move(cylinders[c]));
  return left;
}

// Each of `cylinders` replaced by the cheapest of `alternatives` that covers the same
// faces (each of the two overlaps the other on at least `same_cover` of its own area) and
// costs less. Two merge orders of the same local cylinders give the same cylinder
// described through different sections, and the measure tells the two descriptions
// apart by a few percent: the cover keeps the simpler.
template <class Cylinder>
void take_cheaper_of_same_cover(std::vector<Cylinder>& cylinders, const std::vector<Cylinder>& alternatives,
                                const std::vector<double>& area, double same_cover)
{
  const auto covering = face_incidence(alternatives, area.size());
  std::vector<double> alternative_area(alternatives.size());
  for (std::size_t a = 0; a < alternatives.size(); ++a) alternative_area[a] = faces_area(alternatives[a].faces, area);
  for (Cylinder& cylinder : cylinders) {
    const double own = faces_area(cylinder.faces, area);
    const Cylinder* cheapest = nullptr;
    for (const auto& [a, shared] : shared_areas(cylinder.faces, covering, area)) {
      const bool same = shared >= same_cover * own && shared >= same_cover * alternative_area[a];
      const double best = cheapest ? cheapest->cylindricity() : cylinder.cylindricity();
      if (same && alternatives[a].cylindricity() < best) cheapest = &alternatives[a];
    }
    if (cheapest) cylinder = *cheapest;
  }
}

// The distance between the axis points of the first and the last of `sections`.
template <class GeomTraits>
double end_to_end(const std::vector<Dense_section<GeomTraits>>& sections)
{
  return sections.empty() ? 0. : norm(sub(section_point(sections.back()), section_point(sections.front())));
}

// `cylinder` described afresh: sections cut orthogonal to the polyline of its axis
// points, from its first to its last, at `spacing`, kept where they lie on its cover,
// measured; the fresh description replaces the merged one when it is simpler and spans
// the cylinder as far (90% of its end-to-end length: a description that drops sections
// describes less of the cylinder, and costs less only for that). A merged cylinder keeps
// the cutting planes of the cylinders it came from, tilted a little against each other;
// the measure prices that tilt although the shape does not have it.
template <class Slicer, class Measure, class Cylinder>
void describe_afresh(const Slicer& slicer, const Measure& measure, Cylinder& cylinder, double spacing,
                     double normalization_length)
{
  using Geom_traits = typename Measure::Geom_traits;
  constexpr double minimum_span = 0.9;
  std::vector<Vec3> axis;
  for (const auto& s : cylinder.sections) axis.push_back(section_point(s));
  std::vector<Dense_section<Geom_traits>> sections;
  for (const Axis_sample& sample : resample_axis(axis, spacing, 3, 512, Axis_ends::on_the_ends)) {
    Dense_section<Geom_traits> section;
    if (cut_dense_section<Slicer, Geom_traits>(slicer, sample.point, sample.tangent, section))
      sections.push_back(std::move(section));
  }
  sections = sections_on(sections, [&](std::size_t f) {
    return std::binary_search(cylinder.faces.begin(), cylinder.faces.end(), f);
  });
  orient_along_axis(sections);
  auto evaluation = measure_sections(measure, sections, normalization_length);
  if (!(evaluation.is_valid && evaluation.cylindricity < cylinder.cylindricity())) return;
  if (end_to_end(sections) < minimum_span * end_to_end(cylinder.sections)) return;
  cylinder.sections = std::move(sections);
  cylinder.evaluation = std::move(evaluation);
}

// The faces across each edge of every face, by face index.
template <class TriangleMesh, class FaceIndexMap>
std::vector<std::vector<std::size_t>> face_neighbours(const TriangleMesh& tm, FaceIndexMap face_index)
{
  std::vector<std::vector<std::size_t>> neighbours(num_faces(tm));
  for (auto f : faces(tm))
    for (auto h : halfedges_around_face(halfedge(f, tm), tm)) {
      const auto g = face(opposite(h, tm), tm);
      if (g != boost::graph_traits<TriangleMesh>::null_face()) neighbours[get(face_index, f)].push_back(get(face_index, g));
    }
  return neighbours;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_NON_LOCAL_CYLINDERS_H
