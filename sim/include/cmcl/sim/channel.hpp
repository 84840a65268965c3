#pragma once
/// The radio between robots: latency, random loss and a shared bandwidth cap (FIFO).

#include "cmcl/localization/random.hpp"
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

class Channel {
 public:
  Channel(const scenarios::ChannelSpec& spec, localization::Rng rng) : spec_(spec), rng_(rng) {}

  /// Queues `bytes`; returns the delivery time, or nothing when the message is lost. With a
  /// bandwidth cap a message waits for the ones before it and takes 8 * bytes / bandwidth s.
  std::optional<double> send(double now_s, int sender, int receiver, std::size_t id, std::vector<std::uint8_t> bytes);
  /// Removes and returns the packets due by `now_s`, in delivery order (ties: sending order).
  std::vector<Packet> deliver(double now_s);
  /// When a message sent now would arrive (no loss), for single-robot MCL's t0.
  double delivery_time(double now_s, std::size_t bytes) const;

 private:
  scenarios::ChannelSpec spec_;
  localization::Rng rng_;
  std::deque<Packet> in_flight_;
  double link_free_s_ = 0.0;
};

}  // namespace cmcl::sim
