// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_PARALLEL_LOOP_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_PARALLEL_LOOP_H

// `process(i)` for every i in [0, count), on TBB's threads when the concurrency tag asks
// for it and TBB is there. Each call must write only to its own slot of the output, so
// that the result does not depend on the number of threads. With a progress, each item
// done is polled, so that the loop stops (by Run_cancelled) when the caller asks.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/Progress.h>

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <cstddef>
#include <type_traits>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// how many threads parallel_loop runs on, here and now
template <class ConcurrencyTag>
std::size_t concurrency()
{
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr (std::is_convertible<ConcurrencyTag, Parallel_tag>::value)
    return std::size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
#endif
  return 1;
}

template <class ConcurrencyTag, class Process>
void parallel_loop_without_progress(std::size_t count, const Process& process)
{
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr (std::is_convertible<ConcurrencyTag, Parallel_tag>::value) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count), [&](const tbb::blocked_range<std::size_t>& range) {
      for (std::size_t i = range.begin(); i != range.end(); ++i) process(i);
    });
    return;
  }
#endif
  for (std::size_t i = 0; i < count; ++i) process(i);
}

template <class ConcurrencyTag, class Process>
void parallel_loop(std::size_t count, const Process& process, Progress* progress = nullptr)
{
  if (progress == nullptr) return parallel_loop_without_progress<ConcurrencyTag>(count, process);
  Progress::Counter counter(*progress, count);
  parallel_loop_without_progress<ConcurrencyTag>(count, [&](std::size_t i) {
    process(i);
    counter.item_done();
  });
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_PARALLEL_LOOP_H
