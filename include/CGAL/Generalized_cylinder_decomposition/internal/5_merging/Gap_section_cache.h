// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_GAP_SECTION_CACHE_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_GAP_SECTION_CACHE_H

// Paper section 4, "Over-complete shape cover": the sections a merge trial cuts in the
// gaps between the sections of its two halves, kept for the trials after it. A merged
// cylinder keeps the sections of its halves, so the trials of one merge order meet the
// same gaps again (a cylinder tried with a neighbour, merged with another, then tried
// with that neighbour again); cutting a section is most of what a trial costs.
//
// The sections of a gap depend only on its two ends (points and oriented tangents) and
// the spacing, so a gap found here is exactly what would be cut again. The two merge
// orders start from the same local cylinders, so they share one cache (they meet few of
// the same gaps once their first merges differ: 4% fewer instructions on PSB model 141,
// under 1% on 101), and may use it from two threads at once: a gap is looked up and kept
// under a lock and cut outside it. A gap both cut at once is kept once; both cuts are the
// same sections, so what is kept, and when, changes no result.

#include <CGAL/Generalized_cylinder_decomposition/internal/5_merging/merged_sections.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

template <class Slicer, class GeomTraits>
class Gap_section_cache
{
public:
  using Sections = std::vector<Dense_section<GeomTraits>>;

  // Keeps at most `maximum_points` profile points in all, for both orders, so that its
  // memory stays a small share of what the sections of the cylinders take; past that,
  // gaps are cut and not kept.
  Gap_section_cache(const Slicer& slicer, double spacing, std::size_t maximum_points = std::size_t(1) << 22)
    : slicer_(slicer), spacing_(spacing), maximum_points_(maximum_points)
  {
  }

  // the sections between `a` and `b`, of the wall of `a`, as gap_sections() cuts them:
  // either kept ones, which are never changed nor erased, or `scratch` (given empty) when
  // the gap has none or is not kept. Kept sections are given by reference, not copied: a
  // trial only reads them, and only a merge that is made copies them (see Merged_sections).
  const Sections& operator()(const Dense_section<GeomTraits>& a, const Dense_section<GeomTraits>& b,
                             Sections& scratch)
  {
    const Gap_ends ends = gap_ends(a, b);
    if (!(ends.length > 1.5 * spacing_)) return scratch;
    const Key key = key_of(ends, a.section.wall);
    if (const Sections* kept = find(key)) return *kept;
    scratch = sections_in_gap<Slicer, GeomTraits>(slicer_, ends, spacing_, a.section.wall);
    std::size_t points = 0;
    for (const auto& s : scratch) points += s.section.points.size();
    const std::lock_guard<std::mutex> lock(mutex_);
    if (points_kept_ + points > maximum_points_) return scratch;
    // a gap cut by two trials at once is kept once: both cuts are the same sections
    const auto [kept, added] = cut_.emplace(key, std::move(scratch));
    if (added) points_kept_ += points;
    return kept->second;
  }

  // how many gaps are kept
  std::size_t size() const
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    return cut_.size();
  }

private:
  using Key = std::array<double, 13>;

  struct Key_hash
  {
    std::size_t operator()(const Key& key) const
    {
      std::uint64_t hash = 1469598103934665603ull;  // FNV-1a over the coordinates' bits
      for (double x : key) {
        std::uint64_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        hash = (hash ^ bits) * 1099511628211ull;
      }
      return std::size_t(hash ^ (hash >> 32));
    }
  };

  // the kept sections of the gap `key`, if any; a reference into the map stays valid
  // while other gaps are added
  const Sections* find(const Key& key) const
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto found = cut_.find(key);
    return found == cut_.end() ? nullptr : &found->second;
  }

  static Key key_of(const Gap_ends& ends, std::size_t wall)
  {
    return {ends.p0[0], ends.p0[1], ends.p0[2], ends.t0[0], ends.t0[1], ends.t0[2],
            ends.p1[0], ends.p1[1], ends.p1[2], ends.t1[0], ends.t1[1], ends.t1[2], double(wall)};
  }

  const Slicer& slicer_;
  double spacing_;
  std::size_t maximum_points_;
  std::size_t points_kept_ = 0;
  std::unordered_map<Key, Sections, Key_hash> cut_;
  mutable std::mutex mutex_;
};

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_GAP_SECTION_CACHE_H
