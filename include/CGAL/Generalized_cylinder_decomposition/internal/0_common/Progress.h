// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_PROGRESS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_PROGRESS_H

// The caller's progress callback, polled from inside the long loops of the stages so that
// a run can be stopped within a fraction of a second, whatever stage it is in.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <thread>
#include <utility>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// Thrown by `Progress::poll()` once the callback has asked to stop; caught where the
// stage began, never seen by a caller.
struct Run_cancelled
{
};

// A stage covers the fractions [from, to] of the run; its loops poll with the share of
// the stage done. The callback is called only on the thread that began the stage (a
// caller's callback need not be thread-safe), at most every `interval` seconds, with
// fractions that never go back; the other threads only see that the run was stopped.
class Progress
{
public:
  using Callback = std::function<bool(double)>;

  explicit Progress(Callback callback = Callback(), double interval = 0.1)
    : callback_(std::move(callback)), interval_(interval)
  {
  }

  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

  void begin_stage(double from, double to)
  {
    owner_ = std::this_thread::get_id();
    from_ = std::max(from, reported_);
    to_ = std::max(to, from_);
    last_call_ = std::chrono::steady_clock::now();
  }

  // `done` in [0, 1] is the share of the stage done; throws Run_cancelled when stopped
  void poll(double done)
  {
    if (cancelled()) throw Run_cancelled();
    if (!callback_ || std::this_thread::get_id() != owner_) return;
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_call_).count() < interval_) return;
    last_call_ = now;
    call(from_ + std::clamp(done, 0., 1.) * (to_ - from_));
    if (cancelled()) throw Run_cancelled();
  }

  // calls the callback with the end of the stage; false when the run is stopped
  bool end_stage()
  {
    if (callback_ && !cancelled()) call(to_);
    return !cancelled();
  }

  // the last call, once the output is written: with 1, and what it returns is ignored
  void finish()
  {
    if (callback_ && !cancelled()) callback_(1.);
  }

  // the number of items of a loop done, for `poll()` from several threads
  class Counter
  {
  public:
    Counter(Progress& progress, std::size_t count) : progress_(progress), count_(count) {}
    void item_done()
    {
      const std::size_t done = done_.fetch_add(1, std::memory_order_relaxed) + 1;
      progress_.poll(count_ == 0 ? 1. : double(done) / double(count_));
    }

  private:
    Progress& progress_;
    std::size_t count_;
    std::atomic<std::size_t> done_{0};
  };

private:
  void call(double fraction)
  {
    reported_ = std::max(reported_, fraction);
    if (!callback_(reported_)) cancelled_.store(true, std::memory_order_relaxed);
  }

  Callback callback_;
  double interval_;
  std::atomic<bool> cancelled_{false};
  std::thread::id owner_ = std::this_thread::get_id();
  double from_ = 0., to_ = 1., reported_ = 0.;
  std::chrono::steady_clock::time_point last_call_ = std::chrono::steady_clock::now();
};

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_PROGRESS_H
