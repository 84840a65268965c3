// Render benchmarks: one 800 x 800 frame of a two-robot run (BM_RenderFrame_800, target 15 ms),
// and MP4 encoding of 120 frames, a tenth of a 120 s run at 10 fps (target 30 s for 1200 frames).

#include "cmcl/render/renderer.hpp"
#include "cmcl/render/video.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace cmcl::render;

// A reproducible uniform number in [0, 1) from an integer (splitmix64 finalizer).
double hash01(std::uint64_t i) {
  i += 0x9e3779b97f4a7c15ULL;
  i = (i ^ (i >> 30)) * 0xbf58476d1ce4e5b9ULL;
  i = (i ^ (i >> 27)) * 0x94d049bb133111ebULL;
  i ^= i >> 31;
  return static_cast<double>(i >> 11) * 0x1.0p-53;
}

// A 640 x 640 map of 0.05 m cells (32 m square) with walls, its bytes bottom row first.
MapImage map_image() {
  std::vector<std::uint8_t> cells(640 * 640, 254);
  for (int r = 0; r < 640; ++r) {
    for (int c = 0; c < 640; ++c) {
      const bool border = r < 6 || c < 6 || r >= 634 || c >= 634;
      const bool wall = (c % 160 < 4 && r % 200 > 60) || (r % 128 < 3 && c % 256 > 90);
      if (border || wall) cells[static_cast<std::size_t>(r) * 640 + c] = 0;
    }
  }
  return map_from_bottom_up(640, 640, cells, {0, 0, 32, 32});
}

Polygon footprint(double x, double y, double yaw, Color color) {
  Polygon p;
  const double hx = 0.16, hy = 0.12;
  for (const auto& [u, v] : {std::pair{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}}) {
    p.vertices_m.push_back({x + u * std::cos(yaw) - v * std::sin(yaw), y + u * std::sin(yaw) + v * std::cos(yaw)});
  }
  p.fill = color;
  p.outline = Color{0, 0, 0, 1};
  return p;
}

// The frame of step `k` of a run: particles drift with k so that encoded frames differ.
Scene run_frame(const MapImage& map, int k) {
  Scene s;
  s.view_m = {0, 0, 32, 32};
  s.width_px = 800;
  s.height_px = 800;
  s.add(map);
  const double t = 0.1 * k;
  const Vec2 a{8 + 0.2 * t, 10}, b{20, 12 + 0.1 * t};
  for (int robot = 0; robot < 2; ++robot) {
    PointCloud cloud{{}, robot == 0 ? Color{0.1f, 0.3f, 1, 0.5f} : Color{1, 0.4f, 0.1f, 0.5f}, 2};
    const Vec2 centre = robot == 0 ? a : b;
    const double spread = robot == 0 ? 0.5 : 6.0;
    for (std::uint64_t i = 0; i < 10000; ++i) {
      const std::uint64_t key = (static_cast<std::uint64_t>(robot) << 40) + (static_cast<std::uint64_t>(k) << 20) + i;
      cloud.points_m.push_back({centre.x + spread * (hash01(2 * key) - 0.5), centre.y + spread * (hash01(2 * key + 1) - 0.5)});
    }
    s.add(std::move(cloud));
  }
  Segments rays{{}, {1, 0, 0, 0.35f}, 1};
  for (int i = 0; i < 667; ++i) {
    const double angle = 2 * std::numbers::pi * i / 667;
    const double range = 2 + 6 * hash01(static_cast<std::uint64_t>(i) + 7777);
    rays.segments.push_back({a, {a.x + range * std::cos(angle), a.y + range * std::sin(angle)}});
  }
  s.add(std::move(rays));
  s.add(footprint(a.x, a.y, 0.3, {0.1f, 0.3f, 1, 1})).add(footprint(b.x, b.y, -1.2, {1, 0.4f, 0.1f, 1}));
  s.add(Wedge{a, 0.3, 0.5, 6, Color{0, 0.7f, 0, 0.15f}, Color{0, 0.5f, 0, 1}, 1});
  Markers marks{{}, MarkerShape::kCross, {0.8f, 0, 0.8f, 1}, 10, true, 2};
  for (int i = 0; i < 20; ++i) marks.positions_m.push_back({4 + 1.2 * i, 28 - 0.4 * i});
  s.add(std::move(marks));
  s.text("t = " + std::to_string(t) + " s", 10, 10);
  s.text("method: compresspp", 10, 30);
  s.text("A: error 0.12 m", 10, 50);
  s.text("B: error 3.40 m", 10, 70);
  return s;
}

void BM_RenderFrame_800(benchmark::State& state) {
  const MapImage map = map_image();
  const Scene scene = run_frame(map, 0);
  OffscreenRenderer renderer;
  for (auto _ : state) {
    cv::Mat image = renderer.render(scene);
    benchmark::DoNotOptimize(image.data);
  }
  state.SetLabel(renderer.gl_renderer());
}
BENCHMARK(BM_RenderFrame_800)->Unit(benchmark::kMillisecond);

// The same frame rendered into a reused image, as a video loop does.
void BM_RenderFrame_800_ReusedImage(benchmark::State& state) {
  const MapImage map = map_image();
  const Scene scene = run_frame(map, 0);
  OffscreenRenderer renderer;
  cv::Mat image;
  for (auto _ : state) {
    renderer.render(scene, image);
    benchmark::DoNotOptimize(image.data);
  }
}
BENCHMARK(BM_RenderFrame_800_ReusedImage)->Unit(benchmark::kMillisecond);

// Encoding alone: 120 frames cycled from 10 rendered ones, 800 x 800 at 10 fps.
void BM_EncodeVideo_120Frames(benchmark::State& state) {
  const MapImage map = map_image();
  OffscreenRenderer renderer;
  std::vector<cv::Mat> frames;
  for (int k = 0; k < 10; ++k) frames.push_back(renderer.render(run_frame(map, k)));
  const std::string path = (std::filesystem::temp_directory_path() / "cmcl_render_bench.mp4").string();
  std::string used;
  for (auto _ : state) {
    VideoWriter writer;
    used = writer.open(path, 10, {800, 800});
    for (int i = 0; i < 120; ++i) writer.write(frames[static_cast<std::size_t>(i % 10)]);
    writer.close();
  }
  state.SetLabel(std::filesystem::path(used).extension().string() + ", " + std::to_string(std::filesystem::file_size(used) / 1024) +
                 " KiB");
  std::filesystem::remove(used);
  state.SetItemsProcessed(state.iterations() * 120);
}
BENCHMARK(BM_EncodeVideo_120Frames)->Unit(benchmark::kMillisecond);

// The whole video path of a run for 120 frames: build the scene, render, encode.
void BM_RenderAndEncode_120Frames(benchmark::State& state) {
  const MapImage map = map_image();
  OffscreenRenderer renderer;
  const std::string path = (std::filesystem::temp_directory_path() / "cmcl_render_bench_full.mp4").string();
  std::string used;
  for (auto _ : state) {
    VideoWriter writer;
    used = writer.open(path, 10, {800, 800});
    cv::Mat image;
    for (int i = 0; i < 120; ++i) {
      renderer.render(run_frame(map, i), image);
      writer.write(image);
    }
    writer.close();
  }
  std::filesystem::remove(used);
  state.SetItemsProcessed(state.iterations() * 120);
}
BENCHMARK(BM_RenderAndEncode_120Frames)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
