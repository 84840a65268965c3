// What a command loads: the media plugin (OSMesa, image codecs, video encoders; about 230
// shared libraries) only when it draws, encodes or decodes an image (cmcl/render/media.hpp).

#include "run_binary.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

namespace cmcl::apps {
namespace {

using testing::run_cmcl;

/// run_cmcl with one environment variable set.
testing::CommandResult run_with(const char* variable, const char* value, const std::string& args) {
  ::setenv(variable, value, 1);
  auto result = run_cmcl(args);
  ::unsetenv(variable);
  return result;
}

TEST(Startup, TheExecutableLinksNoneOfTheMediaLibraries) {
  // Every shared library loaded at start, as ldd lists them.
  testing::TempDir dir;
  const std::string listing = dir.file("ldd");
  ASSERT_EQ(std::system(("ldd " + std::string(CMCL_BINARY) + " >" + listing).c_str()), 0);
  const std::string text = testing::file_bytes(listing);
  int libraries = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    ++libraries;
    for (const char* heavy :
         {"libOSMesa", "libLLVM", "libopencv_imgcodecs", "libopencv_videoio", "libgdal", "libavcodec", "libgstreamer"}) {
      EXPECT_EQ(line.find(heavy), std::string::npos) << line;
    }
  }
  EXPECT_GT(libraries, 5);
  EXPECT_LT(libraries, 40) << text;
}

TEST(Startup, ThePluginLoadsOnlyForImages) {
  const std::string scenario = std::string(CMCL_SOURCE_DIR) + "/scenarios/demo.yaml";
  const auto check = run_with("LD_DEBUG", "files", "scenario check " + scenario);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  EXPECT_EQ(check.err.find("cmcl_media.so"), std::string::npos);
  const auto version = run_with("LD_DEBUG", "files", "--version");
  EXPECT_EQ(version.err.find("cmcl_media.so"), std::string::npos);
  testing::TempDir dir;
  const auto map_export = run_with("LD_DEBUG", "files", "map export env3 -o " + dir.file("env3.yaml"));
  ASSERT_EQ(map_export.exit_code, 0) << map_export.err;
  EXPECT_NE(map_export.err.find("cmcl_media.so"), std::string::npos);
}

}  // namespace
}  // namespace cmcl::apps
