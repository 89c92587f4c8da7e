#pragma once
// Scratch directories for the tests: one root per test process under the system's temporary
// directory, removed with everything in it when the process exits, so that a run of the suite
// leaves nothing behind (each run left about a thousand directories in /tmp before).

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace redline::test {

/// `name` (a relative path) under this test process's scratch root, created; emptied first when
/// `fresh`, for a test that must not see an earlier test's files.
inline std::filesystem::path scratchDir(const std::string& name, bool fresh = false) {
  struct Root {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("redline_test_" + std::to_string(::getpid()));
    // At exit. A process forked by a test leaves by _exit, which runs no destructors, so only the
    // process that made the root removes it.
    ~Root() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Root root;
  const std::filesystem::path dir = root.path / name;
  if (fresh) std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace redline::test
