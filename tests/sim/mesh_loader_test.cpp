#include "sim/world/mesh_loader.hpp"

#include <catch2/catch.hpp>
#include <fstream>

#include "sim/scenario/scenario_error.hpp"
#include "sim/scenario/scenario_loader.hpp"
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
  } catch (const sim::scenario::ScenarioError& e) {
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
  CHECK_THAT(error_of(write(dir, "empty.obj", "# nothing\n")), Catch::Contains("empty.obj: obstacles[0].file: expected"));
  CHECK_THAT(error_of(write(dir, "faceless.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")), Catch::Contains("faces"));
  CHECK_THAT(error_of(write(dir, "range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")), Catch::Contains("expected"));
  CHECK_THAT(error_of(dir.path() + "/missing.obj"), Catch::Contains("no such file"));
}
