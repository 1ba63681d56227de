// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The metrics of the Princeton Segmentation Benchmark (Chen, Golovinskiy, Funkhouser
// 2009), as the README beside its data defines them, between an evaluated segmentation
// and a reference one of the same faces. Labels are any non-negative integers; they need
// not be consecutive. Each function compares one pair; a model's figure is the mean over
// its reference segmentations, a data set's the mean over its models.

#ifndef GCD_SEGMENTATION_METRICS_H
#define GCD_SEGMENTATION_METRICS_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <stdexcept>
#include <utility>
#include <vector>

namespace Segmentation_metrics {

using Labels = std::vector<std::size_t>;

/// A triangle mesh by indices, as the benchmark's OFF files give it.
struct Indexed_mesh
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> faces;
};

namespace detail {

inline double pairs(double n) { return n * (n - 1.) / 2.; }

inline void check_sizes(const Labels& a, const Labels& b)
{
  if (a.size() != b.size()) throw std::invalid_argument("segmentations of different face counts");
}

// The weight of each segment of `a`, of `b`, and of each pair (segment of a, segment of b).
struct Overlaps
{
  std::map<std::size_t, double> a, b;
  std::map<std::pair<std::size_t, std::size_t>, double> joint;
};

inline Overlaps overlaps(const Labels& a, const Labels& b, const std::vector<double>& weight)
{
  Overlaps o;
  for (std::size_t f = 0; f < a.size(); ++f) {
    o.a[a[f]] += weight[f];
    o.b[b[f]] += weight[f];
    o.joint[{a[f], b[f]}] += weight[f];
  }
  return o;
}

inline std::vector<double> ones(std::size_t n) { return std::vector<double>(n, 1.); }

}  // namespace detail

/// 1 - Rand index on face counts:
/// [sum_i C(a_i,2) + sum_j C(b_j,2) - 2 sum_ij C(n_ij,2)] / C(N,2); 0 for N < 2.
inline double rand_index_error(const Labels& a, const Labels& b)
{
  detail::check_sizes(a, b);
  const std::size_t n = a.size();
  if (n < 2) return 0.;
  const detail::Overlaps o = detail::overlaps(a, b, detail::ones(n));
  double sum = 0.;
  for (const auto& [label, c] : o.a) sum += detail::pairs(c);
  for (const auto& [label, c] : o.b) sum += detail::pairs(c);
  for (const auto& [labels, c] : o.joint) sum -= 2. * detail::pairs(c);
  return sum / detail::pairs(double(n));
}

struct Hamming
{
  double missing_rate = 0.;      ///< Rm
  double false_alarm_rate = 0.;  ///< Rf
  double distance = 0.;          ///< (Rm + Rf) / 2
};

/// The area-weighted Hamming distance of `evaluated` to `reference`:
/// Rm = (A - sum_j max_i I_ij) / A, Rf = (A - sum_i max_j I_ij) / A, i over the evaluated
/// segments, j over the reference ones. All zero when the total area is zero.
inline Hamming hamming_distance(const Labels& evaluated, const Labels& reference, const std::vector<double>& area)
{
  detail::check_sizes(evaluated, reference);
  if (area.size() != evaluated.size()) throw std::invalid_argument("one area per face is needed");
  const detail::Overlaps o = detail::overlaps(evaluated, reference, area);
  double total = 0.;
  for (const auto& [label, a] : o.a) total += a;
  Hamming h;
  if (!(total > 0.)) return h;
  std::map<std::size_t, double> best_of_reference, best_of_evaluated;
  for (const auto& [labels, i] : o.joint) {
    best_of_reference[labels.second] = std::max(best_of_reference[labels.second], i);
    best_of_evaluated[labels.first] = std::max(best_of_evaluated[labels.first], i);
  }
  double matched_reference = 0., matched_evaluated = 0.;
  for (const auto& [label, i] : best_of_reference) matched_reference += i;
  for (const auto& [label, i] : best_of_evaluated) matched_evaluated += i;
  h.missing_rate = (total - matched_reference) / total;
  h.false_alarm_rate = (total - matched_evaluated) / total;
  h.distance = (h.missing_rate + h.false_alarm_rate) / 2.;
  return h;
}

struct Consistency
{
  double global = 0.;  ///< GCE
  double local = 0.;   ///< LCE
};

/// The global and local consistency errors: with E12(f) = 1 - n_ij / a_i and
/// E21(f) = 1 - n_ij / b_j for the segments i, j of face f, GCE = min(sum E12, sum E21) / N
/// and LCE = sum min(E12, E21) / N; both 0 when either segmentation has a single segment
/// or one segment per face.
inline Consistency consistency_errors(const Labels& a, const Labels& b)
{
  detail::check_sizes(a, b);
  const std::size_t n = a.size();
  Consistency c;
  const detail::Overlaps o = detail::overlaps(a, b, detail::ones(n));
  const auto degenerate = [n](const std::map<std::size_t, double>& segments) {
    return segments.size() <= 1 || segments.size() == n;
  };
  if (n == 0 || degenerate(o.a) || degenerate(o.b)) return c;
  double sum12 = 0., sum21 = 0., local = 0.;
  for (std::size_t f = 0; f < n; ++f) {
    const double shared = o.joint.at({a[f], b[f]});
    const double e12 = 1. - shared / o.a.at(a[f]);
    const double e21 = 1. - shared / o.b.at(b[f]);
    sum12 += e12;
    sum21 += e21;
    local += std::min(e12, e21);
  }
  c.global = std::min(sum12, sum21) / double(n);
  c.local = local / double(n);
  return c;
}

/// The vertices at the ends of edges between faces of different labels, sorted.
inline std::vector<std::size_t> cut_vertices(const Indexed_mesh& mesh, const Labels& labels)
{
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> first_face;
  std::vector<bool> on_cut(mesh.points.size(), false);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::size_t u = mesh.faces[f][k], v = mesh.faces[f][(k + 1) % 3];
      const auto edge = std::minmax(u, v);
      const auto found = first_face.emplace(edge, f);
      if (!found.second && labels[found.first->second] != labels[f]) on_cut[u] = on_cut[v] = true;
    }
  std::vector<std::size_t> cut;
  for (std::size_t v = 0; v < on_cut.size(); ++v)
    if (on_cut[v]) cut.push_back(v);
  return cut;
}

/// The area-weighted mean distance from face centroids to the area-weighted centroid.
inline double average_radius(const Indexed_mesh& mesh)
{
  std::vector<std::array<double, 3>> centroid(mesh.faces.size());
  std::vector<double> area(mesh.faces.size());
  std::array<double, 3> center{0., 0., 0.};
  double total = 0.;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& p = mesh.points[mesh.faces[f][0]];
    const auto& q = mesh.points[mesh.faces[f][1]];
    const auto& r = mesh.points[mesh.faces[f][2]];
    const std::array<double, 3> u{q[0] - p[0], q[1] - p[1], q[2] - p[2]}, v{r[0] - p[0], r[1] - p[1], r[2] - p[2]};
    const std::array<double, 3> n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    area[f] = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3; ++k) {
      centroid[f][k] = (p[k] + q[k] + r[k]) / 3.;
      center[k] += area[f] * centroid[f][k];
    }
    total += area[f];
  }
  if (!(total > 0.)) return 0.;
  for (double& c : center) c /= total;
  double sum = 0.;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const double dx = centroid[f][0] - center[0], dy = centroid[f][1] - center[1], dz = centroid[f][2] - center[2];
    sum += area[f] * std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return sum / total;
}

/// Shortest-path distances along mesh edges from every vertex to the nearest of `sources`.
inline std::vector<double> edge_distances(const Indexed_mesh& mesh, const std::vector<std::size_t>& sources)
{
  std::vector<std::vector<std::pair<std::size_t, double>>> adjacent(mesh.points.size());
  std::map<std::pair<std::size_t, std::size_t>, bool> seen;
  for (const auto& face : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const std::size_t u = face[k], v = face[(k + 1) % 3];
      if (!seen.emplace(std::minmax(u, v), true).second) continue;
      const auto& p = mesh.points[u];
      const auto& q = mesh.points[v];
      const double length = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                      (p[2] - q[2]) * (p[2] - q[2]));
      adjacent[u].emplace_back(v, length);
      adjacent[v].emplace_back(u, length);
    }
  std::vector<double> distance(mesh.points.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (std::size_t s : sources) {
    distance[s] = 0.;
    queue.emplace(0., s);
  }
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > distance[u]) continue;
    for (const auto& [v, length] : adjacent[u])
      if (d + length < distance[v]) {
        distance[v] = d + length;
        queue.emplace(distance[v], v);
      }
  }
  return distance;
}

struct Cut_discrepancy
{
  double mean_distance = 0.;  ///< the mean edge-path distance of a cut vertex to the other cut
  double value = 0.;          ///< mean_distance divided by the average radius
};

/// The cut discrepancy: the mean, over the cut vertices of both segmentations, of the
/// shortest-path distance along mesh edges to the other segmentation's cut, divided by
/// the average radius of the mesh. No value when either segmentation has no cut.
inline std::optional<Cut_discrepancy> cut_discrepancy(const Indexed_mesh& mesh, const Labels& a, const Labels& b)
{
  detail::check_sizes(a, b);
  if (a.size() != mesh.faces.size()) throw std::invalid_argument("one label per face is needed");
  const std::vector<std::size_t> cut_a = cut_vertices(mesh, a), cut_b = cut_vertices(mesh, b);
  if (cut_a.empty() || cut_b.empty()) return std::nullopt;
  const std::vector<double> to_b = edge_distances(mesh, cut_b), to_a = edge_distances(mesh, cut_a);
  double sum = 0.;
  for (std::size_t v : cut_a) sum += to_b[v];
  for (std::size_t v : cut_b) sum += to_a[v];
  Cut_discrepancy cd;
  cd.mean_distance = sum / double(cut_a.size() + cut_b.size());
  const double radius = average_radius(mesh);
  cd.value = radius > 0. ? cd.mean_distance / radius : std::numeric_limits<double>::infinity();
  return cd;
}

/// A model's scores: each metric's mean over the reference segmentations of its face count
/// (the cut discrepancy's over the pairs that give one; NaN when none does).
struct Scores
{
  double rand_index_error = 0., hamming = 0., missing = 0., false_alarm = 0., gce = 0., lce = 0., cut = 0.;
  std::size_t cut_pairs = 0, humans = 0;  ///< the pairs with a cut discrepancy; the references compared
};

/// The scores of `labels` against every segmentation of `humans` that has as many faces;
/// `area` is the area of each face.
inline Scores mean_scores(const Indexed_mesh& mesh, const std::vector<double>& area, const Labels& labels,
                          const std::vector<Labels>& humans)
{
  Scores s;
  for (const Labels& human : humans) {
    if (human.size() != labels.size()) continue;
    ++s.humans;
    s.rand_index_error += rand_index_error(labels, human);
    const Hamming h = hamming_distance(labels, human, area);
    s.hamming += h.distance;
    s.missing += h.missing_rate;
    s.false_alarm += h.false_alarm_rate;
    const Consistency c = consistency_errors(labels, human);
    s.gce += c.global;
    s.lce += c.local;
    if (const auto cd = cut_discrepancy(mesh, labels, human)) {
      s.cut += cd->value;
      ++s.cut_pairs;
    }
  }
  const double n = double(std::max<std::size_t>(s.humans, 1));
  for (double* v : {&s.rand_index_error, &s.hamming, &s.missing, &s.false_alarm, &s.gce, &s.lce}) *v /= n;
  s.cut = s.cut_pairs ? s.cut / double(s.cut_pairs) : std::nan("");
  return s;
}

}  // namespace Segmentation_metrics

#endif  // GCD_SEGMENTATION_METRICS_H
