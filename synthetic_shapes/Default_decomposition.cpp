#include "Default_decomposition.h"

template class CGAL::Generalized_cylinder_decomposition::Decomposition<
    Default_decomposition::Mesh, Default_decomposition::Kernel, Default_decomposition::Vertex_point_map,
    CGAL::Generalized_cylinder_decomposition::Cylindricity_measure<Default_decomposition::Kernel>,
    CGAL::Parallel_if_available_tag>;
template class CGAL::Generalized_cylinder_decomposition::Decomposition<
    Default_decomposition::Mesh, Default_decomposition::Kernel, Default_decomposition::Vertex_point_map,
    CGAL::Generalized_cylinder_decomposition::Cylindricity_measure<Default_decomposition::Kernel>,
    CGAL::Sequential_tag>;
