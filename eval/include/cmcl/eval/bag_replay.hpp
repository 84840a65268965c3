#pragma once
/// A bag's sensor data as the events of a run (docs/ros.md, "Running on a bag"): a bag that cmcl
/// wrote brings its scenario, map, seed and method; a recording of other robots is read through a
/// topic map (TOPICS.yaml) with a map file, and a scenario is made for it.

#include "cmcl/localization/exchange/registry.hpp"
#include "cmcl/ros/bag.hpp"
#include "cmcl/scenarios/scenario.hpp"
#include "cmcl/sim/events.hpp"
#include "cmcl/world/map.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cmcl::eval {

/// Where one robot's data are in a bag.
struct RobotTopics {
  std::string robot;
  std::string scan, odom, ground_truth;
  /// Detections by this robot: cmcl_interfaces/msg/RobotDetection, cmcl_msgs/msg/RobotDetection
  /// (robots by their index in the topic map), or geometry_msgs/msg/PoseStamped or PointStamped in
  /// the robot's base frame, whose target is `target`.
  struct Detections {
    std::string topic, target;
  };
  std::vector<Detections> detections;
};

/// What a run on a bag needs.
struct BagInput {
  scenarios::Scenario scenario;
  std::shared_ptr<const world::Map> map;
  std::optional<std::uint64_t> seed;             ///< a cmcl bag's run seed
  std::optional<localization::MethodId> method;  ///< a cmcl bag's method
  std::optional<int> particles;                  ///< a cmcl bag's particles per filter
  std::shared_ptr<const sim::EventRecording> events;
};

/// Reads a bag (an .mcap or .db3 file, or a rosbag2 folder). Without `topics_yaml` it must be one
/// that cmcl wrote (it has the run metadata); a map it carries is written into `map_folder` (where
/// the scenario then finds it; without one, into a temporary folder removed before returning).
/// With `topics_yaml`, `map_path` is the map the filters use.
/// Throws cmcl::InputError naming the file and the record or key: unreadable files, missing
/// topics, unknown message types, stamps that go back in time or jump ahead, scans of another
/// beam count.
BagInput read_bag_input(const std::string& bag_path, const std::optional<std::string>& topics_yaml,
                        const std::optional<std::string>& map_path, const std::optional<std::filesystem::path>& map_folder = std::nullopt);

}  // namespace cmcl::eval
