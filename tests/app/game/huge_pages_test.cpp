#include "app/game/huge_pages.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include "app/game/process_clock.h"

namespace redline {
namespace {

TEST(HugePages, TheTunableIsAddedToWhatIsThereAndNeverTwice) {
  EXPECT_EQ(tunablesWithHugePages(nullptr), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(tunablesWithHugePages(""), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(tunablesWithHugePages("glibc.malloc.check=3"), "glibc.malloc.check=3:glibc.malloc.hugetlb=1");
  // Named already: the user's choice (even "off"), or this program having run itself again.
  EXPECT_FALSE(tunablesWithHugePages("glibc.malloc.hugetlb=0"));
  EXPECT_FALSE(tunablesWithHugePages("glibc.malloc.check=3:glibc.malloc.hugetlb=1"));
}

TEST(HugePages, OnlyAKernelThatOffersThemIsAsked) {
  EXPECT_TRUE(transparentHugePagesOffered("always [madvise] never\n"));
  EXPECT_TRUE(transparentHugePagesOffered("[always] madvise never\n"));
  EXPECT_FALSE(transparentHugePagesOffered("always madvise [never]\n"));
  EXPECT_FALSE(transparentHugePagesOffered(""));  // No such file: no THP in this kernel.
}

TEST(HugePages, MallocIsSaidToUseThemOnlyWhenTheTunableAsksForThem) {
  const char* before = std::getenv("GLIBC_TUNABLES");
  const std::string kept = before != nullptr ? before : "";
  setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 1);
  EXPECT_TRUE(mallocHugePages());
  setenv("GLIBC_TUNABLES", "glibc.malloc.check=3:glibc.malloc.hugetlb=0", 1);
  EXPECT_FALSE(mallocHugePages());
  unsetenv("GLIBC_TUNABLES");
  EXPECT_FALSE(mallocHugePages());
  if (before != nullptr) setenv("GLIBC_TUNABLES", kept.c_str(), 1);
}

TEST(ProcessClock, TheStartCarriedAcrossAnExecIsTakenAndRemoved) {
  using Clock = std::chrono::steady_clock;
  markProcessStart();
  const Clock::time_point first = processStart();
  carryProcessStart();
  ASSERT_NE(std::getenv("REDLINE_STARTED_NS"), nullptr);
  // As the next image of the process would: later, it takes the carried time, not its own.
  markProcessStart();
  EXPECT_EQ(processStart(), first);
  EXPECT_EQ(std::getenv("REDLINE_STARTED_NS"), nullptr);
  // A value that is not a time before now is not taken.
  setenv("REDLINE_STARTED_NS", "not a number", 1);
  markProcessStart();
  EXPECT_GE(processStart(), first);
  EXPECT_EQ(std::getenv("REDLINE_STARTED_NS"), nullptr);
  const auto future = std::chrono::duration_cast<std::chrono::nanoseconds>(
                          (Clock::now() + std::chrono::hours(1)).time_since_epoch())
                          .count();
  setenv("REDLINE_STARTED_NS", std::to_string(future).c_str(), 1);
  markProcessStart();
  EXPECT_LE(processStart(), Clock::now());
}

}  // namespace
}  // namespace redline
