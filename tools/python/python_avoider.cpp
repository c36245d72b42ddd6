#include "tools/python/python_avoider.hpp"

#include <pybind11/numpy.h>

#include "tools/python/python_types.hpp"

namespace py = pybind11;

namespace protean::python {

namespace {
constexpr const char* kExpected = "; expected (v_mps, omega_radps) or (v_mps, omega_radps, mode): numbers, and a str";

/// `value` as a float the way Python's float() takes it (numpy scalars too), or none.
std::optional<double> number_of(const py::handle& value) {
  if (py::isinstance<py::str>(value)) return std::nullopt;
  PyObject* number = PyNumber_Float(value.ptr());
  if (number == nullptr) {
    PyErr_Clear();
    return std::nullopt;
  }
  const double result = PyFloat_AsDouble(number);
  Py_DECREF(number);
  return result;
}
}  // namespace

PythonAvoider::PythonAvoider(std::shared_ptr<py::object> function) : function_(std::move(function)) {}

PythonAvoider::~PythonAvoider() {
  // Runs may end (and be destroyed) with the GIL released: Python objects go with it held.
  py::gil_scoped_acquire gil;
  angles_ = py::object();
}

controllers::DriveCommand PythonAvoider::step(const controllers::Pose2& pose, const controllers::RangeScan& scan,
                                              const Eigen::Vector2d& goal_m, double t_s) {
  if (failure_) return {};
  py::gil_scoped_acquire gil;
  try {
    if (!angles_ || py::len(angles_) != scan.angle_rad.size()) angles_ = read_only_array(scan.angle_rad);
    const py::object result =
        (*function_)(Pose{pose.x_m, pose.y_m, pose.yaw_rad},
                     Scan{angles_, read_only_array(scan.range_m), scan.max_range_m, scan.min_range_m, scan.t_s},
                     py::make_tuple(goal_m.x(), goal_m.y()), t_s);
    const auto values = py::isinstance<py::sequence>(result) && !py::isinstance<py::str>(result)
                            ? result.cast<py::sequence>()
                            : py::sequence(py::make_tuple(result));
    if (values.size() != 2 && values.size() != 3) {
      failure_ = "the Python avoider returned " + py::repr(result).cast<std::string>() + kExpected;
      return {};
    }
    const auto v = number_of(values[0]);
    const auto omega = number_of(values[1]);
    if (!v || !omega || (values.size() == 3 && !py::isinstance<py::str>(values[2]))) {
      failure_ = "the Python avoider returned " + py::repr(result).cast<std::string>() + kExpected;
      return {};
    }
    if (values.size() == 3) mode_ = values[2].cast<std::string>();
    return {*v, *omega};
  } catch (py::error_already_set& e) {
    const py::object lines = py::module_::import("traceback").attr("format_exception")(e.type(), e.value(), e.trace());
    failure_ = "the Python avoider raised:\n" + py::str("").attr("join")(lines).cast<std::string>();
  }
  return {};
}

}  // namespace protean::python
