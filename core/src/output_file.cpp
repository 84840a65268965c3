#include "cmcl/core/output_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <string>

namespace cmcl {
namespace {

constexpr std::size_t kBufferBytes = 1 << 16;

/// The temporaries being written, so that a process ended by SIGTERM, SIGINT or SIGHUP removes
/// them before it dies (docs/reliability.md): their names, one slot each, set and cleared atomically.
constexpr std::size_t kSlots = 512;
std::atomic<const char*> g_temporaries[kSlots];

extern "C" void remove_temporaries_and_die(int signal) {
  for (auto& slot : g_temporaries) {
    if (const char* name = slot.load()) ::unlink(name);  // async-signal-safe
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

/// Installs the handler once, for the signals whose action is still the default.
void install_cleanup_handler() {
  static const bool installed = [] {
    for (const int s : {SIGTERM, SIGINT, SIGHUP}) {
      struct sigaction current {};
      if (::sigaction(s, nullptr, &current) == 0 && current.sa_handler == SIG_DFL) std::signal(s, remove_temporaries_and_die);
    }
    return true;
  }();
  (void)installed;
}

std::string os_reason(int error) { return std::strerror(error); }

/// A hidden name beside `path`, unique to this process and file object.
std::filesystem::path temporary_beside(const std::filesystem::path& path, const void* owner) {
  const std::string tag = std::to_string(::getpid()) + "-" + std::to_string(reinterpret_cast<std::uintptr_t>(owner) % 100000007);
  return path.parent_path() / ("." + path.filename().string() + ".partial-" + tag);
}

}  // namespace

RemovedOnSignal::RemovedOnSignal(std::filesystem::path path) : name_(path.string()), slot_(kSlots) {
  install_cleanup_handler();
  for (std::size_t i = 0; i < kSlots; ++i) {
    const char* empty = nullptr;
    if (g_temporaries[i].compare_exchange_strong(empty, name_.c_str())) {
      slot_ = i;
      return;
    }
  }
}

RemovedOnSignal::~RemovedOnSignal() {
  if (slot_ < kSlots) g_temporaries[slot_].store(nullptr);
}

OutputFile::OutputFile(std::filesystem::path path, Durability durability) : path_(std::move(path)), durability_(durability) {
  if (path_.filename().empty()) throw WriteError(path_, "not a file name");
  struct stat existing {};
  if (::stat(path_.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode)) {
    // A device or pipe (/dev/stdout, /dev/full): written in place, as nothing can be renamed over it.
    if (S_ISDIR(existing.st_mode)) throw WriteError(path_, "is a folder");
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) throw WriteError(path_, os_reason(errno));
    return;
  }
  temporary_ = temporary_beside(path_, this);
  guard_ = std::make_unique<RemovedOnSignal>(temporary_);
  fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw WriteError(path_, os_reason(errno));
  buffer_.reserve(kBufferBytes);
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) {
    ::close(fd_);
    if (!temporary_.empty()) ::unlink(temporary_.c_str());
  }
}

void OutputFile::write(std::string_view bytes) {
  if (fd_ < 0) throw WriteError(path_, "written after it was committed");
  if (buffer_.size() + bytes.size() > kBufferBytes) flush();
  if (bytes.size() >= kBufferBytes) {
    buffer_.assign(bytes);
    flush();
  } else {
    buffer_.append(bytes);
  }
}

void OutputFile::flush() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw WriteError(path_, os_reason(n < 0 ? errno : ENOSPC));
    done += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void OutputFile::commit() {
  if (fd_ < 0) throw WriteError(path_, "committed twice");
  flush();
  const bool in_place = temporary_.empty();
  if (!in_place && durability_ == Durability::kSynced && ::fsync(fd_) != 0) throw WriteError(path_, os_reason(errno));
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0 && !in_place) {
    const int error = errno;
    ::unlink(temporary_.c_str());
    throw WriteError(path_, os_reason(error));
  }
  if (in_place) return;
  if (::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary_.c_str());
    throw WriteError(path_, os_reason(error));
  }
  guard_.reset();
}

void write_file(const std::filesystem::path& path, std::string_view bytes, Durability durability) {
  OutputFile file(path, durability);
  file.write(bytes);
  file.commit();
}

}  // namespace cmcl
