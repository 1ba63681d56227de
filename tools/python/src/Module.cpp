// cgal_gcd._core: the package's pipeline for Python. The public functions, with their
// checks of Python arguments and their documentation, are in cgal_gcd/__init__.py.

#include "Application_bindings.h"
#include "Decomposition_binding.h"
#include "Run_control.h"

#include <CGAL/Generalized_cylinder_decomposition/Invalid_input.h>
#include <CGAL/Generalized_cylinder_decomposition/No_cover_found.h>

#include <pybind11/pybind11.h>

namespace py = pybind11;
namespace GCD = CGAL::Generalized_cylinder_decomposition;

PYBIND11_MODULE(_core, module)
{
  module.doc() = "CGAL's generalized cylinder decomposition (Zhou et al. 2015): the compiled part of cgal_gcd";
  py::register_exception<gcd_python::Cancelled>(module, "Cancelled");
  py::register_exception_translator([](std::exception_ptr raised) {
    try {
      if (raised) std::rethrow_exception(raised);
    } catch (const GCD::Invalid_input& error) {
      PyErr_SetString(PyExc_ValueError, error.what());
    } catch (const GCD::No_cover_found& error) {
      PyErr_SetString(PyExc_RuntimeError, error.what());
    }
  });
  gcd_python::add_decomposition_binding(module);
  gcd_python::add_application_bindings(module);
  gcd_python::add_metrics_binding(module);
}
