// PREFIX.glb: the decomposition as glTF 2.0, written with tinygltf.

#include "Decomposition_files.h"

#include "Exit_codes.h"
#include "Part_colors.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace gcd_tool {

namespace {

using tinygltf::Value;

// Adds accessors, materials and nodes to one model whose single buffer grows with them.
class Gltf_builder
{
public:
  Gltf_builder()
  {
    model_.asset.version = "2.0";
    model_.asset.generator = "gcd (CGAL Generalized_cylinder_decomposition)";
    model_.buffers.emplace_back();
    model_.scenes.emplace_back();
    model_.defaultScene = 0;
  }

  int add_positions(const std::vector<float>& xyz)
  {
    std::vector<double> low(3, std::numeric_limits<double>::infinity());
    std::vector<double> high(3, -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < xyz.size(); ++i) {
      low[i % 3] = std::min(low[i % 3], double(xyz[i]));
      high[i % 3] = std::max(high[i % 3], double(xyz[i]));
    }
    tinygltf::Accessor accessor;
    accessor.bufferView = add_view(xyz.data(), xyz.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.count = xyz.size() / 3;
    accessor.type = TINYGLTF_TYPE_VEC3;
    accessor.minValues = low;
    accessor.maxValues = high;
    model_.accessors.push_back(accessor);
    return int(model_.accessors.size()) - 1;
  }

  int add_indices(const std::vector<std::uint32_t>& indices)
  {
    tinygltf::Accessor accessor;
    accessor.bufferView =
        add_view(indices.data(), indices.size() * sizeof(std::uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    accessor.count = indices.size();
    accessor.type = TINYGLTF_TYPE_SCALAR;
    model_.accessors.push_back(accessor);
    return int(model_.accessors.size()) - 1;
  }

  int add_material(const std::string& name, const std::array<unsigned char, 3>& srgb, double roughness)
  {
    tinygltf::Material material;
    material.name = name;
    material.pbrMetallicRoughness.baseColorFactor = {linear_channel(srgb[0]), linear_channel(srgb[1]),
                                                     linear_channel(srgb[2]), 1.};
    material.pbrMetallicRoughness.metallicFactor = 0.;
    material.pbrMetallicRoughness.roughnessFactor = roughness;
    material.doubleSided = true;  // open meshes show their inside
    model_.materials.push_back(material);
    return int(model_.materials.size()) - 1;
  }

  // a node named `name` with one primitive, and `kind` and `part` in its extras
  void add_node(const std::string& name, const std::string& kind, std::size_t part, tinygltf::Primitive primitive)
  {
    tinygltf::Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(std::move(primitive));
    model_.meshes.push_back(std::move(mesh));
    tinygltf::Node node;
    node.name = name;
    node.mesh = int(model_.meshes.size()) - 1;
    node.extras = Value(Value::Object{{"kind", Value(kind)}, {"part", Value(int(part))}});
    model_.nodes.push_back(std::move(node));
    model_.scenes[0].nodes.push_back(int(model_.nodes.size()) - 1);
  }

  const tinygltf::Model& model() const { return model_; }

private:
  int add_view(const void* bytes, std::size_t size, int target)
  {
    auto& data = model_.buffers[0].data;
    data.resize((data.size() + 3) / 4 * 4, 0);  // accessors of 4-byte components must be aligned
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = size;
    view.target = target;
    data.resize(data.size() + size);
    std::memcpy(data.data() + view.byteOffset, bytes, size);
    model_.bufferViews.push_back(view);
    return int(model_.bufferViews.size()) - 1;
  }

  tinygltf::Model model_;
};

void push_point(std::vector<float>& xyz, const Kernel::Point_3& p)
{
  xyz.push_back(float(p.x()));
  xyz.push_back(float(p.y()));
  xyz.push_back(float(p.z()));
}

tinygltf::Primitive primitive(int positions, int indices, int material, int mode)
{
  tinygltf::Primitive result;
  result.attributes["POSITION"] = positions;
  if (indices >= 0) result.indices = indices;
  result.material = material;
  result.mode = mode;
  return result;
}

// the triangles of each part, each with its own vertices
void add_part_surfaces(const Decomposed_mesh& result, Gltf_builder& gltf)
{
  const std::size_t parts = result.parts.size();
  std::vector<std::vector<Mesh::Face_index>> part_faces(parts);
  for (auto f : faces(result.mesh)) part_faces[result.face_part[f.idx()]].push_back(f);
  for (std::size_t part = 0; part < parts; ++part) {
    if (part_faces[part].empty()) continue;
    std::unordered_map<std::uint32_t, std::uint32_t> local;
    std::vector<float> xyz;
    std::vector<std::uint32_t> indices;
    for (auto f : part_faces[part])
      for (auto v : vertices_around_face(halfedge(f, result.mesh), result.mesh)) {
        const auto inserted = local.emplace(std::uint32_t(v.idx()), std::uint32_t(local.size()));
        if (inserted.second) push_point(xyz, result.mesh.point(v));
        indices.push_back(inserted.first->second);
      }
    const std::string name = "part " + std::to_string(part);
    const int material = gltf.add_material(name, part_color(part), 0.8);
    gltf.add_node(name, "part", part,
                  primitive(gltf.add_positions(xyz), gltf.add_indices(indices), material, TINYGLTF_MODE_TRIANGLES));
  }
}

// each part's axis as a line strip, its control profiles as line segments
void add_axes_and_profiles(const Decomposed_mesh& result, Gltf_builder& gltf)
{
  const int axis_material = gltf.add_material("axes", {20, 20, 20}, 1.);
  const int profile_material = gltf.add_material("control profiles", {250, 250, 250}, 1.);
  for (const Cylinder& part : result.parts) {
    if (part.axis.size() >= 2) {
      std::vector<float> xyz;
      for (const auto& p : part.axis) push_point(xyz, p);
      gltf.add_node("axis " + std::to_string(part.part), "axis", part.part,
                    primitive(gltf.add_positions(xyz), -1, axis_material, TINYGLTF_MODE_LINE_STRIP));
    }
    std::vector<float> xyz;
    std::vector<std::uint32_t> segments;
    for (const auto& section : part.control_sections) {
      const std::uint32_t first = std::uint32_t(xyz.size() / 3);
      const std::uint32_t n = std::uint32_t(section.points.size());
      for (const auto& p : section.points) push_point(xyz, p);
      const std::uint32_t ends = section.closed ? n : n - 1;
      for (std::uint32_t i = 0; n >= 2 && i < ends; ++i) {
        segments.push_back(first + i);
        segments.push_back(first + (i + 1) % n);
      }
    }
    if (segments.empty()) continue;
    gltf.add_node("profiles " + std::to_string(part.part), "profiles", part.part,
                  primitive(gltf.add_positions(xyz), gltf.add_indices(segments), profile_material,
                            TINYGLTF_MODE_LINE));
  }
}

}  // namespace

void write_gltf_binary(const Decomposed_mesh& result, const std::string& path)
{
  Gltf_builder gltf;
  add_part_surfaces(result, gltf);
  add_axes_and_profiles(result, gltf);
  std::ostringstream bytes;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&gltf.model(), bytes, false, true))
    throw Tool_error(exit_cannot_write, "cannot write " + path + " (tinygltf)");
  write_file_atomically(path, bytes.str());
}

}  // namespace gcd_tool
