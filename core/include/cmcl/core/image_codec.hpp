#pragma once
/// Image files (map images), read and written through the media plugin's codecs
/// (cmcl/core/media_plugin.hpp), as plain pixel arrays.

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace cmcl {

/// An image as its file stores it: `height` rows from the top, `width` pixels of `channels`
/// interleaved samples (BGR and BGRA order for colour), each 8 or 16 bits (native byte order).
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  /// 8 or 16; 0 for a file of any other depth (floating point, 32 bits), whose samples are left out.
  int sample_bits = 8;
  std::vector<std::uint8_t> samples;

  bool empty() const { return width == 0 || height == 0; }
  /// The sample of channel `channel` of pixel (column `col`, row `row`), as stored.
  int sample(int row, int col, int channel) const {
    const std::size_t i = (static_cast<std::size_t>(row) * width + col) * channels + channel;
    if (sample_bits == 16) {
      std::uint16_t v;
      std::memcpy(&v, samples.data() + 2 * i, 2);
      return v;
    }
    return samples[i];
  }
};

/// The codecs of the media plugin.
class ImageCodec {
 public:
  virtual ~ImageCodec() = default;
  /// The image file at `path` as stored; an empty image when it cannot be decoded.
  virtual Image read(const std::string& path) const = 0;
  /// `image` (8 bits per sample) in the format of `extension` (".png", ".pgm"); throws
  /// std::runtime_error with the codec's reason.
  virtual std::vector<std::uint8_t> encode(const std::string& extension, const Image& image) const = 0;
};

/// The plugin's codecs; throws std::runtime_error when the plugin cannot be loaded.
const ImageCodec& image_codec();

}  // namespace cmcl

/// The plugin's entry point for its codecs.
extern "C" const cmcl::ImageCodec* cmcl_image_codec();
