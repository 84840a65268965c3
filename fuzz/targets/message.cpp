#include "targets.hpp"

#include "cmcl/localization/exchange.hpp"
#include "cmcl/localization/exchange_codec.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace cmcl::fuzz {
namespace {

std::optional<localization::ExchangeMessage> decode(Bytes bytes) {
  try {
    return localization::decode_message(bytes);
  } catch (const localization::MessageError&) {
    return std::nullopt;
  }
}

/// Not a documented error: a decoded message gave the receiver numbers it cannot use.
void require(bool ok, const char* what) {
  if (!ok) throw std::logic_error(std::string("a decoded message gives ") + what);
}

/// What the receiver does with a message that decoded: weigh its particles, draw from the
/// proposal, draw the message. Every factor must be finite and >= 0, every position finite.
void use(const localization::ExchangeMessage& message) {
  static const localization::ParticleSet receiver = [] {
    localization::ParticleSet p(25);
    for (std::size_t i = 0; i < p.size(); ++i) p.set(i, {-2.0 + static_cast<double>(i % 5), -2.0 + static_cast<double>(i / 5), 0.1});
    return p;
  }();
  const localization::ExchangeConfig config;
  Rng rng(1);
  for (const double f : localization::message_likelihood(message, receiver, config)) {
    require(std::isfinite(f) && f >= 0.0, "a likelihood that is negative or not finite");
  }
  if (const auto p = localization::sample_proposal(message, config, rng)) require(p->allFinite(), "a proposal that is not finite");
  localization::message_geometry(message);
}

}  // namespace

bool message_input(Bytes bytes) {
  const auto message = decode(bytes);
  if (message) use(*message);
  // Random bytes almost never match their CRC-32: decode them once more with a matching trailer,
  // so the payload decoders see them too.
  if (bytes.size() < localization::kMessageOverheadBytes) return message.has_value();
  std::vector<std::uint8_t> fixed(bytes.begin(), bytes.end());
  const std::uint32_t crc = localization::crc32(Bytes(fixed).first(fixed.size() - 4));
  for (int i = 0; i < 4; ++i) fixed[fixed.size() - 4 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(crc >> (8 * i));
  if (const auto m = decode(fixed)) use(*m);
  return message.has_value();
}

}  // namespace cmcl::fuzz
