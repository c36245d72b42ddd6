#include "sim/run/trajectory_recorder.hpp"

#include <cmath>

#include "sim/scenario/number_format.hpp"

namespace protean::sim {

namespace {
void append(std::string& line, double value) {
  // CSV readers (pandas, numpy) spell non-finite values nan and inf.
  if (!std::isfinite(value)) {
    line += value != value ? "nan," : (value > 0 ? "inf," : "-inf,");
    return;
  }
  line += scenario::format_number(value);
  line += ',';
}

void append_wheel(std::string& line, const std::optional<WheelState>& state) {
  if (!state) {
    line += ",,,,,,";  // no wheels (the kinematic engine): nothing to report, nothing faked
    return;
  }
  const WheelState& wheel = *state;
  append(line, wheel.speed_radps);
  append(line, wheel.target_radps);
  append(line, wheel.torque_nm);
  append(line, wheel.slip_ratio);
  append(line, wheel.lateral_slip_mps);
  line += wheel.in_contact ? "1," : "0,";
}
}  // namespace

const char* TrajectoryRecorder::header() {
  return "t_s,x_m,y_m,yaw_rad,v_forward_mps,v_lateral_mps,omega_radps,"
         "left_speed_radps,left_target_radps,left_torque_nm,left_slip,left_lateral_slip_mps,left_contact,"
         "right_speed_radps,right_target_radps,right_torque_nm,right_slip,right_lateral_slip_mps,right_contact,"
         "cmd_v_mps,cmd_omega_radps,goal_index,mode,fto,kin_x_m,kin_y_m,tracking_error_m\n";
}

TrajectoryRecorder::TrajectoryRecorder(const std::filesystem::path& file) : file_(file) {
  file_.stream() << header();
  line_.reserve(512);
}

void TrajectoryRecorder::record(const TrajectorySample& s) {
  line_.clear();
  append(line_, s.t_s);
  append(line_, s.pose.x_m);
  append(line_, s.pose.y_m);
  append(line_, s.pose.yaw_rad);
  append(line_, s.velocity.forward_mps);
  append(line_, s.velocity.lateral_mps);
  append(line_, s.velocity.yaw_rate_radps);
  append_wheel(line_, s.left);
  append_wheel(line_, s.right);
  append(line_, s.command.v_mps);
  append(line_, s.command.omega_radps);
  line_ += std::to_string(s.goal_index);
  line_ += ',';
  line_ += s.mode;
  line_ += ',';
  line_ += std::to_string(s.fto_index);
  line_ += ',';
  append(line_, s.kinematic.x_m);
  append(line_, s.kinematic.y_m);
  append(line_, s.tracking_error_m);
  line_.back() = '\n';
  file_.stream() << line_;
  ++rows_;
}

void TrajectoryRecorder::finish() { file_.commit(); }

}  // namespace protean::sim
