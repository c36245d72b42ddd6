#pragma once
// A set of square cells of a fixed size on the world plane (cell (i, j) covers
// [i c, (i + 1) c) x [j c, (j + 1) c)): what a robot has sensed or where it has been,
// bounded by the area, not by the run's length.

#include <cstdint>
#include <unordered_set>

#include <Eigen/Core>

namespace protean::controllers::geometry {

class GridCells {
 public:
  explicit GridCells(double cell_m) : cell_m_(cell_m) {}

  /// Marks the cell holding `p_W`; true when it was not marked before.
  bool insert(const Eigen::Vector2d& p_W) { return cells_.insert(key(cell_of(p_W.x()), cell_of(p_W.y()))).second; }
  bool contains(std::int64_t i, std::int64_t j) const { return cells_.count(key(i, j)) != 0; }
  void clear() { cells_.clear(); }
  bool empty() const { return cells_.empty(); }
  std::size_t size() const { return cells_.size(); }

  double cell_m() const { return cell_m_; }
  /// The index of the cells holding `coordinate_m` along one axis.
  std::int64_t cell_of(double coordinate_m) const;
  /// The centre of cell (i, j).
  Eigen::Vector2d centre(std::int64_t i, std::int64_t j) const {
    return {(static_cast<double>(i) + 0.5) * cell_m_, (static_cast<double>(j) + 0.5) * cell_m_};
  }

 private:
  static std::int64_t key(std::int64_t i, std::int64_t j) { return (i << 32) ^ (j & 0xffffffff); }

  double cell_m_;
  std::unordered_set<std::int64_t> cells_;
};

}  // namespace protean::controllers::geometry
