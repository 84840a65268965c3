#pragma once
/// The simulator's output: a time-ordered stream of sensor events, consumed through EventSink.
///
/// Order within a step (fixed): for each robot in scenario order, its ground truth, then its
/// odometry, then its scan when the LiDAR fires; then, for each observer and target in order, the
/// detections when the cameras fire; then the end of the step.

#include "cmcl/core/pose.hpp"
#include "cmcl/robots/camera.hpp"
#include "cmcl/robots/lidar.hpp"

#include <cstdint>
#include <vector>

namespace cmcl::sim {

/// Time of a step, s.
inline double step_time_s(std::int64_t step, int steps_per_second) { return static_cast<double>(step) / steps_per_second; }

/// A camera detection of `target` by `observer` (robot indices in the scenario).
struct Detection {
  int observer = 0;
  int target = 0;
  robots::RangeBearing measurement;
};

/// Receives the events of a run. Every method has an empty default.
class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual void on_ground_truth(std::int64_t /*step*/, int /*robot*/, const Pose2& /*map_T_robot*/) {}
  virtual void on_odometry(std::int64_t /*step*/, int /*robot*/, const Pose2& /*odom_T_robot*/) {}
  virtual void on_scan(std::int64_t /*step*/, int /*robot*/, const robots::Scan& /*scan*/) {}
  virtual void on_detection(std::int64_t /*step*/, const Detection& /*detection*/) {}
  /// After every event of `step`.
  virtual void on_step_end(std::int64_t /*step*/) {}
};

/// Events that can be replayed into a sink, any number of times: a checked event log, a bag.
class EventSource {
 public:
  virtual ~EventSource() = default;
  virtual void replay(EventSink& sink) const = 0;
};

/// Forwards every event to several sinks, in order.
class FanOut final : public EventSink {
 public:
  explicit FanOut(std::vector<EventSink*> sinks) : sinks_(std::move(sinks)) {}
  void on_ground_truth(std::int64_t step, int robot, const Pose2& p) override {
    for (auto* s : sinks_) s->on_ground_truth(step, robot, p);
  }
  void on_odometry(std::int64_t step, int robot, const Pose2& p) override {
    for (auto* s : sinks_) s->on_odometry(step, robot, p);
  }
  void on_scan(std::int64_t step, int robot, const robots::Scan& scan) override {
    for (auto* s : sinks_) s->on_scan(step, robot, scan);
  }
  void on_detection(std::int64_t step, const Detection& d) override {
    for (auto* s : sinks_) s->on_detection(step, d);
  }
  void on_step_end(std::int64_t step) override {
    for (auto* s : sinks_) s->on_step_end(step);
  }

 private:
  std::vector<EventSink*> sinks_;
};

/// Events kept in memory as they arrive, in order, and replayed as they came.
class EventRecording final : public EventSink, public EventSource {
 public:
  void on_ground_truth(std::int64_t step, int robot, const Pose2& p) override { events_.push_back({Kind::kTruth, step, robot, p, {}, {}}); }
  void on_odometry(std::int64_t step, int robot, const Pose2& p) override { events_.push_back({Kind::kOdometry, step, robot, p, {}, {}}); }
  void on_scan(std::int64_t step, int robot, const robots::Scan& scan) override {
    events_.push_back({Kind::kScan, step, robot, {}, scan, {}});
  }
  void on_detection(std::int64_t step, const Detection& d) override { events_.push_back({Kind::kDetection, step, 0, {}, {}, d}); }
  void on_step_end(std::int64_t step) override { events_.push_back({Kind::kStepEnd, step, 0, {}, {}, {}}); }
  void replay(EventSink& sink) const override;
  std::size_t size() const { return events_.size(); }

 private:
  enum class Kind { kTruth, kOdometry, kScan, kDetection, kStepEnd };
  struct Event {
    Kind kind;
    std::int64_t step;
    int robot;
    Pose2 pose;
    robots::Scan scan;
    Detection detection;
  };
  std::vector<Event> events_;
};

}  // namespace cmcl::sim
