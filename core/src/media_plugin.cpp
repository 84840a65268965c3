#include "cmcl/core/media_plugin.hpp"
#include "cmcl/core/image_codec.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>

namespace cmcl {
namespace {

std::mutex host_dir_mutex;
std::filesystem::path host_dir;  ///< set_media_plugin_dir's, empty: the executable's folder

/// cmcl_media.so in the host's folder, or beside the running executable (symbolic links resolved).
std::filesystem::path plugin_path() {
  {
    const std::lock_guard lock(host_dir_mutex);
    if (!host_dir.empty()) return host_dir / "cmcl_media.so";
  }
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cmcl_media.so: cannot find the running executable's folder: " + error.message());
  return exe.parent_path() / "cmcl_media.so";
}

void* load() {
  const std::filesystem::path path = plugin_path();
  // Never closed: what the plugin made lives until the process ends.
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* reason = ::dlerror();
    throw std::runtime_error(std::string("cannot load cmcl's media plugin (drawing, images and video): ") +
                             (reason != nullptr ? reason : path.string()) + " (it is built with cmcl, into the folder of the executable)");
  }
  return handle;
}

}  // namespace

void set_media_plugin_dir(const std::filesystem::path& dir) {
  const std::lock_guard lock(host_dir_mutex);
  host_dir = dir;
}

void* media_plugin_symbol(const char* name) {
  static void* const handle = load();  // once, thread-safe; a failed load is tried again
  void* symbol = ::dlsym(handle, name);
  if (symbol == nullptr) throw std::runtime_error(plugin_path().string() + ": not a cmcl media plugin (no " + name + ")");
  return symbol;
}

const ImageCodec& image_codec() {
  static const ImageCodec* const codec = reinterpret_cast<decltype(&cmcl_image_codec)>(media_plugin_symbol("cmcl_image_codec"))();
  return *codec;
}

}  // namespace cmcl
