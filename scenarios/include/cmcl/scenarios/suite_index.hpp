#pragma once
/// A suite's index.yaml (docs/scenario-format.md, "Suites"): comment lines saying how the suite
/// was made, then `scenarios:`, the list of its scenario files relative to the index's folder.

#include <string>
#include <vector>

namespace cmcl::scenarios {

/// The scenario files the index at `path` lists, as paths from the current folder, in its order.
/// Throws cmcl::InputError naming the file, line and key: not a map with exactly the key
/// `scenarios`, an entry that is not a file name, a file listed twice.
std::vector<std::string> read_suite_index(const std::string& path);

/// The text of an index: `comment` (lines, each written after "# "), then the files.
std::string suite_index_yaml(const std::vector<std::string>& comment, const std::vector<std::string>& files);

}  // namespace cmcl::scenarios
