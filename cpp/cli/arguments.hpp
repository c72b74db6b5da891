// Command-line options: `--name value`, repeated options, flags and positionals.
#pragma once

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace modus::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The whole of `text` as a number (no trailing characters), or false.
inline bool parse_double(const std::string& text, double& out) {
  size_t used = 0;
  try {
    out = std::stod(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used > 0 && used == text.size();
}

class Arguments {
 public:
  // `valued` lists the options that take a value; any other `--x` is a flag.
  Arguments(int argc, char** argv, int first, const std::vector<std::string>& valued,
            const std::vector<std::string>& flags) {
    for (int i = first; i < argc; ++i) {
      const std::string a = argv[i];
      if (a.rfind("--", 0) != 0) {
        positional_.push_back(a);
        continue;
      }
      const std::string name = a.substr(2);
      if (std::find(valued.begin(), valued.end(), name) != valued.end()) {
        if (i + 1 >= argc) throw UsageError("option " + a + " needs a value");
        values_[name].push_back(argv[++i]);
      } else if (std::find(flags.begin(), flags.end(), name) != flags.end()) {
        values_[name].push_back("");
      } else {
        throw UsageError("unknown option " + a);
      }
    }
  }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::vector<std::string> all(const std::string& name) const {
    auto it = values_.find(name);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
  }
  std::string value(const std::string& name, const std::string& fallback) const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second.back();
  }
  double number(const std::string& name, double fallback, double lo, double hi) const {
    if (!has(name)) return fallback;
    const std::string v = value(name, "");
    double d = 0;
    if (!parse_double(v, d) || !(d >= lo && d <= hi))
      throw UsageError("--" + name + " must be a number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                       ", not '" + v + "'");
    return d;
  }
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

}  // namespace modus::cli
