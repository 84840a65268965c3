#include "cmcl/core/output_file.hpp"

#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <sys/mount.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

namespace cmcl {
namespace {

std::vector<std::string> names_in(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

TEST(OutputFile, WritesAndReplacesWholeFilesLeavingNoTemporary) {
  testing::TempDir dir;
  write_file(dir.file("a.txt"), "first");
  EXPECT_EQ(testing::file_bytes(dir.file("a.txt")), "first");
  const std::string big(3 << 16, 'x');  // more than the buffer
  write_file(dir.file("a.txt"), big, Durability::kAtomic);
  EXPECT_EQ(testing::file_bytes(dir.file("a.txt")), big);
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"a.txt"});
}

TEST(OutputFile, NothingAppearsWithoutACommit) {
  testing::TempDir dir;
  write_file(dir.file("kept.txt"), "old");
  {
    OutputFile file(dir.file("kept.txt"));
    file.write("new, but never committed");
  }
  {
    OutputFile file(dir.file("fresh.txt"));
    file.write("never committed");
  }
  EXPECT_EQ(testing::file_bytes(dir.file("kept.txt")), "old");
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"kept.txt"});
}

TEST(OutputFile, FailuresNameTheFileAndTheReason) {
  testing::TempDir dir;
  try {
    write_file(dir.file("no/such/folder/x.txt"), "x");
    FAIL() << "expected a WriteError";
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/folder/x.txt: cannot write: No such file or directory"), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_file(dir.path(), "x"), WriteError);  // a folder
  // A device is written in place: /dev/full accepts the open and fails the write, however short.
  try {
    write_file("/dev/full", "x");
    FAIL() << "expected a WriteError";
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full: cannot write: No space left on device"), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_file("/dev/full", std::string(1 << 20, 'x')), WriteError);
}

TEST(OutputFile, AFullDiskLeavesTheOldFileAndNoTemporary) {
  if (::geteuid() != 0) GTEST_SKIP() << "mounting a small tmpfs needs root";
  testing::TempDir dir;
  const std::filesystem::path disk = dir.path() / "disk";
  std::filesystem::create_directory(disk);
  if (::mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=64k") != 0) GTEST_SKIP() << "cannot mount a tmpfs here";
  write_file(disk / "results.csv", "old rows\n");
  EXPECT_THROW(write_file(disk / "results.csv", std::string(1 << 20, 'r')), WriteError);
  EXPECT_EQ(testing::file_bytes(disk / "results.csv"), "old rows\n");
  EXPECT_EQ(names_in(disk), std::vector<std::string>{"results.csv"});
  ::umount(disk.c_str());
}

}  // namespace
}  // namespace cmcl
