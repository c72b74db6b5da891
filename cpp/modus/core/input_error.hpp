// The one error type for bad input: it names where the problem is (file and line, or a
// field of a JSON document) so that every front end can report it the same way.
#pragma once

#include <stdexcept>
#include <string>

namespace modus {

class InputError : public std::runtime_error {
 public:
  InputError(std::string source, int line, const std::string& message)
      : std::runtime_error(format(source, line, message)), source_(std::move(source)), line_(line) {}
  const std::string& source() const { return source_; }
  int line() const { return line_; }

 private:
  static std::string format(const std::string& source, int line, const std::string& message) {
    std::string where = source;
    if (line > 0) where += ":" + std::to_string(line);
    return where.empty() ? message : where + ": " + message;
  }
  std::string source_;
  int line_;
};

}  // namespace modus
