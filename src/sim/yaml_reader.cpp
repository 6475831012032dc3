#include "yaml_reader.hpp"

#include "agm/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace agm::sim::detail {

std::string formatNumber(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

YamlValue::YamlValue(YAML::Node node, YAML::Mark mark, std::string path,
                     std::shared_ptr<const std::string> file)
    : node_(std::move(node)), mark_(mark), path_(std::move(path)), file_(std::move(file)) {}

YamlValue YamlValue::missing(YAML::Mark parent_mark, std::string path,
                             std::shared_ptr<const std::string> file) {
  YamlValue value(YAML::Node(), parent_mark, std::move(path), std::move(file));
  value.present_ = false;
  return value;
}

std::string YamlValue::where() const {
  // yaml-cpp counts lines and columns from 0; a null mark (-1) has no position at all.
  if (mark_.line < 0) return *file_;
  return *file_ + ":" + std::to_string(mark_.line + 1) + ":" + std::to_string(mark_.column + 1);
}

void YamlValue::fail(const std::string& what) const {
  if (path_.empty()) throw Error(where() + ": " + what);
  throw Error(where() + ": field '" + path_ + "': " + what);
}

void YamlValue::expected(const std::string& what) const {
  if (!present_) fail("missing, expected " + what);
  fail("expected " + what + ", got " + describe());
}

std::string YamlValue::describe() const {
  if (node_.IsMap()) return "a mapping";
  if (node_.IsSequence()) return "a list of " + std::to_string(node_.size());
  if (node_.IsNull()) return "nothing";
  return "'" + node_.Scalar() + "'";
}

std::optional<double> YamlValue::tryNumber() const {
  if (!isScalar()) return std::nullopt;
  try {
    const double x = node_.as<double>();
    if (std::isfinite(x)) return x;
  } catch (const YAML::Exception&) {
  }
  return std::nullopt;
}

double YamlValue::number() const {
  const std::optional<double> x = tryNumber();
  if (!x) expected("a finite number");
  return *x;
}

double YamlValue::positive() const {
  const std::optional<double> x = tryNumber();
  if (!x || !(*x > 0.0)) expected("a positive number");
  return *x;
}

double YamlValue::nonNegative() const {
  const std::optional<double> x = tryNumber();
  if (!x || *x < 0.0) expected("a number >= 0");
  return *x;
}

int YamlValue::positiveInteger() const {
  long long x = 0;
  bool ok = isScalar();
  if (ok) {
    try {
      x = node_.as<long long>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok || x <= 0 || x > std::numeric_limits<int>::max()) expected("a positive integer");
  return static_cast<int>(x);
}

std::uint64_t YamlValue::unsignedInteger() const {
  bool ok = isScalar() && !node_.Scalar().empty() && node_.Scalar()[0] != '-';
  std::uint64_t x = 0;
  if (ok) {
    try {
      x = node_.as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok) expected("an integer >= 0");
  return x;
}

std::string YamlValue::string() const {
  if (!isScalar() || node_.Scalar().empty()) expected("a string");
  return node_.Scalar();
}

std::vector<double> YamlValue::numbers(std::size_t count) const {
  const std::string what = "a list of " + std::to_string(count) + " numbers";
  if (!present_ || !node_.IsSequence() || node_.size() != count) expected(what);
  std::vector<double> values;
  for (const YamlValue& item : list()) {
    if (!item.isScalar()) expected(what);
    values.push_back(item.number());
  }
  return values;
}

Eigen::Vector2d YamlValue::point() const {
  const std::vector<double> xy = numbers(2);
  return {xy[0], xy[1]};
}

Eigen::Vector2d YamlValue::positiveSize() const {
  const std::vector<double> ab = numbers(2);
  if (!(ab[0] > 0.0) || !(ab[1] > 0.0)) {
    fail("expected two positive numbers, got [" + formatNumber(ab[0]) + ", " +
         formatNumber(ab[1]) + "]");
  }
  return {ab[0], ab[1]};
}

Pose2D YamlValue::pose() const {
  const std::vector<double> p = numbers(3);
  return {p[0], p[1], Pose2D::normalizeAngle(p[2])};
}

std::vector<YamlValue> YamlValue::list() const {
  if (!present_ || !node_.IsSequence()) expected("a list");
  std::vector<YamlValue> items;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const YAML::Node item = node_[i];
    items.emplace_back(item, item.Mark(), path_ + "[" + std::to_string(i) + "]", file_);
  }
  return items;
}

std::vector<Eigen::Vector2d> YamlValue::points(std::size_t min_count) const {
  const std::string what = "a list of at least " + std::to_string(min_count) + " points [x, y]";
  if (!present_ || !node_.IsSequence() || node_.size() < min_count) expected(what);
  std::vector<Eigen::Vector2d> result;
  for (const YamlValue& item : list()) result.push_back(item.point());
  return result;
}

YamlMap YamlValue::map() const {
  if (!present_ || !node_.IsMap()) expected("a mapping");
  return YamlMap(*this, node_);
}

YamlMap::YamlMap(const YamlValue& value, YAML::Node node) : self_(value) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node key_node = it->first;
    if (!key_node.IsScalar()) {
      YamlValue(key_node, key_node.Mark(), self_.path(), self_.file()).expected("a string key");
    }
    const std::string key = key_node.Scalar();
    YamlValue key_value(key_node, key_node.Mark(), childPath(key), self_.file());
    if (!index_.emplace(key, entries_.size()).second) key_value.fail("duplicate key");
    YamlValue value_value(it->second, it->second.Mark(), childPath(key), self_.file());
    entries_.push_back({key, std::move(value_value), std::move(key_value), false});
  }
}

std::string YamlMap::childPath(const std::string& key) const {
  return self_.path().empty() ? key : self_.path() + "." + key;
}

std::optional<YamlValue> YamlMap::optional(const std::string& key) {
  asked_.push_back(key);
  const auto found = index_.find(key);
  if (found == index_.end()) return std::nullopt;
  Entry& entry = entries_[found->second];
  entry.taken = true;
  return entry.value;
}

YamlValue YamlMap::required(const std::string& key) {
  if (std::optional<YamlValue> value = optional(key)) return *value;
  return YamlValue::missing(self_.mark(), childPath(key), self_.file());
}

bool YamlMap::has(const std::string& key) const {
  return index_.count(key) != 0;
}

void YamlMap::finish() const {
  for (const Entry& entry : entries_) {
    if (entry.taken) continue;
    std::vector<std::string> known;
    for (const std::string& key : asked_) {
      if (std::find(known.begin(), known.end(), key) == known.end()) known.push_back(key);
    }
    if (known.empty()) entry.key_value.fail("unknown key, expected no keys here");
    std::string list;
    for (const std::string& key : known) list += (list.empty() ? "" : ", ") + key;
    entry.key_value.fail("unknown key, expected one of: " + list);
  }
}

YamlValue parseYaml(const std::string& text, const std::string& file) {
  auto name = std::make_shared<const std::string>(file);
  try {
    const YAML::Node root = YAML::Load(text);
    return YamlValue(root, root.Mark(), "", name);
  } catch (const YAML::ParserException& e) {
    const YamlValue at(YAML::Node(), e.mark, "", name);
    throw Error(at.where() + ": YAML syntax error: " + e.msg);
  }
}

}  // namespace agm::sim::detail
