#pragma once
// The invalid-input corpora under tests/data: every file names, on its first line, the message it
// must produce ("# expect: key: problem"); a file without that line must say "empty file".

#include "cmcl/core/input_error.hpp"

#include <gtest/gtest.h>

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

/// Loads every file of the corpus in `dir` with `load`, which must throw cmcl::InputError with a
/// one-line message that starts with the file's path and holds its expected part; returns the
/// number of files tried.
template <class Load>
int expect_corpus_errors(const std::filesystem::path& dir, Load load) {
  int cases = 0;
  for (const auto& [path, expected] : invalid_corpus(dir)) {
    SCOPED_TRACE(path.filename().string());
    try {
      load(path.string());
      ADD_FAILURE() << "no error";
    } catch (const cmcl::InputError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(path.string() + ":", 0), 0u) << message;
      EXPECT_NE(message.find(expected), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
    ++cases;
  }
  return cases;
}

}  // namespace cmcl::testing
