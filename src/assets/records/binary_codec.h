#pragma once
// The little-endian binary codec the records' files share (replay .rlr, ghost .rlg): a writer
// that appends fixed-width fields, and a reader whose first read past the end, or first value
// out of range, becomes the Error; every later read is then a no-op, so a decoder can read on
// and check once.

#include <bit>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/error.h"

namespace redline::codec {

static_assert(std::endian::native == std::endian::little,
              "The records' codec copies floats as little-endian words; add a byte swap here to "
              "build on a big-endian machine.");

/// No car or track file comes near this (bytes); a longer string is a damaged length.
inline constexpr std::uint32_t kMaxStringBytes = 16u << 20;

class Writer {
 public:
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void u16(std::uint16_t v) {
    for (int i = 0; i < 2; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void i8(std::int8_t v) { u8(static_cast<std::uint8_t>(v)); }
  void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void i32(int v) { u32(static_cast<std::uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    out_ += s;
  }
  /// A one-byte length, then the bytes (at most 255: the LAN race's names and reasons, whose
  /// decoders refuse anything longer than their own limits well under that).
  void str8(const std::string& s) {
    const std::size_t n = s.size() < 255 ? s.size() : 255;
    u8(static_cast<std::uint8_t>(n));
    out_.append(s, 0, n);
  }
  void raw(const char* p, std::size_t n) { out_.append(p, n); }
  [[nodiscard]] std::string& bytes() { return out_; }

 private:
  std::string out_;
};

// Reads fields in order; the first read past the end, or the first value out of range, becomes
// the Error, and every later read is a no-op, so a decoder can read on and check once.
class Reader {
 public:
  float f32(const char* key) { return std::bit_cast<float>(u32(key)); }
  /// Reads from byte `start` on; offsets in messages count from the file's first byte.
  Reader(std::string_view bytes, const std::string& path, std::size_t start)
      : bytes_(bytes), path_(path), at_(start) {}

  std::uint8_t u8(const char* key) {
    if (!need(1, key)) return 0;
    return static_cast<std::uint8_t>(bytes_[at_++]);
  }
  std::uint16_t u16(const char* key) {
    if (!need(2, key)) return 0;
    std::uint16_t v = 0;
    for (int i = 0; i < 2; ++i) v = static_cast<std::uint16_t>(v | std::uint16_t{static_cast<std::uint8_t>(bytes_[at_++])} << (8 * i));
    return v;
  }
  std::int8_t i8(const char* key) { return static_cast<std::int8_t>(u8(key)); }
  std::int16_t i16(const char* key) { return static_cast<std::int16_t>(u16(key)); }
  std::uint32_t u32(const char* key) {
    if (!need(4, key)) return 0;
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= std::uint32_t{static_cast<std::uint8_t>(bytes_[at_++])} << (8 * i);
    return v;
  }
  std::uint64_t u64(const char* key) {
    if (!need(8, key)) return 0;
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= std::uint64_t{static_cast<std::uint8_t>(bytes_[at_++])} << (8 * i);
    return v;
  }
  int i32(const char* key, int lo, int hi) {
    const int v = static_cast<int>(u32(key));
    if (ok() && (v < lo || v > hi)) {
      fail(key, "a value from " + std::to_string(lo) + " to " + std::to_string(hi),
           std::to_string(v));
    }
    return v;
  }
  double f64(const char* key) { return std::bit_cast<double>(u64(key)); }
  std::string str(const char* key) {
    const std::uint32_t n = u32(key);
    if (ok() && n > kMaxStringBytes) {
      fail(key, "a string under 16 MiB", std::to_string(n) + " bytes");
    }
    if (!need(n, key)) return {};
    std::string s(bytes_.substr(at_, n));
    at_ += n;
    return s;
  }

  /// Writer::str8's string.
  std::string str8(const char* key) {
    const std::uint8_t n = u8(key);
    if (!need(n, key)) return {};
    std::string s(bytes_.substr(at_, n));
    at_ += n;
    return s;
  }

  [[nodiscard]] bool need(std::size_t n, const char* key) {
    if (!ok()) return false;
    if (bytes_.size() - at_ < n) {
      fail(key, std::to_string(n) + " more bytes at byte " + std::to_string(at_),
           "the end of the file at byte " + std::to_string(bytes_.size()) + " (truncated)");
      return false;
    }
    return true;
  }
  void fail(const std::string& key, const std::string& expected, const std::string& got) {
    if (ok()) error_ = Error{path_, 0, key, expected, got};
  }
  [[nodiscard]] bool ok() const { return error_.expected.empty(); }
  [[nodiscard]] const Error& error() const { return error_; }
  [[nodiscard]] std::size_t offset() const { return at_; }
  [[nodiscard]] std::size_t remaining() const { return bytes_.size() - at_; }
  /// Every read so far was within the bytes, and every byte was read: a message with bytes
  /// left over is as malformed as a short one.
  [[nodiscard]] bool done() const { return ok() && remaining() == 0; }

 private:
  std::string_view bytes_;
  std::string path_;
  std::size_t at_ = 0;
  Error error_;
};

/// Opens a Redline binary file: `magic`, then a format version from 1 to `newest`. Anything else
/// is the Error, saying the file should be a Redline `kind` ("replay", "ghost"). The reader
/// stands after the version; a file too short to hold one comes back as a reader in error, for
/// the decoder to read on and report once.
inline Result<Reader> openFile(std::string_view bytes, const std::string& path, std::string_view magic,
                               const std::string& kind, std::uint32_t newest) {
  if (bytes.size() < magic.size() || bytes.substr(0, magic.size()) != magic) {
    std::string shown(magic);
    while (!shown.empty() && shown.back() == '\0') shown.pop_back();
    return Error{path, 0, "magic", "a Redline " + kind + " (a file starting '" + shown + "')",
                 bytes.size() < magic.size() ? "a file of " + std::to_string(bytes.size()) + " bytes" : "other bytes"};
  }
  Reader rd(bytes, path, magic.size());
  const std::uint32_t version = rd.u32("format_version");
  if (rd.ok() && (version == 0 || version > newest)) {
    return Error{path, 0, "format_version",
                 "format version " + std::to_string(newest) + " or older (a newer Redline wrote this " + kind + "?)",
                 std::to_string(version)};
  }
  return rd;
}

}  // namespace redline::codec
