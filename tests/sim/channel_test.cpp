// The shared channel: FIFO queue on one link, latency, loss and the stale-message policy.

#include "cmcl/sim/channel.hpp"

#include <gtest/gtest.h>

namespace cmcl::sim {
namespace {

std::vector<std::uint8_t> bytes(std::size_t n) { return std::vector<std::uint8_t>(n, 0); }

TEST(Channel, MessagesQueueForTheSharedLinkInOrder) {
  // 8000 bit/s: 1000 bytes take 1 s on the link, then 0.5 s of latency.
  Channel channel({.latency_s = 0.5, .drop_probability = 0.0, .bandwidth_bps = 8000.0}, Rng(1));
  const Transmission a = channel.send(0.0, 0, 1, 0, bytes(1000));
  const Transmission b = channel.send(0.2, 2, 3, 1, bytes(500));  // another pair: the same medium
  const Transmission c = channel.send(3.0, 0, 1, 2, bytes(1000));
  EXPECT_EQ(a.start_s, 0.0);
  EXPECT_EQ(*a.delivered_s, 1.5);
  EXPECT_EQ(b.queued_s, 0.2);
  EXPECT_EQ(b.start_s, 1.0);  // waits 0.8 s for a
  EXPECT_EQ(*b.delivered_s, 2.0);
  EXPECT_EQ(c.start_s, 3.0);  // the link is free again
  EXPECT_TRUE(channel.deliver(1.4).empty());
  const auto due = channel.deliver(2.0);
  ASSERT_EQ(due.size(), 2u);
  EXPECT_EQ(due[0].id, 0u);
  EXPECT_EQ(due[1].id, 1u);
  EXPECT_EQ(due[1].sender, 2);
}

TEST(Channel, AMessageThatWouldWaitTooLongIsStaleAndLeavesTheLinkFree) {
  Channel channel({.latency_s = 0.0, .drop_probability = 0.0, .bandwidth_bps = 8000.0, .max_wait_s = 0.5}, Rng(1));
  channel.send(0.0, 0, 1, 0, bytes(1000));                            // on the link until 1 s
  const Transmission late = channel.send(0.4, 0, 1, 1, bytes(1000));  // would wait 0.6 s
  EXPECT_EQ(late.fate, Fate::kStale);
  EXPECT_FALSE(late.delivered_s);
  const Transmission next = channel.send(0.6, 0, 1, 2, bytes(1000));  // waits 0.4 s: sent
  EXPECT_EQ(next.fate, Fate::kDelivered);
  EXPECT_EQ(next.start_s, 1.0);  // the stale one took no link time
  EXPECT_EQ(std::string(fate_name(Fate::kStale)), "stale");
}

TEST(Channel, LostMessagesTakeTheLinkAndFollowTheSeed) {
  const scenarios::ChannelSpec spec{.latency_s = 0.0, .drop_probability = 0.5, .bandwidth_bps = 8000.0};
  Channel one(spec, Rng(7)), two(spec, Rng(7));
  int lost = 0;
  double previous_start = -1.0;
  for (std::size_t i = 0; i < 200; ++i) {
    const Transmission a = one.send(0.0, 0, 1, i, bytes(10));
    const Transmission b = two.send(0.0, 0, 1, i, bytes(10));
    EXPECT_EQ(a.fate, b.fate);
    EXPECT_GT(a.start_s, previous_start);  // every message, lost or not, took its turn on the link
    previous_start = a.start_s;
    lost += a.fate == Fate::kLost;
  }
  EXPECT_GT(lost, 70);
  EXPECT_LT(lost, 130);
}

}  // namespace
}  // namespace cmcl::sim
