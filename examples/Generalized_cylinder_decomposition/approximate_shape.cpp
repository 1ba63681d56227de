// Decomposes a mesh into generalized cylinders, builds the skeleton+profile approximation
// of the decomposition under a budget (paper section 6 and Table 2) and prints how far it
// is from the mesh.
//
//   approximate_shape [INPUT] [OUTPUT.off] [PROFILES] [CONTROL_POINTS]
//
// INPUT is any mesh read_and_repair_mesh() reads (default: the bundled
// data/t_junction.off); OUTPUT (default "approximation.off") receives the approximation,
// a closed surface per part. PROFILES is #P, the profile curves over the whole shape
// (default: 10 per part), CONTROL_POINTS is #C, their control points (default: 10 per
// profile). Prints #G, #P and #C as built, then H, M12 and M21 in percent of the
// bounding-box diagonal.
//
// Exit code: 0 done; 1 the file cannot be read; 2 the library refuses the mesh or a
// budget is not a number; 3 the output cannot be written.

#include <CGAL/Generalized_cylinder_decomposition/IO/read_and_repair_mesh.h>
#include <CGAL/Generalized_cylinder_decomposition/approximate_shape.h>
#include <CGAL/Generalized_cylinder_decomposition/measure_approximation_errors.h>
#include <CGAL/generalized_cylinder_decomposition.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdio>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace GCD = CGAL::Generalized_cylinder_decomposition;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : std::string(GCD_DATA_DIR) + "/t_junction.off";
  const std::string output = argc > 2 ? argv[2] : "approximation.off";
  Mesh mesh;
  GCD::Mesh_repair_report repairs;
  if (!GCD::read_and_repair_mesh(input, mesh, repairs)) {
    std::cerr << input << ": " << repairs.error << "\n";
    return 1;
  }
  for (const std::string& change : repairs.changes()) std::printf("repaired: %s\n", change.c_str());

  auto part = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:part", 0).first;
  std::vector<GCD::Generalized_cylinder<Mesh, Kernel>> cylinders;
  Mesh approximation;
  GCD::Approximation_counts counts;
  try {
    CGAL::generalized_cylinder_decomposition(
        mesh, part, CGAL::parameters::generalized_cylinders(std::back_inserter(cylinders)));
    std::size_t described = 0;
    for (const auto& gc : cylinders) described += gc.is_measured ? 1 : 0;
    const std::size_t profiles = argc > 3 ? std::stoul(argv[3]) : 10 * described;
    const std::size_t control_points = argc > 4 ? std::stoul(argv[4]) : 10 * profiles;
    counts = CGAL::approximate_shape(mesh, cylinders, approximation,
                                     CGAL::parameters::number_of_profiles(profiles)
                                         .number_of_control_points(control_points));
  } catch (const GCD::Invalid_input& error) {
    std::cerr << input << ": " << error.what() << "\n";
    return 2;
  } catch (const std::logic_error& error) {  // std::stoul
    std::cerr << "PROFILES and CONTROL_POINTS must be numbers: " << error.what() << "\n";
    return 2;
  }
  if (!CGAL::IO::write_polygon_mesh(output, approximation, CGAL::parameters::stream_precision(17))) {
    std::cerr << "cannot write " << output << "\n";
    return 3;
  }
  std::printf("%s: #G %zu, #P %zu, #C %zu (asked %zu and %zu), %zu parts left out\n", input.c_str(),
              counts.cylinders, counts.profiles, counts.control_points, counts.requested_profiles,
              counts.requested_control_points, counts.parts_left_out);
  if (num_faces(approximation) > 0) {
    const GCD::Approximation_errors errors = CGAL::measure_approximation_errors(mesh, approximation);
    std::printf("H %.3f%%, M12 %.3f%%, M21 %.3f%% of the diagonal\n", errors.hausdorff,
                errors.mean_original_to_approximation, errors.mean_approximation_to_original);
  }
  std::printf("wrote %s\n", output.c_str());
  return 0;
}
