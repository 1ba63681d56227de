// cgal_gcd.decompose() and what it returns: the labels, the parts, the statistics, and the
// mesh they belong to, which the applications (Application_bindings.cpp) take again.

#ifndef GCD_PYTHON_DECOMPOSITION_BINDING_H
#define GCD_PYTHON_DECOMPOSITION_BINDING_H

#include "Mesh_arrays.h"

#include <CGAL/Generalized_cylinder_decomposition/Generalized_cylinder.h>

#include <pybind11/pybind11.h>

#include <memory>
#include <vector>

namespace gcd_python {

using Cylinder = CGAL::Generalized_cylinder_decomposition::Generalized_cylinder<Mesh, Kernel>;
using Face_part_map = Mesh::Property_map<Mesh::Face_index, std::size_t>;

// cgal_gcd.Decomposition
struct Decomposition_result
{
  std::shared_ptr<Mesh> mesh;  // owns the property map `part`
  Face_part_map part;
  std::vector<Cylinder> parts;
  py::array labels;
  py::dict statistics;
};

void add_decomposition_binding(py::module_& module);

}  // namespace gcd_python

#endif  // GCD_PYTHON_DECOMPOSITION_BINDING_H
