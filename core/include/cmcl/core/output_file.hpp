#pragma once
/// The one way the project writes a file (docs/reliability.md): into a temporary beside the
/// final name, every write checked, flushed and closed (and synced to disk for results), then
/// renamed over the final name. A reader therefore sees the old file or the whole new one,
/// never a part; a failed write leaves nothing under the final name. A path that exists and is
/// not a regular file (a device such as /dev/stdout, a pipe) is written in place.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace cmcl {

/// A write that failed: what() reads "path: cannot write: reason" with the OS's reason
/// (e.g. "No space left on device"). Command-line tools exit 1 on it.
class WriteError : public std::runtime_error {
 public:
  WriteError(const std::filesystem::path& path, const std::string& reason)
      : std::runtime_error(path.string() + ": cannot write: " + reason) {}
};

/// Whether the file is forced to the disk before it is renamed into place.
enum class Durability {
  kSynced,  ///< fsync before the rename: results, logs, anything a resume trusts
  kAtomic,  ///< rename only: pictures and other outputs that are cheap to redo
};

/// A file written in pieces that appears under `path` only at commit(); destroyed without a
/// commit (an error, an exception), it removes its temporary and `path` is untouched.
class OutputFile {
 public:
  explicit OutputFile(std::filesystem::path path, Durability durability = Durability::kSynced);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// Appends `bytes` (buffered); throws WriteError.
  void write(std::string_view bytes);
  /// Flushes, syncs as asked, closes and renames into place; throws WriteError.
  void commit();

 private:
  void flush();

  std::filesystem::path path_;
  std::filesystem::path temporary_;
  Durability durability_;
  int fd_ = -1;
  std::size_t slot_ = static_cast<std::size_t>(-1);  ///< where the temporary's name is held for a signal's cleanup
  std::string buffer_;
};

/// Writes `bytes` as the whole content of `path` through an OutputFile.
void write_file(const std::filesystem::path& path, std::string_view bytes, Durability durability = Durability::kSynced);

}  // namespace cmcl
