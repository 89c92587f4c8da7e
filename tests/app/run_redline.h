#pragma once
// Runs the redline binary as a user does, for the CLI tests: its exit code, stdout and stderr,
// with lap records sent to a scratch directory, never into the user's own.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "scratch_dir.h"

namespace redline::test {

struct CommandRun {
  int code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A directory of this test process's own (scratch_dir.h), gone when the process exits.
inline std::filesystem::path scratch(const std::string& suite) { return scratchDir(suite); }

/// `redline ARGS` with stdin closed and $XDG_DATA_HOME in `dir`; `env` ("NAME=value ...") is
/// set for the command too.
/// `binary` is the redline executable to run (a copy, for a test that runs it as another user).
inline CommandRun runRedline(const std::filesystem::path& dir, const std::string& args, const std::string& env = "",
                             const std::string& binary = REDLINE_BINARY) {
  const std::string cmd = env + " XDG_DATA_HOME=" + (dir / "xdg").string() + " " + binary + " " + args +
                          " >" + (dir / "out").string() + " 2>" + (dir / "err").string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

inline int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace redline::test
