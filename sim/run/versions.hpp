#pragma once
// Versions of protean and of what it was built with, for summary.json.

#include <string>
#include <utility>
#include <vector>

namespace protean::sim {

/// (name, version) pairs: protean, compiler, and the libraries that shape results.
std::vector<std::pair<std::string, std::string>> dependency_versions();

}  // namespace protean::sim
