#include "cmcl/ros/messages.hpp"

#include <cmath>
#include <functional>
#include <map>
#include <set>

namespace cmcl::ros {
namespace {

// The parts every message shares, in their CDR order.
void put(CdrWriter& out, const Time& t) { out.put(t.sec), out.put(t.nanosec); }
void put(CdrWriter& out, const Header& h) { put(out, h.stamp), out.put_string(h.frame_id); }
void put(CdrWriter& out, const Vector3& v) { out.put(v.x), out.put(v.y), out.put(v.z); }
void put(CdrWriter& out, const Quaternion& q) { out.put(q.x), out.put(q.y), out.put(q.z), out.put(q.w); }
void put(CdrWriter& out, const Pose& p) { put(out, p.position), put(out, p.orientation); }
void put(CdrWriter& out, const Covariance& c) { out.put_array(c.data(), c.size()); }
void put(CdrWriter& out, const ColorRGBA& c) { out.put(c.r), out.put(c.g), out.put(c.b), out.put(c.a); }
void put(CdrWriter& out, const TransformStamped& t);
void put(CdrWriter& out, const Marker& m);
template <class T>
void put_sequence(CdrWriter& out, const std::vector<T>& items) {
  out.put_count(items.size());
  if constexpr (std::is_arithmetic_v<T>) {
    out.put_array(items.data(), items.size());
  } else {
    for (const auto& item : items) put(out, item);
  }
}

void get(CdrReader& in, Time& t) { t.sec = in.get<std::int32_t>(), t.nanosec = in.get<std::uint32_t>(); }
void get(CdrReader& in, Header& h) { get(in, h.stamp), h.frame_id = in.get_string(); }
void get(CdrReader& in, Vector3& v) { v.x = in.get<double>(), v.y = in.get<double>(), v.z = in.get<double>(); }
void get(CdrReader& in, Quaternion& q) { q.x = in.get<double>(), q.y = in.get<double>(), q.z = in.get<double>(), q.w = in.get<double>(); }
void get(CdrReader& in, Pose& p) { get(in, p.position), get(in, p.orientation); }
void get(CdrReader& in, Covariance& c) { in.get_array(c.data(), c.size()); }
void get(CdrReader& in, ColorRGBA& c) { c.r = in.get<float>(), c.g = in.get<float>(), c.b = in.get<float>(), c.a = in.get<float>(); }
void get(CdrReader& in, TransformStamped& t);
void get(CdrReader& in, Marker& m);
/// The fewest bytes an element takes, so a count is checked against the bytes left.
template <class T>
std::size_t min_bytes() {
  if constexpr (std::is_arithmetic_v<T>) return sizeof(T);
  return 4;
}
template <class T>
void get_sequence(CdrReader& in, std::vector<T>& items) {
  items.resize(in.get_count(min_bytes<T>()));
  if constexpr (std::is_arithmetic_v<T>) {
    in.get_array(items.data(), items.size());
  } else {
    for (auto& item : items) get(in, item);
  }
}

void put(CdrWriter& out, const TransformStamped& t) {
  put(out, t.header), out.put_string(t.child_frame_id), put(out, t.translation), put(out, t.rotation);
}
void get(CdrReader& in, TransformStamped& t) {
  get(in, t.header), t.child_frame_id = in.get_string(), get(in, t.translation), get(in, t.rotation);
}
void put(CdrWriter& out, const Marker& m) {
  put(out, m.header), out.put_string(m.ns), out.put(m.id), out.put(m.type), out.put(m.action);
  put(out, m.pose), put(out, m.scale), put(out, m.color), put(out, m.lifetime), out.put<std::uint8_t>(m.frame_locked);
  put_sequence(out, m.points), put_sequence(out, m.colors);
  out.put_string(m.text), out.put_string(m.mesh_resource), out.put<std::uint8_t>(m.mesh_use_embedded_materials);
}
bool get_bool(CdrReader& in) {
  const auto v = in.get<std::uint8_t>();
  if (v > 1) throw CdrError("a bool reads " + std::to_string(v) + ", expected 0 or 1");
  return v == 1;
}
void get(CdrReader& in, Marker& m) {
  get(in, m.header), m.ns = in.get_string(), m.id = in.get<std::int32_t>(), m.type = in.get<std::int32_t>();
  m.action = in.get<std::int32_t>(), get(in, m.pose), get(in, m.scale), get(in, m.color), get(in, m.lifetime);
  m.frame_locked = get_bool(in), get_sequence(in, m.points), get_sequence(in, m.colors);
  m.text = in.get_string(), m.mesh_resource = in.get_string(), m.mesh_use_embedded_materials = get_bool(in);
}

}  // namespace

Time time_from_ns(std::int64_t ns) {
  if (ns < 0 || ns / 1000000000 > INT32_MAX) throw CdrError("time " + std::to_string(ns) + " ns outside a ROS time");
  return {static_cast<std::int32_t>(ns / 1000000000), static_cast<std::uint32_t>(ns % 1000000000)};
}
std::int64_t to_ns(const Time& t) { return std::int64_t{t.sec} * 1000000000 + t.nanosec; }

double quaternion_yaw(const Quaternion& q) {
  if (q.x == 0.0 && q.y == 0.0) return q.w < 0.0 ? 2.0 * std::atan2(-q.z, -q.w) : 2.0 * std::atan2(q.z, q.w);
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

Quaternion yaw_quaternion(double yaw_rad) {
  const Quaternion q{0.0, 0.0, std::sin(yaw_rad / 2.0), std::cos(yaw_rad / 2.0)};
  if (!std::isfinite(yaw_rad) || quaternion_yaw(q) == yaw_rad) return q;
  // atan2 resolves z and w finer than the yaw's last bit, so a few neighbours hold the exact one.
  for (int steps = 1; steps <= 8; ++steps) {
    for (int dz = -steps; dz <= steps; ++dz) {
      for (int dw = -steps; dw <= steps; ++dw) {
        if (std::max(std::abs(dz), std::abs(dw)) != steps) continue;
        Quaternion n = q;
        for (int k = 0; k < std::abs(dz); ++k) n.z = std::nextafter(n.z, dz > 0 ? 2.0 : -2.0);
        for (int k = 0; k < std::abs(dw); ++k) n.w = std::nextafter(n.w, dw > 0 ? 2.0 : -2.0);
        if (quaternion_yaw(n) == yaw_rad) return n;
      }
    }
  }
  // Near +-pi, w is a few ulps of 1e-16 that a neighbour search does not reach: w = 0 gives +-pi.
  const Quaternion edge{0.0, 0.0, yaw_rad < 0 ? -1.0 : 1.0, 0.0};
  return quaternion_yaw(edge) == yaw_rad ? edge : q;
}

void write(CdrWriter& out, const PoseStamped& m) { put(out, m.header), put(out, m.pose); }
void write(CdrWriter& out, const PointStamped& m) { put(out, m.header), put(out, m.point); }
void write(CdrWriter& out, const PoseWithCovarianceStamped& m) { put(out, m.header), put(out, m.pose), put(out, m.covariance); }
void write(CdrWriter& out, const PoseArray& m) { put(out, m.header), put_sequence(out, m.poses); }
void write(CdrWriter& out, const Odometry& m) {
  put(out, m.header), out.put_string(m.child_frame_id), put(out, m.pose), put(out, m.pose_covariance);
  put(out, m.linear), put(out, m.angular), put(out, m.twist_covariance);
}
void write(CdrWriter& out, const LaserScan& m) {
  put(out, m.header);
  for (const float v : {m.angle_min, m.angle_max, m.angle_increment, m.time_increment, m.scan_time, m.range_min, m.range_max}) out.put(v);
  put_sequence(out, m.ranges), put_sequence(out, m.intensities);
}
void write(CdrWriter& out, const TFMessage& m) { put_sequence(out, m.transforms); }
void write(CdrWriter& out, const OccupancyGrid& m) {
  put(out, m.header), put(out, m.map_load_time), out.put(m.resolution), out.put(m.width), out.put(m.height), put(out, m.origin);
  put_sequence(out, m.data);
}
void write(CdrWriter& out, const MarkerArray& m) { put_sequence(out, m.markers); }
void write(CdrWriter& out, const RobotDetection& m) {
  put(out, m.header), out.put_string(m.observer), out.put_string(m.target), out.put(m.range), out.put(m.bearing), put(out, m.position);
}
void write(CdrWriter& out, const IndexedRobotDetection& m) {
  put(out, m.header), out.put(m.observer_id), out.put(m.detected_id), put(out, m.pose), out.put(m.type);
}
void write(CdrWriter& out, const BeliefMessage& m) {
  put(out, m.header), out.put_string(m.method), out.put_string(m.sender), out.put_string(m.receiver), out.put<std::uint8_t>(m.reply);
  out.put_string(m.fate), put(out, m.delivered), put_sequence(out, m.data), put_sequence(out, m.points), put_sequence(out, m.weights);
}

void read(CdrReader& in, PoseStamped& m) { get(in, m.header), get(in, m.pose); }
void read(CdrReader& in, PointStamped& m) { get(in, m.header), get(in, m.point); }
void read(CdrReader& in, PoseWithCovarianceStamped& m) { get(in, m.header), get(in, m.pose), get(in, m.covariance); }
void read(CdrReader& in, PoseArray& m) { get(in, m.header), get_sequence(in, m.poses); }
void read(CdrReader& in, Odometry& m) {
  get(in, m.header), m.child_frame_id = in.get_string(), get(in, m.pose), get(in, m.pose_covariance);
  get(in, m.linear), get(in, m.angular), get(in, m.twist_covariance);
}
void read(CdrReader& in, LaserScan& m) {
  get(in, m.header);
  for (float* v : {&m.angle_min, &m.angle_max, &m.angle_increment, &m.time_increment, &m.scan_time, &m.range_min, &m.range_max}) {
    *v = in.get<float>();
  }
  get_sequence(in, m.ranges), get_sequence(in, m.intensities);
}
void read(CdrReader& in, TFMessage& m) { get_sequence(in, m.transforms); }
void read(CdrReader& in, OccupancyGrid& m) {
  get(in, m.header), get(in, m.map_load_time), m.resolution = in.get<float>(), m.width = in.get<std::uint32_t>();
  m.height = in.get<std::uint32_t>(), get(in, m.origin), get_sequence(in, m.data);
}
void read(CdrReader& in, MarkerArray& m) { get_sequence(in, m.markers); }
void read(CdrReader& in, RobotDetection& m) {
  get(in, m.header), m.observer = in.get_string(), m.target = in.get_string(), m.range = in.get<double>();
  m.bearing = in.get<double>(), get(in, m.position);
}
void read(CdrReader& in, IndexedRobotDetection& m) {
  get(in, m.header), m.observer_id = in.get<std::int32_t>(), m.detected_id = in.get<std::int32_t>(), get(in, m.pose);
  m.type = in.get<std::uint8_t>();
}
void read(CdrReader& in, BeliefMessage& m) {
  get(in, m.header), m.method = in.get_string(), m.sender = in.get_string(), m.receiver = in.get_string(), m.reply = get_bool(in);
  m.fate = in.get_string(), get(in, m.delivered), get_sequence(in, m.data), get_sequence(in, m.points), get_sequence(in, m.weights);
}

namespace {

/// One message definition as a .msg file has it, and the messages its fields use.
struct Definition {
  std::string_view text;
  std::vector<std::string_view> uses;
};

const std::map<std::string_view, Definition>& definitions() {
  static const std::map<std::string_view, Definition> table = {
      {"builtin_interfaces/Time", {"int32 sec\nuint32 nanosec\n", {}}},
      {"builtin_interfaces/Duration", {"int32 sec\nuint32 nanosec\n", {}}},
      {"std_msgs/Header", {"builtin_interfaces/Time stamp\nstring frame_id\n", {"builtin_interfaces/Time"}}},
      {"std_msgs/ColorRGBA", {"float32 r\nfloat32 g\nfloat32 b\nfloat32 a\n", {}}},
      {"geometry_msgs/Point", {"float64 x\nfloat64 y\nfloat64 z\n", {}}},
      {"geometry_msgs/Vector3", {"float64 x\nfloat64 y\nfloat64 z\n", {}}},
      {"geometry_msgs/Quaternion", {"float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n", {}}},
      {"geometry_msgs/Pose", {"Point position\nQuaternion orientation\n", {"geometry_msgs/Point", "geometry_msgs/Quaternion"}}},
      {"geometry_msgs/PoseStamped", {"std_msgs/Header header\nPose pose\n", {"std_msgs/Header", "geometry_msgs/Pose"}}},
      {"geometry_msgs/PointStamped", {"std_msgs/Header header\nPoint point\n", {"std_msgs/Header", "geometry_msgs/Point"}}},
      {"geometry_msgs/PoseWithCovariance", {"Pose pose\nfloat64[36] covariance\n", {"geometry_msgs/Pose"}}},
      {"geometry_msgs/PoseWithCovarianceStamped",
       {"std_msgs/Header header\nPoseWithCovariance pose\n", {"std_msgs/Header", "geometry_msgs/PoseWithCovariance"}}},
      {"geometry_msgs/PoseArray", {"std_msgs/Header header\nPose[] poses\n", {"std_msgs/Header", "geometry_msgs/Pose"}}},
      {"geometry_msgs/Twist", {"Vector3 linear\nVector3 angular\n", {"geometry_msgs/Vector3"}}},
      {"geometry_msgs/TwistWithCovariance", {"Twist twist\nfloat64[36] covariance\n", {"geometry_msgs/Twist"}}},
      {"geometry_msgs/Transform", {"Vector3 translation\nQuaternion rotation\n", {"geometry_msgs/Vector3", "geometry_msgs/Quaternion"}}},
      {"geometry_msgs/TransformStamped",
       {"std_msgs/Header header\nstring child_frame_id\nTransform transform\n", {"std_msgs/Header", "geometry_msgs/Transform"}}},
      {"nav_msgs/Odometry",
       {"std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\ngeometry_msgs/TwistWithCovariance twist\n",
        {"std_msgs/Header", "geometry_msgs/PoseWithCovariance", "geometry_msgs/TwistWithCovariance"}}},
      {"nav_msgs/MapMetaData",
       {"builtin_interfaces/Time map_load_time\nfloat32 resolution\nuint32 width\nuint32 height\ngeometry_msgs/Pose origin\n",
        {"builtin_interfaces/Time", "geometry_msgs/Pose"}}},
      {"nav_msgs/OccupancyGrid", {"std_msgs/Header header\nMapMetaData info\nint8[] data\n", {"std_msgs/Header", "nav_msgs/MapMetaData"}}},
      {"sensor_msgs/LaserScan",
       {"std_msgs/Header header\nfloat32 angle_min\nfloat32 angle_max\nfloat32 angle_increment\nfloat32 time_increment\n"
        "float32 scan_time\nfloat32 range_min\nfloat32 range_max\nfloat32[] ranges\nfloat32[] intensities\n",
        {"std_msgs/Header"}}},
      {"tf2_msgs/TFMessage", {"geometry_msgs/TransformStamped[] transforms\n", {"geometry_msgs/TransformStamped"}}},
      {"visualization_msgs/Marker",
       {"int32 ARROW=0\nint32 CUBE=1\nint32 SPHERE=2\nint32 CYLINDER=3\nint32 LINE_STRIP=4\nint32 LINE_LIST=5\nint32 CUBE_LIST=6\n"
        "int32 SPHERE_LIST=7\nint32 POINTS=8\nint32 TEXT_VIEW_FACING=9\nint32 MESH_RESOURCE=10\nint32 TRIANGLE_LIST=11\n"
        "int32 ADD=0\nint32 MODIFY=0\nint32 DELETE=2\nint32 DELETEALL=3\n"
        "std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\ngeometry_msgs/Pose pose\n"
        "geometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\nbuiltin_interfaces/Duration lifetime\nbool frame_locked\n"
        "geometry_msgs/Point[] points\nstd_msgs/ColorRGBA[] colors\nstring text\nstring mesh_resource\nbool mesh_use_embedded_materials\n",
        {"std_msgs/Header", "geometry_msgs/Pose", "geometry_msgs/Vector3", "std_msgs/ColorRGBA", "builtin_interfaces/Duration",
         "geometry_msgs/Point"}}},
      {"visualization_msgs/MarkerArray", {"Marker[] markers\n", {"visualization_msgs/Marker"}}},
      {"cmcl_interfaces/RobotDetection",
       {"# A camera detection of target by observer, as the filter takes it.\n"
        "std_msgs/Header header\nstring observer\nstring target\nfloat64 range\nfloat64 bearing\ngeometry_msgs/Point position\n",
        {"std_msgs/Header", "geometry_msgs/Point"}}},
      {"cmcl_msgs/RobotDetection",
       {"std_msgs/Header header\nint32 observer_id\nint32 detected_id\ngeometry_msgs/Pose pose\nuint8 type\n",
        {"std_msgs/Header", "geometry_msgs/Pose"}}},
      {"cmcl_interfaces/BeliefMessage",
       {"# One belief message of the exchange: its bytes on the link and what the receiver decodes.\n"
        "std_msgs/Header header\nstring method\nstring sender\nstring receiver\nbool reply\nstring fate\n"
        "builtin_interfaces/Time delivered\nuint8[] data\ngeometry_msgs/Point[] points\nfloat64[] weights\n",
        {"std_msgs/Header", "builtin_interfaces/Time", "geometry_msgs/Point"}}},
  };
  return table;
}

}  // namespace

std::string definition(std::string_view type) {
  std::string name(type);
  if (const auto at = name.find("/msg/"); at != std::string::npos) name.erase(at, 4);
  const auto& table = definitions();
  const auto top = table.find(name);
  if (top == table.end()) return "";
  std::string out(top->second.text);
  std::set<std::string_view> written{top->first};
  const std::function<void(const Definition&)> add_uses = [&](const Definition& d) {
    for (const std::string_view used : d.uses) {
      if (!written.insert(used).second) continue;
      const Definition& u = table.at(used);
      out += std::string(80, '=') + "\nMSG: " + std::string(used) + "\n" + std::string(u.text);
      add_uses(u);
    }
  };
  add_uses(top->second);
  return out;
}

}  // namespace cmcl::ros
