#pragma once
// Strict reading of YAML for world files (internal to agm::sim). Every value knows the field
// it is ("obstacles[3].radius") and where it was in the file, so each error can say
// "file:line:col: field 'obstacles[3].radius': expected a positive number, got -1". Maps
// reject keys nobody asked for and keys given twice.

#include "agm/sensor/pose2d.hpp"

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace agm::sim::detail {

class YamlMap;

class YamlValue {
 public:
  // 'node' at 'mark' in 'file', named 'path' in messages.
  YamlValue(YAML::Node node, YAML::Mark mark, std::string path,
            std::shared_ptr<const std::string> file);
  // A field that is not there; errors point at its parent, at 'parent_mark'.
  static YamlValue missing(YAML::Mark parent_mark, std::string path,
                           std::shared_ptr<const std::string> file);

  [[nodiscard]] bool present() const { return present_; }
  [[nodiscard]] bool isScalar() const { return present_ && node_.IsScalar(); }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const YAML::Mark& mark() const { return mark_; }
  [[nodiscard]] const std::shared_ptr<const std::string>& file() const { return file_; }
  // "file:line:col" (1-based), as compilers print it.
  [[nodiscard]] std::string where() const;

  // Throws agm::Error "where: field 'path': what".
  [[noreturn]] void fail(const std::string& what) const;
  // Throws "... missing, expected <what>" or "... expected <what>, got <this value>".
  [[noreturn]] void expected(const std::string& what) const;

  [[nodiscard]] double number() const;  // Finite.
  [[nodiscard]] double positive() const;
  [[nodiscard]] double nonNegative() const;
  [[nodiscard]] int positiveInteger() const;
  [[nodiscard]] std::uint64_t unsignedInteger() const;
  [[nodiscard]] std::string string() const;
  [[nodiscard]] Eigen::Vector2d point() const;         // [x, y]
  [[nodiscard]] Eigen::Vector2d positiveSize() const;  // [a, b], both > 0
  [[nodiscard]] Pose2D pose() const;                   // [x, y, theta]
  [[nodiscard]] std::vector<double> numbers(std::size_t count) const;  // Exactly 'count'.
  [[nodiscard]] std::vector<YamlValue> list() const;
  // A list of at least 'min_count' points.
  [[nodiscard]] std::vector<Eigen::Vector2d> points(std::size_t min_count) const;
  [[nodiscard]] YamlMap map() const;

 private:
  // The value as a finite number, if it is one.
  [[nodiscard]] std::optional<double> tryNumber() const;
  // What the value is, for "got ...": the scalar itself, "a list" or "a mapping".
  [[nodiscard]] std::string describe() const;

  YAML::Node node_;
  YAML::Mark mark_;
  std::string path_;
  std::shared_ptr<const std::string> file_;
  bool present_ = true;
};

class YamlMap {
 public:
  // Precondition: 'value' holds a YAML map (YamlValue::map() checks it).
  explicit YamlMap(const YamlValue& value, YAML::Node node);

  // The value of 'key', or a missing value whose conversions report it missing.
  [[nodiscard]] YamlValue required(const std::string& key);
  [[nodiscard]] std::optional<YamlValue> optional(const std::string& key);
  [[nodiscard]] bool has(const std::string& key) const;
  [[nodiscard]] const YamlValue& self() const { return self_; }

  // Throws for the first key that no required() or optional() asked for, listing those asked.
  void finish() const;

 private:
  struct Entry {
    std::string key;
    YamlValue value;
    YamlValue key_value;  // The key itself, for its position.
    bool taken = false;
  };
  [[nodiscard]] std::string childPath(const std::string& key) const;

  YamlValue self_;
  std::vector<Entry> entries_;
  // Key -> its entry: duplicates are found, and keys looked up, in constant time, so a map of
  // 100,000 keys takes linear time, not quadratic.
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<std::string> asked_;
};

// Parses 'text' as YAML; a syntax error becomes "file:line:col: YAML syntax error: ...".
[[nodiscard]] YamlValue parseYaml(const std::string& text, const std::string& file);

// Formats 'x' compactly for messages ("0.42", "-1", "1e+06").
[[nodiscard]] std::string formatNumber(double x);

}  // namespace agm::sim::detail
