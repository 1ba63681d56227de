// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_LAZY_MERGING_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_LAZY_MERGING_H

// Paper section 4, "Over-complete shape cover": merging local generalized cylinders into
// non-local ones. A and B are merged while cyl(A + B) < cyl(A) + cyl(B), equation (5).
//
// Pairs worth trying are cylinders whose covers overlap or touch; the pair with the
// largest gain is merged first (lazily, see Lazy_merging). A merged cylinder takes the
// sections of both (see merged_sections.h), so a merge cuts new profiles only in the gap
// between them, and a gap met again is not cut again (see Gap_section_cache.h).

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/Progress.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/mesh_faces.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/parallel_loop.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/sorted_sets.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/5_merging/Gap_section_cache.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/5_merging/Measured_cylinder.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/5_merging/merged_sections.h>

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

// A + B: the sections of both in order along the axis, measured, and the faces of both
// and of the profiles cut in the gaps, which `gaps` gives (see Merged_sections). Two
// cylinders of different walls are not merged. A merge that costs at least `bound` is not
// made: it is left without its sections and faces, and may be left not valid as soon as
// the measure knows it.
template <class Gaps, class Measure, class Cylinder>
Cylinder merged_cylinder(Gaps& gaps, const Measure& measure, const Cylinder& a, const Cylinder& b,
                         double normalization_length, double bound = std::numeric_limits<double>::infinity())
{
  Cylinder merged;
  // the walls of a hollow part are two surfaces, described each by cylinders of its own
  if (wall_of(a) != wall_of(b)) return merged;
  // one workspace per thread, which the trials of the thread take in turn
  thread_local Merge_workspace<typename Measure::Geom_traits> workspace;
  const Merged_sections<typename Measure::Geom_traits> trial(a.sections, b.sections, gaps, workspace);
  merged.evaluation =
      kept_evaluation(measure_cross_sections(measure, trial.cross_sections(), normalization_length, bound));
  if (!(merged.cylindricity() < bound)) return merged;
  merged.sections = trial.materialized();
  merged.faces = sorted_union(a.faces, b.faces);
  // the faces that sections cross outside both covers: few, mostly those of the profiles
  // cut in the gaps, so they are searched for rather than all sorted together
  std::vector<std::size_t> crossed;
  for (const auto& s : merged.sections)
    for (std::size_t f : s.faces)
      if (!std::binary_search(merged.faces.begin(), merged.faces.end(), f)) crossed.push_back(f);
  sort_unique(crossed);
  merged.faces = sorted_union(merged.faces, crossed);
  return merged;
}

// The pairs (i < j) of cylinders whose covers share a face or an edge, in increasing
// order; polls `progress` (if any) after each cylinder, since wide covers that overlap
// make this long.
//
// The cylinders that cover a face are kept as a bit mask per face, or-ed over the faces
// of a cover and their neighbours: a few words per face, where walking each face's list
// of cylinders cost its length, the tens of covers that overlap there. The masks are made
// for a block of 512 cylinders at a time, so that they take at most 64 bytes per face.
template <class Cylinder, class FaceNeighbours>
std::vector<std::pair<std::uint32_t, std::uint32_t>>
overlapping_or_touching_pairs(const std::vector<Cylinder>& cylinders,
                              const std::vector<std::vector<std::uint32_t>>& covering,
                              const FaceNeighbours& neighbours, Progress* progress = nullptr)
{
  constexpr std::size_t block_words = 8;
  const std::size_t count = cylinders.size(), faces = covering.size();
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  std::vector<std::uint64_t> masks;
  std::vector<std::uint64_t> reached(block_words);
  // a face is looked at once per cylinder: the faces of a cover are mostly each other's
  // neighbours, and covers overlap widely
  std::vector<std::size_t> face_stamp(faces, std::size_t(-1));
  std::size_t stamp = 0;
  for (std::size_t first = 0; first < count; first += 64 * block_words) {
    const std::size_t last = std::min(count, first + 64 * block_words);
    const std::size_t words = (last - first + 63) / 64;
    masks.assign(faces * words, 0);
    for (std::size_t f = 0; f < faces; ++f)
      for (auto d = std::lower_bound(covering[f].begin(), covering[f].end(), first);
           d != covering[f].end() && *d < last; ++d)
        masks[f * words + (*d - first) / 64] |= std::uint64_t(1) << ((*d - first) % 64);
    // every cylinder before the block's last finds its pairs in the block
    for (std::size_t c = 0; c + 1 < last; ++c, ++stamp) {
      std::fill(reached.begin(), reached.begin() + words, 0);
      const auto visit = [&](std::size_t f) {
        if (face_stamp[f] == stamp) return;
        face_stamp[f] = stamp;
        for (std::size_t w = 0; w < words; ++w) reached[w] |= masks[f * words + w];
      };
      for (std::size_t f : cylinders[c].faces) {
        visit(f);
        for (std::size_t g : neighbours[f]) visit(g);
      }
      for (std::size_t w = 0; w < words; ++w)
        for (std::size_t bit = 0; reached[w] != 0 && bit < 64; ++bit) {
          const std::size_t d = first + 64 * w + bit;
          if ((reached[w] >> bit & 1) != 0 && d > c) pairs.emplace_back(std::uint32_t(c), std::uint32_t(d));
        }
      if (progress != nullptr) progress->poll(0.);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

// Merges `cylinders` while some pair of neighbours gains, the largest gain first.
//
// Measuring every pair again after each merge would cost the number of neighbours times
// the length of the growing cylinder, at every merge. The queue is lazy instead: pairs
// are ordered by an estimate of their gain, and the pair at the top is measured and
// merged if it gains, so that each merge costs one measure of the merged cylinder. A
// merged cylinder inherits, for each neighbour, the best gain its two parts had with it
// (a pair that lost stays lost); a pair never measured is estimated at the smaller
// cylindricity of the two, which is what merging two cylinders of one part gains when
// the merged one is as simple as the larger.
template <class ConcurrencyTag, class Slicer, class Measure, class Cylinder>
class Lazy_merging
{
public:
  using Gaps = Gap_section_cache<Slicer, typename Measure::Geom_traits>;

  // `covering` is the face_incidence of `local`; both are read, not copied, since the
  // other merge order reads them too
  Lazy_merging(Gaps& gaps, const Measure& measure, const std::vector<Cylinder>& local,
               const std::vector<std::vector<std::uint32_t>>& covering,
               const std::vector<std::vector<std::size_t>>& face_neighbours, double spacing,
               double normalization_length, Progress* progress = nullptr)
    : gaps_(gaps), measure_(measure), local_(local), spacing_(spacing), normalization_length_(normalization_length),
      alive_(local.size(), true), adjacent_(local.size()), queue_(before)
  {
    for (const auto& [i, j] : overlapping_or_touching_pairs(local_, covering, face_neighbours, progress)) {
      adjacent_[i].push_back(j);
      adjacent_[j].push_back(i);
      known_gain_[key(i, j)] = estimate(i, j);
      queue_.push(Trial{estimate(i, j), i, j});
    }
  }

  // the cylinders left, in the order of their creation; counts the merges measured, and
  // polls `progress` (if any) after each.
  //
  // The trials at the top of the queue are measured as many at a time as there are
  // threads, then taken in the queue's order as if they had been measured one by one: a
  // trial that a merge before it in the batch left with a merged-away cylinder is skipped,
  // as it would have been, and once a merge has pushed a trial that comes before the rest
  // of the batch, the rest goes back to the queue. A trial's measure depends on its two
  // cylinders alone, so the cylinders left are the same whatever the number of threads.
  // The measures thrown away so were 250 of 1,622 on PSB model 348 and 38 of 2,781 on
  // 141, with two threads.
  std::vector<Cylinder> run(std::size_t& measured, Progress* progress)
  {
    const std::size_t width = concurrency<ConcurrencyTag>();
    std::size_t measured_here = 0;
    std::vector<Trial> batch;
    std::vector<Cylinder> results;
    while (!queue_.empty()) {
      batch.clear();
      while (batch.size() < width && !queue_.empty()) {
        const Trial trial = queue_.top();
        queue_.pop();
        if (live(trial)) batch.push_back(trial);
      }
      results.assign(batch.size(), Cylinder());
      parallel_loop_without_progress<ConcurrencyTag>(batch.size(),
                                                     [&](std::size_t i) { results[i] = measured_merge(batch[i]); });
      for (std::size_t i = 0; i < batch.size(); ++i) {
        if (!queue_.empty() && before(batch[i], queue_.top())) {
          for (std::size_t j = i; j < batch.size(); ++j) queue_.push(batch[j]);
          break;
        }
        if (!live(batch[i])) continue;
        ++measured;
        take_merge(batch[i], std::move(results[i]));
        // the queue's length is a bound of the merges left, so the share only grows as it empties
        ++measured_here;
        if (progress != nullptr) progress->poll(double(measured_here) / double(measured_here + queue_.size()));
      }
    }
    std::vector<Cylinder> left;
    for (std::size_t c = 0; c < local_.size(); ++c)
      if (alive_[c]) left.push_back(local_[c]);
    for (std::size_t c = 0; c < merged_.size(); ++c)
      if (alive_[local_.size() + c]) left.push_back(std::move(merged_[c]));
    return left;
  }

private:
  struct Trial { double gain; std::uint32_t a, b; };

  static bool before(const Trial& x, const Trial& y)
  {
    return std::make_tuple(x.gain, y.a, y.b) < std::make_tuple(y.gain, x.a, x.b);
  }

  static std::uint64_t key(std::uint32_t i, std::uint32_t j)
  {
    return i < j ? (std::uint64_t(i) << 32) | j : (std::uint64_t(j) << 32) | i;
  }

  // the cylinder `id`: a local one, or one merged here (after the local ones)
  const Cylinder& cylinder(std::uint32_t id) const
  {
    return id < local_.size() ? local_[id] : merged_[id - local_.size()];
  }

  // nothing reads a merged-away cylinder again (trials with it are skipped, inherited
  // gains are in known_gain_): one merged here is dropped, since keeping every one of
  // them was what made the memory of a long merge grow with the profiles' resolution
  void release(std::uint32_t id)
  {
    alive_[id] = false;
    if (id >= local_.size()) merged_[id - local_.size()] = Cylinder();
  }

  // whether neither cylinder of `trial` was merged away
  bool live(const Trial& trial) const { return alive_[trial.a] && alive_[trial.b]; }

  // what the two cylinders of `trial` cost apart: the bound a merge must stay under
  double parts(const Trial& trial) const
  {
    return cylinder(trial.a).cylindricity() + cylinder(trial.b).cylindricity();
  }

  double estimate(std::uint32_t i, std::uint32_t j) const
  {
    return std::min(cylinder(i).cylindricity(), cylinder(j).cylindricity());
  }

  // the merged cylinder of `trial`; the merge gains if it costs less than its parts
  // together, so it is measured up to that
  Cylinder measured_merge(const Trial& trial) const
  {
    return merged_cylinder(gaps_, measure_, cylinder(trial.a), cylinder(trial.b), normalization_length_, parts(trial));
  }

  // records the gain of `trial`, and merges its cylinders into `merged` if it gains
  void take_merge(const Trial& trial, Cylinder merged)
  {
    // a merge stopped at the bound has a gain of minus infinity instead of the loss it
    // has: a lost pair's gain only matters by its sign (see inherit)
    const double gain = parts(trial) - merged.cylindricity();
    known_gain_[key(trial.a, trial.b)] = gain;
    if (!(gain > 0.)) return;
    release(trial.a);
    release(trial.b);
    thin_sections(merged.sections, spacing_);
    const std::uint32_t id = std::uint32_t(local_.size() + merged_.size());
    merged_.push_back(std::move(merged));
    alive_.push_back(true);
    std::vector<std::uint32_t> neighbours;
    for (std::uint32_t n : adjacent_[trial.a]) if (alive_[n]) neighbours.push_back(n);
    for (std::uint32_t n : adjacent_[trial.b]) if (alive_[n]) neighbours.push_back(n);
    sort_unique(neighbours);
    adjacent_.push_back(neighbours);
    for (std::uint32_t n : neighbours) inherit(id, n, trial);
  }

  // the trial of the merged cylinder `id` with its neighbour `n`, from its parents' gains
  void inherit(std::uint32_t id, std::uint32_t n, const Trial& parents)
  {
    adjacent_[n].push_back(id);
    double inherited = -std::numeric_limits<double>::infinity();
    for (std::uint32_t parent : {parents.a, parents.b}) {
      const auto found = known_gain_.find(key(parent, n));
      if (found != known_gain_.end()) inherited = std::max(inherited, found->second);
    }
    if (!(inherited > 0.)) return;
    const double guess = std::min(inherited, estimate(id, n));
    known_gain_[key(id, n)] = guess;
    queue_.push(Trial{guess, n, id});
  }

  Gaps& gaps_;
  const Measure& measure_;
  const std::vector<Cylinder>& local_;
  std::vector<Cylinder> merged_;
  double spacing_;
  double normalization_length_;
  std::vector<bool> alive_;
  std::vector<std::vector<std::uint32_t>> adjacent_;
  std::unordered_map<std::uint64_t, double> known_gain_;
  std::priority_queue<Trial, std::vector<Trial>, bool (*)(const Trial&, const Trial&)> queue_;
};

// The gaps' sections are cut by, and kept in, `gaps`, which may be shared with the
// other merge order; `covering` is face_incidence(local).
template <class ConcurrencyTag, class Slicer, class Measure, class Cylinder>
std::vector<Cylinder> merge_cylinders(Gap_section_cache<Slicer, typename Measure::Geom_traits>& gaps,
                                      const Measure& measure, const std::vector<Cylinder>& local,
                                      const std::vector<std::vector<std::uint32_t>>& covering,
                                      const std::vector<std::vector<std::size_t>>& face_neighbours, double spacing,
                                      double normalization_length, std::size_t& measured,
                                      Progress* progress = nullptr)
{
  return Lazy_merging<ConcurrencyTag, Slicer, Measure, Cylinder>(gaps, measure, local, covering, face_neighbours,
                                                                 spacing, normalization_length, progress)
      .run(measured, progress);
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_5_MERGING_LAZY_MERGING_H
