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
    return text + problem;
  }
};

}  // namespace cmcl
