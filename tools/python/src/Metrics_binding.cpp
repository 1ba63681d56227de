// cgal_gcd.segmentation_metrics(): benchmark/metrics/Segmentation_metrics.h, the code
// psb_benchmark scores with, so that a data-set run in Python reports the same figures.

#include "Application_bindings.h"
#include "Mesh_arrays.h"
#include "Run_control.h"

#include "metrics/Indexed_mesh_of.h"
#include "metrics/Segmentation_metrics.h"

#include <pybind11/numpy.h>

#include <cmath>
#include <string>

namespace gcd_python {

namespace {

namespace SM = Segmentation_metrics;

SM::Labels labels_of(const py::array& array, const std::string& name, std::size_t face_count)
{
  if (array.ndim() != 1 || std::string("iu").find(array.dtype().kind()) == std::string::npos)
    throw py::value_error(name + " must be a one-dimensional array of integers");
  if (std::size_t(array.shape(0)) != face_count)
    throw py::value_error(name + " has " + std::to_string(array.shape(0)) + " labels for " +
                          std::to_string(face_count) + " faces");
  const auto values = py::array_t<Index, py::array::c_style | py::array::forcecast>::ensure(array);
  const auto view = values.unchecked<1>();
  SM::Labels labels(std::size_t(view.shape(0)));
  for (py::ssize_t f = 0; f < view.shape(0); ++f) {
    if (view(f) < 0) throw py::value_error(name + " has a negative label");
    labels[std::size_t(f)] = std::size_t(view(f));
  }
  return labels;
}

py::dict segmentation_metrics(const py::array& vertices, const py::array& faces, const py::array& labels,
                              const py::list& humans)
{
  const Mesh mesh = mesh_from_arrays(vertices, faces);
  const SM::Indexed_mesh indexed = SM::indexed_mesh_of(mesh);
  const std::vector<double> area = SM::face_areas_of(mesh);
  const SM::Labels evaluated = labels_of(labels, "labels", indexed.faces.size());
  std::vector<SM::Labels> references;
  for (std::size_t i = 0; i < humans.size(); ++i)
    references.push_back(labels_of(humans[i].cast<py::array>(), "humans[" + std::to_string(i) + "]",
                                   indexed.faces.size()));
  const SM::Scores s = without_gil([&] { return SM::mean_scores(indexed, area, evaluated, references); });
  py::dict result;
  result["rand_index_error"] = s.rand_index_error;
  result["hamming"] = s.hamming;
  result["missing_rate"] = s.missing;
  result["false_alarm_rate"] = s.false_alarm;
  result["gce"] = s.gce;
  result["lce"] = s.lce;
  result["cut_discrepancy"] = s.cut;
  result["references"] = s.humans;
  return result;
}

}  // namespace

void add_metrics_binding(py::module_& module)
{
  module.def("_segmentation_metrics", &segmentation_metrics, py::arg("vertices"), py::arg("faces"),
             py::arg("labels"), py::arg("humans"));
}

}  // namespace gcd_python
