#pragma once
/// What one robot sends another when it detects it (paper Sec. III-B to III-D): the observer's
/// belief about the detected robot's position, compressed by one of the exchange methods.

#include "cmcl/localization/exchange/registry.hpp"

#include <array>
#include <cstdint>
#include <optional>

namespace cmcl::localization {

/// A message as both robots see it; `encode_message` turns it into bytes. The payload's
/// alternative names the method.
struct ExchangeMessage {
  std::uint16_t sender = 0;
  std::uint16_t receiver = 0;
  double time_s = 0.0;   ///< detection time
  float range_m = 0.0f;  ///< the detection, observer frame
  float bearing_rad = 0.0f;
  /// A reply (docs/messages.md, "Replies"): the payload is the sender's belief of its own
  /// position, and the detection is the receiver's of the sender. Otherwise the payload is the
  /// observer's (the sender's) belief of the receiver's position.
  bool reply = false;
  /// The original implementation's variance field (docs/original.md, B1; docs/messages.md): the
  /// sender's stale particle-set variances x, y, m^2, which its point methods fuse with. Sent only
  /// with OriginalBehaviours::point_fusion.
  std::optional<std::array<float, 2>> stale_variance_m2;
  MessagePayload payload;

  /// The method that made the payload (for a method registered at run time, its family).
  MethodId method() const;
  /// Elements in the payload (points, leaves, clusters or components).
  std::size_t size() const;
};

}  // namespace cmcl::localization
