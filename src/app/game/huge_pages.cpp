#include "app/game/huge_pages.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

#include "app/game/process_clock.h"

#ifdef __linux__
#include <unistd.h>
#endif

namespace redline {

namespace {

constexpr const char* kTunable = "glibc.malloc.hugetlb";

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitizedAllocator = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitizedAllocator = true;
#else
constexpr bool kSanitizedAllocator = false;
#endif
#else
constexpr bool kSanitizedAllocator = false;
#endif

}  // namespace

std::optional<std::string> tunablesWithHugePages(const char* current) {
  if (current == nullptr || *current == '\0') return std::string(kTunable) + "=1";
  if (std::strstr(current, kTunable) != nullptr) return std::nullopt;
  return std::string(current) + ":" + kTunable + "=1";
}

bool transparentHugePagesOffered(const std::string& enabled_text) {
  return enabled_text.find("[always]") != std::string::npos || enabled_text.find("[madvise]") != std::string::npos;
}

bool mallocHugePages() {
  const char* t = std::getenv("GLIBC_TUNABLES");
  if (t == nullptr) return false;
  const std::string s = t;
  const std::string key = std::string(kTunable) + "=";
  const std::size_t at = s.find(key);
  if (at == std::string::npos) return false;
  const char v = at + key.size() < s.size() ? s[at + key.size()] : '0';
  return v == '1' || v == '2';
}

void reexecWithHugePages(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
  if (kSanitizedAllocator) return;
  // Under valgrind the new image would run outside it (valgrind does not follow execv by default).
  const char* preload = std::getenv("LD_PRELOAD");
  if (preload != nullptr && std::strstr(preload, "vgpreload") != nullptr) return;
  const char* before = std::getenv("GLIBC_TUNABLES");
  const std::optional<std::string> tunables = tunablesWithHugePages(before);
  if (!tunables) return;
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  const std::string enabled((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!transparentHugePagesOffered(enabled)) return;
  const std::optional<std::string> kept = before != nullptr ? std::optional<std::string>(before) : std::nullopt;
  setenv("GLIBC_TUNABLES", tunables->c_str(), 1);
  carryProcessStart();
  execv("/proc/self/exe", argv);
  // Still here: the run goes on as it was, with the environment as it was.
  if (kept) {
    setenv("GLIBC_TUNABLES", kept->c_str(), 1);
  } else {
    unsetenv("GLIBC_TUNABLES");
  }
  dropCarriedProcessStart();
#else
  (void)argv;
  (void)kSanitizedAllocator;
#endif
}

}  // namespace redline
