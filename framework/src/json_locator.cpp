// Framework internals: students need not read this.
#include "json_locator.h"

#include <algorithm>
#include <cstdint>
#include <utility>

namespace shadelab::detail {
namespace {

using nlohmann::json;

// A SAX consumer that builds nothing: it only catches the first error with its
// byte position, which json::parse's exceptions lack for some errors (a number
// that overflows a double throws out_of_range, which has no position).
class SyntaxCheck final : public nlohmann::json_sax<json> {
 public:
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const json::exception& error) override {
    byte = position;
    token_size = last_token.size();
    id = error.id;
    message = error.what();
    return false;
  }

  std::size_t byte = 0;  // 1-based index of the last character read; size + 1 at the end
  std::size_t token_size = 0;
  int id = 0;
  std::string message;
};

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// "[json.exception.parse_error.101] parse error at line 1, column 8: syntax error ..."
// -> "syntax error ..."
std::string stripPrefix(std::string message) {
  if (message.starts_with("[json.exception.")) {
    if (const auto end = message.find("] "); end != std::string::npos) message.erase(0, end + 2);
  }
  if (message.starts_with("parse error")) {
    if (const auto colon = message.find(": "); colon != std::string::npos) {
      message.erase(0, colon + 2);
    }
  }
  return message;
}

void appendUtf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += char(cp);
  } else if (cp < 0x800) {
    out += char(0xC0 | (cp >> 6));
    out += char(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += char(0xE0 | (cp >> 12));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  } else {
    out += char(0xF0 | (cp >> 18));
    out += char(0x80 | ((cp >> 12) & 0x3F));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  }
}

// The offset of the first '{' or '[' (outside strings) that opens level
// kMaxJsonDepth + 1, or npos. Runs before any parser: it allocates nothing.
std::size_t firstTooDeep(const std::string& s, std::size_t begin) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = begin; i < s.size(); ++i) {
    const char c = s[i];
    if (in_string) {
      if (c == '\\') ++i;  // skips the escaped character, a quote included
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      if (++depth > kMaxJsonDepth) return i;
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return std::string::npos;
}

}  // namespace

JsonLocator::JsonLocator(std::string text) : text_(std::move(text)) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  }
  if (text_.starts_with("\xEF\xBB\xBF")) begin_ = 3;
  if (const std::size_t deep = firstTooDeep(text_, begin_); deep != std::string::npos) {
    throw JsonSyntaxError(positionOfOffset(deep),
                          "nesting deeper than " + std::to_string(kMaxJsonDepth) +
                              " levels (objects and arrays inside each other); a scene needs a handful, "
                              "so look for brackets that were never closed or a file generated wrongly");
  }

  SyntaxCheck check;
  if (!json::sax_parse(text_, &check)) {
    std::size_t offset = check.byte > 0 ? check.byte - 1 : 0;
    std::string message = stripPrefix(check.message);
    const auto isWordChar = [&](std::size_t k) {
      const char c = text_[k];
      return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    };
    if (check.id == 406 && check.byte >= check.token_size) {
      // "number overflow parsing '1e999'": point at the number, not its last digit.
      offset = check.byte - check.token_size;
      message += " (the number does not fit in a double)";
    } else if (message.find("unexpected string literal") != std::string::npos ||
               message.find("unexpected number literal") != std::string::npos ||
               message.find("invalid number") != std::string::npos ||
               message.find("missing closing quote") != std::string::npos) {
      // Reported at the token's last character; point at its first. The token
      // text is not always just the token, so check what it points at.
      if (check.token_size > 0 && check.token_size <= check.byte) {
        const std::size_t start = check.byte - check.token_size;
        const char c = text_[start];
        if (start >= begin_ && (c == '"' || c == '-' || (c >= '0' && c <= '9'))) offset = start;
      }
    } else if (message.find("invalid literal") != std::string::npos) {
      // "tru}" is reported at the '}' that ended the word; point at the word.
      while (offset > begin_ && offset <= text_.size() && isWordChar(offset - 1)) --offset;
    }
    if (offset >= text_.size()) {
      // At the end of the text: point just after the last thing written, not
      // at the empty line a final newline starts.
      offset = text_.size();
      while (offset > begin_ && isSpace(text_[offset - 1])) --offset;
    } else {
      const char c = text_[offset];
      std::size_t before = offset;
      while (before > begin_ && isSpace(text_[before - 1])) --before;
      if ((c == '}' || c == ']') && before > begin_ && text_[before - 1] == ',') {
        message += " (JSON allows no comma before a closing '}' or ']')";
      } else if (c == '/' || c == '#') {
        message += " (JSON has no comments)";
      } else if (c == '\'') {
        message += " (JSON strings and keys need double quotes)";
      }
    }
    throw JsonSyntaxError(positionOfOffset(offset), message);
  }
  root_ = json::parse(text_);
  scan();
}

void JsonLocator::scan() {
  const std::string& s = text_;
  std::size_t i = begin_;
  const auto at = [&](std::size_t k) { return k < s.size() ? s[k] : '\0'; };
  const auto skipSpace = [&] {
    while (i < s.size() && isSpace(s[i])) ++i;
  };
  const auto hex4 = [&] {
    std::uint32_t value = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = at(i++);
      value <<= 4;
      if (c >= '0' && c <= '9')
        value |= std::uint32_t(c - '0');
      else if (c >= 'a' && c <= 'f')
        value |= std::uint32_t(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F')
        value |= std::uint32_t(c - 'A' + 10);
    }
    return value;
  };
  // At the opening quote; returns the decoded string, as nlohmann decodes it.
  const auto readString = [&] {
    std::string out;
    ++i;
    while (i < s.size() && s[i] != '"') {
      const char c = s[i++];
      if (c != '\\') {
        out += c;
        continue;
      }
      const char e = at(i++);
      switch (e) {
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          std::uint32_t cp = hex4();
          if (cp >= 0xD800 && cp < 0xDC00 && at(i) == '\\' && at(i + 1) == 'u') {
            i += 2;
            const std::uint32_t low = hex4();
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          }
          appendUtf8(out, cp);
          break;
        }
        default:
          out += e;
          break;  // \" \\ \/
      }
    }
    ++i;  // the closing quote
    return out;
  };
  // A number, true, false or null; always advances, so the scan terminates.
  const auto skipScalar = [&] {
    do {
      ++i;
    } while (i < s.size() && !isSpace(s[i]) && s[i] != ',' && s[i] != ']' && s[i] != '}');
  };

  struct Frame {
    std::string pointer;
    bool object;
    std::size_t count;
  };
  std::vector<Frame> stack;
  const auto startValue = [&](std::string pointer) {
    skipSpace();
    values_[pointer] = i;
    const char c = at(i);
    if (c == '{' || c == '[') {
      ++i;
      stack.push_back({std::move(pointer), c == '{', 0});
    } else if (c == '"') {
      readString();
    } else {
      skipScalar();
    }
  };

  startValue("");
  while (!stack.empty() && i < s.size()) {
    skipSpace();
    const char c = at(i);
    if (c == '}' || c == ']') {
      ++i;
      stack.pop_back();
      continue;
    }
    Frame& top = stack.back();
    if (top.count > 0) {  // the ',' between members
      ++i;
      skipSpace();
    }
    const std::size_t index = top.count++;
    std::string child;
    if (top.object) {
      const std::size_t key_offset = i;
      child = appendKey(top.pointer, readString());
      if (duplicate_key_.empty() && keys_.contains(child)) duplicate_key_ = child;
      keys_[child] = key_offset;
      skipSpace();
      ++i;  // ':'
    } else {
      child = appendIndex(top.pointer, index);
    }
    startValue(std::move(child));  // may grow `stack`: `top` is not used after this
  }
}

TextPosition JsonLocator::valuePosition(const std::string& pointer) const {
  const auto it = values_.find(pointer);
  return it == values_.end() ? TextPosition{} : positionOfOffset(it->second);
}

TextPosition JsonLocator::keyPosition(const std::string& pointer) const {
  const auto it = keys_.find(pointer);
  return it == keys_.end() ? TextPosition{} : positionOfOffset(it->second);
}

TextPosition JsonLocator::positionOfOffset(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  const auto next = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  const auto line = std::size_t(next - line_starts_.begin());  // >= 1: line_starts_[0] == 0
  const std::size_t start = line == 1 ? std::min(begin_, offset) : line_starts_[line - 1];
  int column = 1;
  for (std::size_t k = start; k < offset; ++k) {
    if ((static_cast<unsigned char>(text_[k]) & 0xC0) != 0x80) ++column;  // not a UTF-8 continuation
  }
  return {int(line), column};
}

std::string JsonLocator::appendKey(const std::string& pointer, std::string_view key) {
  std::string out = pointer;
  out += '/';
  for (const char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string JsonLocator::appendIndex(const std::string& pointer, std::size_t index) {
  return pointer + '/' + std::to_string(index);
}

}  // namespace shadelab::detail
