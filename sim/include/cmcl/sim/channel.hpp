#pragma once
/// The radio between robots (docs/models.md, "Channel"): one medium for every robot, with latency,
/// random loss, a shared bandwidth cap (one FIFO queue) and a stale-message policy.

#include "cmcl/core/random.hpp"
#include "cmcl/scenarios/scenario.hpp"

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

namespace cmcl::sim {

/// A message in flight.
struct Packet {
  double sent_s = 0.0;
  double deliver_s = 0.0;
  int sender = 0;
  int receiver = 0;
  std::size_t id = 0;  ///< the sender's label, returned on delivery
  std::vector<std::uint8_t> bytes;
};

/// What became of a message handed to the channel.
enum class Fate {
  kDelivered,  ///< (to be) delivered at `delivered_s`
  kLost,       ///< sent on the link, lost on the way (drop_probability)
  kStale,      ///< not sent: it would have waited longer than max_wait_s for the link
};

/// The times of one message on the channel.
struct Transmission {
  double queued_s = 0.0;              ///< handed to the channel
  double start_s = 0.0;               ///< its first bit on the link (after the messages before it)
  std::optional<double> delivered_s;  ///< its arrival; nothing when lost or stale
  Fate fate = Fate::kDelivered;
};

/// "delivered", "lost" or "stale".
const char* fate_name(Fate fate);

class Channel {
 public:
  Channel(const scenarios::ChannelSpec& spec, Rng rng) : spec_(spec), rng_(rng) {}

  /// Queues `bytes`. With a bandwidth cap a message waits for the ones before it and takes
  /// 8 * bytes / bandwidth s on the link, then the latency; without one it starts at once. A
  /// message that would wait more than max_wait_s is stale and does not take the link; one that
  /// takes it is lost with drop_probability (one draw of the channel stream per message sent).
  Transmission send(double now_s, int sender, int receiver, std::size_t id, std::vector<std::uint8_t> bytes);
  /// Removes and returns the packets due by `now_s`, in delivery order (ties: sending order).
  std::vector<Packet> deliver(double now_s);
  /// When a message sent now would arrive (no loss), for single-robot MCL's t0.
  double delivery_time(double now_s, std::size_t bytes) const;

 private:
  scenarios::ChannelSpec spec_;
  Rng rng_;
  std::deque<Packet> in_flight_;
  double link_free_s_ = 0.0;
};

}  // namespace cmcl::sim
