// A small recursive-descent JSON reader for the report (RFC 8259): objects,
// arrays, strings with every escape (\uXXXX and surrogate pairs to UTF-8),
// numbers, true, false, null. Errors name the source, line and column.

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/report.h"

namespace hydrofit {
namespace report {

JsonValue JsonValue::Bool(bool b) {
  JsonValue v;
  v.type_ = Type::kBool;
  v.bool_ = b;
  return v;
}

JsonValue JsonValue::Number(double x) {
  JsonValue v;
  v.type_ = Type::kNumber;
  v.number_ = x;
  return v;
}

JsonValue JsonValue::String(std::string s) {
  JsonValue v;
  v.type_ = Type::kString;
  v.string_ = std::move(s);
  return v;
}

JsonValue JsonValue::Array(std::vector<JsonValue> items) {
  JsonValue v;
  v.type_ = Type::kArray;
  v.items_ = std::move(items);
  return v;
}

JsonValue JsonValue::Object(
    std::vector<std::pair<std::string, JsonValue>> members) {
  JsonValue v;
  v.type_ = Type::kObject;
  v.members_ = std::move(members);
  return v;
}

const JsonValue* JsonValue::Find(const std::string& key) const {
  if (type_ != Type::kObject) return nullptr;
  // the last one wins, as in most readers
  for (auto it = members_.rbegin(); it != members_.rend(); ++it) {
    if (it->first == key) return &it->second;
  }
  return nullptr;
}

const JsonValue* JsonValue::At(const std::string& dotted_path) const {
  const JsonValue* v = this;
  size_t start = 0;
  while (v != nullptr && start <= dotted_path.size()) {
    const size_t dot = dotted_path.find('.', start);
    const std::string key = dotted_path.substr(
        start, dot == std::string::npos ? std::string::npos : dot - start);
    v = v->Find(key);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return v;
}

double JsonValue::NumberAt(const std::string& dotted_path) const {
  const JsonValue* v = At(dotted_path);
  return v != nullptr && v->is_number()
             ? v->number()
             : std::numeric_limits<double>::quiet_NaN();
}

std::string JsonValue::StringAt(const std::string& dotted_path,
                                const std::string& fallback) const {
  const JsonValue* v = At(dotted_path);
  return v != nullptr && v->is_string() ? v->string() : fallback;
}

namespace {

std::string Quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

}  // namespace

std::string JsonValue::ToText() const {
  switch (type_) {
    case Type::kNull:
      return "null";
    case Type::kBool:
      return bool_ ? "true" : "false";
    case Type::kNumber: {
      char buf[32];
      std::snprintf(buf, sizeof(buf), "%.6g", number_);
      return buf;
    }
    case Type::kString:
      return string_;
    case Type::kArray: {
      std::string s = "[";
      for (size_t i = 0; i < items_.size(); ++i) {
        if (i) s += ", ";
        s += items_[i].is_string() ? Quoted(items_[i].string())
                                   : items_[i].ToText();
      }
      return s + "]";
    }
    case Type::kObject: {
      std::string s = "{";
      for (size_t i = 0; i < members_.size(); ++i) {
        if (i) s += ", ";
        const JsonValue& m = members_[i].second;
        s += Quoted(members_[i].first) + ": " +
             (m.is_string() ? Quoted(m.string()) : m.ToText());
      }
      return s + "}";
    }
  }
  return "";
}

namespace {

constexpr int kMaxDepth = 200;

class Parser {
 public:
  Parser(const std::string& text, const std::string& source)
      : text_(text), source_(source) {}

  JsonValue Document() {
    SkipSpace();
    JsonValue v = Value(0);
    SkipSpace();
    if (pos_ < text_.size()) {
      Fail("unexpected " + Describe() +
           " after the end of the document; "
           "expected nothing more");
    }
    return v;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    size_t line = 1, column = 1;
    for (size_t i = 0; i < pos_ && i < text_.size(); ++i) {
      if (text_[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw InputError(source_ + ": line " + std::to_string(line) + ", column " +
                     std::to_string(column) + ": " + what);
  }

  // what is at the current position, for messages
  std::string Describe() const {
    if (pos_ >= text_.size()) return "end of file";
    const char c = text_[pos_];
    if (static_cast<unsigned char>(c) < 0x20) {
      char buf[40];
      std::snprintf(buf, sizeof(buf), "control character 0x%02x",
                    static_cast<unsigned char>(c));
      return buf;
    }
    return std::string("'") + c + "'";
  }

  void SkipSpace() {
    while (pos_ < text_.size() &&
           (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n' ||
            text_[pos_] == '\r')) {
      ++pos_;
    }
  }

  JsonValue Value(int depth) {
    if (depth > kMaxDepth) {
      Fail("nesting deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    if (pos_ >= text_.size()) Fail("unexpected end of file; expected a value");
    const char c = text_[pos_];
    if (c == '{') return ObjectValue(depth);
    if (c == '[') return ArrayValue(depth);
    if (c == '"') return JsonValue::String(StringValue());
    if (c == '-' || (c >= '0' && c <= '9')) return NumberValue();
    if (Literal("true")) return JsonValue::Bool(true);
    if (Literal("false")) return JsonValue::Bool(false);
    if (Literal("null")) return JsonValue();
    Fail("unexpected " + Describe() +
         "; expected a value (object, array, string, number, true, false or "
         "null)");
  }

  bool Literal(const char* word) {
    const std::string w(word);
    if (text_.compare(pos_, w.size(), w) != 0) return false;
    pos_ += w.size();
    return true;
  }

  JsonValue ObjectValue(int depth) {
    ++pos_;  // {
    std::vector<std::pair<std::string, JsonValue>> members;
    SkipSpace();
    if (pos_ < text_.size() && text_[pos_] == '}') {
      ++pos_;
      return JsonValue::Object(std::move(members));
    }
    while (true) {
      SkipSpace();
      if (pos_ >= text_.size() || text_[pos_] != '"') {
        Fail("unexpected " + Describe() + "; expected a key in double quotes");
      }
      std::string key = StringValue();
      SkipSpace();
      if (pos_ >= text_.size() || text_[pos_] != ':') {
        Fail("unexpected " + Describe() + " after the key \"" + key +
             "\"; expected ':'");
      }
      ++pos_;
      SkipSpace();
      JsonValue v = Value(depth + 1);
      members.emplace_back(std::move(key), std::move(v));
      SkipSpace();
      if (pos_ < text_.size() && text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (pos_ < text_.size() && text_[pos_] == '}') {
        ++pos_;
        return JsonValue::Object(std::move(members));
      }
      Fail("unexpected " + Describe() + " in an object; expected ',' or '}'");
    }
  }

  JsonValue ArrayValue(int depth) {
    ++pos_;  // [
    std::vector<JsonValue> items;
    SkipSpace();
    if (pos_ < text_.size() && text_[pos_] == ']') {
      ++pos_;
      return JsonValue::Array(std::move(items));
    }
    while (true) {
      SkipSpace();
      items.push_back(Value(depth + 1));
      SkipSpace();
      if (pos_ < text_.size() && text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (pos_ < text_.size() && text_[pos_] == ']') {
        ++pos_;
        return JsonValue::Array(std::move(items));
      }
      Fail("unexpected " + Describe() + " in an array; expected ',' or ']'");
    }
  }

  unsigned Hex4() {
    unsigned u = 0;
    for (int k = 0; k < 4; ++k) {
      if (pos_ >= text_.size()) Fail("unexpected end of file in \\u escape");
      const char c = text_[pos_];
      u <<= 4;
      if (c >= '0' && c <= '9') {
        u |= c - '0';
      } else if (c >= 'a' && c <= 'f') {
        u |= c - 'a' + 10;
      } else if (c >= 'A' && c <= 'F') {
        u |= c - 'A' + 10;
      } else {
        Fail("unexpected " + Describe() +
             " in a \\u escape; expected 4 hexadecimal digits");
      }
      ++pos_;
    }
    return u;
  }

  static void AppendUtf8(unsigned cp, std::string* out) {
    if (cp < 0x80) {
      *out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      *out += static_cast<char>(0xC0 | (cp >> 6));
      *out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      *out += static_cast<char>(0xE0 | (cp >> 12));
      *out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      *out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      *out += static_cast<char>(0xF0 | (cp >> 18));
      *out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      *out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      *out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  std::string StringValue() {
    ++pos_;  // "
    std::string s;
    while (true) {
      if (pos_ >= text_.size()) {
        Fail("unexpected end of file in a string; expected a closing '\"'");
      }
      const char c = text_[pos_];
      if (c == '"') {
        ++pos_;
        return s;
      }
      if (static_cast<unsigned char>(c) < 0x20) {
        Fail("unexpected " + Describe() +
             " in a string; expected it escaped (\\n, \\t, \\u00XX)");
      }
      if (c != '\\') {
        s += c;
        ++pos_;
        continue;
      }
      ++pos_;
      if (pos_ >= text_.size()) Fail("unexpected end of file after '\\'");
      const char e = text_[pos_++];
      switch (e) {
        case '"':
          s += '"';
          break;
        case '\\':
          s += '\\';
          break;
        case '/':
          s += '/';
          break;
        case 'b':
          s += '\b';
          break;
        case 'f':
          s += '\f';
          break;
        case 'n':
          s += '\n';
          break;
        case 'r':
          s += '\r';
          break;
        case 't':
          s += '\t';
          break;
        case 'u': {
          unsigned cp = Hex4();
          if (cp >= 0xD800 && cp <= 0xDBFF) {
            if (text_.compare(pos_, 2, "\\u") != 0) {
              Fail("a high surrogate \\u escape not followed by a low one");
            }
            pos_ += 2;
            const unsigned low = Hex4();
            if (low < 0xDC00 || low > 0xDFFF) {
              Fail("a high surrogate \\u escape not followed by a low one");
            }
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
            Fail("a low surrogate \\u escape without a high one before it");
          }
          AppendUtf8(cp, &s);
          break;
        }
        default:
          --pos_;
          Fail("unknown escape '\\" + std::string(1, e) +
               "'; expected one of \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\uXXXX");
      }
    }
  }

  JsonValue NumberValue() {
    const size_t start = pos_;
    auto digits = [&]() {
      const size_t from = pos_;
      while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') {
        ++pos_;
      }
      return pos_ - from;
    };
    if (text_[pos_] == '-') ++pos_;
    if (pos_ < text_.size() && text_[pos_] == '0') {
      ++pos_;
      if (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') {
        Fail("a number with a leading zero; expected no leading zeros");
      }
    } else if (digits() == 0) {
      Fail("unexpected " + Describe() + " in a number; expected a digit");
    }
    if (pos_ < text_.size() && text_[pos_] == '.') {
      ++pos_;
      if (digits() == 0) {
        Fail("unexpected " + Describe() +
             " after the decimal point; expected a digit");
      }
    }
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      ++pos_;
      if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) {
        ++pos_;
      }
      if (digits() == 0) {
        Fail("unexpected " + Describe() + " in an exponent; expected a digit");
      }
    }
    const std::string number = text_.substr(start, pos_ - start);
    // strtod is locale-dependent only in the decimal point; JSON numbers
    // use '.', as does the "C" locale the program runs in.
    return JsonValue::Number(std::strtod(number.c_str(), nullptr));
  }

  const std::string& text_;
  const std::string& source_;
  size_t pos_ = 0;
};

}  // namespace

JsonValue ParseJson(const std::string& text, const std::string& source) {
  return Parser(text, source).Document();
}

JsonValue ReadJsonFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot be read (" + std::strerror(errno) + ")");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  return ParseJson(ss.str(), path);
}

}  // namespace report
}  // namespace hydrofit
