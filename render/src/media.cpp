#include "cmcl/render/media.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>

namespace cmcl::render::media {
namespace {

/// cmcl_media.so beside the running executable (symbolic links resolved).
std::filesystem::path plugin_path() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cmcl_media.so: cannot find the running executable's folder: " + error.message());
  return exe.parent_path() / "cmcl_media.so";
}

const Backend* load() {
  const std::filesystem::path path = plugin_path();
  // Never closed: the backend and everything it made live until the process ends.
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* reason = ::dlerror();
    throw std::runtime_error(std::string("cannot load cmcl's media plugin (drawing, images and video): ") +
                             (reason != nullptr ? reason : path.string()) + " (it is built with cmcl, into the folder of the executable)");
  }
  using Entry = const Backend* (*)();
  const auto entry = reinterpret_cast<Entry>(::dlsym(handle, "cmcl_media_backend"));
  if (entry == nullptr) throw std::runtime_error(path.string() + ": not a cmcl media plugin (no cmcl_media_backend)");
  return entry();
}

}  // namespace

const Backend& backend() {
  static const Backend* const loaded_backend = load();  // once, thread-safe; a failed load is tried again
  return *loaded_backend;
}

}  // namespace cmcl::render::media
