#include "Default_decomposition.h"

// Both in one file: the stages' internal functions do not depend on the concurrency tag,
// so a file per tag compiled them twice (under the sanitizers, 205 s for each file).
template class CGAL::Generalized_cylinder_decomposition::Decomposition<
    Default_decomposition::Mesh, Default_decomposition::Kernel, Default_decomposition::Vertex_point_map,
    Default_decomposition::Measure, CGAL::Parallel_if_available_tag>;
#ifdef CGAL_LINKED_WITH_TBB  // without TBB, Parallel_if_available_tag is Sequential_tag
template class CGAL::Generalized_cylinder_decomposition::Decomposition<
    Default_decomposition::Mesh, Default_decomposition::Kernel, Default_decomposition::Vertex_point_map,
    Default_decomposition::Measure, CGAL::Sequential_tag>;
#endif
