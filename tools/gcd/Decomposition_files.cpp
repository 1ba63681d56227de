#include "Decomposition_files.h"

#include "Atomic_file.h"
#include "Exit_codes.h"
#include "Part_colors.h"

#include <CGAL/IO/Color.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace gcd_tool {

namespace {

using json = nlohmann::json;

// JSON has no infinity: a part the measure could not describe has none of its terms
json number_or_null(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

json point_json(const Kernel::Point_3& p) { return json::array({p.x(), p.y(), p.z()}); }

json vector_json(const Kernel::Vector_3& v) { return json::array({v.x(), v.y(), v.z()}); }

json control_profiles_json(const Cylinder& part)
{
  json profiles = json::array();
  for (std::size_t i = 0; i < part.control_sections.size(); ++i) {
    const auto& section = part.control_sections[i];
    json points = json::array();
    for (const auto& p : section.points) points.push_back(point_json(p));
    json rectified = json::array();
    if (i < part.control_profiles.size())
      for (const auto& q : part.control_profiles[i]) rectified.push_back(json::array({q[0], q[1]}));
    profiles.push_back({{"axis_point", point_json(section.axis_point)},
                        {"axis_direction", vector_json(section.axis_direction)},
                        {"closed", section.closed},
                        {"points", points},
                        {"rectified", rectified}});
  }
  return profiles;
}

json part_json(const Cylinder& part);

// a hollow part's inner walls, each as a part is written
json inner_walls_json(const Cylinder& part)
{
  json walls = json::array();
  for (const Cylinder& wall : part.inner_walls) walls.push_back(part_json(wall));
  return walls;
}

json part_json(const Cylinder& part)
{
  json axis = json::array();
  for (const auto& p : part.axis) axis.push_back(point_json(p));
  const auto color = part_color(part.part);
  return {{"id", part.part},
          {"faces", part.faces.size()},
          {"color", json::array({color[0], color[1], color[2]})},
          {"is_measured", part.is_measured},
          {"cylindricity", number_or_null(part.cylindricity)},
          {"straightness", number_or_null(part.straightness)},
          {"profile_variation", number_or_null(part.profile_variation)},
          {"joint_cost", number_or_null(part.joint_cost)},
          {"chained_cylinders", part.chained_cylinders},
          {"axis", axis},
          {"axis_control_points", part.axis_control_points},
          {"control_profiles", control_profiles_json(part)},
          {"inner_walls", inner_walls_json(part)}};
}

json statistics_json(const CGAL::Generalized_cylinder_decomposition::Decomposition_statistics& s)
{
  return {{"samples", s.samples},
          {"local_cylinders", s.local_cylinders},
          {"merges_tried", s.merges_tried},
          {"non_local_cylinders", s.non_local_cylinders},
          {"building_blocks", s.building_blocks},
          {"joints", s.joints},
          {"chains", s.chains},
          {"candidate_cylinders", s.candidate_cylinders},
          {"parts", s.parts},
          {"objective", number_or_null(s.objective)},
          {"proven_optimal", s.proven_optimal},
          {"explored_nodes", s.explored_nodes},
          {"seconds",
           {{"sampling", s.sampling_seconds},
            {"local_cylinders", s.local_cylinder_seconds},
            {"merging", s.merging_seconds},
            {"building_blocks", s.building_block_seconds},
            {"candidates", s.candidate_seconds},
            {"cover", s.cover_seconds},
            {"boundaries", s.boundary_seconds},
            {"total", s.total_seconds}}}};
}

json parameters_json(const Decomposition_options& options)
{
  return {{"samples", options.samples},
          {"seed", options.seed},
          {"tau", options.cylindricity_threshold},
          {"C", options.description_length},
          {"alpha", options.profile_weight},
          {"epsilon", options.tolerance},
          {"overlapping_cover", options.overlapping_cover},
          {"boundary_refinement", options.boundary_refinement},
          {"joint_pricing", options.joint_pricing},
          {"joint_measurement", options.joint_measurement},
          {"joint_parts", options.joint_parts},
          {"inner_and_outer_walls", options.inner_and_outer_walls},
          {"step_splitting", options.step_splitting},
          {"waist_splitting", options.waist_splitting},
          {"threads", options.threads}};
}

}  // namespace

void write_segmentation(const Decomposed_mesh& result, const std::string& path)
{
  std::string text;
  for (auto f : faces(result.mesh)) text += std::to_string(result.face_part[f.idx()]) + "\n";
  write_file_atomically(path, text);
}

void write_colored_ply(const Decomposed_mesh& result, const std::string& path)
{
  Mesh colored = result.mesh;
  auto color = colored.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
  for (auto f : faces(colored)) {
    const auto c = part_color(result.face_part[f.idx()]);
    color[f] = CGAL::IO::Color(c[0], c[1], c[2]);
  }
  const std::string temporary = temporary_file_name(path);
  if (!CGAL::IO::write_polygon_mesh(temporary, colored, CGAL::parameters::stream_precision(17))) {
    std::remove(temporary.c_str());
    throw Tool_error(exit_cannot_write, "cannot write " + path);
  }
  move_into_place(temporary, path);
}

json decomposition_json(const Decomposed_mesh& result, const Decomposition_options& options)
{
  json parts = json::array();
  for (const auto& part : result.parts) parts.push_back(part_json(part));
  return {{"format", "gcd-decomposition"},
          {"version", 1},
          {"input", result.input},
          {"vertices", num_vertices(result.mesh)},
          {"faces", num_faces(result.mesh)},
          {"repairs", result.repairs.changes()},
          {"parameters", parameters_json(options)},
          {"statistics", statistics_json(result.statistics)},
          {"parts", parts}};
}

json summary_json(const Decomposed_mesh& result)
{
  const auto& s = result.statistics;
  return {{"input", result.input},
          {"faces", num_faces(result.mesh)},
          {"parts", result.parts.size()},
          {"objective", number_or_null(s.objective)},
          {"proven_optimal", s.proven_optimal},
          {"seconds", s.total_seconds}};
}

}  // namespace gcd_tool
