#include "controllers/geometry/grid_cells.hpp"

#include <cmath>

namespace protean::controllers::geometry {

std::int64_t GridCells::cell_of(double coordinate_m) const {
  return static_cast<std::int64_t>(std::floor(coordinate_m / cell_m_));
}

}  // namespace protean::controllers::geometry
