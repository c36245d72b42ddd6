#pragma once
// Numbers as text: the shortest form that reads back to the same double, and strict
// parsing that accepts only what a person would call a number.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace protean::sim {

/// Shortest decimal text that parses back to exactly `value` ("0.25", "1e-05").
std::string format_number(double value);

/// Appends that text for a finite `value` to `out` (no string made per number: the
/// trajectory writer's rows).
void append_number(std::string& out, double value);

/// `value` with `digits` significant digits ("%.*g"), for messages meant for people.
std::string format_significant(double value, int digits);

/// A decimal or scientific number, or YAML's .inf/.nan spellings; nothing else.
std::optional<double> parse_number(std::string_view text);

/// A decimal integer with an optional sign; nothing else.
std::optional<std::int64_t> parse_integer(std::string_view text);

}  // namespace protean::sim
