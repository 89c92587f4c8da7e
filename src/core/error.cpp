#include "core/error.h"

#include "core/utf8.h"

namespace redline {
namespace {

// A message is one line (shared/CLI.md): a path, key or value read from a file may hold a
// newline, a terminal escape or bytes that are not UTF-8, and a value may be a whole binary
// file's worth of garbage. Paths and keys are kept whole; what was found is cut at this many
// bytes.
constexpr std::size_t kMaxGotBytes = 120;
constexpr std::size_t kMaxFieldBytes = 4096;

}  // namespace

std::string Error::message() const {
  std::string out;
  if (!file.empty()) {
    out += printableOneLine(file, kMaxFieldBytes);
    if (line > 0) out += ":" + std::to_string(line);
    out += ": ";
  }
  if (!key.empty()) out += "key '" + printableOneLine(key, kMaxFieldBytes) + "': ";
  out += "expected " + printableOneLine(expected, kMaxFieldBytes);
  if (!got.empty()) out += ", got " + printableOneLine(got, kMaxGotBytes);
  return out;
}

}  // namespace redline
