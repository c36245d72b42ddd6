#pragma once
// The numbers of the studies' reports (table1.md, strategies.md, team.md, threat,
// compare, sensitivity, perimeter), written the one way they all share.

#include <optional>
#include <string>

namespace protean::tools {

/// `value` with `digits` decimals ("%.*f").
std::string fixed(double value, int digits);
/// The same, or "" for no value (an empty table cell).
std::string fixed(const std::optional<double>& value, int digits);
/// `value` to ten significant digits ("%.10g"): a parameter as a sweep file writes it.
std::string number(double value);

}  // namespace protean::tools
