// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The metrics of the Princeton Segmentation Benchmark (Chen, Golovinskiy, Funkhouser
// 2009), as the README beside its data defines them, between two labelings of the same
// faces. Labels are any non-negative integers; they need not be consecutive.

#ifndef GCD_SEGMENTATION_METRICS_H
#define GCD_SEGMENTATION_METRICS_H

#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace Segmentation_metrics {

inline double pairs(double n) { return n * (n - 1.) / 2.; }

/// 1 - Rand index on face counts:
/// [sum_i C(a_i,2) + sum_j C(b_j,2) - 2 sum_ij C(n_ij,2)] / C(N,2); 0 for N < 2.
inline double rand_index_error(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b)
{
  const std::size_t n = a.size();
  if (n < 2) return 0.;
  std::map<std::size_t, double> count_a, count_b;
  std::map<std::pair<std::size_t, std::size_t>, double> joint;
  for (std::size_t f = 0; f < n; ++f) {
    count_a[a[f]] += 1.;
    count_b[b[f]] += 1.;
    joint[{a[f], b[f]}] += 1.;
  }
  double sum = 0.;
  for (const auto& [label, c] : count_a) sum += pairs(c);
  for (const auto& [label, c] : count_b) sum += pairs(c);
  for (const auto& [labels, c] : joint) sum -= 2. * pairs(c);
  return sum / pairs(double(n));
}

}  // namespace Segmentation_metrics

#endif  // GCD_SEGMENTATION_METRICS_H
