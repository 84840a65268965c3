#pragma once
/// The wire format of exchange messages: versioned, little-endian, float32 payload, CRC-32
/// trailer (docs/messages.md). Decoding never trusts its input.

#include "cmcl/localization/exchange_message.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace cmcl::localization {

inline constexpr std::uint8_t kMessageVersion = 1;
/// Bytes of header and trailer around the payload.
inline constexpr std::size_t kMessageOverheadBytes = 32;

std::vector<std::uint8_t> encode_message(const ExchangeMessage& message);
/// Throws MessageError on any malformed input.
ExchangeMessage decode_message(std::span<const std::uint8_t> bytes);

/// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320).
std::uint32_t crc32(std::span<const std::uint8_t> bytes);

}  // namespace cmcl::localization
