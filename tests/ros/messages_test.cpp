// The CDR coder against bytes laid out by hand, every message through a round trip, refused
// bytes, and the yaw's exact round trip through a quaternion.

#include "cmcl/core/random.hpp"
#include "cmcl/ros/messages.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <numbers>

namespace cmcl::ros {
namespace {

std::string bytes(std::initializer_list<int> values) {
  std::string out;
  for (const int v : values) out.push_back(static_cast<char>(v));
  return out;
}

TEST(Cdr, PoseStampedHasTheLayoutOfTheSpecification) {
  PoseStamped m;
  m.header = {{1, 2}, "m"};
  m.pose.position = {1.0, 0.0, 0.0};
  const std::string out = encode(m);
  // The encapsulation header, sec, nanosec, the string "m" (length 2 with its NUL), padding to a
  // multiple of 8 counted from the end of the encapsulation header (14 -> 16), then seven doubles.
  const std::string head = bytes({0, 1, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 0, 'm', 0, 0, 0});
  ASSERT_EQ(out.size(), head.size() + 7 * 8);
  EXPECT_EQ(out.substr(0, head.size()), head);
  double x;
  std::memcpy(&x, out.data() + head.size(), 8);
  EXPECT_EQ(x, 1.0);
  double w;
  std::memcpy(&w, out.data() + head.size() + 6 * 8, 8);
  EXPECT_EQ(w, 1.0);
}

TEST(Cdr, EveryMessageComesBackAsItWent) {
  LaserScan scan;
  scan.header = {{5, 6}, "A/base_link"};
  scan.angle_min = -3.1f, scan.angle_increment = 0.01f, scan.range_max = 12.f;
  scan.ranges = {1.f, std::numeric_limits<float>::infinity(), 3.5f};
  const auto back = decode<LaserScan>(encode(scan));
  EXPECT_EQ(back.header.frame_id, "A/base_link");
  EXPECT_EQ(back.header.stamp.nanosec, 6u);
  EXPECT_EQ(back.ranges, scan.ranges);
  EXPECT_EQ(back.angle_increment, 0.01f);

  Odometry odom;
  odom.child_frame_id = "A/base_link";
  odom.pose.position = {1, 2, 3};
  odom.pose_covariance[35] = 0.5;
  const auto odom_back = decode<Odometry>(encode(odom));
  EXPECT_EQ(odom_back.pose.position.y, 2.0);
  EXPECT_EQ(odom_back.pose_covariance[35], 0.5);

  MarkerArray markers;
  markers.markers.resize(2);
  markers.markers[1].points = {{1, 2, 3}};
  markers.markers[1].text = "hello";
  const auto markers_back = decode<MarkerArray>(encode(markers));
  ASSERT_EQ(markers_back.markers.size(), 2u);
  EXPECT_EQ(markers_back.markers[1].points[0].z, 3.0);
  EXPECT_EQ(markers_back.markers[1].text, "hello");

  BeliefMessage belief;
  belief.method = "compresspp", belief.sender = "A", belief.receiver = "B", belief.fate = "delivered";
  belief.data = {1, 2, 3};
  belief.points = {{1, 1, 0}};
  belief.weights = {1.0};
  const auto belief_back = decode<BeliefMessage>(encode(belief));
  EXPECT_EQ(belief_back.data, belief.data);
  EXPECT_EQ(belief_back.weights, belief.weights);

  OccupancyGrid grid;
  grid.width = 2, grid.height = 1, grid.data = {0, -1};
  EXPECT_EQ(decode<OccupancyGrid>(encode(grid)).data, grid.data);

  TFMessage tf;
  tf.transforms.push_back({{{1, 0}, "map"}, "A/odom", {1, 2, 0}, {}});
  EXPECT_EQ(decode<TFMessage>(encode(tf)).transforms[0].child_frame_id, "A/odom");

  RobotDetection d{{{0, 0}, "A/base_link"}, "A", "B", 2.5, -0.25, {}};
  const auto d_back = decode<RobotDetection>(encode(d));
  EXPECT_EQ(d_back.range, 2.5);
  EXPECT_EQ(d_back.bearing, -0.25);
  EXPECT_EQ(d_back.target, "B");
}

TEST(Cdr, RefusesCutAndOversizedMessages) {
  PoseArray poses;
  poses.poses.resize(3);
  const std::string whole = encode(poses);
  for (std::size_t n = 0; n + 3 < whole.size(); ++n) {
    EXPECT_THROW(decode<PoseArray>(whole.substr(0, n)), CdrError) << n;
  }
  std::string huge = whole;
  huge[4 + 12] = '\xff', huge[4 + 13] = '\xff', huge[4 + 14] = '\xff', huge[4 + 15] = '\x7f';  // the pose count
  EXPECT_THROW(decode<PoseArray>(huge), CdrError);
  EXPECT_THROW(decode<PoseArray>(whole + std::string(8, '\0')), CdrError);
  std::string big_endian = whole;
  big_endian[1] = 0;
  EXPECT_THROW(decode<PoseArray>(big_endian), CdrError);
}

TEST(Yaw, ComesBackToTheBitFromItsQuaternion) {
  Rng rng(7);
  std::vector<double> yaws = {0.0, -0.0, -std::numbers::pi, std::nextafter(std::numbers::pi, 0.0), 1e-300, -1e-17, 0.5, -2.0};
  for (int i = 0; i < 200000; ++i) yaws.push_back(rng.uniform(-std::numbers::pi, std::numbers::pi));
  for (const double yaw : yaws) {
    const Quaternion q = yaw_quaternion(yaw);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(quaternion_yaw(q)), std::bit_cast<std::uint64_t>(yaw)) << yaw;
    ASSERT_NEAR(q.z * q.z + q.w * q.w, 1.0, 1e-15) << yaw;
  }
}

TEST(Yaw, OfAGeneralRotationIsTheEulerYaw) {
  // 90 degrees about z after 90 about x: the yaw is still 90 degrees.
  const double h = std::sqrt(0.5);
  const Quaternion z90{0, 0, h, h}, x90{h, 0, 0, h};
  const Quaternion q{
      z90.w * x90.x + z90.x * x90.w + z90.y * x90.z - z90.z * x90.y, z90.w * x90.y - z90.x * x90.z + z90.y * x90.w + z90.z * x90.x,
      z90.w * x90.z + z90.x * x90.y - z90.y * x90.x + z90.z * x90.w, z90.w * x90.w - z90.x * x90.x - z90.y * x90.y - z90.z * x90.z};
  EXPECT_NEAR(quaternion_yaw(q), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(quaternion_yaw({0, 0, -h, -h}), std::numbers::pi / 2, 1e-15);  // -q is the same rotation
}

TEST(Definitions, ListEveryMessageTheyUseOnce) {
  const std::string scan = definition("sensor_msgs/msg/LaserScan");
  EXPECT_EQ(scan.rfind("std_msgs/Header header\n", 0), 0u);
  EXPECT_NE(scan.find("\nMSG: std_msgs/Header\n"), std::string::npos);
  EXPECT_NE(scan.find("\nMSG: builtin_interfaces/Time\n"), std::string::npos);
  const std::string markers = definition("visualization_msgs/msg/MarkerArray");
  const auto first = markers.find("MSG: geometry_msgs/Point\n");
  ASSERT_NE(first, std::string::npos);
  EXPECT_EQ(markers.find("MSG: geometry_msgs/Point\n", first + 1), std::string::npos);
  EXPECT_EQ(definition("foo_msgs/msg/Bar"), "");
}

}  // namespace
}  // namespace cmcl::ros
