#include "assets/io/regular_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <limits>

namespace redline {
namespace {

// What a file that is not a regular one is, in the words of ls(1).
std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a named pipe (FIFO)";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  return "not a regular file";
}

std::string whyNot(int err) {
  switch (err) {
    case ENOENT:
    case ENOTDIR: return "no such file";
    case EACCES:
    case EPERM: return "no permission to read it";
    case ELOOP: return "a loop of symbolic links";
    case ENAMETOOLONG: return "a path too long";
    default: return "a file that cannot be read (errno " + std::to_string(err) + ")";
  }
}

// The checks on a stat result both callers share.
Result<bool> checkStat(const struct stat& st, const std::filesystem::path& path, const std::string& what,
                       const std::string& key, std::uintmax_t max_bytes) {
  if (!S_ISREG(st.st_mode)) return Error{path.string(), 0, key, what, kindOf(st.st_mode)};
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    return Error{path.string(), 0, key, what + " of at most " + std::to_string(max_bytes >> 20) + " MiB",
                 std::to_string(st.st_size) + " bytes"};
  }
  return true;
}

// Closes the descriptor on every return.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

Result<bool> checkRegularFile(const std::filesystem::path& path, const std::string& what, const std::string& key,
                              std::uintmax_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return Error{path.string(), 0, key, what, whyNot(errno)};
  Result<bool> regular = checkStat(st, path, what, key, max_bytes);
  if (!regular) return regular;
  // stat(2) succeeds on a file the process may not read; access(2) says whether it may.
  if (::access(path.c_str(), R_OK) != 0) return Error{path.string(), 0, key, what, whyNot(errno)};
  return true;
}

namespace {

// Opens a checked regular file and reads up to `limit` bytes of it (all of it when the file is
// no longer than `limit`); the file must be at most `max_bytes` long.
Result<std::string> readChecked(const std::filesystem::path& path, const std::string& what, const std::string& key,
                                std::uintmax_t max_bytes, std::size_t limit) {
  // stat first: open(2) itself blocks on a FIFO without O_NONBLOCK, and a FIFO is not worth
  // opening at all.
  Result<bool> before = checkRegularFile(path, what, key, max_bytes);
  if (!before) return before.error();
  const Fd file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (file.fd < 0) return Error{path.string(), 0, key, what, whyNot(errno)};
  struct stat st {};
  if (::fstat(file.fd, &st) != 0) return Error{path.string(), 0, key, what, whyNot(errno)};
  Result<bool> opened = checkStat(st, path, what, key, max_bytes);
  if (!opened) return opened.error();

  std::string bytes;
  bytes.resize(std::min<std::size_t>(limit, static_cast<std::size_t>(st.st_size)));
  std::size_t got = 0;
  for (;;) {
    if (got == bytes.size()) {
      // The file may have grown since fstat; read on, within the limit.
      if (bytes.size() >= limit) break;
      bytes.resize(std::min<std::size_t>(limit, bytes.size() + 65536));
    }
    const ssize_t n = ::read(file.fd, bytes.data() + got, bytes.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      return Error{path.string(), 0, key, what, "a read error (errno " + std::to_string(errno) + ")"};
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  bytes.resize(got);
  return bytes;
}

}  // namespace

Result<std::string> readWholeFile(const std::filesystem::path& path, const std::string& what, const std::string& key,
                                  std::uintmax_t max_bytes) {
  return readChecked(path, what, key, max_bytes, static_cast<std::size_t>(max_bytes));
}

Result<std::string> readFileStart(const std::filesystem::path& path, std::size_t count, const std::string& what,
                                  const std::string& key) {
  return readChecked(path, what, key, std::numeric_limits<std::uintmax_t>::max(), count);
}

}  // namespace redline
