#include "cmcl/ros/bag.hpp"

#include "cmcl/core/input_error.hpp"

#include <sqlite3.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>

namespace cmcl::ros {
namespace {

void add_mcap(Bag& bag, const std::string& file) {
  std::optional<McapReader> reader;
  try {
    reader.emplace(file);
  } catch (const McapError& e) {
    throw InputError(file, "", e.detail());
  }
  for (const auto& [id, channel] : reader->channels()) {
    if (channel.message_encoding != "cdr") {
      throw InputError(file, "channel " + channel.topic, "message encoding '" + channel.message_encoding + "', expected cdr (ROS 2)");
    }
    const auto schema = reader->schemas().find(channel.schema);
    bag.topic_types[channel.topic] = schema == reader->schemas().end() ? "" : schema->second.name;
  }
  std::size_t index = 0;
  for (const auto& m : reader->messages()) {
    // A message in a chunk is named by the chunk's record and its place in the file.
    bag.messages.push_back({reader->channels().at(m.channel).topic, static_cast<std::int64_t>(m.log_time_ns), m.data,
                            file + ": byte " + std::to_string(m.file_offset) + ", message " + std::to_string(index++)});
  }
  bag.metadata.insert(bag.metadata.end(), reader->metadata().begin(), reader->metadata().end());
  bag.attachments.insert(bag.attachments.end(), reader->attachments().begin(), reader->attachments().end());
}

void add_sqlite(Bag& bag, const std::string& file) {
  sqlite3* raw = nullptr;
  const int opened = sqlite3_open_v2(file.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
  const std::unique_ptr<sqlite3, int (*)(sqlite3*)> db(raw, sqlite3_close);
  const auto fail = [&](const std::string& what) {
    throw InputError(file, "", what + ": " + (db ? sqlite3_errmsg(db.get()) : "cannot open") + ", expected a rosbag2 sqlite3 file");
  };
  if (opened != SQLITE_OK) fail("cannot open");
  const auto query = [&](const char* sql, auto&& row) {
    sqlite3_stmt* raw_statement = nullptr;
    if (sqlite3_prepare_v2(db.get(), sql, -1, &raw_statement, nullptr) != SQLITE_OK) fail(std::string("cannot read (") + sql + ")");
    const std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> statement(raw_statement, sqlite3_finalize);
    int rc;
    while ((rc = sqlite3_step(statement.get())) == SQLITE_ROW) row(statement.get());
    if (rc != SQLITE_DONE) fail(std::string("cannot read (") + sql + ")");
  };
  const auto text = [](sqlite3_stmt* s, int column) {
    const auto* p = sqlite3_column_text(s, column);
    return p ? std::string(reinterpret_cast<const char*>(p)) : std::string();
  };
  std::map<std::int64_t, std::string> topics;
  query("SELECT id, name, type, serialization_format FROM topics", [&](sqlite3_stmt* s) {
    const std::string name = text(s, 1), format = text(s, 3);
    if (format != "cdr") throw InputError(file, "topic " + name, "serialization format '" + format + "', expected cdr (ROS 2)");
    topics[sqlite3_column_int64(s, 0)] = name;
    bag.topic_types[name] = text(s, 2);
  });
  query("SELECT id, topic_id, timestamp, data FROM messages ORDER BY timestamp, id", [&](sqlite3_stmt* s) {
    const auto id = sqlite3_column_int64(s, 0);
    const auto topic = topics.find(sqlite3_column_int64(s, 1));
    const std::string where = file + ": message id " + std::to_string(id);
    if (topic == topics.end()) throw InputError(where, "topic_id", "no topic " + std::to_string(sqlite3_column_int64(s, 1)));
    const auto* blob = static_cast<const char*>(sqlite3_column_blob(s, 3));
    bag.messages.push_back({topic->second, sqlite3_column_int64(s, 2), std::string(blob ? blob : "", sqlite3_column_bytes(s, 3)), where});
  });
}

void add_file(Bag& bag, const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[16] = {};
  in.read(magic, sizeof magic);
  if (std::string_view(magic, 5) == "\x89MCAP") {
    add_mcap(bag, file);
  } else if (std::string_view(magic, 16) == std::string_view("SQLite format 3\0", 16)) {
    add_sqlite(bag, file);
  } else {
    throw InputError(file, "", "neither an MCAP file nor an sqlite3 database, expected a ROS 2 bag");
  }
}

}  // namespace

Bag read_bag(const std::string& path) {
  Bag bag;
  bag.path = path;
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    const std::string yaml_path = (std::filesystem::path(path) / "metadata.yaml").string();
    if (!std::filesystem::is_regular_file(yaml_path, error))
      throw InputError(yaml_path, "", "missing: a rosbag2 folder holds metadata.yaml");
    YAML::Node info;
    try {
      info = YAML::LoadFile(yaml_path)["rosbag2_bagfile_information"];
    } catch (const YAML::Exception& e) {
      throw InputError(yaml_path, e.mark.line + 1, "", e.msg);
    }
    if (!info || !info["relative_file_paths"] || !info["relative_file_paths"].IsSequence()) {
      throw InputError(yaml_path, "rosbag2_bagfile_information.relative_file_paths", "missing, expected the list of the bag's files");
    }
    // A key's text; a list or a map where text belongs is an input error, not a conversion's.
    const auto text = [&](const YAML::Node& node, const std::string& key) {
      if (!node) return std::string();
      if (!node.IsScalar()) {
        throw InputError(yaml_path, node.Mark().line + 1, "rosbag2_bagfile_information." + key, "expected text, got a list or a map");
      }
      return node.Scalar();
    };
    const std::string storage = text(info["storage_identifier"], "storage_identifier");
    if (storage != "mcap" && storage != "sqlite3") {
      throw InputError(yaml_path, "rosbag2_bagfile_information.storage_identifier", "'" + storage + "', expected mcap or sqlite3");
    }
    if (const std::string compression = text(info["compression_format"], "compression_format"); !compression.empty()) {
      throw InputError(yaml_path, "rosbag2_bagfile_information.compression_format",
                       "'" + compression + "': compressed bag files are not read, decompress them first");
    }
    for (const auto& file : info["relative_file_paths"]) {
      const std::string listed = text(file, "relative_file_paths");
      if (listed.empty())
        throw InputError(yaml_path, file.Mark().line + 1, "rosbag2_bagfile_information.relative_file_paths", "an empty file name");
      const std::string name = (std::filesystem::path(path) / listed).string();
      if (!std::filesystem::is_regular_file(name, error)) throw InputError(name, "", "missing: listed in " + yaml_path);
      add_file(bag, name);
    }
  } else if (std::filesystem::is_regular_file(path, error)) {
    add_file(bag, path);
  } else {
    throw InputError(path, "", "no such bag: expected an .mcap or .db3 file or a rosbag2 folder");
  }
  std::stable_sort(bag.messages.begin(), bag.messages.end(),
                   [](const BagMessage& a, const BagMessage& b) { return a.time_ns < b.time_ns; });
  return bag;
}

std::string rosbag2_metadata(const std::string& file, const std::vector<TopicInfo>& topics, std::int64_t start_ns, std::int64_t end_ns) {
  std::uint64_t total = 0;
  for (const auto& t : topics) total += t.count;
  std::ostringstream out;
  out << "rosbag2_bagfile_information:\n"
      << "  version: 5\n"
      << "  storage_identifier: mcap\n"
      << "  duration:\n    nanoseconds: " << end_ns - start_ns << "\n"
      << "  starting_time:\n    nanoseconds_since_epoch: " << start_ns << "\n"
      << "  message_count: " << total << "\n"
      << "  topics_with_message_count:\n";
  for (const auto& t : topics) {
    std::string qos = "\"\"";
    if (!t.qos.empty()) {
      // A literal block, indented under its key.
      qos = "|\n";
      std::istringstream lines(t.qos);
      for (std::string line; std::getline(lines, line);) qos += "          " + line + "\n";
      qos.pop_back();
    }
    out << "    - topic_metadata:\n        name: " << t.name << "\n        type: " << t.type
        << "\n        serialization_format: cdr\n        offered_qos_profiles: " << qos << "\n      message_count: " << t.count << "\n";
  }
  out << "  compression_format: \"\"\n  compression_mode: \"\"\n"
      << "  relative_file_paths:\n    - " << file << "\n"
      << "  files:\n    - path: " << file << "\n      starting_time:\n        nanoseconds_since_epoch: " << start_ns
      << "\n      duration:\n        nanoseconds: " << end_ns - start_ns << "\n      message_count: " << total << "\n";
  return out.str();
}

}  // namespace cmcl::ros
