#include "modus/io/bvh.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>

#include "modus/core/input_error.hpp"

namespace modus {
namespace {

// Reads a BVH file token by token, remembering the line each token came from.
class Tokenizer {
 public:
  Tokenizer(const std::string& text, const std::string& source) : text_(text), source_(source) {}

  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  std::string next(const char* what) {
    skip_space();
    if (pos_ >= text_.size()) fail("unexpected end of file, expected " + std::string(what));
    const size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  // The rest of the current line, trimmed (joint names may contain spaces).
  std::string rest_of_line(const char* what) {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
    const size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r') ++pos_;
    std::string s = text_.substr(start, pos_ - start);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    if (s.empty()) fail("missing " + std::string(what));
    return s;
  }
  void expect(const char* word) {
    const std::string t = next(word);
    if (t != word) fail("expected '" + std::string(word) + "', found '" + t + "'");
  }
  double number(const char* what) { return to_number(next(what), what); }
  double to_number(const std::string& t, const char* what) {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE)
      fail("'" + t + "' is not a number (" + std::string(what) + ")");
    if (!std::isfinite(v)) fail("'" + t + "' is not a finite number (" + std::string(what) + ")");
    return v;
  }
  int line() const { return line_; }
  size_t position() const { return pos_; }
  [[noreturn]] void fail(const std::string& message) const { throw InputError(source_, line_, message); }

  // Moves to the next non-empty line and gives its range in the text; false at end of file.
  bool next_line(size_t& begin, size_t& end) {
    while (pos_ < text_.size()) {
      if (text_[pos_] == '\n') ++line_;
      begin = pos_ + (text_[pos_] == '\n' ? 1 : 0);
      end = text_.find('\n', begin);
      if (end == std::string::npos) end = text_.size();
      pos_ = end;
      for (size_t i = begin; i < end; ++i)
        if (text_[i] != ' ' && text_[i] != '\t' && text_[i] != '\r') return true;
    }
    return false;
  }
  const char* data() const { return text_.c_str(); }

 private:
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  const std::string& text_;
  const std::string& source_;
  size_t pos_ = 0;
  int line_ = 1;
};

Channel parse_channel(Tokenizer& tok) {
  const std::string t = tok.next("channel name");
  static const char* names[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
  for (int i = 0; i < 6; ++i)
    if (t == names[i]) return static_cast<Channel>(i);
  tok.fail("unknown channel '" + t + "'");
}

Vec3 parse_offset(Tokenizer& tok) {
  tok.expect("OFFSET");
  const double x = tok.number("OFFSET x"), y = tok.number("OFFSET y"), z = tok.number("OFFSET z");
  return {x, y, z};
}

void parse_joint(Tokenizer& tok, BvhFile& file, int parent) {
  Joint joint;
  joint.name = tok.rest_of_line("joint name");
  joint.parent = parent;
  tok.expect("{");
  joint.offset = parse_offset(tok);
  tok.expect("CHANNELS");
  const double count = tok.number("channel count");
  if (count < 0 || count > 6 || count != std::floor(count)) tok.fail("channel count must be 0 to 6");
  std::vector<Channel> channels;
  for (int i = 0; i < static_cast<int>(count); ++i) channels.push_back(parse_channel(tok));
  const int index = file.skeleton.size();
  file.skeleton.joints.push_back(joint);
  file.channels.push_back(channels);
  for (;;) {
    const std::string t = tok.next("JOINT, End Site or }");
    if (t == "}") return;
    if (t == "JOINT") {
      parse_joint(tok, file, index);
    } else if (t == "End") {
      tok.expect("Site");
      tok.expect("{");
      file.skeleton.joints[index].end_site = parse_offset(tok);
      file.skeleton.joints[index].has_end_site = true;
      tok.expect("}");
    } else {
      tok.fail("unknown keyword '" + t + "' in joint '" + joint.name + "'");
    }
  }
}

std::string channel_name(Channel c) {
  static const char* names[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
  return names[static_cast<int>(c)];
}

}  // namespace

int BvhFile::channel_count() const {
  int n = 0;
  for (const auto& c : channels) n += static_cast<int>(c.size());
  return n;
}

BvhFile parse_bvh(const std::string& text, const std::string& source) {
  Tokenizer tok(text, source);
  BvhFile file;
  tok.expect("HIERARCHY");
  tok.expect("ROOT");
  parse_joint(tok, file, -1);
  const std::string t = tok.next("MOTION");
  if (t == "ROOT") tok.fail("more than one ROOT is not supported");
  if (t != "MOTION") tok.fail("unknown keyword '" + t + "', expected MOTION");
  tok.expect("Frames:");
  const double frames = tok.number("frame count");
  if (frames < 0 || frames != std::floor(frames) || frames > 1e7) tok.fail("invalid frame count");
  file.frames = static_cast<int>(frames);
  tok.expect("Frame");
  tok.expect("Time:");
  file.frame_time = tok.number("frame time");
  if (!(file.frame_time > 0.0)) tok.fail("frame time must be positive");

  const int n = file.channel_count();
  file.values.reserve(static_cast<size_t>(file.frames) * n);
  size_t begin = 0, end = 0;
  for (int f = 0; f < file.frames; ++f) {
    if (!tok.next_line(begin, end))
      tok.fail("truncated: 'Frames: " + std::to_string(file.frames) + "' but the file ends after " + std::to_string(f) +
               " frames");
    if (f == 0) file.first_motion_line = tok.line();
    // Numbers are read in place (strtod stops at the white space after each): the motion is
    // most of a BVH file, and copying every token made parsing slow in WebAssembly.
    const char* p = tok.data() + begin;
    const char* const line_end = tok.data() + end;
    int count = 0;
    for (;;) {
      while (p < line_end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
      if (p >= line_end) break;
      const char* token_end = p;
      while (token_end < line_end && *token_end != ' ' && *token_end != '\t' && *token_end != '\r') ++token_end;
      if (count < n) {
        errno = 0;
        char* stop = nullptr;
        const double v = std::strtod(p, &stop);
        if (stop != token_end || errno == ERANGE || !std::isfinite(v))
          file.values.push_back(tok.to_number(std::string(p, token_end), "channel value"));  // throws the message
        else
          file.values.push_back(v);
      }
      ++count;
      p = token_end;
    }
    if (count != n)
      tok.fail("frame " + std::to_string(f) + " has " + std::to_string(count) + " values, the hierarchy declares " +
               std::to_string(n) + " channels");
  }
  if (tok.next_line(begin, end)) tok.fail("more frames than 'Frames: " + std::to_string(file.frames) + "' declares");
  return file;
}

std::string write_bvh(const BvhFile& file) {
  std::ostringstream out;
  out.precision(9);
  const Skeleton& s = file.skeleton;
  // Children lists, to write the hierarchy depth-first.
  std::vector<std::vector<int>> children(s.size());
  for (int i = 1; i < s.size(); ++i) children[s.joints[i].parent].push_back(i);
  auto indent = [&](int depth) { return std::string(static_cast<size_t>(depth), '\t'); };
  auto offset = [](const Vec3& v) {
    std::ostringstream o;
    o.precision(9);
    o << "OFFSET " << v.x() << " " << v.y() << " " << v.z();
    return o.str();
  };
  std::function<void(int, int)> write_joint = [&](int j, int depth) {
    const Joint& joint = s.joints[j];
    out << indent(depth) << (joint.parent < 0 ? "ROOT " : "JOINT ") << joint.name << "\n" << indent(depth) << "{\n";
    out << indent(depth + 1) << offset(joint.offset) << "\n";
    out << indent(depth + 1) << "CHANNELS " << file.channels[j].size();
    for (Channel c : file.channels[j]) out << " " << channel_name(c);
    out << "\n";
    for (int c : children[j]) write_joint(c, depth + 1);
    if (joint.has_end_site) {
      out << indent(depth + 1) << "End Site\n" << indent(depth + 1) << "{\n";
      out << indent(depth + 2) << offset(joint.end_site) << "\n" << indent(depth + 1) << "}\n";
    }
    out << indent(depth) << "}\n";
  };
  out << "HIERARCHY\n";
  write_joint(0, 0);
  out << "MOTION\nFrames: " << file.frames << "\nFrame Time: " << file.frame_time << "\n";
  const int n = file.channel_count();
  for (int f = 0; f < file.frames; ++f) {
    for (int c = 0; c < n; ++c) out << (c ? " " : "") << file.values[static_cast<size_t>(f) * n + c];
    out << "\n";
  }
  return out.str();
}

}  // namespace modus
