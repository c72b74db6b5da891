// The one reader of the core's JSON formats (scenes, tasks, manifests): a parsed document that
// can tell the line any field starts on, and a reader of an object's fields whose every error
// is an InputError naming the file, the line and the field ("doors[0].width").
#pragma once

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

namespace modus {

class JsonDocument {
 public:
  // Parses; invalid JSON is an InputError at the line where parsing stopped.
  JsonDocument(std::string text, std::string source);
  const nlohmann::json& root() const { return root_; }
  const std::string& source() const { return source_; }
  // The line the value at `path` ("" for the whole document, "goal.position[1]") starts on; 0
  // when there is no such value.
  int line_of(const std::string& path) const;

 private:
  std::string text_, source_;
  nlohmann::json root_;
};

// The fields of one JSON object of a document, at `path` (for messages).
class JsonFields {
 public:
  // InputError when the value is not an object.
  JsonFields(const JsonDocument& document, const nlohmann::json& object, std::string path);
  // The whole document, which must be an object.
  explicit JsonFields(const JsonDocument& document) : JsonFields(document, document.root(), "") {}

  // "field 'doors[0].width' must be positive", at the field's line (else the object's).
  [[noreturn]] void fail(const std::string& field, const std::string& what) const;
  std::string at(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& path() const { return path_; }
  bool has(const char* key) const { return j_.contains(key); }
  const nlohmann::json& get(const char* key) const;  // fails when missing
  JsonFields object(const char* key) const { return JsonFields(doc_, get(key), at(key)); }
  // An array (fails otherwise); its elements' paths are at(key) + "[i]".
  const nlohmann::json& array(const char* key) const;

  double number(const char* key) const { return number_of(get(key), at(key)); }
  double number(const char* key, double fallback) const { return has(key) ? number(key) : fallback; }
  double positive(const char* key, double fallback) const;
  // A whole number within [lo, hi].
  int integer(const char* key, int fallback, int lo, int hi) const;
  std::string text(const char* key) const { return text_of(get(key), at(key)); }
  std::string text(const char* key, const std::string& fallback) const { return has(key) ? text(key) : fallback; }
  // An [x, z] pair.
  std::pair<double, double> pair(const char* key) const;
  // One of a few words.
  std::string choice(const char* key, const std::string& fallback, std::initializer_list<const char*> allowed) const;

  // A value anywhere in the document, named `field` in errors.
  double number_of(const nlohmann::json& v, const std::string& field) const;
  std::string text_of(const nlohmann::json& v, const std::string& field) const;

 private:
  const JsonDocument& doc_;
  const nlohmann::json& j_;
  std::string path_;
};

}  // namespace modus
