#pragma once
/// The media plugin, `cmcl_media.so` in the folder of the running executable (built with it; or
/// where the host says): the
/// heavy libraries of drawing, image files and video (OSMesa with LLVM, OpenCV's codecs with GDAL,
/// GStreamer, FFmpeg: about 230 shared libraries), loaded the first time one of them is needed,
/// so that a command that needs none starts in a few milliseconds (docs/architecture.md).

#include <filesystem>

namespace cmcl {

/// Where the plugin is for a host that is not one of cmcl's executables (the Python module, whose
/// plugin lies beside it); effective when called before the plugin's first use. Thread-safe.
void set_media_plugin_dir(const std::filesystem::path& dir);

/// The plugin's exported symbol `name`, the plugin loaded once per process (thread-safe). Throws
/// std::runtime_error naming the file and the loader's reason when it cannot be loaded or lacks
/// the symbol.
void* media_plugin_symbol(const char* name);

}  // namespace cmcl
