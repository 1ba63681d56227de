// The module's functions other than decompose(): reading, the applications, the metrics.

#ifndef GCD_PYTHON_APPLICATION_BINDINGS_H
#define GCD_PYTHON_APPLICATION_BINDINGS_H

#include <pybind11/pybind11.h>

namespace gcd_python {

// read_mesh, extract_curve_skeleton, approximate_shape, measure_approximation_errors
void add_application_bindings(pybind11::module_& module);

// segmentation_metrics: the Princeton Segmentation Benchmark's, as psb_benchmark computes them
void add_metrics_binding(pybind11::module_& module);

}  // namespace gcd_python

#endif  // GCD_PYTHON_APPLICATION_BINDINGS_H
