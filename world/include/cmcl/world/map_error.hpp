#pragma once
/// The error every map, world and scenario loader throws on bad input.

#include <stdexcept>
#include <string>

namespace cmcl::world {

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
    return text + problem;
  }
};

}  // namespace cmcl::world
