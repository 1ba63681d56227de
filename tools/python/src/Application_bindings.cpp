// cgal_gcd.read_mesh() and the paper's applications (section 6) of a decomposition: the
// curve skeleton, the skeleton+profile approximation and its errors.

#include "Application_bindings.h"

#include "Decomposition_binding.h"
#include "Default_mesh_reading.h"
#include "Run_control.h"

#include <CGAL/Generalized_cylinder_decomposition/Curve_skeleton.h>
#include <CGAL/Generalized_cylinder_decomposition/approximate_shape.h>
#include <CGAL/Generalized_cylinder_decomposition/extract_curve_skeleton.h>
#include <CGAL/Generalized_cylinder_decomposition/measure_approximation_errors.h>

#include <pybind11/stl.h>

#include <string>

namespace gcd_python {

namespace {

namespace GCD = CGAL::Generalized_cylinder_decomposition;

py::tuple read_mesh(const std::string& path)
{
  Mesh mesh;
  GCD::Mesh_repair_report report;
  if (!without_gil([&] { return GCD::read_and_repair_mesh(path, mesh, report); })) throw py::value_error(path + ": " + report.error);
  auto [vertices, faces] = arrays_from_mesh(mesh);
  return py::make_tuple(vertices, faces, report.changes());
}

py::dict curve_skeleton(const Decomposition_result& decomposition)
{
  using Skeleton = GCD::Curve_skeleton<Mesh, Kernel::Point_3>;
  const Skeleton skeleton = without_gil([&] {
    Skeleton extracted;
    CGAL::extract_curve_skeleton(*decomposition.mesh, decomposition.part, decomposition.parts, extracted);
    return extracted;
  });
  std::vector<Kernel::Point_3> points;
  py::list mesh_vertices;
  for (auto v : CGAL::make_range(vertices(skeleton))) {
    points.push_back(skeleton[v].point);
    mesh_vertices.append(index_array(skeleton[v].vertices));
  }
  std::vector<Index> ends;
  for (auto e : CGAL::make_range(edges(skeleton)))
    ends.insert(ends.end(), {Index(source(e, skeleton)), Index(target(e, skeleton))});
  const auto edge_count = py::ssize_t(ends.size() / 2);
  py::list branches;
  for (const auto& branch : GCD::skeleton_branches(skeleton)) branches.append(index_array(branch));
  py::dict result;
  result["points"] = point_array(points);
  result["edges"] = owning_array(std::move(ends), {edge_count, 2});
  result["branches"] = branches;
  result["mesh_vertices"] = mesh_vertices;
  return result;
}

py::dict approximate_shape(const Decomposition_result& decomposition, const py::object& profiles,
                           const py::object& control_points)
{
  Mesh approximation;
  GCD::Approximation_counts counts;
  {
    // the package's defaults stay its own: a budget is passed only when one is given
    const std::size_t profile_budget = profiles.is_none() ? 0 : profiles.cast<std::size_t>();
    const std::size_t point_budget = control_points.is_none() ? 0 : control_points.cast<std::size_t>();
    py::gil_scoped_release release;
    const auto& mesh = *decomposition.mesh;
    const auto& parts = decomposition.parts;
    if (profile_budget > 0 && point_budget > 0)
      counts = CGAL::approximate_shape(
          mesh, parts, approximation,
          CGAL::parameters::number_of_profiles(profile_budget).number_of_control_points(point_budget));
    else if (profile_budget > 0)
      counts = CGAL::approximate_shape(mesh, parts, approximation, CGAL::parameters::number_of_profiles(profile_budget));
    else if (point_budget > 0)
      counts = CGAL::approximate_shape(mesh, parts, approximation,
                                       CGAL::parameters::number_of_control_points(point_budget));
    else
      counts = CGAL::approximate_shape(mesh, parts, approximation);
  }
  auto [vertices, faces] = arrays_from_mesh(approximation);
  py::dict result;
  result["vertices"] = vertices;
  result["faces"] = faces;
  result["cylinders"] = counts.cylinders;
  result["profiles"] = counts.profiles;
  result["control_points"] = counts.control_points;
  result["requested_profiles"] = counts.requested_profiles;
  result["requested_control_points"] = counts.requested_control_points;
  result["parts_left_out"] = counts.parts_left_out;
  return result;
}

py::dict approximation_errors(const py::array& vertices, const py::array& faces,
                              const py::array& approximation_vertices, const py::array& approximation_faces,
                              std::size_t samples, unsigned int seed)
{
  const Mesh original = mesh_from_arrays(vertices, faces);
  const Mesh approximation = mesh_from_arrays(approximation_vertices, approximation_faces);
  const GCD::Approximation_errors errors =
      without_gil([&] { return CGAL::measure_approximation_errors(original, approximation, samples, seed); });
  py::dict result;
  result["hausdorff"] = errors.hausdorff;
  result["M12"] = errors.mean_original_to_approximation;
  result["M21"] = errors.mean_approximation_to_original;
  return result;
}

}  // namespace

void add_application_bindings(py::module_& module)
{
  module.def("_read_mesh", &read_mesh, py::arg("path"));
  module.def("_extract_curve_skeleton", &curve_skeleton, py::arg("decomposition"));
  module.def("_approximate_shape", &approximate_shape, py::arg("decomposition"), py::arg("number_of_profiles"),
             py::arg("number_of_control_points"));
  module.def("_measure_approximation_errors", &approximation_errors, py::arg("vertices"), py::arg("faces"),
             py::arg("approximation_vertices"), py::arg("approximation_faces"), py::arg("samples"),
             py::arg("seed"));
}

}  // namespace gcd_python
