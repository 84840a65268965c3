#include "cmcl/sim/channel.hpp"

#include <algorithm>

namespace cmcl::sim {

double Channel::delivery_time(double now_s, std::size_t bytes) const {
  const double start = spec_.bandwidth_bps > 0.0 ? std::max(now_s, link_free_s_) : now_s;
  const double transmit = spec_.bandwidth_bps > 0.0 ? 8.0 * static_cast<double>(bytes) / spec_.bandwidth_bps : 0.0;
  return start + transmit + spec_.latency_s;
}

const char* fate_name(Fate fate) {
  switch (fate) {
    case Fate::kDelivered: return "delivered";
    case Fate::kLost: return "lost";
    case Fate::kStale: return "stale";
  }
  return "?";
}

Transmission Channel::send(double now_s, int sender, int receiver, std::size_t id, std::vector<std::uint8_t> bytes) {
  Transmission t;
  t.queued_s = now_s;
  t.start_s = spec_.bandwidth_bps > 0.0 ? std::max(now_s, link_free_s_) : now_s;
  if (spec_.max_wait_s > 0.0 && t.start_s - now_s > spec_.max_wait_s) {
    t.fate = Fate::kStale;
    return t;
  }
  const double deliver_s = delivery_time(now_s, bytes.size());
  if (spec_.bandwidth_bps > 0.0) link_free_s_ = deliver_s - spec_.latency_s;
  if (spec_.drop_probability > 0.0 && rng_.uniform01() < spec_.drop_probability) {
    t.fate = Fate::kLost;
    return t;
  }
  // FIFO link: later sends never arrive earlier, so the queue stays sorted by delivery time.
  in_flight_.push_back({now_s, deliver_s, sender, receiver, id, std::move(bytes)});
  t.delivered_s = deliver_s;
  return t;
}

std::vector<Packet> Channel::deliver(double now_s) {
  std::vector<Packet> due;
  while (!in_flight_.empty() && in_flight_.front().deliver_s <= now_s + 1e-9) {
    due.push_back(std::move(in_flight_.front()));
    in_flight_.pop_front();
  }
  return due;
}

}  // namespace cmcl::sim
