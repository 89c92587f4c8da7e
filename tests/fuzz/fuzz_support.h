#pragma once
// What every fuzz harness shares (docs/design.md, "Fuzzing"): the checks whose failure is a
// finding, and a scratch file of this process's own for the loaders that only read a path.
// A returned Error is a fine outcome for any input; an abort here is what the fuzzer reports.

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <string>
#include <string_view>
#include <system_error>

#include "core/error.h"

namespace redline::fuzz {

[[noreturn]] inline void fail(const char* invariant, const std::string& detail) {
  std::fprintf(stderr, "fuzz: invariant broken: %s\n  %s\n", invariant, detail.c_str());
  std::fflush(stderr);
  std::abort();
}

inline void check(bool holds, const char* invariant, const std::string& detail = {}) {
  if (!holds) fail(invariant, detail);
}

/// The app prints Error::message() as one line (docs/design.md, "Errors and config files"); a
/// line break in it splits one error into two lines of a terminal or a log.
inline void checkOneLine(const std::string& message) {
  check(message.find_first_of("\n\r") == std::string::npos, "an error or warning is one line",
        "'" + message + "'");
}
inline void checkOneLine(const Error& error) {
  check(!error.expected.empty(), "an Error says what was expected", error.message());
  checkOneLine(error.message());
}

inline void checkFinite(double v, const char* what) {
  check(std::isfinite(v), "a successful load gives finite numbers", what);
}

/// A file under the temp directory, named for this process so that parallel fuzzers and ctest's
/// parallel tests never share one; removed (with `extra_suffixes` beside it) when destroyed.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("redline-fuzz-" + std::to_string(::getpid()) + "-" + name)) {}
  ~ScratchFile() { remove(); }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  const std::filesystem::path& write(std::string_view bytes) {
    remove();
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    check(out.good(), "the scratch file can be written", path_.string());
    return path_;
  }
  [[nodiscard]] std::string read() const {
    std::ifstream in(path_, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  /// Also removes PATH + each suffix (SQLite's -wal and -shm).
  void remove(std::initializer_list<const char*> extra_suffixes = {}) {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
    for (const char* s : extra_suffixes) std::filesystem::remove(path_.string() + s, ec);
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace redline::fuzz
