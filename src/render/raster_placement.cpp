#include "render/raster_placement.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <system_error>

#ifdef __linux__
#include <sched.h>
#include <unistd.h>
#endif

namespace redline {

namespace {

constexpr std::string_view kThreadPrefix = "llvmpipe-";  // Mesa's lp_rast.c names its threads so.

std::optional<int> rasterIndex(std::string_view comm) {
  if (comm.substr(0, kThreadPrefix.size()) != kThreadPrefix) return std::nullopt;
  const std::string_view digits = comm.substr(kThreadPrefix.size());
  if (digits.empty() || digits.size() > 6) return std::nullopt;
  int index = 0;
  for (const char c : digits) {
    if (std::isdigit(static_cast<unsigned char>(c)) == 0) return std::nullopt;
    index = 10 * index + (c - '0');
  }
  return index;
}


}  // namespace

std::vector<int> allowedCpus() {
#ifdef __linux__
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  }
  return cpus;
#else
  return {};
#endif
}

std::vector<RasterThread> findRasterThreads(const std::string& task_dir) {
  std::vector<RasterThread> found;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(task_dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || !std::all_of(name.begin(), name.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; })) {
      continue;
    }
    std::ifstream comm(entry.path() / "comm");
    std::string line;
    if (!std::getline(comm, line)) continue;  // The thread may have ended since the listing.
    if (const auto index = rasterIndex(line)) found.push_back({*index, static_cast<pid_t>(std::stol(name))});
  }
  std::sort(found.begin(), found.end(), [](const RasterThread& a, const RasterThread& b) { return a.index < b.index; });
  return found;
}

std::optional<PlacementPlan> planPlacement(std::span<const int> cpus, std::size_t threads) {
  if (cpus.size() < 2 || threads != cpus.size()) return std::nullopt;
  PlacementPlan plan;
  plan.issuer_cpu = cpus[0];
  // Thread k on the CPU after the issuer's; the last one, with none of its own, beside the one
  // before it while the issuer works, and on the issuer's CPU while the issuer waits.
  for (std::size_t k = 0; k + 1 < threads; ++k) {
    plan.while_issuing.push_back(cpus[k + 1]);
    plan.while_waiting.push_back(cpus[k + 1]);
  }
  plan.while_issuing.push_back(cpus[threads - 1]);
  plan.while_waiting.push_back(cpus[0]);
  return plan;
}

RasterPlacement::RasterPlacement(PlacementPlan plan, std::vector<RasterThread> threads, pid_t issuer,
                                 std::vector<int> allowed)
    : plan_(std::move(plan)), threads_(std::move(threads)), issuer_(issuer), allowed_(std::move(allowed)) {}

std::unique_ptr<RasterPlacement> RasterPlacement::forThisProcess(std::string_view gl_renderer) {
#ifdef __linux__
  if (gl_renderer.find("llvmpipe") == std::string_view::npos) return nullptr;
  std::vector<int> cpus = allowedCpus();
  std::vector<RasterThread> threads = findRasterThreads("/proc/self/task");
  // Indices 0..n−1, each once: anything else is not the thread pool this plan is for.
  for (std::size_t k = 0; k < threads.size(); ++k) {
    if (threads[k].index != static_cast<int>(k)) return nullptr;
  }
  std::optional<PlacementPlan> plan = planPlacement(cpus, threads.size());
  if (!plan) return nullptr;
  return std::unique_ptr<RasterPlacement>(
      new RasterPlacement(std::move(*plan), std::move(threads), static_cast<pid_t>(gettid()), std::move(cpus)));
#else
  (void)gl_renderer;
  return nullptr;
#endif
}

RasterPlacement::~RasterPlacement() { release(); }

bool RasterPlacement::hold(pid_t tid, int cpu) {
#ifdef __linux__
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (sched_setaffinity(tid, sizeof set, &set) == 0) return true;
#else
  (void)tid;
  (void)cpu;
#endif
  failed_ = true;
  release();
  return false;
}

void RasterPlacement::enter(Phase phase) {
  if (failed_ || phase == phase_) return;
  // From the scheduler's placement every thread is held; from the other phase only those that
  // move (the last one).
  const bool first = phase_ == Phase::Released;
  const std::vector<int>& to = phase == Phase::Issuing ? plan_.while_issuing : plan_.while_waiting;
  const std::vector<int>& from = phase == Phase::Issuing ? plan_.while_waiting : plan_.while_issuing;
  if (first && !hold(issuer_, plan_.issuer_cpu)) return;
  phase_ = phase;
  for (std::size_t k = 0; k < threads_.size(); ++k) {
    if (!first && to[k] == from[k]) continue;
    if (!hold(threads_[k].tid, to[k])) return;
  }
}

void RasterPlacement::issuing() { enter(Phase::Issuing); }

void RasterPlacement::waiting() { enter(Phase::Waiting); }

void RasterPlacement::release() {
  if (phase_ == Phase::Released) return;
  phase_ = Phase::Released;
#ifdef __linux__
  cpu_set_t set;
  CPU_ZERO(&set);
  for (const int c : allowed_) CPU_SET(c, &set);
  // Best effort: a thread that has ended, or a call that fails, leaves nothing to give back.
  (void)sched_setaffinity(issuer_, sizeof set, &set);
  for (const RasterThread& t : threads_) (void)sched_setaffinity(t.tid, sizeof set, &set);
#endif
}

}  // namespace redline
