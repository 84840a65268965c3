#include "cmcl/localization/exchange_codec.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <string>

namespace cmcl::localization {
namespace {

constexpr std::uint8_t kMagic[2] = {'C', 'X'};
constexpr std::size_t kHeaderBytes = 28;
constexpr std::uint32_t kMaxElements = 1u << 22;

/// Floats per element of each payload kind.
std::size_t element_floats(ExchangeMethod m) {
  switch (m) {
    case ExchangeMethod::kNaive:
    case ExchangeMethod::kThinning:
    case ExchangeMethod::kCompressPP: return 2;
    case ExchangeMethod::kFox: return 5;
    case ExchangeMethod::kProrok: return 8;
    case ExchangeMethod::kKMeans: return 6;
    case ExchangeMethod::kNone: return 0;
  }
  return 0;
}

class Writer {
 public:
  void u8(std::uint8_t v) { out.push_back(v); }
  void u16(std::uint16_t v) { raw(v, 2); }
  void u32(std::uint32_t v) { raw(v, 4); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void f64(double v) { raw(std::bit_cast<std::uint64_t>(v), 8); }
  std::vector<std::uint8_t> out;

 private:
  void raw(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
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

void require(bool ok, const char* what) {
  if (!ok) throw MessageError(std::string("message: ") + what);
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

/// The payload kind each method carries.
bool payload_matches(const ExchangeMessage& m) {
  switch (m.method) {
    case ExchangeMethod::kNaive:
    case ExchangeMethod::kThinning:
    case ExchangeMethod::kCompressPP: return std::holds_alternative<PointsPayload>(m.payload);
    case ExchangeMethod::kFox: return std::holds_alternative<DetPayload>(m.payload);
    case ExchangeMethod::kProrok: return std::holds_alternative<ProrokPayload>(m.payload);
    case ExchangeMethod::kKMeans: return std::holds_alternative<KMeansPayload>(m.payload);
    case ExchangeMethod::kNone: return false;
  }
  return false;
}

std::vector<std::uint8_t> encode_message(const ExchangeMessage& m) {
  if (!payload_matches(m)) throw std::invalid_argument("encode_message: the payload does not match the method");
  Writer w;
  const std::size_t count = std::visit([](const auto& p) {
    using T = std::decay_t<decltype(p)>;
    if constexpr (std::is_same_v<T, PointsPayload>) return p.points.size();
    else if constexpr (std::is_same_v<T, DetPayload>) return p.leaves.size();
    else return p.clusters.size();
  }, m.payload);
  w.out.reserve(kMessageOverheadBytes + count * element_floats(m.method) * 4);
  w.u8(kMagic[0]);
  w.u8(kMagic[1]);
  w.u8(kMessageVersion);
  w.u8(static_cast<std::uint8_t>(m.method));
  w.u16(m.sender);
  w.u16(m.receiver);
  w.f64(m.time_s);
  w.f32(m.range_m);
  w.f32(m.bearing_rad);
  std::visit(
      [&](const auto& payload) {
        using T = std::decay_t<decltype(payload)>;
        if constexpr (std::is_same_v<T, PointsPayload>) {
          w.u32(static_cast<std::uint32_t>(payload.points.size()));
          for (const auto& p : payload.points) w.f32(p.x()), w.f32(p.y());
        } else if constexpr (std::is_same_v<T, DetPayload>) {
          w.u32(static_cast<std::uint32_t>(payload.leaves.size()));
          for (const auto& l : payload.leaves) w.f32(l.min_m.x()), w.f32(l.min_m.y()), w.f32(l.max_m.x()), w.f32(l.max_m.y()), w.f32(l.density);
        } else if constexpr (std::is_same_v<T, ProrokPayload>) {
          w.u32(static_cast<std::uint32_t>(payload.clusters.size()));
          for (const auto& c : payload.clusters) {
            w.f32(c.centroid.x()), w.f32(c.centroid.y()), w.f32(c.centroid.z()), w.f32(c.weight);
            w.f32(c.mean.x()), w.f32(c.mean.y()), w.f32(c.variance.x()), w.f32(c.variance.y());
          }
        } else {
          w.u32(static_cast<std::uint32_t>(payload.clusters.size()));
          for (const auto& c : payload.clusters) {
            w.f32(c.mean_m.x()), w.f32(c.mean_m.y());
            w.f32(c.covariance_m2.x()), w.f32(c.covariance_m2.y()), w.f32(c.covariance_m2.z()), w.f32(c.weight);
          }
        }
      },
      m.payload);
  w.u32(crc32(w.out));
  return std::move(w.out);
}

ExchangeMessage decode_message(std::span<const std::uint8_t> bytes) {
  require(bytes.size() >= kMessageOverheadBytes, "truncated: shorter than the header");
  require(bytes[0] == kMagic[0] && bytes[1] == kMagic[1], "not an exchange message (bad magic)");
  require(bytes[2] == kMessageVersion, "unsupported format version");
  const std::uint32_t stored = static_cast<std::uint32_t>(bytes[bytes.size() - 4]) | static_cast<std::uint32_t>(bytes[bytes.size() - 3]) << 8 |
                               static_cast<std::uint32_t>(bytes[bytes.size() - 2]) << 16 | static_cast<std::uint32_t>(bytes[bytes.size() - 1]) << 24;
  require(crc32(bytes.first(bytes.size() - 4)) == stored, "corrupt (checksum mismatch)");

  Reader r(bytes.first(bytes.size() - 4));
  ExchangeMessage m;
  r.u8(), r.u8(), r.u8();
  const std::uint8_t method = r.u8();
  require(method >= 1 && method <= 6, "unknown method");
  m.method = static_cast<ExchangeMethod>(method);
  m.sender = r.u16();
  m.receiver = r.u16();
  m.time_s = r.f64();
  m.range_m = r.f32();
  m.bearing_rad = r.f32();
  require(m.range_m >= 0.0f, "negative detection range");
  const std::uint32_t count = r.u32();
  require(count <= kMaxElements, "implausible element count");
  require(bytes.size() == kHeaderBytes + 4 + static_cast<std::size_t>(count) * element_floats(m.method) * 4,
          "length does not match the element count");
  switch (m.method) {
    case ExchangeMethod::kNaive:
    case ExchangeMethod::kThinning:
    case ExchangeMethod::kCompressPP: {
      PointsPayload p;
      p.points.resize(count);
      for (auto& q : p.points) q.x() = r.f32(), q.y() = r.f32();
      m.payload = std::move(p);
      break;
    }
    case ExchangeMethod::kFox: {
      DetPayload p;
      p.leaves.resize(count);
      for (auto& l : p.leaves) {
        l.min_m.x() = r.f32(), l.min_m.y() = r.f32(), l.max_m.x() = r.f32(), l.max_m.y() = r.f32(), l.density = r.f32();
        require(l.min_m.x() <= l.max_m.x() && l.min_m.y() <= l.max_m.y() && l.density >= 0.0f, "invalid DET leaf");
      }
      m.payload = std::move(p);
      break;
    }
    case ExchangeMethod::kProrok: {
      ProrokPayload p;
      p.clusters.resize(count);
      for (auto& c : p.clusters) {
        c.centroid.x() = r.f32(), c.centroid.y() = r.f32(), c.centroid.z() = r.f32(), c.weight = r.f32();
        c.mean.x() = r.f32(), c.mean.y() = r.f32(), c.variance.x() = r.f32(), c.variance.y() = r.f32();
        require(c.weight >= 0.0f && c.variance.x() > 0.0f && c.variance.y() > 0.0f, "invalid Prorok cluster");
      }
      m.payload = std::move(p);
      break;
    }
    case ExchangeMethod::kKMeans: {
      KMeansPayload p;
      p.clusters.resize(count);
      for (auto& c : p.clusters) {
        c.mean_m.x() = r.f32(), c.mean_m.y() = r.f32();
        c.covariance_m2.x() = r.f32(), c.covariance_m2.y() = r.f32(), c.covariance_m2.z() = r.f32(), c.weight = r.f32();
        const auto& v = c.covariance_m2;
        require(c.weight >= 0.0f && v.x() >= 0.0f && v.z() >= 0.0f && v.x() * v.z() - v.y() * v.y() >= -1e-6f * (v.x() * v.z() + 1e-12f),
                "invalid K-means cluster");
      }
      m.payload = std::move(p);
      break;
    }
    case ExchangeMethod::kNone:
      break;
  }
  return m;
}

}  // namespace cmcl::localization
