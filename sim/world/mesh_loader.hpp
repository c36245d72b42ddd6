#pragma once
// Triangle meshes from Wavefront OBJ and STL (binary or ASCII) files, checked: bad files
// are ScenarioErrors naming the file (and line where the parser gives one). A process
// reads each file once: a file loaded again, unchanged (its size and time of writing),
// comes from memory, so runs that share a world share its meshes.

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace protean::sim {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_m;
  std::vector<std::array<int, 3>> triangles;
};

/// Largest mesh accepted (triangles): a static obstacle needs no more.
inline constexpr std::size_t kMaxMeshTriangles = 1'000'000;

/// Loads `file`, scaled by `scale`. `key_path` names the scenario key in errors.
TriangleMesh load_obj_mesh(const std::filesystem::path& file, double scale, const std::string& key_path);

/// Loads an STL file, binary or ASCII, scaled by `scale` (vertices shared by triangles
/// are not merged).
TriangleMesh load_stl_mesh(const std::filesystem::path& file, double scale, const std::string& key_path);

/// OBJ or STL by the file's extension (either case); anything else (COLLADA .dae, ...)
/// is refused, saying which formats are read.
TriangleMesh load_mesh_file(const std::filesystem::path& file, double scale, const std::string& key_path);

}  // namespace protean::sim
