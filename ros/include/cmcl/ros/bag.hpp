#pragma once
/// ROS 2 bags as cmcl reads and writes them (docs/ros.md, "Bags"): an MCAP file, or a rosbag2
/// folder (metadata.yaml beside its files) whose storage is MCAP or sqlite3.

#include "cmcl/ros/mcap.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace cmcl::ros {

struct BagMessage {
  std::string topic;
  std::int64_t time_ns = 0;  ///< the bag's receive time (MCAP log time, rosbag2 timestamp)
  std::string data;          ///< CDR bytes
  std::string where;         ///< "FILE: byte N" or "FILE: message id N", for messages about it
};

/// Every message of a bag, read and checked, in time order (ties in file order).
struct Bag {
  std::string path;
  std::map<std::string, std::string> topic_types;  ///< topic -> "pkg/msg/Type"
  std::vector<BagMessage> messages;
  std::vector<std::pair<std::string, StringMap>> metadata;  ///< MCAP metadata records
  std::vector<McapAttachment> attachments;
};

/// Reads `path`: an .mcap file, a .db3 file, or a rosbag2 folder. Throws cmcl::InputError naming the
/// file, and the record or message, on anything unreadable: a missing or malformed metadata.yaml,
/// a storage other than mcap or sqlite3, a truncated or corrupt file, a message encoding other than CDR.
Bag read_bag(const std::string& path);

/// One topic of a rosbag2 metadata.yaml.
struct TopicInfo {
  std::string name, type;
  std::uint64_t count = 0;
  std::string qos;  ///< rosbag2's offered_qos_profiles YAML; "" for the player's defaults
};

/// rosbag2's metadata.yaml (version 5) of a bag folder holding one MCAP file `file`, so that
/// `ros2 bag info` and `ros2 bag play` take the folder.
std::string rosbag2_metadata(const std::string& file, const std::vector<TopicInfo>& topics, std::int64_t start_ns, std::int64_t end_ns);

}  // namespace cmcl::ros
