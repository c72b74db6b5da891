#include "modus/io/json_document.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "modus/core/input_error.hpp"

namespace modus {
namespace {

// Coordinates and sizes beyond this are input errors, not places (10 km).
constexpr double kLargestNumber = 1e4;

}  // namespace

JsonDocument::JsonDocument(std::string text, std::string source) : text_(std::move(text)), source_(std::move(source)) {
  try {
    root_ = nlohmann::json::parse(text_);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann reports a byte offset; turn it into a line for the message.
    const size_t byte = std::min(e.byte, text_.size());
    const int line =
        1 + static_cast<int>(std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(byte), '\n'));
    const std::string what = e.what();
    const size_t colon = what.rfind(": ");
    throw InputError(source_, line, "invalid JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2)));
  }
}

int JsonDocument::line_of(const std::string& target) const {
  // A walk over the (valid) text that keeps the path of the container it is in, iterative so
  // that deep nesting cannot overflow the stack.
  struct Container {
    bool object;
    std::string path;
    int index = 0;         // arrays: the element being read
    std::string key;       // objects: the member being read
    bool want_key = true;  // objects: a string now is a key
  };
  std::vector<Container> stack;
  int line = 1;
  const std::string& t = text_;
  auto value_path = [&]() -> std::string {
    if (stack.empty()) return "";
    const Container& c = stack.back();
    if (!c.object) return c.path + "[" + std::to_string(c.index) + "]";
    return c.path.empty() ? c.key : c.path + "." + c.key;
  };
  for (size_t i = 0; i < t.size(); ++i) {
    const char ch = t[i];
    if (ch == '\n') {
      ++line;
      continue;
    }
    if (ch == ' ' || ch == '\t' || ch == '\r' || ch == ':') continue;
    if (ch == ',') {
      if (!stack.empty()) {
        if (stack.back().object)
          stack.back().want_key = true;
        else
          stack.back().index++;
      }
      continue;
    }
    if (ch == '}' || ch == ']') {
      if (!stack.empty()) stack.pop_back();
      continue;
    }
    if (ch == '"') {
      std::string s;
      for (++i; i < t.size() && t[i] != '"'; ++i) {
        if (t[i] == '\\' && i + 1 < t.size()) ++i;
        s += t[i];
      }
      if (!stack.empty() && stack.back().object && stack.back().want_key) {
        stack.back().key = s;
        stack.back().want_key = false;
        continue;
      }
      if (value_path() == target) return line;
      continue;
    }
    // A value starts here: an object, an array, a number or a literal.
    const std::string path = value_path();
    if (path == target) return line;
    if (ch == '{' || ch == '[') {
      stack.push_back({ch == '{', path});
      continue;
    }
    while (i + 1 < t.size() && std::string(",]}\n \t\r").find(t[i + 1]) == std::string::npos) ++i;
  }
  return 0;
}

JsonFields::JsonFields(const JsonDocument& document, const nlohmann::json& object, std::string path)
    : doc_(document), j_(object), path_(std::move(path)) {
  if (!j_.is_object()) fail(path_, "must be an object");
}

void JsonFields::fail(const std::string& field, const std::string& what) const {
  int line = doc_.line_of(field);
  if (line == 0) line = doc_.line_of(path_);
  const std::string message = field.empty() ? "the document " + what : "field '" + field + "' " + what;
  throw InputError(doc_.source(), line, message);
}

const nlohmann::json& JsonFields::get(const char* key) const {
  if (!j_.contains(key)) fail(at(key), "is missing");
  return j_[key];
}

const nlohmann::json& JsonFields::array(const char* key) const {
  const nlohmann::json& v = get(key);
  if (!v.is_array()) fail(at(key), "must be an array");
  return v;
}

double JsonFields::positive(const char* key, double fallback) const {
  const double v = number(key, fallback);
  if (!(v > 0.0)) fail(at(key), "must be positive");
  return v;
}

int JsonFields::integer(const char* key, int fallback, int lo, int hi) const {
  if (!has(key)) return fallback;
  const nlohmann::json& v = get(key);
  if (!v.is_number_integer() || v.get<double>() < lo || v.get<double>() > hi)
    fail(at(key), "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
  return v.get<int>();
}

std::pair<double, double> JsonFields::pair(const char* key) const {
  const nlohmann::json& v = get(key);
  if (!v.is_array() || v.size() != 2) fail(at(key), "must be an array [x, z] of two numbers");
  return {number_of(v[0], at(key) + "[0]"), number_of(v[1], at(key) + "[1]")};
}

std::string JsonFields::choice(const char* key, const std::string& fallback,
                               std::initializer_list<const char*> allowed) const {
  if (!has(key)) return fallback;
  const nlohmann::json& v = get(key);
  std::string list;
  for (const char* a : allowed) {
    if (v.is_string() && v.get<std::string>() == a) return a;
    list += (list.empty() ? "'" : ", '") + std::string(a) + "'";
  }
  fail(at(key), "must be one of " + list);
}

double JsonFields::number_of(const nlohmann::json& v, const std::string& field) const {
  if (!v.is_number()) fail(field, "must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(field, "must be finite");
  if (std::abs(d) > kLargestNumber) fail(field, "is out of range (more than 10 km)");
  return d;
}

std::string JsonFields::text_of(const nlohmann::json& v, const std::string& field) const {
  if (!v.is_string()) fail(field, "must be a string");
  return v.get<std::string>();
}

}  // namespace modus
