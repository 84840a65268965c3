#include "cmcl/sim/events.hpp"

namespace cmcl::sim {

void EventRecording::replay(EventSink& sink) const {
  for (const Event& e : events_) {
    switch (e.kind) {
      case Kind::kTruth: sink.on_ground_truth(e.step, e.robot, e.pose); break;
      case Kind::kOdometry: sink.on_odometry(e.step, e.robot, e.pose); break;
      case Kind::kScan: sink.on_scan(e.step, e.robot, e.scan); break;
      case Kind::kDetection: sink.on_detection(e.step, e.detection); break;
      case Kind::kStepEnd: sink.on_step_end(e.step); break;
    }
  }
}

}  // namespace cmcl::sim
