// Bags in every storage: an MCAP file, a rosbag2 folder of MCAP or sqlite3 files; and what is refused.

#include "cmcl/core/input_error.hpp"
#include "cmcl/ros/bag.hpp"
#include "cmcl/ros/messages.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>

namespace cmcl::ros {
namespace {

/// A rosbag2 sqlite3 file with the tables of rosbag2's sqlite3 storage.
void write_db3(const std::string& path, const std::vector<std::tuple<std::string, std::string, std::int64_t, std::string>>& messages) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_exec(db,
               "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, serialization_format TEXT NOT NULL,"
               " offered_qos_profiles TEXT NOT NULL);"
               "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL, data BLOB NOT NULL);",
               nullptr, nullptr, nullptr);
  std::map<std::string, int> ids;
  for (const auto& [topic, type, time, data] : messages) {
    if (!ids.count(topic)) {
      ids[topic] = static_cast<int>(ids.size()) + 1;
      const std::string sql = "INSERT INTO topics VALUES(" + std::to_string(ids[topic]) + ", '" + topic + "', '" + type + "', 'cdr', '');";
      sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
    }
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(db, "INSERT INTO messages(topic_id, timestamp, data) VALUES(?, ?, ?)", -1, &s, nullptr);
    sqlite3_bind_int(s, 1, ids[topic]);
    sqlite3_bind_int64(s, 2, time);
    sqlite3_bind_blob(s, 3, data.data(), static_cast<int>(data.size()), SQLITE_TRANSIENT);
    sqlite3_step(s);
    sqlite3_finalize(s);
  }
  sqlite3_close(db);
}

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
