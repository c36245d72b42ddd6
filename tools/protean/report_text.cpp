#include "tools/protean/report_text.hpp"

#include <cstdio>

namespace protean::tools {

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string fixed(const std::optional<double>& value, int digits) { return value ? fixed(*value, digits) : ""; }

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

}  // namespace protean::tools
