#pragma once
/// Versioned binary log of a run's event stream, and its replay (docs/event-log.md). Every block
/// of records carries a CRC-32, and the reader checks the whole log before the first event is
/// replayed, so a replay never stops half way.

#include "cmcl/core/output_file.hpp"
#include "cmcl/scenarios/scenario.hpp"
#include "cmcl/sim/events.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cmcl::sim {

/// What a log says about its run.
struct LogHeader {
  std::uint32_t version = 2;
  std::uint32_t steps_per_second = 60;
  std::uint64_t seed = 0;
  std::uint64_t scenario_fingerprint = 0;  ///< scenarios::scenario_fingerprint of the recorded scenario
  std::vector<std::string> robot_names;
  std::vector<std::uint32_t> beams;  ///< LiDAR beams of every robot, as its scans must have
};

/// The most bytes an event log may hold: a replay reads it into memory.
inline constexpr std::uintmax_t kMaxEventLogBytes = std::uintmax_t{4} << 30;

/// An upper bound on the bytes of the event log of `scenario`: ground truth and odometry of every
/// robot each step, every scan, at most one detection per camera frame and robot, the step ends.
double event_log_bytes(const scenarios::Scenario& scenario);

/// CRC-32 (IEEE 802.3, reflected, as zlib's crc32) of `bytes`.
std::uint32_t crc32(std::string_view bytes);

/// An EventSink that writes every event to a file, little-endian.
class EventLogWriter final : public EventSink {
 public:
  /// The log appears under `path` only at close() (cmcl/output_file.hpp). Throws
  /// cmcl::WriteError when the file cannot be written.
  EventLogWriter(const std::string& path, const LogHeader& header);

  void on_ground_truth(std::int64_t step, int robot, const Pose2& p) override;
  void on_odometry(std::int64_t step, int robot, const Pose2& p) override;
  void on_scan(std::int64_t step, int robot, const robots::Scan& scan) override;
  void on_detection(std::int64_t step, const Detection& d) override;
  void on_step_end(std::int64_t step) override;
  /// Writes the end of the log and renames it into place; throws cmcl::WriteError.
  void close();

 private:
  void flush_block();

  OutputFile out_;
  std::vector<char> block_;
  std::int64_t steps_ = 0;
};

/// Bad or truncated log bytes.
class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads a log, checks all of it, and replays its events, in order, into a sink.
class EventLogReader final : public EventSource {
 public:
  /// Reads and checks the whole file (checksums, record structure, steps, values: the table of
  /// docs/event-log.md); throws LogError "PATH: byte N: problem" on the first problem.
  explicit EventLogReader(const std::string& path);

  const LogHeader& header() const { return header_; }
  /// Replays every event of the checked log.
  void replay(EventSink& sink) const override;

 private:
  void walk(EventSink* sink) const;

  std::string path_;
  LogHeader header_;
  std::vector<char> bytes_;
  std::size_t body_offset_ = 0;
};

}  // namespace cmcl::sim
