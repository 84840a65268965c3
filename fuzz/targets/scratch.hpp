#pragma once
/// Files for the loaders that only take paths: one folder per process, removed at exit.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace cmcl::fuzz {

/// The folder of this process under the system's temporary folder.
const std::filesystem::path& scratch_dir();

/// Writes `bytes` as `name` in `scratch_dir()`, replacing it; returns the file's path.
std::string write_scratch_file(const std::string& name, std::span<const std::uint8_t> bytes);

}  // namespace cmcl::fuzz
