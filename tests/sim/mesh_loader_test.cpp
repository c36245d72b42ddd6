#include "sim/world/mesh_loader.hpp"

#include <cstdint>
#include <fstream>

#include <catch2/catch.hpp>

#include "sim/scenario/scenario_loader.hpp"
#include "sim/text/scenario_error.hpp"
#include "tests/support/run_process.hpp"

using namespace protean;

namespace {
std::string write(const test::TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.path() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    sim::load_obj_mesh(path, 1.0, "obstacles[0].file");
  } catch (const sim::ScenarioError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("an OBJ mesh loads scaled", "[sim][mesh]") {
  const auto mesh = sim::load_obj_mesh(sim::scenario::worlds_dir() / "meshes" / "unit_cube.obj", 0.5, "k");
  CHECK(mesh.vertices_m.size() == 8);
  CHECK(mesh.triangles.size() == 12);
  CHECK(mesh.vertices_m[6] == Eigen::Vector3d(0.5, 0.5, 0.5));
}

TEST_CASE("malformed OBJ files are refused with the file and the problem", "[sim][mesh]") {
  test::TempDir dir;
  CHECK_THAT(error_of(write(dir, "empty.obj", "# nothing\n")),
             Catch::Contains("empty.obj: obstacles[0].file: expected"));
  CHECK_THAT(error_of(write(dir, "faceless.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")), Catch::Contains("faces"));
  CHECK_THAT(error_of(write(dir, "range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")), Catch::Contains("expected"));
  CHECK_THAT(error_of(dir.path() + "/missing.obj"), Catch::Contains("no such file"));
}

namespace {
std::string mesh_error(const std::string& path) {
  try {
    sim::load_mesh_file(path, 1.0, "robot.urdf");
  } catch (const sim::ScenarioError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("STL meshes load, binary and ASCII, other formats are refused by name", "[sim][mesh]") {
  test::TempDir dir;
  // One triangle, binary: an 80-byte header that itself starts with "solid", the count, one facet.
  std::string binary(80, ' ');
  binary.replace(0, 5, "solid");
  const std::uint32_t count = 1;
  binary.append(reinterpret_cast<const char*>(&count), 4);
  const float facet[12] = {0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 2, 0};
  binary.append(reinterpret_cast<const char*>(facet), sizeof facet);
  binary.append(2, '\0');
  const auto b = sim::load_mesh_file(write(dir, "tri.STL", binary), 0.5, "k");
  REQUIRE(b.triangles.size() == 1);
  CHECK(b.vertices_m[1] == Eigen::Vector3d(1, 0, 0));
  const auto a = sim::load_mesh_file(write(dir, "tri.stl",
                                           "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 2 0 "
                                           "0\nvertex 0 2 0\nendloop\nendfacet\nendsolid t\n"),
                                     1.0, "k");
  REQUIRE(a.triangles.size() == 1);
  CHECK(a.vertices_m[2] == Eigen::Vector3d(0, 2, 0));
  CHECK_THAT(mesh_error(write(dir, "short.stl", "solid t\nfacet\nouter loop\nvertex 0 0 0\nvertex 1 0\n")),
             Catch::Contains("short.stl:5"));
  std::string cut = binary.substr(0, 120);
  cut.replace(0, 5, "     ");  // not "solid": binary, but 14 bytes short of its facet
  CHECK_THAT(mesh_error(write(dir, "cut.stl", cut)), Catch::Contains("binary STL"));
  CHECK_THAT(mesh_error(write(dir, "base.dae", "<COLLADA/>")), Catch::Contains("OBJ or STL"));
}
