// The two hooks of the decomposition: a cylindricity measure and a cover solver of one's
// own. The measure here is the default one with the straightness weighted twice, which
// favours straight parts; the solver is the default exact cover asked for its three best
// covers, which it prints before returning them.
//
//   custom_measure_and_solver [INPUT]
//
// INPUT is an OFF, OBJ or PLY triangle mesh (default: the bundled data/t_junction.off).

#include <CGAL/generalized_cylinder_decomposition.h>
#include <CGAL/Generalized_cylinder_decomposition/IO/read_and_repair_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace GCD = CGAL::Generalized_cylinder_decomposition;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

// A model of CylindricityMeasure: 2 Es + Ev, from the default measure's two terms.
struct Straightness_first_measure
{
  using Geom_traits = Kernel;
  using Section = GCD::Cross_section<Kernel>;
  using Evaluation = GCD::Cylindricity_evaluation<Kernel>;

  template <class Slicer, class PointRange>
  Evaluation operator()(const Slicer& slicer, const PointRange& axis, double normalization_length) const
  {
    return reweighted(base(slicer, axis, normalization_length));
  }
  template <class SectionRange>
  Evaluation operator()(const SectionRange& sections, double normalization_length) const
  {
    return reweighted(base(sections, normalization_length));
  }

private:
  static Evaluation reweighted(Evaluation e)
  {
    if (e.is_valid) e.cylindricity = 2. * e.straightness + e.profile_variation;
    return e;
  }
  GCD::Cylindricity_measure<Kernel> base;
};

// A model of CoverSolver: the three cheapest exact covers, printed, then returned.
struct Printing_solver
{
  GCD::Set_cover_result operator()(std::size_t elements, const std::vector<std::vector<std::size_t>>& sets,
                                   const std::vector<double>& costs, const std::vector<double>& weights) const
  {
    GCD::Set_cover_result result = GCD::Exact_cover_solver(3)(elements, sets, costs, weights);
    std::printf("%zu elements, %zu candidates; the cheapest covers:\n", elements, sets.size());
    for (const GCD::Set_cover& cover : result.covers)
      std::printf("  %zu parts, cost %.4f\n", cover.sets.size(), cover.cost);
    return result;
  }
};

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : std::string(GCD_DATA_DIR) + "/t_junction.off";
  Mesh mesh;
  CGAL::Generalized_cylinder_decomposition::Mesh_repair_report repairs;
  if (!CGAL::Generalized_cylinder_decomposition::read_and_repair_mesh(input, mesh, repairs)) {
    std::cerr << input << ": " << repairs.error << "\n";
    return 1;
  }
  for (const std::string& change : repairs.changes()) std::cout << "repaired: " << change << "\n";
  auto part = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:part", 0).first;
  // tau applies to the custom measure's values: 2 Es + Ev is about Es + Ev + C
  const std::size_t parts = CGAL::generalized_cylinder_decomposition(
      mesh, part,
      CGAL::parameters::cylindricity_measure(Straightness_first_measure())
          .cover_solver(Printing_solver())
          .cylindricity_threshold(0.25));
  std::printf("%zu parts\n", parts);
  return 0;
}
