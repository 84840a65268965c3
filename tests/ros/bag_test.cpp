// Bags in every storage: an MCAP file, a rosbag2 folder of MCAP or sqlite3 files; and what is refused.

#include "cmcl/core/input_error.hpp"
#include "cmcl/ros/bag.hpp"
#include "cmcl/ros/messages.hpp"
#include "bag_files.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>

namespace cmcl::ros {
namespace {

using testing::write_db3;

std::string metadata_yaml(const std::string& storage, const std::string& file) {
  return "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: " + storage + "\n  relative_file_paths:\n    - " + file + "\n";
}

TEST(Bag, ReadsEveryStorageInTimeOrder) {
  testing::TempDir dir;
  const std::string odom = encode(Odometry{});
  write_db3(dir.file("rec_0.db3"), {{"/a/odom", "nav_msgs/msg/Odometry", 20, odom}, {"/a/odom", "nav_msgs/msg/Odometry", 10, odom}});
  std::ofstream(dir.file("metadata.yaml")) << metadata_yaml("sqlite3", "rec_0.db3");
  for (const std::string& path : {dir.path().string(), dir.file("rec_0.db3")}) {
    const Bag bag = read_bag(path);
    ASSERT_EQ(bag.messages.size(), 2u);
    EXPECT_EQ(bag.messages[0].time_ns, 10);
    EXPECT_EQ(bag.messages[1].time_ns, 20);
    EXPECT_EQ(bag.topic_types.at("/a/odom"), "nav_msgs/msg/Odometry");
    EXPECT_EQ(bag.messages[0].data, odom);
  }
  testing::TempDir mcap_dir;
  {
    McapWriter w(mcap_dir.path() / "run.mcap");
    const auto schema = w.add_schema("nav_msgs/msg/Odometry", "ros2msg", definition("nav_msgs/msg/Odometry"));
    const auto channel = w.add_channel(schema, "/a/odom", "cdr");
    w.write(channel, 5, odom);
    w.close();
  }
  std::ofstream(mcap_dir.file("metadata.yaml")) << rosbag2_metadata("run.mcap", {{"/a/odom", "nav_msgs/msg/Odometry", 1, ""}}, 5, 5);
  EXPECT_EQ(read_bag(mcap_dir.path().string()).messages.at(0).time_ns, 5);
}

TEST(Bag, RefusesWhatIsNotABag) {
  testing::TempDir dir;
  const auto refused = [&](const std::string& path, const std::string& part) {
    try {
      read_bag(path);
      ADD_FAILURE() << path << " read as a bag";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  refused(dir.file("nothing.mcap"), "no such bag");
  std::ofstream(dir.file("text.mcap")) << "hello";
  refused(dir.file("text.mcap"), "neither an MCAP file nor an sqlite3 database");
  refused(dir.path().string(), "metadata.yaml: missing");
  std::ofstream(dir.file("metadata.yaml")) << metadata_yaml("rosbag_v2", "x.bag");
  refused(dir.path().string(), "storage_identifier: 'rosbag_v2', expected mcap or sqlite3");
  std::ofstream(dir.file("metadata.yaml")) << metadata_yaml("sqlite3", "gone.db3");
  refused(dir.path().string(), "gone.db3: missing");
  std::ofstream(dir.file("metadata.yaml")) << "rosbag2_bagfile_information: [";
  refused(dir.path().string(), "metadata.yaml:");
  // An sqlite3 file without rosbag2's tables, and one cut short.
  sqlite3* db = nullptr;
  sqlite3_open(dir.file("empty.db3").c_str(), &db);
  sqlite3_exec(db, "CREATE TABLE other(x INTEGER);", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  refused(dir.file("empty.db3"), "no such table: topics");
  write_db3(dir.file("cut.db3"), {{"/a", "nav_msgs/msg/Odometry", 1, std::string(20000, 'x')}});
  std::filesystem::resize_file(dir.file("cut.db3"), 5000);
  refused(dir.file("cut.db3"), "cut.db3: ");
}

}  // namespace
}  // namespace cmcl::ros
