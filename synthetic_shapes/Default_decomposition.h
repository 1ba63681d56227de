// The decomposition of a Surface_mesh with the default kernel, point map and measure,
// parallel and sequential, instantiated once in Default_decomposition.cpp for the tests,
// benchmarks and examples that include this header: each of them would otherwise compile
// the whole pipeline again, which took half of test_decomposition's compile time.

#ifndef GCD_DEFAULT_DECOMPOSITION_H
#define GCD_DEFAULT_DECOMPOSITION_H

#include <CGAL/Generalized_cylinder_decomposition/Cylindricity_measure.h>
#include <CGAL/Generalized_cylinder_decomposition/Decomposition.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/tags.h>

#include <boost/graph/properties.hpp>

namespace Default_decomposition {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
// the point map type that CGAL::generalized_cylinder_decomposition() uses by default
using Vertex_point_map = boost::property_map<Mesh, CGAL::vertex_point_t>::const_type;

using Measure = CGAL::Generalized_cylinder_decomposition::Cylindricity_measure<Kernel>;

// the type CGAL::generalized_cylinder_decomposition<ConcurrencyTag>() runs on a `Mesh`
// with the default named parameters
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag>
using Decomposition =
    CGAL::Generalized_cylinder_decomposition::Decomposition<Mesh, Kernel, Vertex_point_map, Measure, ConcurrencyTag>;

}  // namespace Default_decomposition

extern template class CGAL::Generalized_cylinder_decomposition::Decomposition<
    Default_decomposition::Mesh, Default_decomposition::Kernel, Default_decomposition::Vertex_point_map,
    Default_decomposition::Measure, CGAL::Parallel_if_available_tag>;
#ifdef CGAL_LINKED_WITH_TBB  // without TBB, Parallel_if_available_tag is Sequential_tag
extern template class CGAL::Generalized_cylinder_decomposition::Decomposition<
    Default_decomposition::Mesh, Default_decomposition::Kernel, Default_decomposition::Vertex_point_map,
    Default_decomposition::Measure, CGAL::Sequential_tag>;
#endif

#endif  // GCD_DEFAULT_DECOMPOSITION_H
