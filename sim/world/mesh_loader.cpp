#include "sim/world/mesh_loader.hpp"

#include <tiny_obj_loader.h>

#include <cmath>

#include "sim/scenario/scenario_error.hpp"

namespace protean::sim {

namespace {
[[noreturn]] void fail(const std::filesystem::path& file, const std::string& key_path, std::string expected,
                       std::string found) {
  throw scenario::ScenarioError({file.string(), 0, 0}, key_path, std::move(expected), std::move(found));
}

std::string first_line(const std::string& text) {
  const auto end = text.find('\n');
  return end == std::string::npos ? text : text.substr(0, end);
}
}  // namespace

TriangleMesh load_obj_mesh(const std::filesystem::path& file, double scale, const std::string& key_path) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(file, ec);
  if (ec) fail(file, key_path, "a readable OBJ file", "no such file");
  if (bytes > 512u * 1024u * 1024u) fail(file, key_path, "an OBJ file of at most 512 MiB", std::to_string(bytes) + " bytes");

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = file.parent_path().string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(file.string(), config)) {
    fail(file, key_path, "a valid OBJ file", "a parse error (" + first_line(reader.Error()) + ")");
  }
  const auto& attrib = reader.GetAttrib();
  TriangleMesh mesh;
  if (attrib.vertices.size() % 3 != 0 || attrib.vertices.empty()) {
    fail(file, key_path, "an OBJ file with vertices ('v x y z' lines)", "none");
  }
  mesh.vertices_m.reserve(attrib.vertices.size() / 3);
  for (std::size_t i = 0; i + 2 < attrib.vertices.size(); i += 3) {
    const Eigen::Vector3d v(attrib.vertices[i], attrib.vertices[i + 1], attrib.vertices[i + 2]);
    if (!v.allFinite()) fail(file, key_path, "finite vertex coordinates", "vertex " + std::to_string(i / 3 + 1) + " is not finite");
    mesh.vertices_m.push_back(v * scale);
  }
  const int vertex_count = static_cast<int>(mesh.vertices_m.size());
  for (const auto& shape : reader.GetShapes()) {
    const auto& indices = shape.mesh.indices;
    if (indices.size() / 3 + mesh.triangles.size() > kMaxMeshTriangles) {
      fail(file, key_path, "at most " + std::to_string(kMaxMeshTriangles) + " triangles", "more");
    }
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
      std::array<int, 3> tri{indices[i].vertex_index, indices[i + 1].vertex_index, indices[i + 2].vertex_index};
      for (const int index : tri) {
        if (index < 0 || index >= vertex_count) {
          fail(file, key_path, "faces that index existing vertices (1 to " + std::to_string(vertex_count) + ")",
               "index " + std::to_string(index + 1) + " in shape '" + shape.name + "'");
        }
      }
      mesh.triangles.push_back(tri);
    }
  }
  if (mesh.triangles.empty()) fail(file, key_path, "an OBJ file with faces ('f a b c' lines)", "none");
  return mesh;
}

}  // namespace protean::sim
