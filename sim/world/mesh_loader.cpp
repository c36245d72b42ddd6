#include "sim/world/mesh_loader.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <fstream>
#include <iterator>
#include <mutex>
#include <sstream>

#include <Eigen/Geometry>

#include "sim/text/scenario_error.hpp"

namespace protean::sim {

namespace {
[[noreturn]] void fail(const std::filesystem::path& file, const std::string& key_path, std::string expected,
                       std::string found) {
  throw sim::ScenarioError({file.string(), 0, 0}, key_path, std::move(expected), std::move(found));
}

std::string first_line(const std::string& text) {
  const auto end = text.find('\n');
  return end == std::string::npos ? text : text.substr(0, end);
}

/// Refuses a missing file, or one over 512 MiB, as a `format` mesh.
void check_mesh_file(const std::filesystem::path& file, const std::string& key_path, const std::string& format) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(file, ec);
  if (ec) fail(file, key_path, "a readable " + format + " file", "no such file");
  if (bytes > 512u * 1024u * 1024u) {
    fail(file, key_path, "an " + format + " file of at most 512 MiB", std::to_string(bytes) + " bytes");
  }
}
TriangleMesh read_obj_mesh(const std::filesystem::path& file, double scale, const std::string& key_path) {
  check_mesh_file(file, key_path, "OBJ");

  // tinyobjloader reads a coordinate it cannot parse ("nan", "1e999", "x") as 0 without a
  // word: check the vertex lines ourselves, with their line numbers.
  {
    std::ifstream in(file);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t')) continue;
      std::istringstream fields(line.substr(2));
      std::string token;
      for (int k = 0; k < 3 && fields >> token; ++k) {
        double value = 0.0;
        const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
        if (error != std::errc() || end != token.data() + token.size() || !std::isfinite(value)) {
          throw sim::ScenarioError({file.string(), number, 0}, key_path, "finite vertex coordinates",
                                   "'" + token + "'");
        }
      }
    }
  }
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
    if (!v.allFinite())
      fail(file, key_path, "finite vertex coordinates", "vertex " + std::to_string(i / 3 + 1) + " is not finite");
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
  // A mesh of zero-area triangles has no surface: nothing would collide with it or see it.
  const bool has_area = std::any_of(mesh.triangles.begin(), mesh.triangles.end(), [&](const std::array<int, 3>& t) {
    const Eigen::Vector3d& a = mesh.vertices_m[static_cast<std::size_t>(t[0])];
    return (mesh.vertices_m[static_cast<std::size_t>(t[1])] - a)
               .cross(mesh.vertices_m[static_cast<std::size_t>(t[2])] - a)
               .squaredNorm() > 1e-24;
  });
  if (!has_area) fail(file, key_path, "at least one triangle of non-zero area", "only degenerate triangles");
  return mesh;
}

void check_surface(const TriangleMesh& mesh, const std::filesystem::path& file, const std::string& key_path) {
  if (mesh.triangles.empty()) fail(file, key_path, "an STL file with facets", "none");
  if (mesh.triangles.size() > kMaxMeshTriangles) {
    fail(file, key_path, "at most " + std::to_string(kMaxMeshTriangles) + " triangles",
         std::to_string(mesh.triangles.size()));
  }
  for (const auto& v : mesh.vertices_m) {
    if (!v.allFinite()) fail(file, key_path, "finite vertex coordinates", "a vertex that is not finite");
  }
}

TriangleMesh read_binary_stl(const std::string& bytes, const std::filesystem::path& file, double scale,
                             const std::string& key_path) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  if (bytes.size() != 84 + 50 * static_cast<std::size_t>(count)) {
    fail(file, key_path, "a binary STL of 84 + 50 x " + std::to_string(count) + " bytes",
         std::to_string(bytes.size()) + " bytes");
  }
  TriangleMesh mesh;
  mesh.vertices_m.reserve(3 * static_cast<std::size_t>(count));
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* facet = bytes.data() + 84 + 50 * static_cast<std::size_t>(t);
    for (int corner = 0; corner < 3; ++corner) {
      float xyz[3];
      std::memcpy(xyz, facet + 12 + 12 * corner, 12);
      mesh.vertices_m.emplace_back(scale * xyz[0], scale * xyz[1], scale * xyz[2]);
    }
    const int first = static_cast<int>(3 * t);
    mesh.triangles.push_back({first, first + 1, first + 2});
  }
  return mesh;
}

TriangleMesh read_ascii_stl(const std::string& text, const std::filesystem::path& file, double scale,
                            const std::string& key_path) {
  TriangleMesh mesh;
  std::istringstream in(text);
  std::string line;
  int corners = 0;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream fields(line);
    std::string word;
    if (!(fields >> word) || word != "vertex") continue;
    Eigen::Vector3d v;
    std::string token;
    for (int k = 0; k < 3; ++k) {
      if (!(fields >> token)) {
        throw sim::ScenarioError({file.string(), number, 0}, key_path, "'vertex x y z'", "a short vertex line");
      }
      const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), v[k]);
      if (error != std::errc() || end != token.data() + token.size() || !std::isfinite(v[k])) {
        throw sim::ScenarioError({file.string(), number, 0}, key_path, "finite vertex coordinates", "'" + token + "'");
      }
    }
    mesh.vertices_m.push_back(scale * v);
    if (++corners % 3 == 0) {
      const int first = corners - 3;
      mesh.triangles.push_back({first, first + 1, first + 2});
    }
  }
  if (corners % 3 != 0) fail(file, key_path, "facets of three vertices", std::to_string(corners) + " vertices");
  return mesh;
}

TriangleMesh read_stl_mesh(const std::filesystem::path& file, double scale, const std::string& key_path) {
  check_mesh_file(file, key_path, "STL");
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 15) fail(file, key_path, "an STL file", std::to_string(bytes.size()) + " bytes");
  // A binary STL's 80-byte header may itself start with "solid": its size decides.
  std::uint32_t count = 0;
  if (bytes.size() >= 84) std::memcpy(&count, bytes.data() + 80, 4);
  const bool binary = bytes.size() >= 84 && bytes.size() == 84 + 50 * static_cast<std::size_t>(count);
  TriangleMesh mesh;
  if (binary || bytes.compare(0, 5, "solid") != 0) {
    mesh = read_binary_stl(bytes, file, scale, key_path);
  } else {
    mesh = read_ascii_stl(bytes, file, scale, key_path);
  }
  check_surface(mesh, file, key_path);
  return mesh;
}

/// The meshes this process has read, by file (as it is on disk now: its size and time of
/// writing) and scale: runs that share a world read each of its meshes once. Bad files
/// are not kept: they are refused again, with their message, each time.
template <typename Read>
TriangleMesh read_once(const std::filesystem::path& file, double scale, const std::string& key_path, Read read) {
  struct Entry {
    std::filesystem::path file;
    std::uintmax_t bytes;
    std::filesystem::file_time_type written;
    double scale;
    TriangleMesh mesh;
  };
  constexpr std::size_t kKept = 16;
  static std::mutex mutex;
  static std::deque<Entry> kept;
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(file, ec);
  const auto bytes = std::filesystem::file_size(file, ec);
  const auto written = ec ? std::filesystem::file_time_type{} : std::filesystem::last_write_time(file, ec);
  if (ec) return read(file, scale, key_path);  // it says what is wrong with the file
  {
    const std::lock_guard lock(mutex);
    for (const Entry& e : kept) {
      if (e.file == absolute && e.bytes == bytes && e.written == written && e.scale == scale) return e.mesh;
    }
  }
  TriangleMesh mesh = read(file, scale, key_path);
  const std::lock_guard lock(mutex);
  kept.push_back({absolute, bytes, written, scale, mesh});
  if (kept.size() > kKept) kept.pop_front();
  return mesh;
}

}  // namespace

TriangleMesh load_obj_mesh(const std::filesystem::path& file, double scale, const std::string& key_path) {
  return read_once(file, scale, key_path, read_obj_mesh);
}

TriangleMesh load_stl_mesh(const std::filesystem::path& file, double scale, const std::string& key_path) {
  return read_once(file, scale, key_path, read_stl_mesh);
}

TriangleMesh load_mesh_file(const std::filesystem::path& file, double scale, const std::string& key_path) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (extension == ".obj") return load_obj_mesh(file, scale, key_path);
  if (extension == ".stl") return load_stl_mesh(file, scale, key_path);
  fail(file, key_path, "a mesh file in OBJ or STL format (.obj, .stl)",
       "'" + file.extension().string() + "' (convert it, e.g. with meshlab or assimp, or use a primitive collision)");
}

}  // namespace protean::sim
