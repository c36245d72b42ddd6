#include "sim/run/trajectory_recorder.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>

#include "sim/text/number_format.hpp"

namespace protean::sim {

const char* TrajectoryRecorder::header() {
  return "t_s,x_m,y_m,yaw_rad,v_forward_mps,v_lateral_mps,omega_radps,"
         "left_speed_radps,left_target_radps,left_torque_nm,left_slip,left_lateral_slip_mps,left_contact,"
         "right_speed_radps,right_target_radps,right_torque_nm,right_slip,right_lateral_slip_mps,right_contact,"
         "cmd_v_mps,cmd_omega_radps,goal_index,mode,fto,kin_x_m,kin_y_m,tracking_error_m\n";
}

TrajectoryRecorder::TrajectoryRecorder(const std::filesystem::path& file, TrajectoryTable* table)
    : file_(file), table_(table) {
  file_.stream() << header();
  line_.reserve(512);
  if (table_ != nullptr) {
    *table_ = TrajectoryTable{};
    std::string names = header();
    names.pop_back();  // the newline
    for (std::size_t start = 0; start <= names.size();) {
      const std::size_t comma = std::min(names.find(',', start), names.size());
      table_->names.push_back(names.substr(start, comma - start));
      start = comma + 1;
    }
    table_->numbers.resize(table_->names.size());
    table_->text.resize(table_->names.size());
  }
}

void TrajectoryRecorder::number(double value) {
  // A column that holds its value from row to row (the command, a wheel at rest, the
  // goal) is written from the text it had.
  if (last_.size() <= column_) last_.resize(column_ + 1);
  Written& last = last_[column_];
  if (last.length > 0 && std::bit_cast<std::uint64_t>(value) == last.bits) {
    line_.append(last.text.data(), last.length);
  } else {
    const std::size_t start = line_.size();
    // CSV readers (pandas, numpy) spell non-finite values nan and inf.
    if (!std::isfinite(value)) {
      line_ += value != value ? "nan," : (value > 0 ? "inf," : "-inf,");
    } else {
      sim::append_number(line_, value);
      line_ += ',';
    }
    const std::size_t length = line_.size() - start;
    last.bits = std::bit_cast<std::uint64_t>(value);
    last.length = length <= last.text.size() ? static_cast<std::uint8_t>(length) : 0;
    if (last.length > 0) line_.copy(last.text.data(), length, start);
  }
  if (table_ != nullptr) table_->numbers[column_].push_back(value);
  ++column_;
}

void TrajectoryRecorder::integer(std::int64_t value) {
  char buffer[24];
  line_.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
  line_ += ',';
  if (table_ != nullptr) table_->numbers[column_].push_back(static_cast<double>(value));
  ++column_;
}

void TrajectoryRecorder::empty() {
  line_ += ',';  // nothing to report, nothing faked
  if (table_ != nullptr) table_->numbers[column_].push_back(std::numeric_limits<double>::quiet_NaN());
  ++column_;
}

void TrajectoryRecorder::text(std::string_view value) {
  line_ += value;
  line_ += ',';
  if (table_ != nullptr) table_->text[column_].emplace_back(value);
  ++column_;
}

void TrajectoryRecorder::record(const TrajectorySample& s) {
  line_.clear();
  column_ = 0;
  number(s.t_s);
  number(s.pose.x_m);
  number(s.pose.y_m);
  number(s.pose.yaw_rad);
  number(s.velocity.forward_mps);
  number(s.velocity.lateral_mps);
  number(s.velocity.yaw_rate_radps);
  for (const auto& state : {s.left, s.right}) {
    if (!state) {
      for (int i = 0; i < 6; ++i) empty();  // no wheels (the kinematic engine)
      continue;
    }
    number(state->speed_radps);
    number(state->target_radps);
    number(state->torque_nm);
    number(state->slip_ratio);
    number(state->lateral_slip_mps);
    integer(state->in_contact ? 1 : 0);
  }
  number(s.command.v_mps);
  number(s.command.omega_radps);
  integer(static_cast<std::int64_t>(s.goal_index));
  text(s.mode);
  integer(s.fto_index);
  number(s.kinematic.x_m);
  number(s.kinematic.y_m);
  number(s.tracking_error_m);
  line_.back() = '\n';
  file_.stream() << line_;
  ++rows_;
}

void TrajectoryRecorder::finish() { file_.commit(); }

}  // namespace protean::sim
