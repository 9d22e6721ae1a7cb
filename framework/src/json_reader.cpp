// Framework internals: students need not read this.
#include "shadelab/json_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <system_error>
#include <utility>

#include "bounded_file.h"
#include "json_locator.h"

namespace shadelab {

namespace fs = std::filesystem;
using detail::JsonLocator;
using detail::TextPosition;
using nlohmann::json;

namespace {

// Scene and grading.json files are read whole before parsing; the largest
// scene is about 2 KB, so this only stops the wrong file (or a hostile one).
constexpr std::uintmax_t kMaxJsonFileBytes = 4u << 20;

std::string located(const fs::path& file, int line, int column, const std::string& message) {
  std::string out = file.string();
  if (line > 0) {
    out += ':' + std::to_string(line);
    if (column > 0) out += ':' + std::to_string(column);
  }
  return out + ": error: " + message;
}

// Optimal string alignment distance: Levenshtein plus adjacent transpositions.
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

// One JSON pointer segment, unescaped: "a~1b" -> "a/b".
std::string unescapeSegment(std::string segment) {
  for (std::size_t k = 0; (k = segment.find('~', k)) != std::string::npos; ++k) {
    segment.replace(k, 2, segment.compare(k, 2, "~1") == 0 ? "/" : "~");
  }
  return segment;
}

// "/objects/0/mesh" -> "objects[0].mesh"; for messages about a pointer only.
std::string pathOfPointer(const std::string& pointer) {
  std::string path;
  std::size_t start = 1;
  while (start <= pointer.size() && !pointer.empty()) {
    std::size_t end = pointer.find('/', start);
    if (end == std::string::npos) end = pointer.size();
    const std::string segment = unescapeSegment(pointer.substr(start, end - start));
    const bool index = !segment.empty() && std::all_of(segment.begin(), segment.end(),
                                                       [](char c) { return c >= '0' && c <= '9'; });
    if (index)
      path += "[" + segment + "]";
    else
      path += (path.empty() ? "" : ".") + segment;
    start = end + 1;
  }
  return path;
}

}  // namespace

JsonFileError::JsonFileError(fs::path file, int line, int column, const std::string& message)
    : std::runtime_error(located(file, line, column, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(message) {}

// ---- the document --------------------------------------------------------------

JsonDocument::JsonDocument(fs::path file, std::unique_ptr<const JsonLocator> locator)
    : file_(std::move(file)), locator_(std::move(locator)) {}
JsonDocument::~JsonDocument() = default;

std::shared_ptr<const JsonDocument> JsonDocument::read(const fs::path& file, const char* what) {
  std::error_code error;
  if (fs::is_directory(file, error)) {
    throw JsonFileError(file, 0, 0, std::string("this is a folder; give the path of a ") + what + " (.json)");
  }
  std::string text;
  try {
    text = detail::readBoundedFile(file, kMaxJsonFileBytes);
  } catch (const detail::BoundedReadError& e) {
    throw JsonFileError(file, 0, 0,
                        e.reason == detail::BoundedReadError::Reason::Missing ? std::string("no such ") + what
                                                                               : e.what());
  }
  return parse(file, std::move(text));
}

std::shared_ptr<const JsonDocument> JsonDocument::parse(const fs::path& file, std::string text) {
  try {
    return std::make_shared<const JsonDocument>(file, std::make_unique<const JsonLocator>(std::move(text)));
  } catch (const detail::JsonSyntaxError& syntax) {
    throw JsonFileError(file, syntax.position().line, syntax.position().column,
                        std::string("invalid JSON: ") + syntax.what());
  }
}

const json& JsonDocument::root() const { return locator_->root(); }

std::pair<int, int> JsonDocument::valuePosition(const std::string& pointer) const {
  const TextPosition at = locator_->valuePosition(pointer);
  return {at.line, at.column};
}

std::pair<int, int> JsonDocument::keyPosition(const std::string& pointer) const {
  const TextPosition at = locator_->keyPosition(pointer);
  return {at.line, at.column};
}

const std::string& JsonDocument::duplicateKey() const { return locator_->duplicateKey(); }

const json& JsonSection::value() const { return document->root().at(json::json_pointer(pointer)); }

// ---- messages ------------------------------------------------------------------

std::string inQuotes(std::string_view text) {
  return json(std::string(text)).dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string shown(const json& value) {
  std::string text = value.dump(-1, ' ', false, json::error_handler_t::replace);
  constexpr std::size_t kMax = 60;
  if (text.size() > kMax) {
    std::size_t cut = kMax;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
    text = text.substr(0, cut) + "...";
  }
  return text;
}

std::string quotedList(const std::vector<std::string_view>& words) {
  std::string out;
  for (const std::string_view word : words) {
    if (!out.empty()) out += ", ";
    out += inQuotes(word);
  }
  return out;
}

std::string suggestion(std::string_view word, const std::vector<std::string_view>& known) {
  std::string_view best;
  std::size_t best_distance = 3;
  for (const std::string_view candidate : known) {
    const std::size_t distance = editDistance(word, candidate);
    if (distance < best_distance && distance < std::max(word.size(), candidate.size())) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best.empty() ? std::string() : " (did you mean " + inQuotes(best) + "?)";
}

// ---- the reader ----------------------------------------------------------------

JsonReader::JsonReader(std::shared_ptr<const JsonDocument> document, std::string root_name)
    : document_(std::move(document)), root_name_(std::move(root_name)) {}

void JsonReader::fail(const JsonNode& node, const std::string& message) const {
  const auto [line, column] = document_->valuePosition(node.pointer);
  throw JsonFileError(file(), line, column, message);
}

void JsonReader::failAtKey(const JsonNode& node, const std::string& message) const {
  auto [line, column] = document_->keyPosition(node.pointer);
  if (line == 0) std::tie(line, column) = document_->valuePosition(node.pointer);
  throw JsonFileError(file(), line, column, message);
}

void JsonReader::checkNoDuplicateKeys() const {
  const std::string& duplicate = document_->duplicateKey();
  if (duplicate.empty()) return;
  const std::string parent = pathOfPointer(duplicate.substr(0, duplicate.rfind('/')));
  const std::string key = unescapeSegment(duplicate.substr(duplicate.rfind('/') + 1));
  const auto [line, column] = document_->keyPosition(duplicate);
  throw JsonFileError(file(), line, column,
                      "duplicate key " + inQuotes(key) + " in " + (parent.empty() ? root_name_ : parent) +
                          "; JSON keeps only the last one, so remove or rename one of them");
}

std::optional<JsonNode> JsonReader::member(const JsonNode& object, std::string_view key) {
  if (!object->is_object()) return std::nullopt;
  const auto it = object->find(key);
  if (it == object->end()) return std::nullopt;
  return JsonNode{&*it, JsonLocator::appendKey(object.pointer, key),
                  object.path.empty() ? std::string(key) : object.path + "." + std::string(key)};
}

JsonNode JsonReader::element(const JsonNode& array, std::size_t index) {
  return JsonNode{&(*array)[index], JsonLocator::appendIndex(array.pointer, index),
                  array.path + "[" + std::to_string(index) + "]"};
}

JsonNode JsonReader::firstOf(const JsonNode& object, std::initializer_list<std::string_view> keys) {
  for (const std::string_view key : keys) {
    if (auto found = member(object, key)) return *found;
  }
  return object;
}

void JsonReader::expectObject(const JsonNode& node, std::string_view example) const {
  if (!node->is_object()) {
    fail(node, name(node) + " must be an object, e.g. " + std::string(example) + "; got " + shown(*node));
  }
}

void JsonReader::expectArray(const JsonNode& node, std::string_view what) const {
  if (!node->is_array()) {
    fail(node, name(node) + " must be an array [...] of " + std::string(what) + "; got " + shown(*node));
  }
}

void JsonReader::checkKeys(const JsonNode& object, const Keys& known, const std::string& context) const {
  std::optional<JsonNode> first;
  std::pair<int, int> first_at;
  for (auto it = object->begin(); it != object->end(); ++it) {
    if (std::find(known.begin(), known.end(), it.key()) != known.end()) continue;
    // path = the bare key, for the message below
    JsonNode child{&it.value(), JsonLocator::appendKey(object.pointer, it.key()), it.key()};
    const auto at = document_->keyPosition(child.pointer);
    if (!first || at < first_at) {
      first = std::move(child);
      first_at = at;
    }
  }
  if (!first) return;
  failAtKey(*first, "unknown key " + inQuotes(first->path) + " in " + name(object) + context +
                        suggestion(first->path, known) + "; the accepted keys are " + quotedList(known));
}

std::string JsonReader::string(const JsonNode& node) const {
  if (!node->is_string()) fail(node, name(node) + " must be a string \"...\"; got " + shown(*node));
  return node->get<std::string>();
}

bool JsonReader::boolean(const JsonNode& node) const {
  if (!node->is_boolean()) fail(node, name(node) + " must be true or false; got " + shown(*node));
  return node->get<bool>();
}

double JsonReader::real(const JsonNode& node) const {
  if (!node->is_number()) fail(node, name(node) + " must be a number; got " + shown(*node));
  return node->get<double>();  // finite: the parser rejects numbers that overflow a double
}

float JsonReader::floating(const JsonNode& node) const {
  const double value = real(node);
  if (!std::isfinite(value) || std::abs(value) > double(std::numeric_limits<float>::max())) {
    fail(node, name(node) + " must be a finite number that fits a float (|x| <= 3.4e38); got " + shown(*node));
  }
  return float(value);
}

float JsonReader::floatIn(const JsonNode& node, float lo, float hi, const std::string& rule) const {
  const float value = floating(node);
  if (!(value >= lo && value <= hi)) fail(node, name(node) + " must be in " + rule + "; got " + shown(*node));
  return value;
}

double JsonReader::realIn(const JsonNode& node, double lo, double hi, const std::string& rule) const {
  const double value = real(node);
  if (!(value >= lo && value <= hi)) fail(node, name(node) + " must be in " + rule + "; got " + shown(*node));
  return value;
}

int JsonReader::integer(const JsonNode& node, int lo, int hi) const {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!node->is_number_integer()) {
    const char* hint = node->is_number_float() ? " (written without a fraction or exponent)" : "";
    fail(node, name(node) + " must be an integer in " + range + hint + "; got " + shown(*node));
  }
  const bool in_range = node->is_number_unsigned()
                            ? node->get<std::uint64_t>() <= std::uint64_t(hi) &&
                                  std::int64_t(node->get<std::uint64_t>()) >= lo
                            : node->get<std::int64_t>() >= lo && node->get<std::int64_t>() <= hi;
  if (!in_range) fail(node, name(node) + " must be in " + range + "; got " + shown(*node));
  return int(node->get<std::int64_t>());
}

std::vector<float> JsonReader::floats(const JsonNode& node, std::initializer_list<std::size_t> sizes,
                                      std::string_view shape) const {
  if (!node->is_array() || std::find(sizes.begin(), sizes.end(), node->size()) == sizes.end()) {
    fail(node, name(node) + " must be " + std::string(shape) + "; got " + shown(*node));
  }
  std::vector<float> out;
  for (std::size_t i = 0; i < node->size(); ++i) out.push_back(floating(element(node, i)));
  return out;
}

std::size_t JsonReader::choiceIndex(const JsonNode& node, const Keys& words) const {
  if (!node->is_string()) fail(node, name(node) + " must be one of " + quotedList(words) + "; got " + shown(*node));
  const std::string& text = node->get_ref<const std::string&>();
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (words[i] == text) return i;
  }
  fail(node, "unknown " + name(node) + " " + shown(*node) + suggestion(text, words) + "; the accepted values are " +
                 quotedList(words));
}

}  // namespace shadelab
