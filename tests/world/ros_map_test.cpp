#include "cmcl/world/map.hpp"
#include "cmcl/core/input_error.hpp"
#include "cmcl/world/ros_map.hpp"
#include "temp_dir.hpp"

#include "invalid_corpus.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace cmcl::world {
namespace {

using testing::TempDir;

std::string metadata(const std::string& image, const std::string& extra = "") {
  return "image: " + image + "\nresolution: 0.1\norigin: [-1.0, 2.0, 0.0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra;
}

TEST(RosMap, PixelRulesFollowMapServer) {
  RosMapMetadata meta;  // 0.65 / 0.196, trinary, not negated
  EXPECT_EQ(occupancy_of_pixel(0, 255, meta), Cell::kOccupied);
  EXPECT_EQ(occupancy_of_pixel(254, 255, meta), Cell::kFree);
  EXPECT_EQ(occupancy_of_pixel(205, 255, meta), Cell::kUnknown);  // p = 0.19608 > 0.196
  EXPECT_EQ(occupancy_of_pixel(254, 100, meta), Cell::kFree);     // alpha only matters between thresholds
  meta.free_thresh = 0.25;                                        // the paper's maps
  EXPECT_EQ(occupancy_of_pixel(205, 255, meta), Cell::kFree);
  meta.negate = true;
  EXPECT_EQ(occupancy_of_pixel(0, 255, meta), Cell::kFree);
  EXPECT_EQ(occupancy_of_pixel(255, 255, meta), Cell::kOccupied);
}

TEST(RosMap, ThresholdsAreStrict) {
  RosMapMetadata meta;
  meta.occupied_thresh = 0.6;
  meta.free_thresh = 0.2;
  // p = (255 - 102) / 255 = 0.6 exactly: not greater than occupied_thresh.
  EXPECT_EQ(occupancy_of_pixel(102, 255, meta), Cell::kUnknown);
  EXPECT_EQ(occupancy_of_pixel(101, 255, meta), Cell::kOccupied);
  // p = 51 / 255 = 0.2 exactly: not less than free_thresh.
  EXPECT_EQ(occupancy_of_pixel(204, 255, meta), Cell::kUnknown);
  EXPECT_EQ(occupancy_of_pixel(205, 255, meta), Cell::kFree);
}

TEST(RosMap, ScaleAndRawModes) {
  RosMapMetadata scale;
  scale.mode = MapMode::kScale;
  EXPECT_EQ(occupancy_of_pixel(0, 255, scale), Cell::kOccupied);
  EXPECT_EQ(occupancy_of_pixel(255, 255, scale), Cell::kFree);
  const auto mid = static_cast<int>(occupancy_of_pixel(128, 255, scale));  // p = 0.498
  EXPECT_GT(mid, 0);
  EXPECT_LT(mid, 100);
  EXPECT_NEAR(mid, 1 + 98 * (127.0 / 255 - 0.196) / (0.65 - 0.196), 1.0);
  EXPECT_EQ(occupancy_of_pixel(128, 200, scale), Cell::kUnknown);  // translucent: unknown
  EXPECT_EQ(occupancy_of_pixel(255, 254, scale), Cell::kUnknown);  // even white and nearly opaque
  EXPECT_EQ(occupancy_of_pixel(0, 0, scale), Cell::kUnknown);
  RosMapMetadata raw;
  raw.mode = MapMode::kRaw;
  EXPECT_EQ(occupancy_of_pixel(0, 255, raw), Cell::kFree);
  EXPECT_EQ(occupancy_of_pixel(100, 255, raw), Cell::kOccupied);
  EXPECT_EQ(static_cast<int>(occupancy_of_pixel(42, 255, raw)), 42);
  EXPECT_EQ(occupancy_of_pixel(101, 255, raw), Cell::kUnknown);
}

TEST(RosMap, RowZeroIsTheTopAndOriginIsLowerLeft) {
  TempDir dir;
  cv::Mat image(3, 4, CV_8UC1, cv::Scalar(254));
  image.at<std::uint8_t>(0, 3) = 0;    // top-right pixel
  image.at<std::uint8_t>(2, 0) = 205;  // bottom-left pixel
  cv::imwrite(dir.file("m.pgm"), image);
  const auto grid = load_ros_map(dir.write("m.yaml", metadata("m.pgm")));
  ASSERT_EQ(grid.width, 4);
  ASSERT_EQ(grid.height, 3);
  EXPECT_EQ(grid.at({3, 2}), Cell::kOccupied);
  EXPECT_EQ(grid.at({0, 0}), Cell::kUnknown);
  EXPECT_EQ(grid.count(Cell::kFree), 10u);
  EXPECT_DOUBLE_EQ(grid.origin_m.x(), -1.0);
  EXPECT_DOUBLE_EQ(grid.origin_m.y(), 2.0);
  EXPECT_EQ(grid.cell_at({-0.95, 2.05}), (CellIndex{0, 0}));
  EXPECT_EQ(grid.cell_at({-1.0 + 0.35, 2.0 + 0.25}), (CellIndex{3, 2}));
  EXPECT_TRUE(grid.center_of({3, 2}).isApprox(Eigen::Vector2d(-0.65, 2.25)));
}

TEST(RosMap, PngAlphaIsAveragedInTrinaryModeAndUnknownWhenNotOpaqueInScaleMode) {
  TempDir dir;
  cv::Mat image(1, 6, CV_8UC4);
  image.at<cv::Vec4b>(0, 0) = {0, 0, 0, 255};        // black, opaque: occupied
  image.at<cv::Vec4b>(0, 1) = {255, 255, 255, 255};  // white, opaque: free
  image.at<cv::Vec4b>(0, 2) = {255, 255, 0, 255};    // trinary (255 + 255 + 0 + 255) / 4: p = 0.25, unknown
  image.at<cv::Vec4b>(0, 3) = {255, 255, 255, 0};    // white, transparent: trinary p = 0.25, unknown
  image.at<cv::Vec4b>(0, 4) = {0, 0, 0, 0};          // black, transparent: trinary p = 1, occupied
  image.at<cv::Vec4b>(0, 5) = {255, 255, 255, 230};  // white, almost opaque: trinary p = 0.025, free
  cv::imwrite(dir.file("m.png"), image);
  const auto trinary = load_ros_map(dir.write("m.yaml", metadata("m.png")));
  const std::vector<Cell> expected_trinary = {Cell::kOccupied, Cell::kFree, Cell::kUnknown, Cell::kUnknown, Cell::kOccupied, Cell::kFree};
  EXPECT_EQ(trinary.cells, expected_trinary);
  // Scale: colour without the alpha; every pixel that is not opaque is unknown.
  const auto scale = load_ros_map(dir.write("s.yaml", metadata("m.png", "mode: scale\n")));
  EXPECT_EQ(scale.at({0, 0}), Cell::kOccupied);
  EXPECT_EQ(scale.at({1, 0}), Cell::kFree);
  EXPECT_GT(static_cast<int>(scale.at({2, 0})), 0);  // average 170 of the colour: p = 0.33, a scaled value
  for (const int col : {3, 4, 5}) EXPECT_EQ(scale.at({col, 0}), Cell::kUnknown) << col;
}

TEST(RosMap, ImagesBeyondTheCellLimitAreRefusedWithTheLimit) {
  TempDir dir;
  cv::Mat image(1, 70000, CV_8UC1, cv::Scalar(254));  // long, but few cells
  cv::imwrite(dir.file("wide.png"), image);
  EXPECT_EQ(load_ros_map(dir.write("wide.yaml", metadata("wide.png"))).width, 70000);
  EXPECT_TRUE(grid_size_allowed(16000, 16000));  // 800 x 800 m at 5 cm
  EXPECT_FALSE(grid_size_allowed(16385, 16385));
  EXPECT_FALSE(grid_size_allowed(4294967295.0, 1));
  EXPECT_FALSE(grid_size_allowed(std::nan(""), 10));
  EXPECT_FALSE(grid_size_allowed(0, 10));
}

TEST(RosMap, OptionalKeysAndImagePathRelativeToYaml) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "maps" / "img");
  cv::Mat image(2, 2, CV_8UC1, cv::Scalar(0));
  image.at<std::uint8_t>(0, 0) = 255;
  cv::imwrite(dir.file("maps/img/m.pgm"), image);
  const auto plain = load_ros_map(dir.write("maps/plain.yaml", metadata("img/m.pgm")));
  const auto negated = load_ros_map(dir.write("maps/negated.yaml", metadata("img/m.pgm", "negate: 1\nmode: trinary\n")));
  EXPECT_EQ(plain.count(Cell::kOccupied), 3u);
  EXPECT_EQ(negated.count(Cell::kOccupied), 1u);
  std::vector<std::string> unknown;
  load_ros_map(dir.write("maps/extra.yaml", metadata("img/m.pgm", "comment: hello\n")), &unknown);
  EXPECT_EQ(unknown, std::vector<std::string>{"comment"});
}

TEST(RosMap, ExportWritesMapSaverValuesAndReadsBack) {
  TempDir dir;
  OccupancyGrid grid(5, 3, 0.05, {-16.0, -16.0}, Cell::kUnknown);
  grid.at({0, 0}) = Cell::kOccupied;
  grid.at({4, 2}) = Cell::kFree;
  grid.at({2, 1}) = Cell::kFree;
  const std::string pgm = save_ros_map(grid, dir.file("out/exported.yaml"));
  const cv::Mat image = cv::imread(pgm, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(image.type(), CV_8UC1);
  EXPECT_EQ(image.at<std::uint8_t>(2, 0), 0);  // cell (0, 0) is the image's bottom-left
  EXPECT_EQ(image.at<std::uint8_t>(0, 4), 254);
  EXPECT_EQ(image.at<std::uint8_t>(0, 0), 205);
  const auto back = load_ros_map(dir.file("out/exported.yaml"));
  EXPECT_EQ(back.cells, grid.cells);
  EXPECT_EQ(back.resolution_m, grid.resolution_m);
  EXPECT_EQ(back.origin_m, grid.origin_m);
}

// Every file of tests/data/maps/invalid names the message it must produce on its first line
// ("# expect: key: problem"); the message must also start with the file's path.
TEST(RosMap, InvalidCorpusGivesMessagesNamingFileAndKey) {
  const std::filesystem::path dir = std::filesystem::path(CMCL_TEST_DATA_DIR) / "maps" / "invalid";
  EXPECT_GE(cmcl::testing::expect_corpus_errors(dir, [](const std::string& file) { load_map(file); }), 40);
}

}  // namespace
}  // namespace cmcl::world
