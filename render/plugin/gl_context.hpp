#pragma once
/// The media plugin's OpenGL context (OSMesa).

#include "cmcl/render/media.hpp"

#include <memory>

namespace cmcl::render {

/// Throws std::runtime_error when OSMesa cannot create or bind a context.
std::unique_ptr<media::GlContext> make_gl_context();

}  // namespace cmcl::render
