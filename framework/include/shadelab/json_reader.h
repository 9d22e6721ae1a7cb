// Framework internals: students need not read this.
// Reading a JSON input file by schema, with errors that point into the text:
// "file:line:col: error: objects[0].material.shininess must be in [0, 128]; got 200".
// Knows nothing of scenes: the scene schema (framework/src/scene_reader.h) and
// the grader's grading policy both read through it.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

namespace detail {
class JsonLocator;
}

// A problem with an input file: where it is (line 0: the whole file) and what to do.
// what() is "file:line:col: error: message".
class JsonFileError : public std::runtime_error {
 public:
  JsonFileError(std::filesystem::path file, int line, int column, const std::string& message);
  const std::filesystem::path& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& message() const { return message_; }  // without the location

 private:
  std::filesystem::path file_;
  int line_, column_;
  std::string message_;
};

// One parsed file with the position of every value and key.
class JsonDocument {
 public:
  // Files are read whole first, so they are bounded (4 MiB, nesting 64, regular
  // files only). `what` names the kind of file in messages, e.g. "scene file".
  static std::shared_ptr<const JsonDocument> read(const std::filesystem::path& file, const char* what);
  // `text` as if read from `file` (relative paths in it start at file's folder).
  static std::shared_ptr<const JsonDocument> parse(const std::filesystem::path& file, std::string text);

  const std::filesystem::path& file() const { return file_; }
  const nlohmann::json& root() const;
  // Line/column of the value (or the key) at a JSON pointer; line 0 when unknown.
  std::pair<int, int> valuePosition(const std::string& pointer) const;
  std::pair<int, int> keyPosition(const std::string& pointer) const;
  // The pointer of a key given twice in one object, or "".
  const std::string& duplicateKey() const;

  JsonDocument(std::filesystem::path file, std::unique_ptr<const detail::JsonLocator> locator);
  ~JsonDocument();

 private:
  std::filesystem::path file_;
  std::unique_ptr<const detail::JsonLocator> locator_;
};

// A value of a document with its JSON pointer (for positions) and its path as
// messages spell it, e.g. "objects[0].material.shininess".
struct JsonNode {
  const nlohmann::json* value = nullptr;
  std::string pointer;
  std::string path;

  const nlohmann::json& operator*() const { return *value; }
  const nlohmann::json* operator->() const { return value; }
};

// A part of a document kept for a later reader (e.g. a scene's "grading", which
// the grader reads): errors about it stay located in the file it came from.
struct JsonSection {
  std::shared_ptr<const JsonDocument> document;
  std::string pointer;
  std::string path;

  const nlohmann::json& value() const;
};

// One row of an enum's name table (shadelab/scene_names.h).
template <class E>
struct EnumName {
  std::string_view name;
  E value;
};

// Message helpers, shared by every reader so messages read alike.
std::string inQuotes(std::string_view text);  // "\"text\"", JSON-escaped
std::string shown(const nlohmann::json& value);  // a value after "got", shortened
std::string quotedList(const std::vector<std::string_view>& words);  // "\"a\", \"b\""
// " (did you mean \"lights\"?)" when a known word is within edit distance 2, else "".
std::string suggestion(std::string_view word, const std::vector<std::string_view>& known);

// Typed access to a document's values; every failure throws JsonFileError at
// the value (or its key).
class JsonReader {
 public:
  using Keys = std::vector<std::string_view>;

  // `root_name` is how messages name the document's root, e.g. "the scene".
  JsonReader(std::shared_ptr<const JsonDocument> document, std::string root_name);

  const std::filesystem::path& file() const { return document_->file(); }
  const std::shared_ptr<const JsonDocument>& document() const { return document_; }
  JsonNode root() const { return {&document_->root(), "", ""}; }
  JsonNode node(const JsonSection& section) const { return {&section.value(), section.pointer, section.path}; }
  JsonSection section(const JsonNode& node) const { return {document_, node.pointer, node.path}; }

  [[noreturn]] void fail(const JsonNode& node, const std::string& message) const;
  [[noreturn]] void failAtKey(const JsonNode& node, const std::string& message) const;
  // Refuses a key given twice anywhere in the document (JSON keeps the last).
  void checkNoDuplicateKeys() const;

  // The root's name for the root, else the path.
  std::string name(const JsonNode& node) const { return node.path.empty() ? root_name_ : node.path; }
  static std::optional<JsonNode> member(const JsonNode& object, std::string_view key);
  static JsonNode element(const JsonNode& array, std::size_t index);
  // The first of `keys` that `object` has, else the object: where to report a
  // problem with a combination of values, some of them defaults.
  static JsonNode firstOf(const JsonNode& object, std::initializer_list<std::string_view> keys);

  void expectObject(const JsonNode& node, std::string_view example) const;
  void expectArray(const JsonNode& node, std::string_view what) const;
  // Rejects the unknown key that comes first in the text, with a suggestion.
  void checkKeys(const JsonNode& object, const Keys& known, const std::string& context = {}) const;

  std::string string(const JsonNode& node) const;
  bool boolean(const JsonNode& node) const;
  double real(const JsonNode& node) const;
  float floating(const JsonNode& node) const;  // finite and within float's range
  // lo <= x <= hi; `rule` says so in the message, e.g. "[0, 128] (GL rejects ...)".
  float floatIn(const JsonNode& node, float lo, float hi, const std::string& rule) const;
  double realIn(const JsonNode& node, double lo, double hi, const std::string& rule) const;
  int integer(const JsonNode& node, int lo, int hi) const;
  // An array of one of `sizes` numbers; `shape` describes it for the message.
  std::vector<float> floats(const JsonNode& node, std::initializer_list<std::size_t> sizes,
                            std::string_view shape) const;

  // The value named by a string, from the enum's table.
  template <class E, std::size_t N>
  E choice(const JsonNode& node, const EnumName<E> (&table)[N]) const {
    return choice(node, std::span<const EnumName<E>>(table));
  }
  template <class E>
  E choice(const JsonNode& node, std::span<const EnumName<E>> table) const {
    Keys words;
    for (const auto& row : table) words.push_back(row.name);
    const std::size_t index = choiceIndex(node, words);
    return table[index].value;
  }

 private:
  std::size_t choiceIndex(const JsonNode& node, const Keys& words) const;

  std::shared_ptr<const JsonDocument> document_;
  std::string root_name_;
};

}  // namespace shadelab
