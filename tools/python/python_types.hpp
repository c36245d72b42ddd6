#pragma once
// What Python sees of a run: the pose and scan handed to a Python avoider and returned
// by a stepped simulation, and numpy arrays made from C++ vectors.

#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace protean::python {

struct Pose {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

/// A range scan after the sensor filters (FTO injection): what an avoider sees.
struct Scan {
  pybind11::object angle_rad;  ///< numpy float64, robot frame (rad)
  pybind11::object range_m;    ///< numpy float64; max_range_m where nothing is hit (m)
  double max_range_m = 0.0;
  double min_range_m = 0.0;
  double t_s = 0.0;
};

/// A numpy float64 copy of `values`, marked read-only.
inline pybind11::object read_only_array(const std::vector<double>& values) {
  pybind11::array_t<double> array(static_cast<pybind11::ssize_t>(values.size()), values.data());
  array.attr("setflags")(pybind11::arg("write") = false);
  return array;
}

}  // namespace protean::python
