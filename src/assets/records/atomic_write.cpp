#include "assets/records/atomic_write.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace redline {
namespace {

std::string errnoText() { return std::strerror(errno); }

// write(2) may write less than asked; loop until all is out or it fails.
bool writeAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace

Result<bool> writeFileAtomically(const std::filesystem::path& path, std::string_view bytes,
                                 const std::string& key) {
  // The pid keeps two runs writing the same target from sharing a temporary.
  const std::filesystem::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return Error{path.string(), 0, key, "a writable file path", errnoText()};
  const bool written = writeAll(fd, bytes) && ::fsync(fd) == 0;
  const std::string why = written ? "" : errnoText();
  ::close(fd);
  if (!written) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    return Error{path.string(), 0, key, "a writable file path", why};
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string rename_why = errnoText();
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    return Error{path.string(), 0, key, "a writable file path", rename_why};
  }
  // The rename is only durable once the directory's entry is on disk too.
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  if (const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
  return true;
}

}  // namespace redline
