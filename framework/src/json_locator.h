// Framework internals: students need not read this.
// nlohmann::json keeps no source positions. JsonLocator parses a JSON text with
// nlohmann (for the values) and scans the same text once more to record where
// every value and every object key starts, by JSON pointer ("/objects/0/mesh").
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace shadelab::detail {

// 1-based line and column (columns count Unicode code points, a tab is one);
// line 0 means "unknown".
struct TextPosition {
  int line = 0;
  int column = 0;
};

// The text is not valid JSON. what() is nlohmann's description without its
// "[json.exception...] parse error at ..." prefix, plus a hint for common slips.
class JsonSyntaxError : public std::runtime_error {
 public:
  JsonSyntaxError(TextPosition position, const std::string& message)
      : std::runtime_error(message), position_(position) {}
  TextPosition position() const { return position_; }

 private:
  TextPosition position_;
};

// Objects and arrays nested deeper than this are refused before anything is
// parsed: a scene needs about 5 levels, and a hostile file nested 100,000 deep
// would otherwise cost gigabytes (every level's JSON pointer is kept).
inline constexpr int kMaxJsonDepth = 64;

class JsonLocator {
 public:
  // Parses `text` (strict JSON: no comments, no trailing commas; a UTF-8 BOM is
  // skipped). Throws JsonSyntaxError, also for nesting deeper than kMaxJsonDepth.
  explicit JsonLocator(std::string text);

  const nlohmann::json& root() const { return root_; }

  // Where the value at `pointer` starts ("" is the whole document); {0,0} if
  // there is no such value.
  TextPosition valuePosition(const std::string& pointer) const;
  // Where the key (its opening quote) of the object member at `pointer` starts;
  // {0,0} for array elements, the root, or a member that does not exist.
  TextPosition keyPosition(const std::string& pointer) const;
  // The line and column of a byte offset into the text (offset == size is the end).
  TextPosition positionOfOffset(std::size_t offset) const;

  // A key that occurs twice in one object (nlohmann keeps the last value): the
  // pointer of its second occurrence, or "" when every key is unique.
  const std::string& duplicateKey() const { return duplicate_key_; }

  // JSON pointer building, with RFC 6901 escaping ("~" -> "~0", "/" -> "~1").
  static std::string appendKey(const std::string& pointer, std::string_view key);
  static std::string appendIndex(const std::string& pointer, std::size_t index);

 private:
  void scan();

  std::string text_;
  nlohmann::json root_;
  std::unordered_map<std::string, std::size_t> values_;  // pointer -> byte offset
  std::unordered_map<std::string, std::size_t> keys_;    // pointer -> byte offset
  std::vector<std::size_t> line_starts_;                 // byte offset of each line
  std::size_t begin_ = 0;                                // after a BOM
  std::string duplicate_key_;
};

}  // namespace shadelab::detail
