/*!
\ingroup PkgGeneralizedCylinderDecompositionConcepts
\cgalConcept

The last step of the decomposition: choosing, among the candidate cylinders, the
cheapest set that covers the shape. Elements are the building blocks and joints of the shape,
sets the candidates (the blocks each covers), costs their cylindricities. An exact
cover solver returns covers in which every element is in exactly one set; a solver for
the overlapping cover may return covers whose sets overlap.

\cgalHasModel `CGAL::Generalized_cylinder_decomposition::Exact_cover_solver`
\cgalHasModel `CGAL::Generalized_cylinder_decomposition::Greedy_set_cover_solver`
*/
class CoverSolver
{
public:
  /*!
  returns the covers found of the elements `0 .. number_of_elements - 1` by `sets` (each
  a list of elements) whose costs are `costs` (non-negative, finite), cheapest first.
  An empty list of covers means that there is none. `element_weights` gives the area of
  each element (the decomposition's elements are blocks and joints of faces), for a
  heuristic that weighs what a set newly covers; an exact solver may ignore it.
  */
  CGAL::Generalized_cylinder_decomposition::Set_cover_result
  operator()(std::size_t number_of_elements, const std::vector<std::vector<std::size_t>>& sets,
             const std::vector<double>& costs, const std::vector<double>& element_weights) const;
};
