// read_and_repair_mesh() on the default Surface_mesh, instantiated once in
// Default_mesh_reading.cpp for the programs of this repository that include this header
// (the examples get it from the build, see examples/.../CMakeLists.txt): CGAL's soup
// repair, orientation and triangulation took about half of each example's compile time.

#ifndef GCD_DEFAULT_MESH_READING_H
#define GCD_DEFAULT_MESH_READING_H

#include "Default_decomposition.h"

#include <CGAL/Generalized_cylinder_decomposition/IO/read_and_repair_mesh.h>

#include <cstddef>
#include <istream>
#include <string>

extern template bool CGAL::Generalized_cylinder_decomposition::read_and_repair_mesh<Default_decomposition::Mesh>(
    std::istream&, std::size_t, const std::string&, Default_decomposition::Mesh&,
    CGAL::Generalized_cylinder_decomposition::Mesh_repair_report&);
extern template bool CGAL::Generalized_cylinder_decomposition::read_and_repair_mesh<Default_decomposition::Mesh>(
    const std::string&, Default_decomposition::Mesh&, CGAL::Generalized_cylinder_decomposition::Mesh_repair_report&);

#endif  // GCD_DEFAULT_MESH_READING_H
