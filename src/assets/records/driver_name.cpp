#include "assets/records/driver_name.h"

namespace redline {
namespace {

// Decodes one UTF-8 sequence at `at`; returns its length in bytes and the code point, or 0 for
// a malformed, overlong or surrogate sequence.
int decodeUtf8(const std::string& s, std::size_t at, char32_t& cp) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(at);
  int len = 0;
  char32_t min = 0;
  if (b0 < 0x80) {
    cp = b0;
    return 1;
  } else if ((b0 & 0xe0) == 0xc0) {
    len = 2, cp = b0 & 0x1fu, min = 0x80;
  } else if ((b0 & 0xf0) == 0xe0) {
    len = 3, cp = b0 & 0x0fu, min = 0x800;
  } else if ((b0 & 0xf8) == 0xf0) {
    len = 4, cp = b0 & 0x07u, min = 0x10000;
  } else {
    return 0;
  }
  if (at + static_cast<std::size_t>(len) > s.size()) return 0;
  for (int k = 1; k < len; ++k) {
    const unsigned char b = byte(at + static_cast<std::size_t>(k));
    if ((b & 0xc0) != 0x80) return 0;
    cp = (cp << 6) | (b & 0x3fu);
  }
  if (cp < min || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return 0;
  return len;
}

bool isControl(char32_t cp) { return cp < 0x20 || (cp >= 0x7f && cp <= 0x9f); }

}  // namespace

Result<std::string> validDriverName(const std::string& name) {
  const std::string expected = "a name of 1 to " + std::to_string(kMaxDriverNameChars) +
                               " printable characters with no space at either end";
  if (name.empty()) return Error{"", 0, "--name", expected, "an empty name"};
  int chars = 0;
  for (std::size_t at = 0; at < name.size();) {
    char32_t cp = 0;
    const int len = decodeUtf8(name, at, cp);
    if (len == 0) return Error{"", 0, "--name", expected, "bytes that are not UTF-8"};
    if (isControl(cp)) {
      return Error{"", 0, "--name", expected, "a control character at character " + std::to_string(chars + 1)};
    }
    at += static_cast<std::size_t>(len);
    ++chars;
  }
  if (chars > kMaxDriverNameChars) {
    return Error{"", 0, "--name", expected, std::to_string(chars) + " characters"};
  }
  if (name.front() == ' ' || name.back() == ' ') {
    return Error{"", 0, "--name", expected, "'" + name + "'"};
  }
  return name;
}

}  // namespace redline
