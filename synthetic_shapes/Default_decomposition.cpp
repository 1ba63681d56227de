#include "Default_decomposition.h"

template class CGAL::Generalized_cylinder_decomposition::Decomposition<
    Default_decomposition::Mesh, Default_decomposition::Kernel, Default_decomposition::Vertex_point_map,
    Default_decomposition::Measure, CGAL::Parallel_if_available_tag>;
