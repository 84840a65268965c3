#pragma once
/// The error every loader of the project throws on bad input (maps, worlds, scenarios, logs, point
/// files, command-line paths): one type for every module, so the tools map it to exit code 2.

#include <stdexcept>
#include <string>

namespace cmcl {

/// Bad input: what() reads "file:line: key: problem" (line omitted when unknown,
/// key omitted when the problem is with the file as a whole). Command-line tools exit 2 on it.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, int line, const std::string& key, const std::string& problem)
      : std::runtime_error(format(file, line, key, problem)) {}
  InputError(const std::string& file, const std::string& key, const std::string& problem) : InputError(file, 0, key, problem) {}

 private:
  static std::string format(const std::string& file, int line, const std::string& key, const std::string& problem) {
    std::string text = file;
    if (line > 0) text += ":" + std::to_string(line);
    text += ": ";
    if (!key.empty()) text += key + ": ";
    return one_line(text + problem);
  }
  /// Control characters (a newline of a block scalar, a tab) as escapes: a message is one line.
  static std::string one_line(const std::string& text) {
    std::string out;
    for (const char c : text) {
      const auto u = static_cast<unsigned char>(c);
      if (c == '\n') {
        out += "\\n";
      } else if (u < 0x20 || u == 0x7f) {
        constexpr const char* kHex = "0123456789abcdef";
        out += "\\x";
        out += kHex[u >> 4];
        out += kHex[u & 0xf];
      } else {
        out += c;
      }
    }
    return out;
  }
};

}  // namespace cmcl
