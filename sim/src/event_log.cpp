#include "cmcl/sim/event_log.hpp"

#include <bit>
#include <cstring>
#include <iterator>

namespace cmcl::sim {
namespace {

constexpr char kMagic[8] = {'C', 'M', 'C', 'L', 'L', 'O', 'G', '\0'};
constexpr std::uint32_t kVersion = 1;
enum class Record : std::uint8_t { kGroundTruth = 1, kOdometry = 2, kScan = 3, kDetection = 4, kStepEnd = 5 };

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
void put_pose(std::vector<char>& out, const localization::Pose2& p) {
  put_double(out, p.x);
  put_double(out, p.y);
  put_double(out, p.theta);
}

class Cursor {
 public:
  Cursor(const std::vector<char>& bytes, std::size_t offset, const std::string& path) : bytes_(bytes), pos_(offset), path_(path) {}
  bool at_end() const { return pos_ == bytes_.size(); }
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
  localization::Pose2 get_pose() {
    const double x = get_double(), y = get_double(), t = get_double();
    return {x, y, t};
  }
  void skip(std::size_t n) {
    need(n);
    pos_ += n;
  }
  void need(std::size_t n) const {
    if (bytes_.size() - pos_ < n) fail("truncated");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw LogError(path_ + ": byte " + std::to_string(pos_) + ": " + what + ", expected a cmcl event log (version " +
                   std::to_string(kVersion) + ")");
  }

 private:
  const std::vector<char>& bytes_;
  std::size_t pos_;
  const std::string& path_;
};

}  // namespace

EventLogWriter::EventLogWriter(const std::string& path, const LogHeader& header) : out_(path, std::ios::binary), path_(path) {
  if (!out_) throw std::runtime_error(path + ": cannot write the event log");
  buffer_.reserve(1u << 21);
  for (char c : kMagic) buffer_.push_back(c);
  put(buffer_, kVersion);
  put(buffer_, header.steps_per_second);
  put(buffer_, header.seed);
  put(buffer_, static_cast<std::uint32_t>(header.robot_names.size()));
  for (const auto& name : header.robot_names) {
    put(buffer_, static_cast<std::uint16_t>(name.size()));
    buffer_.insert(buffer_.end(), name.begin(), name.end());
  }
}

EventLogWriter::~EventLogWriter() {
  if (out_.is_open()) {
    flush_buffer();
    out_.close();
  }
}

void EventLogWriter::flush_buffer() {
  out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  buffer_.clear();
}

void EventLogWriter::close() {
  flush_buffer();
  out_.close();
  if (!out_) throw std::runtime_error(path_ + ": writing the event log failed");
}

void EventLogWriter::on_ground_truth(std::int64_t step, int robot, const localization::Pose2& p) {
  put(buffer_, static_cast<std::uint8_t>(Record::kGroundTruth));
  put(buffer_, step);
  put(buffer_, static_cast<std::uint16_t>(robot));
  put_pose(buffer_, p);
}

void EventLogWriter::on_odometry(std::int64_t step, int robot, const localization::Pose2& p) {
  put(buffer_, static_cast<std::uint8_t>(Record::kOdometry));
  put(buffer_, step);
  put(buffer_, static_cast<std::uint16_t>(robot));
  put_pose(buffer_, p);
}

void EventLogWriter::on_scan(std::int64_t step, int robot, const robots::Scan& scan) {
  put(buffer_, static_cast<std::uint8_t>(Record::kScan));
  put(buffer_, step);
  put(buffer_, static_cast<std::uint16_t>(robot));
  put_double(buffer_, scan.angle_min_rad);
  put_double(buffer_, scan.angle_increment_rad);
  put_double(buffer_, scan.range_max_m);
  put(buffer_, static_cast<std::uint32_t>(scan.ranges_m.size()));
  for (float r : scan.ranges_m) put_float(buffer_, r);
  for (std::uint8_t h : scan.hit) put(buffer_, h);
}

void EventLogWriter::on_detection(std::int64_t step, const Detection& d) {
  put(buffer_, static_cast<std::uint8_t>(Record::kDetection));
  put(buffer_, step);
  put(buffer_, static_cast<std::uint16_t>(d.observer));
  put(buffer_, static_cast<std::uint16_t>(d.target));
  put_double(buffer_, d.measurement.range_m);
  put_double(buffer_, d.measurement.bearing_rad);
}

void EventLogWriter::on_step_end(std::int64_t step) {
  put(buffer_, static_cast<std::uint8_t>(Record::kStepEnd));
  put(buffer_, step);
  if (buffer_.size() > (1u << 20)) flush_buffer();
}

EventLogReader::EventLogReader(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LogError(path + ": cannot open the event log");
  bytes_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  Cursor h(bytes_, 0, path_);
  h.need(sizeof kMagic);
  if (std::memcmp(bytes_.data(), kMagic, sizeof kMagic) != 0) h.fail("bad magic");
  h.skip(sizeof kMagic);
  header_.version = h.get<std::uint32_t>();
  if (header_.version != kVersion) h.fail("unsupported version " + std::to_string(header_.version));
  header_.steps_per_second = h.get<std::uint32_t>();
  if (header_.steps_per_second == 0) h.fail("zero steps per second");
  header_.seed = h.get<std::uint64_t>();
  const auto count = h.get<std::uint32_t>();
  if (count > 1024) h.fail("implausible robot count");
  for (std::uint32_t i = 0; i < count; ++i) {
    const auto len = h.get<std::uint16_t>();
    h.need(len);
    header_.robot_names.emplace_back(bytes_.data() + h.position(), len);
    h.skip(len);
  }
  body_offset_ = h.position();
}

void EventLogReader::replay(EventSink& sink) const {
  Cursor c(bytes_, body_offset_, path_);
  const auto robots = static_cast<int>(header_.robot_names.size());
  const auto robot_index = [&](std::uint16_t r) {
    if (r >= robots) c.fail("robot index " + std::to_string(r) + " out of range");
    return static_cast<int>(r);
  };
  while (!c.at_end()) {
    const auto type = static_cast<Record>(c.get<std::uint8_t>());
    const auto step = c.get<std::int64_t>();
    switch (type) {
      case Record::kGroundTruth: {
        const int r = robot_index(c.get<std::uint16_t>());
        sink.on_ground_truth(step, r, c.get_pose());
        break;
      }
      case Record::kOdometry: {
        const int r = robot_index(c.get<std::uint16_t>());
        sink.on_odometry(step, r, c.get_pose());
        break;
      }
      case Record::kScan: {
        const int r = robot_index(c.get<std::uint16_t>());
        robots::Scan scan;
        scan.angle_min_rad = c.get_double();
        scan.angle_increment_rad = c.get_double();
        scan.range_max_m = c.get_double();
        const auto n = c.get<std::uint32_t>();
        c.need(static_cast<std::size_t>(n) * 5);
        scan.ranges_m.resize(n);
        scan.hit.resize(n);
        for (auto& v : scan.ranges_m) v = c.get_float();
        for (auto& h : scan.hit) h = c.get<std::uint8_t>();
        sink.on_scan(step, r, scan);
        break;
      }
      case Record::kDetection: {
        Detection d;
        d.observer = robot_index(c.get<std::uint16_t>());
        d.target = robot_index(c.get<std::uint16_t>());
        d.measurement.range_m = c.get_double();
        d.measurement.bearing_rad = c.get_double();
        sink.on_detection(step, d);
        break;
      }
      case Record::kStepEnd: sink.on_step_end(step); break;
      default: c.fail("unknown record type " + std::to_string(static_cast<int>(type)));
    }
  }
}

}  // namespace cmcl::sim
