#include "cmcl/world/ros_map.hpp"
#include "cmcl/core/output_file.hpp"

#include "cmcl/core/image_codec.hpp"
#include "cmcl/world/yaml_reader.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace cmcl::world {
namespace fs = std::filesystem;

Cell occupancy_of_pixel(double grey, int alpha, const RosMapMetadata& meta) {
  const double value = meta.negate ? 255.0 - grey : grey;
  if (meta.mode == MapMode::kRaw) {
    // Raw: the pixel value is the occupancy in percent; out-of-range values are unknown.
    const double v = std::round(value);
    return v >= 0.0 && v <= 100.0 ? static_cast<Cell>(static_cast<std::int8_t>(v)) : Cell::kUnknown;
  }
  // Scale: a pixel that is not opaque is unknown, whatever its colour (map_server, nav2).
  if (meta.mode == MapMode::kScale && alpha < 255) return Cell::kUnknown;
  const double p = (255.0 - value) / 255.0;
  // map_server: strictly greater than occupied_thresh is occupied, strictly less than
  // free_thresh is free (wiki.ros.org/map_server).
  if (p > meta.occupied_thresh) return Cell::kOccupied;
  if (p < meta.free_thresh) return Cell::kFree;
  if (meta.mode == MapMode::kTrinary) return Cell::kUnknown;
  const double ratio = (p - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh);
  return static_cast<Cell>(static_cast<std::int8_t>(std::clamp(std::lround(1.0 + 98.0 * ratio), 1L, 99L)));
}

namespace {

/// Shortest text that reads back as the same double.
std::string shortest(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

/// A decoded image, or an empty one with what the decoders said (OpenCV on std::cerr, libpng on
/// the stderr file itself): nothing reaches the terminal, and the caller's one-line InputError
/// names the YAML key and carries the decoder's words.
struct DecodedImage {
  Image image;
  std::string decoder_said;
};

DecodedImage read_image_quietly(const std::string& path) {
  // OpenCV refuses to decode images of more pixels than this variable says, read at its first
  // decode: our cell limit, so no image beyond it is ever decoded into memory.
  static const bool limited = ::setenv("OPENCV_IO_MAX_IMAGE_PIXELS", std::to_string(static_cast<long long>(kMaxGridCells)).c_str(), 0) == 0;
  (void)limited;
  const ImageCodec& codecs = image_codec();
  std::ostringstream swallowed;
  std::streambuf* previous = std::cerr.rdbuf(swallowed.rdbuf());
  std::fflush(stderr);
  std::FILE* capture = std::tmpfile();
  const int saved_stderr = capture ? ::dup(STDERR_FILENO) : -1;
  if (saved_stderr >= 0) ::dup2(::fileno(capture), STDERR_FILENO);
  DecodedImage out;
  out.image = codecs.read(path);  // empty when it cannot be decoded, which the caller reports
  std::fflush(stderr);
  if (saved_stderr >= 0) {
    ::dup2(saved_stderr, STDERR_FILENO);
    ::close(saved_stderr);
  }
  std::cerr.rdbuf(previous);
  if (capture) {
    std::rewind(capture);
    char buffer[512];
    const std::size_t n = std::fread(buffer, 1, sizeof buffer - 1, capture);
    out.decoder_said.assign(buffer, n);
    std::fclose(capture);
  }
  while (!out.decoder_said.empty() && (out.decoder_said.back() == '\n' || out.decoder_said.back() == ' ')) out.decoder_said.pop_back();
  return out;
}

RosMapMetadata read_metadata(const YamlNode& root) {
  RosMapMetadata meta;
  meta.image = root["image"].as_string();
  if (meta.image.empty()) root["image"].fail("expected an image file name, got an empty string");
  const YamlNode resolution = root["resolution"];
  meta.resolution_m = resolution.as_double();
  if (!(meta.resolution_m > 0.0)) resolution.fail("expected a positive number of metres per cell, got " + resolution.as_string());
  const YamlNode origin = root["origin"];
  const auto o = origin.as_numbers(3);
  if (o[2] != 0.0) {
    origin.fail("a rotated map (yaw " + origin.elements()[2].as_string() + ") is not supported, expected yaw 0; rotate the image instead");
  }
  meta.origin_m = {o[0], o[1]};
  if (const auto negate = root.find("negate")) {
    // map_server reads negate as an integer; nav2 also takes a boolean.
    const std::string s = negate->as_string();
    if (s == "0" || s == "false" || s == "False") {
      meta.negate = false;
    } else if (s == "1" || s == "true" || s == "True") {
      meta.negate = true;
    } else {
      negate->fail("expected 0 or 1, got '" + s + "'");
    }
  }
  meta.occupied_thresh = root["occupied_thresh"].as_double(0.0, 1.0);
  meta.free_thresh = root["free_thresh"].as_double(0.0, 1.0);
  if (!(meta.free_thresh < meta.occupied_thresh)) {
    root["free_thresh"].fail("expected free_thresh below occupied_thresh (" + root["occupied_thresh"].as_string() + "), got " +
                             root["free_thresh"].as_string());
  }
  if (const auto mode = root.find("mode")) {
    const std::string m = mode->as_choice({"trinary", "scale", "raw"});
    meta.mode = m == "scale" ? MapMode::kScale : m == "raw" ? MapMode::kRaw : MapMode::kTrinary;
  }
  return meta;
}

}  // namespace

OccupancyGrid load_ros_map(const std::string& yaml_path, std::vector<std::string>* unknown_keys) {
  const YamlNode root = YamlNode::load_file(yaml_path);
  const RosMapMetadata meta = read_metadata(root);
  if (unknown_keys) {
    static const char* kKnown[] = {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"};
    for (const auto& entry : root.raw()) {
      const auto name = entry.first.as<std::string>();
      if (std::none_of(std::begin(kKnown), std::end(kKnown), [&](const char* k) { return name == k; })) {
        unknown_keys->push_back(name);
      }
    }
  }

  const fs::path image_path = fs::path(yaml_path).parent_path() / meta.image;
  if (!fs::is_regular_file(image_path)) {
    root["image"].fail("image file '" + image_path.string() + "' does not exist");
  }
  DecodedImage decoded = read_image_quietly(image_path.string());
  const Image& image = decoded.image;
  if (image.empty()) {
    root["image"].fail("cannot decode '" + image_path.string() + "', expected a PGM or PNG image" +
                       (decoded.decoder_said.empty() ? std::string() : " (" + decoded.decoder_said + ")"));
  }
  if (!grid_size_allowed(image.width, image.height)) {
    root["image"].fail(std::to_string(image.width) + " x " + std::to_string(image.height) +
                       " pixels, more than the limit of 2^28 = " + std::to_string(static_cast<long long>(kMaxGridCells)) + " cells");
  }
  if (image.sample_bits != 8 && image.sample_bits != 16) root["image"].fail("expected an 8- or 16-bit image, got another pixel depth");
  const int channels = image.channels;
  const bool has_alpha = channels == 2 || channels == 4;
  // map_server averages the alpha into the colour in trinary mode and leaves it out otherwise.
  const int colour_channels = has_alpha && meta.mode != MapMode::kTrinary ? channels - 1 : channels;
  // A 16-bit sample v reads as the 8-bit round(v / 257) (never a tie: 257 is odd).
  const auto eight_bit = [&](int row, int col, int channel) {
    const int v = image.sample(row, col, channel);
    return image.sample_bits == 16 ? static_cast<int>(std::lround(v / 257.0)) : v;
  };

  OccupancyGrid grid(image.width, image.height, meta.resolution_m, meta.origin_m, Cell::kUnknown);
  for (int r = 0; r < image.height; ++r) {
    const int grid_row = image.height - 1 - r;  // image row 0 is the top of the map
    for (int c = 0; c < image.width; ++c) {
      int sum = 0;
      for (int k = 0; k < colour_channels; ++k) sum += eight_bit(r, c, k);
      const double grey = static_cast<double>(sum) / colour_channels;
      const int alpha = has_alpha ? eight_bit(r, c, channels - 1) : 255;
      grid.at({c, grid_row}) = occupancy_of_pixel(grey, alpha, meta);
    }
  }
  return grid;
}

std::string save_ros_map(const OccupancyGrid& grid, const std::string& yaml_path) {
  fs::path yaml(yaml_path);
  fs::path pgm = yaml;
  pgm.replace_extension(".pgm");
  if (!yaml.parent_path().empty()) fs::create_directories(yaml.parent_path());

  Image image{grid.width, grid.height, 1, 8, std::vector<std::uint8_t>(static_cast<std::size_t>(grid.width) * grid.height)};
  for (int row = 0; row < grid.height; ++row) {
    std::uint8_t* px = image.samples.data() + static_cast<std::size_t>(grid.height - 1 - row) * grid.width;
    for (int col = 0; col < grid.width; ++col) {
      const Cell v = grid.at({col, row});
      px[col] = v == Cell::kFree ? 254 : v == Cell::kOccupied ? 0 : 205;
    }
  }
  const std::vector<std::uint8_t> pgm_bytes = image_codec().encode(".pgm", image);
  write_file(pgm, std::string_view(reinterpret_cast<const char*>(pgm_bytes.data()), pgm_bytes.size()));

  std::ostringstream out;
  out << "image: " << pgm.filename().string() << "\n"
      << "resolution: " << shortest(grid.resolution_m) << "\n"
      << "origin: [" << shortest(grid.origin_m.x()) << ", " << shortest(grid.origin_m.y()) << ", 0.0]\n"
      << "negate: 0\n"
      << "occupied_thresh: 0.65\n"
      << "free_thresh: 0.196\n"
      << "mode: trinary\n";
  write_file(yaml, out.str());
  return pgm.string();
}

}  // namespace cmcl::world
