// Between numpy arrays and the Surface_mesh the pipeline runs on.
//
// What is copied: the points always (a Surface_mesh owns its points); the input arrays only
// when they are not already C-contiguous float64 (vertices) and int64 (faces), which
// pybind11's forcecast converts once; every output array is a numpy array that owns the
// std::vector it was moved from, so results are not copied again.

#ifndef GCD_PYTHON_MESH_ARRAYS_H
#define GCD_PYTHON_MESH_ARRAYS_H

#include "Default_decomposition.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace gcd_python {

namespace py = pybind11;

using Kernel = Default_decomposition::Kernel;
using Mesh = Default_decomposition::Mesh;
using Index = std::int64_t;

using Vertex_array = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Face_array = py::array_t<Index, py::array::c_style | py::array::forcecast>;

// the (n, 3) and (m, 3) arrays as a Surface_mesh whose vertex i is row i of `vertices` and
// face j row j of `faces`, built by CGAL's polygon_soup_to_polygon_mesh() as the file reader
// builds it; throws py::value_error naming the first row that is wrong
Mesh mesh_from_arrays(const py::array& vertices, const py::array& faces);

// the mesh's points as an (n, 3) float64 array and its triangles as an (m, 3) int64 array,
// in the order of its (garbage-free) indices
std::pair<py::array, py::array> arrays_from_mesh(const Mesh& mesh);

// a numpy array of `shape` that takes over `values` without copying them
template <class T>
py::array owning_array(std::vector<T>&& values, std::vector<py::ssize_t> shape)
{
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule release(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(std::move(shape), owned->data(), release);
}

// (k, 3) float64 of any range of CGAL points
template <class PointRange>
py::array point_array(const PointRange& points)
{
  std::vector<double> xyz;
  for (const auto& p : points)
    for (int c = 0; c < 3; ++c) xyz.push_back(CGAL::to_double(p[c]));
  const auto rows = py::ssize_t(xyz.size() / 3);
  return owning_array(std::move(xyz), {rows, 3});
}

// (k,) int64 of a range of indices or of CGAL descriptors
template <class Range>
py::array index_array(const Range& range)
{
  std::vector<Index> indices;
  for (const auto& i : range) indices.push_back(Index(std::size_t(i)));
  const auto rows = py::ssize_t(indices.size());
  return owning_array(std::move(indices), {rows});
}

}  // namespace gcd_python

#endif  // GCD_PYTHON_MESH_ARRAYS_H
