#pragma once
/// Versioned binary log of a run's event stream, and its replay (docs/event-log.md).

#include "cmcl/sim/events.hpp"

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace cmcl::sim {

/// What a log says about its run.
struct LogHeader {
  std::uint32_t version = 1;
  std::uint32_t steps_per_second = 60;
  std::uint64_t seed = 0;
  std::vector<std::string> robot_names;
};

/// An EventSink that writes every event to a file, little-endian.
class EventLogWriter final : public EventSink {
 public:
  /// Throws std::runtime_error when the file cannot be written.
  EventLogWriter(const std::string& path, const LogHeader& header);
  ~EventLogWriter() override;

  void on_ground_truth(std::int64_t step, int robot, const localization::Pose2& p) override;
  void on_odometry(std::int64_t step, int robot, const localization::Pose2& p) override;
  void on_scan(std::int64_t step, int robot, const robots::Scan& scan) override;
  void on_detection(std::int64_t step, const Detection& d) override;
  void on_step_end(std::int64_t step) override;
  /// Flushes and closes; throws std::runtime_error on a write failure.
  void close();

 private:
  std::ofstream out_;
  std::string path_;
  std::vector<char> buffer_;
  void flush_buffer();
};

/// Bad or truncated log bytes.
class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads a log and replays its events, in order, into a sink.
class EventLogReader {
 public:
  /// Reads the whole file; throws LogError (naming the file) when it is not a cmcl event log.
  explicit EventLogReader(const std::string& path);

  const LogHeader& header() const { return header_; }
  /// Replays every event; throws LogError on corrupt or truncated records.
  void replay(EventSink& sink) const;

 private:
  std::string path_;
  LogHeader header_;
  std::vector<char> bytes_;
  std::size_t body_offset_ = 0;
};

}  // namespace cmcl::sim
