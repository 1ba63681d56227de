#include "Decomposition_binding.h"

#include "Run_control.h"

#include <CGAL/generalized_cylinder_decomposition.h>

#include <functional>
#include <iterator>
#include <string>

namespace gcd_python {

namespace {

namespace GCD = CGAL::Generalized_cylinder_decomposition;

struct Decomposition_parameters
{
  std::size_t samples;
  unsigned int seed;
  double tau, C, alpha, epsilon;
  bool overlapping, boundary_refinement, joint_pricing, joint_measurement, joint_parts, step_splitting,
      waist_splitting, inner_and_outer_walls;
};

py::dict statistics_dict(const GCD::Decomposition_statistics& s)
{
  py::dict d;
  d["samples"] = s.samples;
  d["local_cylinders"] = s.local_cylinders;
  d["merges_tried"] = s.merges_tried;
  d["non_local_cylinders"] = s.non_local_cylinders;
  d["building_blocks"] = s.building_blocks;
  d["joints"] = s.joints;
  d["chains"] = s.chains;
  d["candidate_cylinders"] = s.candidate_cylinders;
  d["parts"] = s.parts;
  d["objective"] = s.objective;
  d["proven_optimal"] = s.proven_optimal;
  d["explored_nodes"] = s.explored_nodes;
  d["sampling_seconds"] = s.sampling_seconds;
  d["local_cylinder_seconds"] = s.local_cylinder_seconds;
  d["merging_seconds"] = s.merging_seconds;
  d["building_block_seconds"] = s.building_block_seconds;
  d["candidate_seconds"] = s.candidate_seconds;
  d["cover_seconds"] = s.cover_seconds;
  d["boundary_seconds"] = s.boundary_seconds;
  d["total_seconds"] = s.total_seconds;
  return d;
}

// runs CGAL::generalized_cylinder_decomposition() on `result.mesh` without the GIL
GCD::Decomposition_statistics run(Decomposition_result& result, const Decomposition_parameters& p,
                                  Run_control& control)
{
  GCD::Decomposition_statistics statistics;
  const std::function<bool(double)> callback = [&control](double fraction) { return control(fraction); };
  py::gil_scoped_release release;
  const auto np = CGAL::parameters::cylindricity_threshold(p.tau)
                      .description_length(p.C)
                      .profile_weight(p.alpha)
                      .tolerance(p.epsilon)
                      .overlapping_cover(p.overlapping)
                      .boundary_refinement(p.boundary_refinement)
                      .joint_pricing(p.joint_pricing)
                      .joint_measurement(p.joint_measurement)
                      .joint_parts(p.joint_parts)
                      .step_splitting(p.step_splitting)
                      .waist_splitting(p.waist_splitting)
                      .inner_and_outer_walls(p.inner_and_outer_walls)
                      .number_of_samples(p.samples)
                      .random_seed(p.seed)
                      .generalized_cylinders(std::back_inserter(result.parts))
                      .statistics(&statistics)
                      .callback(callback);
  if (control.sequential())
    CGAL::generalized_cylinder_decomposition<CGAL::Sequential_tag>(*result.mesh, result.part, np);
  else
    CGAL::generalized_cylinder_decomposition<CGAL::Parallel_if_available_tag>(*result.mesh, result.part, np);
  return statistics;
}

Decomposition_result decompose(const py::array& vertices, const py::array& faces, std::size_t samples,
                               unsigned int seed, double tau, double C, double alpha, double epsilon,
                               bool overlapping, bool boundary_refinement, bool joint_pricing,
                               bool joint_measurement, bool joint_parts, bool step_splitting, bool waist_splitting,
                               bool inner_and_outer_walls, const py::object& threads, const py::object& progress)
{
  Run_control control(progress, threads);
  Decomposition_result result;
  result.mesh = std::make_shared<Mesh>(mesh_from_arrays(vertices, faces));
  result.part = result.mesh->add_property_map<Mesh::Face_index, std::size_t>("f:part", 0).first;
  const GCD::Decomposition_statistics statistics =
      run(result,
          {samples, seed, tau, C, alpha, epsilon, overlapping, boundary_refinement, joint_pricing, joint_measurement,
           joint_parts, step_splitting, waist_splitting, inner_and_outer_walls},
          control);
  control.raise_if_stopped();
  if (statistics.cancelled) throw Cancelled();
  std::vector<Index> labels(num_faces(*result.mesh));
  for (auto f : CGAL::faces(*result.mesh)) labels[f.idx()] = Index(result.part[f]);
  const auto rows = py::ssize_t(labels.size());
  result.labels = owning_array(std::move(labels), {rows});
  result.statistics = statistics_dict(statistics);
  return result;
}

py::list control_sections_of(const Cylinder& gc)
{
  py::list sections;
  for (const auto& s : gc.control_sections) {
    py::dict d;
    d["axis_point"] = point_array(std::vector<Kernel::Point_3>{s.axis_point}).attr("reshape")(3);
    d["axis_direction"] =
        point_array(std::vector<Kernel::Point_3>{CGAL::ORIGIN + s.axis_direction}).attr("reshape")(3);
    d["points"] = point_array(s.points);
    d["closed"] = s.closed;
    sections.append(d);
  }
  return sections;
}

py::list control_profiles_of(const Cylinder& gc)
{
  py::list profiles;
  for (const auto& profile : gc.control_profiles) {
    std::vector<double> uv;
    for (const auto& p : profile) uv.insert(uv.end(), {p[0], p[1]});
    const auto rows = py::ssize_t(profile.size());
    profiles.append(owning_array(std::move(uv), {rows, 2}));
  }
  return profiles;
}

// The parts of `parts` as Python objects that refer into them and keep `owner`, whose
// vector it is, alive: reading a part copies none of its arrays.
py::list references_into(const std::vector<Cylinder>& parts, const py::object& owner)
{
  py::list list;
  for (const Cylinder& gc : parts) list.append(py::cast(&gc, py::return_value_policy::reference_internal, owner));
  return list;
}

void add_part_class(py::module_& module)
{
  py::class_<Cylinder>(module, "Part",
                       "A part of a decomposition: a generalized cylinder, or a region that no cylinder "
                       "describes (is_measured False). Each array is made anew, by copy, when read.")
      .def_readonly("part", &Cylinder::part, "the part's id, its label in Decomposition.labels")
      .def_property_readonly(
          "faces", [](const Cylinder& gc) { return index_array(gc.faces); }, "the part's faces, as rows of faces")
      .def_property_readonly(
          "axis", [](const Cylinder& gc) { return point_array(gc.axis); }, "the axis, a (k, 3) polyline")
      .def_property_readonly(
          "axis_control_points", [](const Cylinder& gc) { return index_array(gc.axis_control_points); },
          "the indices in axis of the axis's control points")
      .def_property_readonly("control_sections", &control_sections_of,
                             "the cross-sections at the control points: dicts of axis_point, axis_direction, "
                             "points (q, 3) and closed")
      .def_property_readonly("control_profiles", &control_profiles_of,
                             "the control profiles rectified into their planes, (p, 2) arrays")
      .def_readonly("cylindricity", &Cylinder::cylindricity, "the measure's cylindricity; inf when not measured")
      .def_readonly("straightness", &Cylinder::straightness, "Es, the axis's description cost")
      .def_readonly("profile_variation", &Cylinder::profile_variation, "Ev, the profiles' variation")
      .def_readonly("Es", &Cylinder::straightness, "the paper's name of straightness")
      .def_readonly("Ev", &Cylinder::profile_variation, "the paper's name of profile_variation")
      .def_readonly("joint_cost", &Cylinder::joint_cost, "what the part pays for the joints it takes")
      .def_readonly("is_measured", &Cylinder::is_measured, "whether a cylinder describes the part")
      .def_readonly("chained_cylinders", &Cylinder::chained_cylinders,
                    "the cylinders chained through joints into this part")
      .def_property_readonly(
          "inner_walls",
          [](const py::object& self) { return references_into(self.cast<const Cylinder&>().inner_walls, self); },
          "for a hollow part, described along its outer wall, the parts describing the walls inside it")
      .def("__repr__", [](const Cylinder& gc) {
        return "<cgal_gcd.Part " + std::to_string(gc.part) + ": " + std::to_string(gc.faces.size()) +
               " faces, cylindricity " + std::to_string(gc.cylindricity) + ">";
      });
}

void add_decomposition_class(py::module_& module)
{
  py::class_<Decomposition_result>(module, "Decomposition", "What cgal_gcd.decompose() returns.")
      .def_readonly("labels", &Decomposition_result::labels, "the part of every face, an (m,) int64 array")
      .def_readonly("statistics", &Decomposition_result::statistics, "the counts and seconds of the run")
      .def_property_readonly(
          "parts",
          [](const py::object& self) { return references_into(self.cast<const Decomposition_result&>().parts, self); },
          "the parts, in label order")
      .def("__len__", [](const Decomposition_result& r) { return r.parts.size(); })
      .def("__repr__", [](const Decomposition_result& r) {
        return "<cgal_gcd.Decomposition: " + std::to_string(r.parts.size()) + " parts of " +
               std::to_string(num_faces(*r.mesh)) + " faces>";
      });
}

}  // namespace

void add_decomposition_binding(py::module_& module)
{
  add_part_class(module);
  add_decomposition_class(module);
  module.def("_decompose", &decompose, py::arg("vertices"), py::arg("faces"), py::arg("samples"), py::arg("seed"),
             py::arg("tau"), py::arg("C"), py::arg("alpha"), py::arg("epsilon"), py::arg("overlapping"),
             py::arg("boundary_refinement"), py::arg("joint_pricing"), py::arg("joint_measurement"),
             py::arg("joint_parts"), py::arg("step_splitting"),
             py::arg("waist_splitting"), py::arg("inner_and_outer_walls"), py::arg("threads"), py::arg("progress"));
}

}  // namespace gcd_python
