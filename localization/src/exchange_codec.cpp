#include "cmcl/localization/exchange_codec.hpp"

#include "cmcl/localization/detection_noise.hpp"

#include <array>
#include <cmath>
#include <string>

namespace cmcl::localization {
namespace {

constexpr std::uint8_t kMagic[2] = {'C', 'X'};
constexpr std::size_t kHeaderBytes = 28;
constexpr std::uint32_t kMaxElements = 1u << 22;
/// The high bit of the method byte marks a reply, the next one a message that carries the
/// original's stale variance (two float32 after the count); codec tags stay below both.
constexpr std::uint8_t kReplyBit = 0x80;
constexpr std::uint8_t kStaleVarianceBit = 0x40;
constexpr std::size_t kStaleVarianceBytes = 8;

/// The registry row whose wire tag is `tag`; nothing when no method has it.
std::optional<std::size_t> row_of_tag(std::uint8_t tag) {
  for (std::size_t i = 0; i < Methods::kCount; ++i) {
    if (Methods::kInfo[i].codec_tag == tag) return i;
  }
  return std::nullopt;
}

}  // namespace

std::uint32_t crc32(std::span<const std::uint8_t> bytes) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::uint8_t b : bytes) crc = table[(crc ^ b) & 0xFF] ^ (crc >> 8);
  return crc ^ 0xFFFFFFFFu;
}

std::vector<std::uint8_t> encode_message(const ExchangeMessage& m) {
  ByteWriter w;
  std::visit(
      [&]<class M>(const MethodPayload<M>& p) {
        const std::size_t count = M::size(p.value);
        w.bytes.reserve(kMessageOverheadBytes + kStaleVarianceBytes + count * M::kInfo.element_floats * 4);
        w.u8(kMagic[0]);
        w.u8(kMagic[1]);
        w.u8(kMessageVersion);
        w.u8(static_cast<std::uint8_t>(M::kInfo.codec_tag | (m.reply ? kReplyBit : 0u) | (m.stale_variance_m2 ? kStaleVarianceBit : 0u)));
        w.u16(m.sender);
        w.u16(m.receiver);
        w.f64(m.time_s);
        w.f32(m.range_m);
        w.f32(m.bearing_rad);
        w.u32(static_cast<std::uint32_t>(count));
        if (m.stale_variance_m2) w.f32((*m.stale_variance_m2)[0]), w.f32((*m.stale_variance_m2)[1]);
        M::encode(p.value, w);
      },
      m.payload);
  w.u32(crc32(w.bytes));
  return std::move(w.bytes);
}

ExchangeMessage decode_message(std::span<const std::uint8_t> bytes) {
  require_valid(bytes.size() >= kMessageOverheadBytes, "truncated: shorter than the header");
  require_valid(bytes[0] == kMagic[0] && bytes[1] == kMagic[1], "not an exchange message (bad magic)");
  require_valid(bytes[2] == kMessageVersion, "unsupported format version");
  const std::uint32_t stored =
      static_cast<std::uint32_t>(bytes[bytes.size() - 4]) | static_cast<std::uint32_t>(bytes[bytes.size() - 3]) << 8 |
      static_cast<std::uint32_t>(bytes[bytes.size() - 2]) << 16 | static_cast<std::uint32_t>(bytes[bytes.size() - 1]) << 24;
  require_valid(crc32(bytes.first(bytes.size() - 4)) == stored, "corrupt (checksum mismatch)");

  ByteReader r(bytes.first(bytes.size() - 4));
  ExchangeMessage m;
  r.u8(), r.u8(), r.u8();
  const std::uint8_t tag = r.u8();
  m.reply = (tag & kReplyBit) != 0;
  const bool stale_variance = (tag & kStaleVarianceBit) != 0;
  const auto row = row_of_tag(static_cast<std::uint8_t>(tag & ~(kReplyBit | kStaleVarianceBit)));
  require_valid(row.has_value(), "unknown method");
  m.sender = r.u16();
  m.receiver = r.u16();
  m.time_s = r.f64();
  m.range_m = r.f32();
  m.bearing_rad = r.f32();
  require_valid(valid_detection(m.range_m, m.bearing_rad), "detection range not in [1 mm, 10 km] or bearing beyond +-4 pi");
  const std::uint32_t count = r.u32();
  require_valid(count <= kMaxElements, "implausible element count");
  require_valid(bytes.size() == kHeaderBytes + (stale_variance ? kStaleVarianceBytes : 0) + 4 +
                                    static_cast<std::size_t>(count) * Methods::kInfo[*row].element_floats * 4,
                "length does not match the element count");
  if (stale_variance) {
    const float vx = r.f32(), vy = r.f32();
    require_valid(std::isfinite(vx) && std::isfinite(vy) && vx >= 0.0f && vy >= 0.0f, "invalid stale variance");
    m.stale_variance_m2 = std::array<float, 2>{vx, vy};
  }
  m.payload = Methods::visit(*row, [&]<class M>(std::type_identity<M>) -> MessagePayload { return MethodPayload<M>{M::decode(r, count)}; });
  return m;
}

}  // namespace cmcl::localization
