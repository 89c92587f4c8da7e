#include "assets/io/regular_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

#include "scratch_dir.h"

namespace redline {
namespace {

namespace fs = std::filesystem;

fs::path dir() { return test::scratchDir("regular_file_test"); }

}  // namespace

TEST(RegularFile, AFileIsReadWhole) {
  const fs::path p = dir() / "a.txt";
  std::ofstream(p, std::ios::binary) << std::string("one\0two", 7);
  const Result<std::string> r = readWholeFile(p, "a text");
  ASSERT_TRUE(r) << r.error().message();
  EXPECT_EQ(r.value(), std::string("one\0two", 7));
  const Result<std::string> head = readFileStart(p, 3, "a text");
  ASSERT_TRUE(head);
  EXPECT_EQ(head.value(), "one");
}

TEST(RegularFile, ANamedPipeIsRefusedWithoutBlocking) {
  const fs::path p = dir() / "pipe";
  fs::remove(p);
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  // With no writer, open(2) without O_NONBLOCK would wait here for ever.
  const Result<std::string> r = readWholeFile(p, "a car file", "--car");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().got, "a named pipe (FIFO)");
  EXPECT_EQ(r.error().key, "--car");
  EXPECT_FALSE(checkRegularFile(p, "a database"));
}

TEST(RegularFile, DirectoriesDevicesAndMissingFilesAreRefused) {
  EXPECT_EQ(readWholeFile(dir(), "a file").error().got, "a directory");
  EXPECT_EQ(readWholeFile("/dev/zero", "a file").error().got, "a device");
  EXPECT_EQ(readWholeFile(dir() / "none", "a file").error().got, "no such file");
}

TEST(RegularFile, AFileOverTheLimitIsRefused) {
  const fs::path p = dir() / "big";
  std::ofstream(p, std::ios::binary) << std::string(2000, 'x');
  const Result<std::string> r = readWholeFile(p, "a file", "", 1000);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().got.find("2000 bytes"), std::string::npos);
}

}  // namespace redline
