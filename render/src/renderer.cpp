#include "cmcl/render/renderer.hpp"

#include "cmcl/render/media.hpp"

namespace cmcl::render {

struct OffscreenRenderer::Impl {
  std::unique_ptr<media::GlContext> context;
};

OffscreenRenderer::OffscreenRenderer() : impl_(std::make_unique<Impl>()) { impl_->context = media::backend().gl_context(); }

OffscreenRenderer::~OffscreenRenderer() = default;

std::string OffscreenRenderer::gl_renderer() const { return impl_->context->renderer_name(); }

cv::Mat OffscreenRenderer::render(const Scene& scene) {
  cv::Mat image;
  render(scene, image);
  return image;
}

void OffscreenRenderer::render(const Scene& scene, cv::Mat& image) { impl_->context->render(scene, image); }

}  // namespace cmcl::render
