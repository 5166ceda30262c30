// The report's view of a JSON file: parsed by nlohmann::json (io/json.h,
// whose errors name the source, line and column) into JsonValue.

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
#include "io/json.h"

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

JsonValue FromJson(const json::Json& j) {
  switch (j.type()) {
    case json::Json::value_t::boolean:
      return JsonValue::Bool(j.get<bool>());
    case json::Json::value_t::number_integer:
    case json::Json::value_t::number_unsigned:
    case json::Json::value_t::number_float:
      return JsonValue::Number(j.get<double>());
    case json::Json::value_t::string:
      return JsonValue::String(j.get<std::string>());
    case json::Json::value_t::array: {
      std::vector<JsonValue> items;
      items.reserve(j.size());
      for (const json::Json& item : j) items.push_back(FromJson(item));
      return JsonValue::Array(std::move(items));
    }
    case json::Json::value_t::object: {
      std::vector<std::pair<std::string, JsonValue>> members;
      members.reserve(j.size());
      for (auto it = j.begin(); it != j.end(); ++it) {
        members.emplace_back(it.key(), FromJson(it.value()));
      }
      return JsonValue::Object(std::move(members));
    }
    default:
      return JsonValue();
  }
}

}  // namespace

// json::Parse bounds the nesting (200 levels), so FromJson's recursion is
// bounded too.
JsonValue ParseJson(const std::string& text, const std::string& source) {
  return FromJson(json::Parse(text, source));
}

JsonValue ReadJsonFile(const std::string& path) {
  return FromJson(json::ReadFile(path));
}

}  // namespace report
}  // namespace hydrofit
