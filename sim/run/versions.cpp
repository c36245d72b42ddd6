#include "sim/run/versions.hpp"

#include <Eigen/Core>

namespace protean::sim {

std::vector<std::pair<std::string, std::string>> dependency_versions() {
  return {
      {"protean", PROTEAN_VERSION},
      {"compiler", __VERSION__},
      {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                    std::to_string(EIGEN_MINOR_VERSION)},
  };
}

}  // namespace protean::sim
