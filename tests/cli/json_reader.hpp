#pragma once
// A small JSON reader for the tests that read summary.json files (objects, arrays, strings,
// numbers, true/false/null; member order kept as written).

#include <cctype>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace agm::test {


struct Json {
  enum class Kind { Null, Bool, Number, String, Array, Object };
  Kind kind = Kind::Null;
  bool boolean = false;
  double number = 0.0;
  std::string text;
  std::vector<Json> items;
  std::vector<std::pair<std::string, Json>> members;

  [[nodiscard]] bool has(const std::string& key) const {
    for (const auto& [name, value] : members) {
      if (name == key) return true;
    }
    return false;
  }
  // Throws std::out_of_range for a missing key, so a test fails with the key's name.
  [[nodiscard]] const Json& operator[](const std::string& key) const {
    for (const auto& [name, value] : members) {
      if (name == key) return value;
    }
    throw std::out_of_range("summary.json: no key '" + key + "'");
  }
  [[nodiscard]] std::size_t count() const { return static_cast<std::size_t>(number); }
};

class JsonParser {
 public:
  explicit JsonParser(std::string text) : text_(std::move(text)) {}

  // Throws std::runtime_error naming the offset for anything that is not one JSON value.
  Json parse() {
    Json value = parseValue();
    skipSpace();
    if (pos_ != text_.size()) fail("trailing characters");
    return value;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON: " + what + " at offset " + std::to_string(pos_));
  }
  void skipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool consume(char c) {
    skipSpace();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!consume(c)) fail(std::string("expected '") + c + "'");
  }
  bool literal(const std::string& word) {
    if (text_.compare(pos_, word.size(), word) != 0) return false;
    pos_ += word.size();
    return true;
  }
  std::string parseString() {
    expect('"');
    std::string out;
    while (pos_ < text_.size() && text_[pos_] != '"') {
      char c = text_[pos_++];
      if (c == '\\') {
        if (pos_ >= text_.size()) fail("unterminated escape");
        c = text_[pos_++];
        switch (c) {
          case 'n': c = '\n'; break;
          case 't': c = '\t'; break;
          case 'r': c = '\r'; break;
          case 'b': c = '\b'; break;
          case 'f': c = '\f'; break;
          case 'u': {
            if (pos_ + 4 > text_.size()) fail("short \\u escape");
            const unsigned long code = std::strtoul(text_.substr(pos_, 4).c_str(), nullptr, 16);
            pos_ += 4;
            c = code < 0x80 ? static_cast<char>(code) : '?';
            break;
          }
          default: break;  // '"', '\\', '/'.
        }
      }
      out += c;
    }
    expect('"');
    return out;
  }
  Json parseValue() {
    skipSpace();
    if (pos_ >= text_.size()) fail("unexpected end");
    Json value;
    const char c = text_[pos_];
    if (c == '{') {
      value.kind = Json::Kind::Object;
      ++pos_;
      if (consume('}')) return value;
      do {
        skipSpace();
        std::string key = parseString();
        expect(':');
        value.members.emplace_back(std::move(key), parseValue());
      } while (consume(','));
      expect('}');
    } else if (c == '[') {
      value.kind = Json::Kind::Array;
      ++pos_;
      if (consume(']')) return value;
      do {
        value.items.push_back(parseValue());
      } while (consume(','));
      expect(']');
    } else if (c == '"') {
      value.kind = Json::Kind::String;
      value.text = parseString();
    } else if (literal("true") || literal("false")) {
      value.kind = Json::Kind::Bool;
      value.boolean = text_[pos_ - 1] == 'e' && text_[pos_ - 2] == 'u';
    } else if (literal("null")) {
      value.kind = Json::Kind::Null;
    } else {
      const char* start = text_.c_str() + pos_;
      char* end = nullptr;
      value.number = std::strtod(start, &end);
      if (end == start) fail("expected a value");
      value.kind = Json::Kind::Number;
      pos_ += static_cast<std::size_t>(end - start);
    }
    return value;
  }

  std::string text_;
  std::size_t pos_ = 0;
};

}  // namespace agm::test
