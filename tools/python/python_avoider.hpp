#pragma once
// An avoider written in Python: f(pose, scan, goal, t_s) -> (v_mps, omega_radps) or
// (v_mps, omega_radps, mode), called at the control rate with the GIL held, through the
// run's command limiter, motors and physics like any avoider. An exception inside f is
// the avoider's failure: the run ends as avoider_error with the Python traceback.

#include <memory>
#include <optional>
#include <string>

#include <pybind11/pybind11.h>

#include "controllers/core/avoider.hpp"

namespace protean::python {

class PythonAvoider final : public controllers::Avoider {
 public:
  /// `function` is shared by every avoider a run builds (the run and its FTO-free baseline).
  explicit PythonAvoider(std::shared_ptr<pybind11::object> function);
  ~PythonAvoider() override;

  controllers::DriveCommand step(const controllers::Pose2& pose, const controllers::RangeScan& scan,
                                 const Eigen::Vector2d& goal_m, double t_s) override;
  std::string_view mode() const override { return mode_; }
  std::optional<std::string> failure() const override { return failure_; }

 private:
  std::shared_ptr<pybind11::object> function_;
  pybind11::object angles_;  ///< the scan's ray angles, built once (read-only array)
  std::string mode_ = "python";
  std::optional<std::string> failure_;
};

}  // namespace protean::python
