#pragma once
/// The one way the project writes a file (docs/reliability.md): into a temporary beside the
/// final name, every write checked, flushed and closed (and synced to disk for results), then
/// renamed over the final name. A reader therefore sees the old file or the whole new one,
/// never a part; a failed write leaves nothing under the final name. A path that exists and is
/// not a regular file (a device such as /dev/stdout, a pipe) is written in place.

#include <cstddef>
#include <filesystem>
#include <memory>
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

/// While it lives, `path` is removed when the process is ended by SIGTERM, SIGINT or SIGHUP (a
/// handler installed at the first use, for signals whose action is still the default): the guard
/// of a temporary that must not outlive its writer (docs/reliability.md). Up to 512 at once; more
/// are left for their owner, or the next cmcl eval in their folder, to remove.
class RemovedOnSignal {
 public:
  explicit RemovedOnSignal(std::filesystem::path path);
  ~RemovedOnSignal();
  RemovedOnSignal(const RemovedOnSignal&) = delete;
  RemovedOnSignal& operator=(const RemovedOnSignal&) = delete;

 private:
  std::string name_;  ///< its bytes are what the handler reads
  std::size_t slot_;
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
  std::unique_ptr<RemovedOnSignal> guard_;  ///< of the temporary, until it is renamed or removed
  std::string buffer_;
};

/// Writes `bytes` as the whole content of `path` through an OutputFile.
void write_file(const std::filesystem::path& path, std::string_view bytes, Durability durability = Durability::kSynced);

}  // namespace cmcl
