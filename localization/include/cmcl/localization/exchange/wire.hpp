#pragma once
/// Little-endian float32 reading and writing for exchange messages (docs/messages.md). The reader
/// never trusts its input: short buffers and non-finite numbers throw MessageError.

#include <bit>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace cmcl::localization {

/// Bytes that are not a valid message: truncated, corrupt, of an unknown version or method.
class MessageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws MessageError("message: <what>") unless `ok`.
inline void require_valid(bool ok, const char* what) {
  if (!ok) throw MessageError(std::string("message: ") + what);
}

class ByteWriter {
 public:
  void u8(std::uint8_t v) { bytes.push_back(v); }
  void u16(std::uint16_t v) { raw(v, 2); }
  void u32(std::uint32_t v) { raw(v, 4); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void f64(double v) { raw(std::bit_cast<std::uint64_t>(v), 8); }
  std::vector<std::uint8_t> bytes;

 private:
  void raw(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(raw(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(raw(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(raw(4)); }
  float f32() {
    const float v = std::bit_cast<float>(u32());
    if (!std::isfinite(v)) throw MessageError("message: non-finite value at byte " + std::to_string(pos_ - 4));
    return v;
  }
  double f64() {
    const double v = std::bit_cast<double>(raw(8));
    if (!std::isfinite(v)) throw MessageError("message: non-finite value at byte " + std::to_string(pos_ - 8));
    return v;
  }

 private:
  std::uint64_t raw(int n) {
    if (bytes_.size() - pos_ < static_cast<std::size_t>(n)) throw MessageError("message: truncated at byte " + std::to_string(pos_));
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(bytes_[pos_ + static_cast<std::size_t>(i)]) << (8 * i);
    pos_ += static_cast<std::size_t>(n);
    return v;
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
};

}  // namespace cmcl::localization
