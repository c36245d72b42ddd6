#pragma once
// The one error type of bad input: where (file, line, column or the --set that gave the
// value), which key, what was expected and what was found.

#include <stdexcept>
#include <string>

namespace protean::sim {

struct SourceLocation {
  std::string origin;             ///< a file path, or "--set key=value"
  int line = 0;                   ///< 1-based; 0 when unknown
  int column = 0;                 ///< 1-based; 0 when unknown
  std::string to_string() const;  ///< "file:12:5", "file", "--set a=b"
};

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(SourceLocation where, std::string key_path, std::string expected, std::string found);

  const SourceLocation& where() const { return where_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }

 private:
  SourceLocation where_;
  std::string key_path_;
  std::string expected_;
  std::string found_;
};

}  // namespace protean::sim
