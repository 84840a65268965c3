#pragma once
// Bags written by hand for tests: an MCAP file through cmcl's writer, and an sqlite3 file with the
// tables of rosbag2's sqlite3 storage (topics, messages), as rosbag2 writes them.

#include "cmcl/ros/mcap.hpp"
#include "cmcl/ros/messages.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace cmcl::testing {

/// One message of a hand-made bag.
struct BagRecord {
  std::string topic, type;
  std::int64_t time_ns = 0;
  std::string data;
};

inline void write_mcap(const std::string& path, const std::vector<BagRecord>& messages) {
  ros::McapWriter w(path);
  std::map<std::string, std::uint16_t> channels;
  for (const auto& m : messages) {
    if (!channels.count(m.topic))
      channels[m.topic] = w.add_channel(w.add_schema(m.type, "ros2msg", ros::definition(m.type)), m.topic, "cdr");
    w.write(channels[m.topic], static_cast<std::uint64_t>(m.time_ns), m.data);
  }
  w.close();
}

inline void write_db3(const std::string& path, const std::vector<BagRecord>& messages) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_exec(db,
               "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, serialization_format TEXT NOT NULL,"
               " offered_qos_profiles TEXT NOT NULL);"
               "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL, data BLOB NOT NULL);",
               nullptr, nullptr, nullptr);
  std::map<std::string, int> ids;
  sqlite3_exec(db, "BEGIN", nullptr, nullptr, nullptr);
  for (const auto& m : messages) {
    if (!ids.count(m.topic)) {
      ids[m.topic] = static_cast<int>(ids.size()) + 1;
      const std::string sql =
          "INSERT INTO topics VALUES(" + std::to_string(ids[m.topic]) + ", '" + m.topic + "', '" + m.type + "', 'cdr', '')";
      sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
    }
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(db, "INSERT INTO messages(topic_id, timestamp, data) VALUES(?, ?, ?)", -1, &s, nullptr);
    sqlite3_bind_int(s, 1, ids[m.topic]);
    sqlite3_bind_int64(s, 2, m.time_ns);
    sqlite3_bind_blob(s, 3, m.data.data(), static_cast<int>(m.data.size()), SQLITE_TRANSIENT);
    sqlite3_step(s);
    sqlite3_finalize(s);
  }
  sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr);
  sqlite3_close(db);
}

}  // namespace cmcl::testing
