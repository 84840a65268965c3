#include "cmcl/render/media.hpp"
#include "cmcl/core/media_plugin.hpp"

namespace cmcl::render::media {

const Backend& backend() {
  static const Backend* const loaded = reinterpret_cast<decltype(&cmcl_media_backend)>(media_plugin_symbol("cmcl_media_backend"))();
  return *loaded;
}

}  // namespace cmcl::render::media
