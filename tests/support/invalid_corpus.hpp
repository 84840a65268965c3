#pragma once
// The invalid-input corpora under tests/data: every file names, on its first line, the message it
// must produce ("# expect: key: problem"); a file without that line must say "empty file".

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace cmcl::testing {

struct CorpusCase {
  std::filesystem::path file;
  std::string expected;  ///< a part of the error message
};

/// The .yaml files of `dir`, sorted, with their expected messages.
inline std::vector<CorpusCase> invalid_corpus(const std::filesystem::path& dir) {
  std::vector<CorpusCase> cases;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    const std::string tag = "# expect: ";
    cases.push_back({entry.path(), first.rfind(tag, 0) == 0 ? first.substr(tag.size()) : "empty file"});
  }
  std::sort(cases.begin(), cases.end(), [](const auto& a, const auto& b) { return a.file < b.file; });
  return cases;
}

}  // namespace cmcl::testing
