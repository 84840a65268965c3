#pragma once
/// The ROS 2 messages of a cmcl bag (docs/ros.md, "Topics"), as plain structs with their CDR
/// coders and their definitions (the schemas of an MCAP file). The standard ones follow the ROS 2
/// Humble definitions field for field; two are cmcl's own (package cmcl_interfaces), and one is
/// the detection layout of the paper's implementation (package cmcl_msgs).

#include "cmcl/ros/cdr.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cmcl::ros {

/// builtin_interfaces/msg/Time (also the layout of Duration).
struct Time {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
};
/// Nanoseconds since the epoch as a Time; negative or beyond 2^31 s throws CdrError.
Time time_from_ns(std::int64_t ns);
std::int64_t to_ns(const Time& t);

struct Header {  ///< std_msgs/msg/Header
  Time stamp;
  std::string frame_id;
};
struct Vector3 {  ///< geometry_msgs/msg/Vector3, and the layout of geometry_msgs/msg/Point
  double x = 0.0, y = 0.0, z = 0.0;
};
struct Quaternion {  ///< geometry_msgs/msg/Quaternion
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
};
struct Pose {  ///< geometry_msgs/msg/Pose
  Vector3 position;
  Quaternion orientation;
};
using Covariance = std::array<double, 36>;  ///< row-major 6 x 6: x, y, z, rotation about x, y, z

struct PoseStamped {
  static constexpr std::string_view kType = "geometry_msgs/msg/PoseStamped";
  Header header;
  Pose pose;
};
struct PointStamped {
  static constexpr std::string_view kType = "geometry_msgs/msg/PointStamped";
  Header header;
  Vector3 point;
};
struct PoseWithCovarianceStamped {
  static constexpr std::string_view kType = "geometry_msgs/msg/PoseWithCovarianceStamped";
  Header header;
  Pose pose;
  Covariance covariance{};
};
struct PoseArray {
  static constexpr std::string_view kType = "geometry_msgs/msg/PoseArray";
  Header header;
  std::vector<Pose> poses;
};
struct Odometry {
  static constexpr std::string_view kType = "nav_msgs/msg/Odometry";
  Header header;
  std::string child_frame_id;
  Pose pose;
  Covariance pose_covariance{};
  Vector3 linear, angular;
  Covariance twist_covariance{};
};
struct LaserScan {
  static constexpr std::string_view kType = "sensor_msgs/msg/LaserScan";
  Header header;
  float angle_min = 0, angle_max = 0, angle_increment = 0, time_increment = 0, scan_time = 0, range_min = 0, range_max = 0;
  std::vector<float> ranges, intensities;
};
struct TransformStamped {  ///< geometry_msgs/msg/TransformStamped
  Header header;
  std::string child_frame_id;
  Vector3 translation;
  Quaternion rotation;
};
struct TFMessage {
  static constexpr std::string_view kType = "tf2_msgs/msg/TFMessage";
  std::vector<TransformStamped> transforms;
};
struct OccupancyGrid {
  static constexpr std::string_view kType = "nav_msgs/msg/OccupancyGrid";
  Header header;
  Time map_load_time;
  float resolution = 0;
  std::uint32_t width = 0, height = 0;
  Pose origin;
  std::vector<std::int8_t> data;  ///< row-major from the bottom row: 0 free, 100 occupied, -1 unknown
};
struct ColorRGBA {  ///< std_msgs/msg/ColorRGBA
  float r = 0, g = 0, b = 0, a = 1;
};
struct Marker {  ///< visualization_msgs/msg/Marker (Humble)
  enum Type : std::int32_t { kArrow = 0, kCube = 1, kSphere = 2, kCylinder = 3, kLineStrip = 4, kLineList = 5, kPoints = 8 };
  enum Action : std::int32_t { kAdd = 0, kDeleteAll = 3 };
  Header header;
  std::string ns;
  std::int32_t id = 0, type = kCube, action = kAdd;
  Pose pose;
  Vector3 scale;
  ColorRGBA color;
  Time lifetime;  ///< 0: until replaced
  bool frame_locked = false;
  std::vector<Vector3> points;
  std::vector<ColorRGBA> colors;
  std::string text, mesh_resource;
  bool mesh_use_embedded_materials = false;
};
struct MarkerArray {
  static constexpr std::string_view kType = "visualization_msgs/msg/MarkerArray";
  std::vector<Marker> markers;
};
/// cmcl's camera detection: the target's range and bearing exactly as the filter takes them, and
/// its position in the observer's base frame for viewers.
struct RobotDetection {
  static constexpr std::string_view kType = "cmcl_interfaces/msg/RobotDetection";
  Header header;  ///< frame_id: OBSERVER/base_link
  std::string observer, target;
  double range = 0.0;    ///< m
  double bearing = 0.0;  ///< rad, counter-clockwise from the observer's x axis
  Vector3 position;      ///< range cos(bearing), range sin(bearing), 0
};
/// The paper's implementation's detection (cmcl_msgs/msg/RobotDetection): robots by index, the
/// target's position in the observer's base frame; the orientation is not filled.
struct IndexedRobotDetection {
  static constexpr std::string_view kType = "cmcl_msgs/msg/RobotDetection";
  Header header;
  std::int32_t observer_id = 0, detected_id = 0;
  Pose pose;
  std::uint8_t type = 1;
};
/// One belief message of the exchange: the bytes on the link and what the receiver decodes.
struct BeliefMessage {
  static constexpr std::string_view kType = "cmcl_interfaces/msg/BeliefMessage";
  Header header;  ///< stamp: when it was sent; frame_id: map
  std::string method, sender, receiver;
  bool reply = false;              ///< sent back to an observer (reciprocal exchange)
  std::string fate;                ///< delivered, lost or stale
  Time delivered;                  ///< arrival; 0 unless delivered
  std::vector<std::uint8_t> data;  ///< the encoded message (docs/messages.md)
  std::vector<Vector3> points;     ///< decoded: the points, or the mixture's means, map frame
  std::vector<double> weights;     ///< one per point
};

void write(CdrWriter& out, const PoseStamped& m);
void write(CdrWriter& out, const PointStamped& m);
void write(CdrWriter& out, const PoseWithCovarianceStamped& m);
void write(CdrWriter& out, const PoseArray& m);
void write(CdrWriter& out, const Odometry& m);
void write(CdrWriter& out, const LaserScan& m);
void write(CdrWriter& out, const TFMessage& m);
void write(CdrWriter& out, const OccupancyGrid& m);
void write(CdrWriter& out, const MarkerArray& m);
void write(CdrWriter& out, const RobotDetection& m);
void write(CdrWriter& out, const IndexedRobotDetection& m);
void write(CdrWriter& out, const BeliefMessage& m);

void read(CdrReader& in, PoseStamped& m);
void read(CdrReader& in, PointStamped& m);
void read(CdrReader& in, PoseWithCovarianceStamped& m);
void read(CdrReader& in, PoseArray& m);
void read(CdrReader& in, Odometry& m);
void read(CdrReader& in, LaserScan& m);
void read(CdrReader& in, TFMessage& m);
void read(CdrReader& in, OccupancyGrid& m);
void read(CdrReader& in, MarkerArray& m);
void read(CdrReader& in, RobotDetection& m);
void read(CdrReader& in, IndexedRobotDetection& m);
void read(CdrReader& in, BeliefMessage& m);

/// A message's CDR bytes.
template <class M>
std::string encode(const M& message) {
  CdrWriter out;
  write(out, message);
  return out.take();
}
/// A message from its CDR bytes: all of them, but for up to 3 bytes of final padding. Throws CdrError.
template <class M>
M decode(std::string_view bytes) {
  CdrReader in(bytes);
  M message;
  read(in, message);
  if (in.left() > 3) throw CdrError(std::to_string(in.left()) + " bytes after the end of a " + std::string(M::kType));
  return message;
}

/// The rotation by `yaw_rad` about z. Its z and w are chosen among the neighbours of sin(yaw/2) and
/// cos(yaw/2) so that quaternion_yaw gives `yaw_rad` back to the bit for any yaw in [-pi, pi].
Quaternion yaw_quaternion(double yaw_rad);
/// The yaw of a rotation: 2 atan2(z, w) for a rotation about z only (w made >= 0), else the z-y-x
/// Euler yaw, atan2(2 (w z + x y), 1 - 2 (y^2 + z^2)).
double quaternion_yaw(const Quaternion& q);

/// The ros2msg definition of `type` (e.g. "sensor_msgs/msg/LaserScan") with every message it uses,
/// each after a line of 80 '=' and "MSG: pkg/Name", as rosbag2 writes schemas; "" for a type not
/// listed above.
std::string definition(std::string_view type);

}  // namespace cmcl::ros
