#pragma once
// The scenario schema is written once, as describe() functions that walk every field of
// the config structs through a FieldVisitor. The YAML reader, the YAML writer and the
// reference-doc writer are FieldVisitors, so reading, writing and documenting can never
// disagree about a key, a default or a range.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace protean::sim::scenario {

/// Allowed values of a number: always finite, optionally bounded (open or closed).
struct NumberRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  bool contains(double value) const;
  std::string describe() const;  ///< e.g. "a finite number > 0"
};

NumberRange any_number();
NumberRange positive();
NumberRange non_negative();
NumberRange between(double min, double max);
NumberRange open_unit_interval();  ///< (0, 1)

class FieldVisitor;

/// Lets a visitor walk a std::vector of structs without knowing the element type.
class ListAccess {
 public:
  virtual ~ListAccess() = default;
  virtual std::size_t size() const = 0;
  virtual void resize(std::size_t count) = 0;
  virtual void visit(std::size_t index, FieldVisitor& visitor) = 0;
};

template <class T, class Describe>
class VectorListAccess final : public ListAccess {
 public:
  VectorListAccess(std::vector<T>& items, Describe describe) : items_(items), describe_(describe) {}
  std::size_t size() const override { return items_.size(); }
  void resize(std::size_t count) override { items_.resize(count); }
  void visit(std::size_t index, FieldVisitor& visitor) override { describe_(visitor, items_[index]); }

 private:
  std::vector<T>& items_;
  Describe describe_;
};

class FieldVisitor {
 public:
  using Body = std::function<void(FieldVisitor&)>;
  virtual ~FieldVisitor() = default;

  /// The next field must be present in the file (only the reader cares).
  virtual void require_next() {}
  /// True for the doc writer: describe() then walks every variant of a tagged struct.
  virtual bool wants_all_variants() const { return false; }
  /// Reports a cross-field error at a key path relative to the current section
  /// ("a.b" for nested keys). Only the reader acts on it (it throws).
  virtual void fail(std::string_view relative_key, std::string expected, std::string found);

  virtual void number(std::string_view key, double& value, const NumberRange& range, std::string_view doc) = 0;
  /// A number, or null for none; `null_word`, when given, is read as null too (agmon_p:
  /// optimal). The resolved scenario writes null.
  virtual void optional_number(std::string_view key, std::optional<double>& value, const NumberRange& range,
                               std::string_view doc, std::string_view null_word = {}) = 0;
  virtual void integer(std::string_view key, std::int64_t& value, std::int64_t min, std::int64_t max,
                       std::string_view doc) = 0;
  virtual void boolean(std::string_view key, bool& value, std::string_view doc) = 0;
  virtual void text(std::string_view key, std::string& value, std::string_view doc) = 0;
  virtual void choice(std::string_view key, std::string& value, std::span<const std::string_view> choices,
                      std::string_view doc) = 0;
  /// A file path: relative paths are taken from the scenario file's folder, and the
  /// reader turns them absolute and checks that the file exists.
  virtual void file(std::string_view key, std::string& path, std::string_view doc) = 0;
  virtual void numbers(std::string_view key, std::vector<double>& values, std::size_t min_count, std::size_t max_count,
                       const NumberRange& range, std::string_view doc) = 0;
  virtual void integers(std::string_view key, std::vector<std::int64_t>& values, std::size_t min_count,
                        std::size_t max_count, std::int64_t min, std::int64_t max, std::string_view doc) = 0;
  virtual void texts(std::string_view key, std::vector<std::string>& values, std::string_view doc) = 0;
  /// Folder paths, relative ones taken from the scenario file's folder; the reader turns
  /// them absolute and checks that each is a folder.
  virtual void directories(std::string_view key, std::vector<std::string>& paths, std::string_view doc) = 0;
  /// File paths, as directories: made absolute, and each checked to be a file.
  virtual void files(std::string_view key, std::vector<std::string>& paths, std::string_view doc) = 0;
  virtual void points(std::string_view key, std::vector<Eigen::Vector2d>& values, std::size_t min_count,
                      std::size_t max_count, std::string_view doc) = 0;
  virtual void number_map(std::string_view key, std::map<std::string, double>& values, std::string_view doc) = 0;
  virtual void section(std::string_view key, std::string_view doc, const Body& body) = 0;
  virtual void list(std::string_view key, std::string_view doc, ListAccess& items, std::size_t min_count,
                    std::size_t max_count) = 0;

  // Conveniences built on the primitives above.
  void vec2(std::string_view key, Eigen::Vector2d& value, const NumberRange& range, std::string_view doc);
  void vec3(std::string_view key, Eigen::Vector3d& value, const NumberRange& range, std::string_view doc);

  template <class E, std::size_t N>
  void enumeration(std::string_view key, E& value, const std::array<std::pair<E, std::string_view>, N>& table,
                   std::string_view doc) {
    std::array<std::string_view, N> names{};
    std::string current;
    for (std::size_t i = 0; i < N; ++i) {
      names[i] = table[i].second;
      if (table[i].first == value) current = table[i].second;
    }
    choice(key, current, names, doc);
    for (const auto& [e, name] : table) {
      if (name == current) value = e;
    }
  }

  template <class T, class Describe>
  void list_of(std::string_view key, std::string_view doc, std::vector<T>& items, Describe describe,
               std::size_t min_count = 0, std::size_t max_count = 100000) {
    VectorListAccess<T, Describe> access(items, describe);
    list(key, doc, access, min_count, max_count);
  }
};

}  // namespace protean::sim::scenario
