#include "sim/run/versions.hpp"

#include <Eigen/Core>

#include "protean/version.hpp"

namespace protean::sim {

std::vector<std::pair<std::string, std::string>> dependency_versions() {
  return {
      {"protean", PROTEAN_VERSION_STRING},
      {"compiler", __VERSION__},
      {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                    std::to_string(EIGEN_MINOR_VERSION)},
      // As found when protean was configured (pkg-config and CMake package versions).
      {"bullet", PROTEAN_BULLET_VERSION},
      {"urdfdom", PROTEAN_URDFDOM_VERSION},
      {"yaml-cpp", PROTEAN_YAML_CPP_VERSION},
  };
}

}  // namespace protean::sim
