// The files `gcd decompose` writes for a decomposition, beside each other under one prefix:
// PREFIX.seg, PREFIX.ply, PREFIX.json and PREFIX.glb.

#ifndef GCD_TOOL_DECOMPOSITION_FILES_H
#define GCD_TOOL_DECOMPOSITION_FILES_H

#include "Atomic_file.h"
#include "Decomposition_run.h"

#include <nlohmann/json.hpp>

#include <string>

namespace gcd_tool {

// the part of every face on its own line, in the order of faces(mesh) (the Princeton
// Segmentation Benchmark's format)
void write_segmentation(const Decomposed_mesh& result, const std::string& path);

// the mesh with each face coloured by its part
void write_colored_ply(const Decomposed_mesh& result, const std::string& path);

// the run as tools/gcd/decomposition.schema.json describes it
nlohmann::json decomposition_json(const Decomposed_mesh& result, const Decomposition_options& options);

// a short summary of the run: what --json prints and `gcd batch`'s manifest takes
nlohmann::json summary_json(const Decomposed_mesh& result);

// a glTF 2.0 binary file: each part a coloured triangle primitive in a node "part N", its
// axis a line strip in "axis N" and its control profiles lines in "profiles N"
void write_gltf_binary(const Decomposed_mesh& result, const std::string& path);

}  // namespace gcd_tool

#endif  // GCD_TOOL_DECOMPOSITION_FILES_H
