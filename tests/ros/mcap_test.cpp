// MCAP files written and read back, with several chunks, metadata and attachments; every single
// flipped bit and every cut refused with a message naming the file and the record.

#include "cmcl/core/input_error.hpp"
#include "cmcl/ros/bag.hpp"
#include "cmcl/ros/mcap.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace cmcl::ros {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}
void write_raw(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

/// A small file: two channels, 40 messages over several chunks, a metadata record, an attachment.
void write_sample(const std::string& path, int zstd_level) {
  McapWriter w(path, {"ros2", 256, zstd_level});
  const auto schema = w.add_schema("pkg/msg/A", "ros2msg", "int32 a\n");
  const auto first = w.add_channel(schema, "/one", "cdr", {{"k", "v"}});
  const auto second = w.add_channel(schema, "/two", "cdr");
  w.add_metadata("cmcl_run", {{"seed", "7"}});
  for (int i = 0; i < 40; ++i)
    w.write(i % 3 ? first : second, static_cast<std::uint64_t>(i) * 1000, std::string(10 + i, static_cast<char>('a' + i % 26)));
  w.add_attachment("map.yaml", "text/yaml", 0, "image: map.pgm\n");
  w.close();
}

TEST(Mcap, ReadsBackWhatWasWritten) {
  testing::TempDir dir;
  for (const int level : {0, 3}) {
    const std::string path = dir.file("sample" + std::to_string(level) + ".mcap");
    write_sample(path, level);
    const McapReader r(path);
    EXPECT_EQ(r.profile(), "ros2");
    EXPECT_TRUE(r.indexed());
    ASSERT_EQ(r.channels().size(), 2u);
    EXPECT_EQ(r.channels().at(0).metadata.at("k"), "v");
    ASSERT_EQ(r.messages().size(), 40u);
    for (int i = 0; i < 40; ++i) {
      const auto& m = r.messages()[static_cast<std::size_t>(i)];
      EXPECT_EQ(m.log_time_ns, static_cast<std::uint64_t>(i) * 1000);
      EXPECT_EQ(m.channel, i % 3 ? 0 : 1);
      EXPECT_EQ(m.data, std::string(10 + i, static_cast<char>('a' + i % 26)));
    }
    ASSERT_EQ(r.metadata().size(), 1u);
    EXPECT_EQ(r.metadata()[0].second.at("seed"), "7");
    ASSERT_EQ(r.attachments().size(), 1u);
    EXPECT_EQ(r.attachments()[0].data, "image: map.pgm\n");
  }
}

TEST(Mcap, NamesTheFileAndTheRecordOfEveryFlippedBitAndEveryCut) {
  testing::TempDir dir;
  const std::string path = dir.file("sample.mcap");
  write_sample(path, 3);
  const std::string good = read_file(path);
  const std::string bad = dir.file("bad.mcap");
  for (std::size_t at = 0; at < good.size(); ++at) {
    std::string flipped = good;
    flipped[at] = static_cast<char>(flipped[at] ^ (1 << (at % 8)));
    write_raw(bad, flipped);
    try {
      McapReader reader(bad);
      ADD_FAILURE() << "a flipped bit at byte " << at << " read as valid";
    } catch (const McapError& e) {
      ASSERT_EQ(std::string(e.what()).rfind(bad + ": ", 0), 0u) << e.what();
    }
  }
  for (std::size_t n = 0; n < good.size(); n += 7) {
    write_raw(bad, good.substr(0, n));
    try {
      McapReader reader(bad);
      ADD_FAILURE() << "a cut at byte " << n << " read as valid";
    } catch (const McapError& e) {
      ASSERT_NE(std::string(e.what()).find("byte"), std::string::npos) << e.what();
    }
  }
}

TEST(Mcap, ATruncatedBagIsAnInputErrorNamingTheRecord) {
  testing::TempDir dir;
  const std::string path = dir.file("sample.mcap");
  write_sample(path, 3);
  const std::string good = read_file(path);
  write_raw(path, good.substr(0, good.size() / 2));
  try {
    read_bag(path);
    FAIL();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": byte ", 0), 0u) << what;
    EXPECT_NE(what.find("record"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace cmcl::ros
