#include "cmcl/sim/event_log.hpp"

#include "cmcl/localization/detection_noise.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace cmcl::sim {
namespace {

constexpr char kMagic[8] = {'C', 'M', 'C', 'L', 'L', 'O', 'G', '\0'};
constexpr std::uint32_t kVersion = 2;
enum class Record : std::uint8_t { kGroundTruth = 1, kOdometry = 2, kScan = 3, kDetection = 4, kStepEnd = 5, kEnd = 6 };
constexpr std::size_t kBlockBytes = 1u << 20;       ///< a block is written once it holds this much, at a step end
constexpr std::uint32_t kMaxBlockBytes = 1u << 26;  ///< what the reader accepts
constexpr std::uint32_t kMaxRobots = 1024;
constexpr std::uint32_t kMaxBeams = 100000;

// Little-endian primitives, whatever the host.
template <class T>
void put(std::vector<char>& out, T value) {
  static_assert(std::is_integral_v<T>);
  using U = std::make_unsigned_t<T>;
  auto u = static_cast<U>(value);
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    out.push_back(static_cast<char>(u & 0xFF));
    u = static_cast<U>(u >> 8);
  }
}
void put_double(std::vector<char>& out, double v) { put(out, std::bit_cast<std::uint64_t>(v)); }
void put_float(std::vector<char>& out, float v) { put(out, std::bit_cast<std::uint32_t>(v)); }
void put_pose(std::vector<char>& out, const Pose2& p) {
  put_double(out, p.x);
  put_double(out, p.y);
  put_double(out, p.theta);
}

class Cursor {
 public:
  Cursor(const std::vector<char>& bytes, std::size_t offset, const std::string& path)
      : bytes_(bytes), pos_(offset), end_(bytes.size()), path_(path) {}
  bool at_end() const { return pos_ == end_; }
  /// Reads stop at `end` (a block's end) until the limit is lifted by another call.
  void limit(std::size_t end) { end_ = end; }
  const char* data() const { return bytes_.data() + pos_; }
  std::size_t position() const { return pos_; }
  template <class T>
  T get() {
    static_assert(std::is_integral_v<T>);
    need(sizeof(T));
    std::make_unsigned_t<T> u = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      u |= static_cast<std::make_unsigned_t<T>>(static_cast<std::make_unsigned_t<T>>(static_cast<unsigned char>(bytes_[pos_ + i]))
                                                << (8 * i));
    }
    pos_ += sizeof(T);
    return static_cast<T>(u);
  }
  double get_double() { return std::bit_cast<double>(get<std::uint64_t>()); }
  float get_float() { return std::bit_cast<float>(get<std::uint32_t>()); }
  Pose2 get_pose() {
    const double x = get_double(), y = get_double(), t = get_double();
    return {x, y, t};
  }
  void skip(std::size_t n) {
    need(n);
    pos_ += n;
  }
  void need(std::size_t n) const {
    if (end_ - pos_ < n) fail("truncated");
  }
  [[noreturn]] void fail(const std::string& what) const { fail_at(pos_, what); }
  [[noreturn]] void fail_at(std::size_t at, const std::string& what) const {
    throw LogError(path_ + ": byte " + std::to_string(at) + ": " + what + ", expected a cmcl event log (version " +
                   std::to_string(kVersion) + ")");
  }

 private:
  const std::vector<char>& bytes_;
  std::size_t pos_;
  std::size_t end_;
  const std::string& path_;
};

std::uint32_t checksum(const std::vector<char>& bytes, std::size_t from, std::size_t to) {
  return crc32(std::string_view(bytes.data() + from, to - from));
}

bool finite(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }

}  // namespace

double event_log_bytes(const scenarios::Scenario& scenario) {
  // The records' sizes as the writer puts them: type, step, robot, then the payload.
  constexpr double kPose = 1 + 8 + 2 + 24, kScanHead = 1 + 8 + 2 + 24 + 4, kDetection = 1 + 8 + 2 + 2 + 16, kStepEnd = 1 + 8;
  const double steps = scenario.duration_s * scenario.steps_per_second + 1;
  const double robots = static_cast<double>(scenario.robots.size());
  double per_second = 0.0;
  for (const auto& r : scenario.robots) {
    per_second += r.lidar.rate_hz * (kScanHead + 5.0 * r.lidar.beams);
    if (r.camera_enabled) per_second += r.camera.rate_hz * robots * kDetection;
  }
  return steps * (kStepEnd + robots * 2 * kPose) + scenario.duration_s * per_second + 4096;
}

std::uint32_t crc32(std::string_view bytes) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (const char b : bytes) c = table[(c ^ static_cast<unsigned char>(b)) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

EventLogWriter::EventLogWriter(const std::string& path, const LogHeader& header) : out_(path) {
  std::vector<char> head;
  for (char c : kMagic) head.push_back(c);
  put(head, kVersion);
  put(head, header.steps_per_second);
  put(head, header.seed);
  put(head, header.scenario_fingerprint);
  put(head, static_cast<std::uint32_t>(header.robot_names.size()));
  for (std::size_t i = 0; i < header.robot_names.size(); ++i) {
    const std::string& name = header.robot_names[i];
    put(head, static_cast<std::uint16_t>(name.size()));
    head.insert(head.end(), name.begin(), name.end());
    put(head, i < header.beams.size() ? header.beams[i] : std::uint32_t{0});
  }
  put(head, checksum(head, 0, head.size()));
  out_.write(std::string_view(head.data(), head.size()));
  block_.reserve(kBlockBytes + (1u << 16));
}

/// A block: its length and CRC-32, then its records.
void EventLogWriter::flush_block() {
  if (block_.empty()) return;
  std::vector<char> prefix;
  put(prefix, static_cast<std::uint32_t>(block_.size()));
  put(prefix, checksum(block_, 0, block_.size()));
  out_.write(std::string_view(prefix.data(), prefix.size()));
  out_.write(std::string_view(block_.data(), block_.size()));
  block_.clear();
}

void EventLogWriter::close() {
  put(block_, static_cast<std::uint8_t>(Record::kEnd));
  put(block_, steps_);
  flush_block();
  out_.commit();
}

void EventLogWriter::on_ground_truth(std::int64_t step, int robot, const Pose2& p) {
  put(block_, static_cast<std::uint8_t>(Record::kGroundTruth));
  put(block_, step);
  put(block_, static_cast<std::uint16_t>(robot));
  put_pose(block_, p);
}

void EventLogWriter::on_odometry(std::int64_t step, int robot, const Pose2& p) {
  put(block_, static_cast<std::uint8_t>(Record::kOdometry));
  put(block_, step);
  put(block_, static_cast<std::uint16_t>(robot));
  put_pose(block_, p);
}

void EventLogWriter::on_scan(std::int64_t step, int robot, const robots::Scan& scan) {
  put(block_, static_cast<std::uint8_t>(Record::kScan));
  put(block_, step);
  put(block_, static_cast<std::uint16_t>(robot));
  put_double(block_, scan.angle_min_rad);
  put_double(block_, scan.angle_increment_rad);
  put_double(block_, scan.range_max_m);
  put(block_, static_cast<std::uint32_t>(scan.ranges_m.size()));
  for (float r : scan.ranges_m) put_float(block_, r);
  for (std::uint8_t h : scan.hit) put(block_, h);
}

void EventLogWriter::on_detection(std::int64_t step, const Detection& d) {
  put(block_, static_cast<std::uint8_t>(Record::kDetection));
  put(block_, step);
  put(block_, static_cast<std::uint16_t>(d.observer));
  put(block_, static_cast<std::uint16_t>(d.target));
  put_double(block_, d.measurement.range_m);
  put_double(block_, d.measurement.bearing_rad);
}

void EventLogWriter::on_step_end(std::int64_t step) {
  put(block_, static_cast<std::uint8_t>(Record::kStepEnd));
  put(block_, step);
  steps_ = step + 1;
  if (block_.size() >= kBlockBytes) flush_block();
}

EventLogReader::EventLogReader(const std::string& path) : path_(path) {
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (!error && size > kMaxEventLogBytes) {
    throw LogError(path + ": " + std::to_string(size) + " bytes, more than the 4 GiB limit of an event log (it is read into memory)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path, error)) throw LogError(path + ": cannot open the event log");
  bytes_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  Cursor h(bytes_, 0, path_);
  h.need(sizeof kMagic);
  if (std::memcmp(bytes_.data(), kMagic, sizeof kMagic) != 0) h.fail("bad magic");
  h.skip(sizeof kMagic);
  header_.version = h.get<std::uint32_t>();
  if (header_.version != kVersion) h.fail("unsupported version " + std::to_string(header_.version));
  header_.steps_per_second = h.get<std::uint32_t>();
  if (header_.steps_per_second == 0 || header_.steps_per_second > 10000) h.fail("steps per second not in [1, 10000]");
  header_.seed = h.get<std::uint64_t>();
  header_.scenario_fingerprint = h.get<std::uint64_t>();
  const auto count = h.get<std::uint32_t>();
  if (count == 0 || count > kMaxRobots) h.fail("robot count " + std::to_string(count) + " not in [1, " + std::to_string(kMaxRobots) + "]");
  for (std::uint32_t i = 0; i < count; ++i) {
    const auto len = h.get<std::uint16_t>();
    h.need(len);
    header_.robot_names.emplace_back(h.data(), len);
    h.skip(len);
    const auto beams = h.get<std::uint32_t>();
    if (beams == 0 || beams > kMaxBeams) h.fail("beam count " + std::to_string(beams) + " not in [1, " + std::to_string(kMaxBeams) + "]");
    header_.beams.push_back(beams);
  }
  const std::size_t header_end = h.position();
  if (h.get<std::uint32_t>() != checksum(bytes_, 0, header_end)) h.fail_at(header_end, "header checksum mismatch");
  body_offset_ = h.position();
  walk(nullptr);  // the whole log is checked before anything is replayed
}

void EventLogReader::replay(EventSink& sink) const { walk(&sink); }

void EventLogReader::walk(EventSink* sink) const {
  Cursor c(bytes_, body_offset_, path_);
  const auto robots = static_cast<int>(header_.robot_names.size());
  std::int64_t step = 0;  // of the records until the next step end
  bool ended = false;
  while (!ended) {
    // A block: length, CRC-32, records.
    c.limit(bytes_.size());
    if (c.at_end()) c.fail("truncated: the log has no end record");
    const auto length = c.get<std::uint32_t>();
    const auto crc = c.get<std::uint32_t>();
    const std::size_t start = c.position();
    if (length == 0 || length > kMaxBlockBytes) c.fail_at(start - 8, "block length " + std::to_string(length) + " out of range");
    c.need(length);
    if (checksum(bytes_, start, start + length) != crc) c.fail_at(start - 8, "block checksum mismatch");
    c.limit(start + length);
    while (!c.at_end()) {
      if (ended) c.fail("records after the end record");
      const std::size_t at = c.position();
      const auto type = static_cast<Record>(c.get<std::uint8_t>());
      const auto record_step = c.get<std::int64_t>();
      if (record_step != step) c.fail_at(at, "step " + std::to_string(record_step) + ", expected " + std::to_string(step));
      const auto robot_index = [&](std::uint16_t r) {
        if (r >= robots) c.fail("robot index " + std::to_string(r) + " out of range");
        return static_cast<int>(r);
      };
      switch (type) {
        case Record::kGroundTruth:
        case Record::kOdometry: {
          const int r = robot_index(c.get<std::uint16_t>());
          const Pose2 p = c.get_pose();
          if (!finite(p)) c.fail("a pose that is not finite");
          if (sink && type == Record::kGroundTruth) sink->on_ground_truth(step, r, p);
          if (sink && type == Record::kOdometry) sink->on_odometry(step, r, p);
          break;
        }
        case Record::kScan: {
          const int r = robot_index(c.get<std::uint16_t>());
          robots::Scan scan;
          scan.angle_min_rad = c.get_double();
          scan.angle_increment_rad = c.get_double();
          scan.range_max_m = c.get_double();
          if (!std::isfinite(scan.angle_min_rad) || !std::isfinite(scan.angle_increment_rad) || !(scan.range_max_m > 0.0) ||
              !std::isfinite(scan.range_max_m)) {
            c.fail("scan angles or maximum range not finite and positive");
          }
          const auto n = c.get<std::uint32_t>();
          if (n != header_.beams[static_cast<std::size_t>(r)]) {
            c.fail("a scan of " + std::to_string(n) + " beams, the header says " +
                   std::to_string(header_.beams[static_cast<std::size_t>(r)]));
          }
          c.need(static_cast<std::size_t>(n) * 5);
          scan.ranges_m.resize(n);
          scan.hit.resize(n);
          const auto range_max = static_cast<float>(scan.range_max_m);
          for (auto& v : scan.ranges_m) {
            v = c.get_float();
            if (!(v >= 0.0f && v <= range_max)) c.fail("a range outside [0, maximum range]");
          }
          for (auto& hit : scan.hit) {
            hit = c.get<std::uint8_t>();
            if (hit > 1) c.fail("a hit flag other than 0 or 1");
          }
          if (sink) sink->on_scan(step, r, scan);
          break;
        }
        case Record::kDetection: {
          Detection d;
          d.observer = robot_index(c.get<std::uint16_t>());
          d.target = robot_index(c.get<std::uint16_t>());
          if (d.observer == d.target) c.fail("a robot detecting itself");
          d.measurement.range_m = c.get_double();
          d.measurement.bearing_rad = c.get_double();
          if (!localization::valid_detection(d.measurement.range_m, d.measurement.bearing_rad)) {
            c.fail("a detection range not in [1 mm, 10 km] or a bearing beyond +-4 pi");
          }
          if (sink) sink->on_detection(step, d);
          break;
        }
        case Record::kStepEnd:
          if (sink) sink->on_step_end(step);
          ++step;
          break;
        case Record::kEnd:
          // Its step field is the number of steps, which the walk has just counted.
          ended = true;
          break;
        default: c.fail_at(at, "unknown record type " + std::to_string(static_cast<int>(type)));
      }
    }
  }
  c.limit(bytes_.size());
  if (!c.at_end()) c.fail("bytes after the end of the log");
  if (step == 0) c.fail("a log without steps");
}

}  // namespace cmcl::sim
