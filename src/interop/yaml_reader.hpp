#pragma once
// Strict reading of YAML, for world files (agm::sim) and ROS map files (agm::interop); internal,
// header-only so that both libraries use it without a library of its own. Every value knows the field
// it is ("obstacles[3].radius") and where it was in the file, so each error can say
// "file:line:col: field 'obstacles[3].radius': expected a positive number, got -1". Maps
// reject keys nobody asked for and keys given twice.

#include "agm/sensor/pose2d.hpp"

#include "agm/core/error.hpp"

#include <Eigen/Core>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace agm::detail {

// The most nodes a world or ROS map YAML may hold (scalars, lists, mappings, aliases; about
// 95 MB of yaml-cpp's tree at most): a world's tour of 60,000 waypoints fits, and a file of
// millions of numbers is refused before its tree is built.
inline constexpr std::size_t kMaxYamlNodes = 200000;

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
  [[nodiscard]] bool isMap() const { return present_ && node_.IsMap(); }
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
  // 0, 1, true or false (ROS map_server reads 'negate' as an integer; YAML booleans too).
  [[nodiscard]] bool flag() const;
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
[[nodiscard]] inline YamlValue parseYaml(const std::string& text, const std::string& file);

// ---- Definitions ---------------------------------------------------------------------------



inline YamlValue::YamlValue(YAML::Node node, YAML::Mark mark, std::string path,
                     std::shared_ptr<const std::string> file)
    : node_(std::move(node)), mark_(mark), path_(std::move(path)), file_(std::move(file)) {}

inline YamlValue YamlValue::missing(YAML::Mark parent_mark, std::string path,
                             std::shared_ptr<const std::string> file) {
  YamlValue value(YAML::Node(), parent_mark, std::move(path), std::move(file));
  value.present_ = false;
  return value;
}

inline std::string YamlValue::where() const {
  // yaml-cpp counts lines and columns from 0; a null mark (-1) has no position at all.
  if (mark_.line < 0) return *file_;
  return *file_ + ":" + std::to_string(mark_.line + 1) + ":" + std::to_string(mark_.column + 1);
}

inline void YamlValue::fail(const std::string& what) const {
  if (path_.empty()) throw Error(where() + ": " + what);
  throw Error(where() + ": field '" + path_ + "': " + what);
}

inline void YamlValue::expected(const std::string& what) const {
  if (!present_) fail("missing, expected " + what);
  fail("expected " + what + ", got " + describe());
}

inline std::string YamlValue::describe() const {
  if (node_.IsMap()) return "a mapping";
  if (node_.IsSequence()) return "a list of " + std::to_string(node_.size());
  if (node_.IsNull()) return "nothing";
  return "'" + shownValue(node_.Scalar()) + "'";
}

inline std::optional<double> YamlValue::tryNumber() const {
  if (!isScalar()) return std::nullopt;
  try {
    const double x = node_.as<double>();
    if (std::isfinite(x)) return x;
  } catch (const YAML::Exception&) {
  }
  return std::nullopt;
}

inline double YamlValue::number() const {
  const std::optional<double> x = tryNumber();
  if (!x) expected("a finite number");
  return *x;
}

inline double YamlValue::positive() const {
  const std::optional<double> x = tryNumber();
  if (!x || !(*x > 0.0)) expected("a positive number");
  return *x;
}

inline double YamlValue::nonNegative() const {
  const std::optional<double> x = tryNumber();
  if (!x || *x < 0.0) expected("a number >= 0");
  return *x;
}

inline int YamlValue::positiveInteger() const {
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

inline std::uint64_t YamlValue::unsignedInteger() const {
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

inline std::string YamlValue::string() const {
  if (!isScalar() || node_.Scalar().empty()) expected("a string");
  return node_.Scalar();
}

inline bool YamlValue::flag() const {
  if (isScalar()) {
    const std::string& text = node_.Scalar();
    if (text == "0" || text == "false") return false;
    if (text == "1" || text == "true") return true;
  }
  expected("0, 1, true or false");
}

inline std::vector<double> YamlValue::numbers(std::size_t count) const {
  const std::string what = "a list of " + std::to_string(count) + " numbers";
  if (!present_ || !node_.IsSequence() || node_.size() != count) expected(what);
  std::vector<double> values;
  for (const YamlValue& item : list()) {
    if (!item.isScalar()) expected(what);
    values.push_back(item.number());
  }
  return values;
}

inline Eigen::Vector2d YamlValue::point() const {
  const std::vector<double> xy = numbers(2);
  return {xy[0], xy[1]};
}

inline Eigen::Vector2d YamlValue::positiveSize() const {
  const std::vector<double> ab = numbers(2);
  if (!(ab[0] > 0.0) || !(ab[1] > 0.0)) {
    fail("expected two positive numbers, got [" + shortestNumber(ab[0]) + ", " +
         shortestNumber(ab[1]) + "]");
  }
  return {ab[0], ab[1]};
}

inline Pose2D YamlValue::pose() const {
  const std::vector<double> p = numbers(3);
  return {p[0], p[1], Pose2D::normalizeAngle(p[2])};
}

inline std::vector<YamlValue> YamlValue::list() const {
  if (!present_ || !node_.IsSequence()) expected("a list");
  std::vector<YamlValue> items;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const YAML::Node item = node_[i];
    items.emplace_back(item, item.Mark(), path_ + "[" + std::to_string(i) + "]", file_);
  }
  return items;
}

inline std::vector<Eigen::Vector2d> YamlValue::points(std::size_t min_count) const {
  const std::string what = "a list of at least " + std::to_string(min_count) + " points [x, y]";
  if (!present_ || !node_.IsSequence() || node_.size() < min_count) expected(what);
  std::vector<Eigen::Vector2d> result;
  for (const YamlValue& item : list()) result.push_back(item.point());
  return result;
}

inline YamlMap YamlValue::map() const {
  if (!present_ || !node_.IsMap()) expected("a mapping");
  return YamlMap(*this, node_);
}

inline YamlMap::YamlMap(const YamlValue& value, YAML::Node node) : self_(value) {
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

inline std::string YamlMap::childPath(const std::string& key) const {
  return self_.path().empty() ? shownValue(key) : self_.path() + "." + shownValue(key);
}

inline std::optional<YamlValue> YamlMap::optional(const std::string& key) {
  asked_.push_back(key);
  const auto found = index_.find(key);
  if (found == index_.end()) return std::nullopt;
  Entry& entry = entries_[found->second];
  entry.taken = true;
  return entry.value;
}

inline YamlValue YamlMap::required(const std::string& key) {
  if (std::optional<YamlValue> value = optional(key)) return *value;
  return YamlValue::missing(self_.mark(), childPath(key), self_.file());
}

inline bool YamlMap::has(const std::string& key) const {
  return index_.count(key) != 0;
}

inline void YamlMap::finish() const {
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

inline YamlValue parseYaml(const std::string& text, const std::string& file) {
  auto name = std::make_shared<const std::string>(file);
  try {
    // First a parser that only counts nodes and notes where documents start, so that nothing is
    // built for a file of too many nodes (yaml-cpp's tree takes about 470 bytes a node: a 30 MB
    // list of 15 M numbers took 7 GB), and text after a second '---' or a '...' is parsed too
    // (it had been ignored unread, garbage or a second world alike). yaml-cpp's LoadAll never
    // returns on some input (a lone ','), whose "next document" starts where the last one did.
    // An alias counts as the nodes of what it names (the reader walks each alias's copy: a
    // list of 100,000 aliases of a 100,000-node anchor is 10^10 nodes to read).
    struct NodeCounter : YAML::EventHandler {
      std::shared_ptr<const std::string> file;
      std::vector<YAML::Mark> marks;
      std::size_t nodes = 0;
      std::unordered_map<YAML::anchor_t, std::size_t> anchored;     // Anchor -> its nodes.
      std::vector<std::pair<YAML::anchor_t, std::size_t>> open;     // Lists and maps: anchor, nodes before.
      void count(const YAML::Mark& mark, std::size_t added = 1) {
        nodes += added;
        if (nodes > kMaxYamlNodes) {
          throw Error(YamlValue(YAML::Node(), mark, "", file).where() + ": more than " + std::to_string(kMaxYamlNodes) +
                      " YAML nodes (scalars, lists and mappings, aliases counted as what they name); expected a file of "
                      "at most that many");
        }
      }
      void leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
        count(mark);
        if (anchor != YAML::NullAnchor) anchored[anchor] = 1;
      }
      void start(const YAML::Mark& mark, YAML::anchor_t anchor) {
        open.emplace_back(anchor, nodes);
        count(mark);
      }
      void end() {
        if (open.empty()) return;
        const auto [anchor, before] = open.back();
        open.pop_back();
        if (anchor != YAML::NullAnchor) anchored[anchor] = nodes - before;
      }
      void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
      void OnDocumentEnd() override {}
      void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor); }
      void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        const auto found = anchored.find(anchor);
        count(mark, found == anchored.end() ? 1 : found->second);
      }
      void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string&) override {
        leaf(mark, anchor);
      }
      void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                           YAML::EmitterStyle::value) override {
        start(mark, anchor);
      }
      void OnSequenceEnd() override { end(); }
      void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
        start(mark, anchor);
      }
      void OnMapEnd() override { end(); }
    } counter;
    counter.file = name;
    std::istringstream in(text);
    YAML::Parser parser(in);
    if (parser.HandleNextDocument(counter) && parser.HandleNextDocument(counter) && counter.marks.size() >= 2 &&
        counter.marks[1].pos > counter.marks[0].pos) {
      const YamlValue second(YAML::Node(), counter.marks[1], "", name);
      throw Error(second.where() + ": a second YAML document (after '---' or '...'); expected the file to hold one");
    }
    const YAML::Node root = YAML::Load(text);  // The first document.
    return YamlValue(root, root.Mark(), "", name);
  } catch (const YAML::ParserException& e) {
    const YamlValue at(YAML::Node(), e.mark, "", name);
    throw Error(at.where() + ": YAML syntax error: " + e.msg);
  }
}


}  // namespace agm::detail
