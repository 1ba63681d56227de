#include "Default_mesh_reading.h"

template bool CGAL::Generalized_cylinder_decomposition::read_and_repair_mesh<Default_decomposition::Mesh>(
    std::istream&, std::size_t, const std::string&, Default_decomposition::Mesh&,
    CGAL::Generalized_cylinder_decomposition::Mesh_repair_report&);
template bool CGAL::Generalized_cylinder_decomposition::read_and_repair_mesh<Default_decomposition::Mesh>(
    const std::string&, Default_decomposition::Mesh&, CGAL::Generalized_cylinder_decomposition::Mesh_repair_report&);
