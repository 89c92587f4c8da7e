#include "render/raster_placement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "scratch_dir.h"

namespace redline {
namespace {

namespace fs = std::filesystem;

void addThread(const fs::path& dir, const std::string& tid, const char* comm) {
  fs::create_directories(dir / tid);
  if (comm != nullptr) std::ofstream(dir / tid / "comm") << comm << "\n";
}

TEST(RasterPlacement, FindsLlvmpipesNumberedThreadsAndNothingElse) {
  const fs::path dir = test::scratchDir("raster_threads");
  addThread(dir, "100", "redline");
  addThread(dir, "101", "llvmpipe-1");
  addThread(dir, "102", "llvmpipe-0");
  addThread(dir, "103", "llvmpipe-cs");  // Not a rasteriser thread.
  addThread(dir, "104", "llvmpipe-");
  addThread(dir, "105", nullptr);        // Ended between the listing and the read.
  addThread(dir, "abc", "llvmpipe-2");   // Not a thread id.
  const std::vector<RasterThread> found = findRasterThreads(dir.string());
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].index, 0);
  EXPECT_EQ(found[0].tid, 102);
  EXPECT_EQ(found[1].index, 1);
  EXPECT_EQ(found[1].tid, 101);
  EXPECT_TRUE(findRasterThreads((dir / "missing").string()).empty());
}

TEST(RasterPlacement, OnTwoCoresTheSecondThreadMovesAndTheFirstStays) {
  const std::vector<int> cpus{0, 1};
  const std::optional<PlacementPlan> plan = planPlacement(cpus, 2);
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->issuer_cpu, 0);
  EXPECT_EQ(plan->while_issuing, (std::vector<int>{1, 1}));
  EXPECT_EQ(plan->while_waiting, (std::vector<int>{1, 0}));
}

TEST(RasterPlacement, EveryCpuWorksInBothPhasesAndNoneIsShared) {
  // Whatever CPUs the process may use: while the issuer waits, one rasteriser thread on each
  // CPU; while it issues, none on its CPU and every other CPU busy.
  for (std::size_t n = 2; n <= 8; ++n) {
    std::vector<int> cpus(n);
    for (std::size_t k = 0; k < n; ++k) cpus[k] = static_cast<int>(3 * k + 1);  // Not 0..n−1.
    const std::optional<PlacementPlan> plan = planPlacement(cpus, n);
    ASSERT_TRUE(plan) << n;
    EXPECT_EQ(plan->issuer_cpu, cpus[0]);
    std::vector<int> waiting = plan->while_waiting;
    std::sort(waiting.begin(), waiting.end());
    EXPECT_EQ(waiting, cpus) << n;
    for (const int cpu : cpus) {
      const auto on = std::count(plan->while_issuing.begin(), plan->while_issuing.end(), cpu);
      if (cpu == cpus[0]) {
        EXPECT_EQ(on, 0) << n;
      } else {
        EXPECT_GE(on, 1) << n;
      }
    }
    // Only the last thread moves between the phases: one system call a switch.
    for (std::size_t k = 0; k + 1 < n; ++k) EXPECT_EQ(plan->while_issuing[k], plan->while_waiting[k]);
    EXPECT_NE(plan->while_issuing[n - 1], plan->while_waiting[n - 1]);
  }
}

TEST(RasterPlacement, NoPlanForOneCpuOrAThreadCountThatIsNotTheCpus) {
  const std::vector<int> one{0}, two{0, 1};
  EXPECT_FALSE(planPlacement(one, 1));
  EXPECT_FALSE(planPlacement(two, 1));  // LP_NUM_THREADS=1: nothing to keep apart.
  EXPECT_FALSE(planPlacement(two, 3));
  EXPECT_FALSE(planPlacement(two, 0));
}

TEST(RasterPlacement, NothingIsPlacedForAnotherRasteriser) {
  EXPECT_EQ(RasterPlacement::forThisProcess("softpipe"), nullptr);
  EXPECT_EQ(RasterPlacement::forThisProcess("NVIDIA GeForce RTX 4090/PCIe/SSE2"), nullptr);
  // This process has no llvmpipe threads (no GL context), so none for llvmpipe either.
  EXPECT_EQ(RasterPlacement::forThisProcess("llvmpipe (LLVM 15.0.6, 256 bits)"), nullptr);
}

}  // namespace
}  // namespace redline
