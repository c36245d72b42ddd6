#include "sim/scenario/field_visitor.hpp"

#include <cmath>
#include <sstream>

#include "sim/text/number_format.hpp"

namespace protean::sim::scenario {

bool NumberRange::contains(double value) const {
  if (!std::isfinite(value)) return false;
  if (min_open ? !(value > min) : !(value >= min)) return false;
  if (max_open ? !(value < max) : !(value <= max)) return false;
  return true;
}

std::string NumberRange::describe() const {
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  std::string text = "a finite number";
  if (has_min && has_max) {
    text += std::string(" in ") + (min_open ? "(" : "[") + format_number(min) + ", " + format_number(max) +
            (max_open ? ")" : "]");
  } else if (has_min) {
    text += std::string(min_open ? " > " : " >= ") + format_number(min);
  } else if (has_max) {
    text += std::string(max_open ? " < " : " <= ") + format_number(max);
  }
  return text;
}

NumberRange any_number() { return {}; }
NumberRange positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
NumberRange non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
NumberRange between(double min, double max) { return {min, max, false, false}; }
NumberRange open_unit_interval() { return {0.0, 1.0, true, true}; }

void FieldVisitor::fail(std::string_view, std::string, std::string) {}

void FieldVisitor::vec2(std::string_view key, Eigen::Vector2d& value, const NumberRange& range, std::string_view doc) {
  std::vector<double> values{value.x(), value.y()};
  numbers(key, values, 2, 2, range, doc);
  value = {values[0], values[1]};
}

void FieldVisitor::vec3(std::string_view key, Eigen::Vector3d& value, const NumberRange& range, std::string_view doc) {
  std::vector<double> values{value.x(), value.y(), value.z()};
  numbers(key, values, 3, 3, range, doc);
  value = {values[0], values[1], values[2]};
}

}  // namespace protean::sim::scenario
