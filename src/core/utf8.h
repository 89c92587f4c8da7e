#pragma once
// Text from outside (files, databases, network peers) is bytes, not UTF-8: a driver name typed
// on a Latin-1 terminal or a corrupted record can hold any byte. JSON must be UTF-8 and an error
// message must be one readable line, so such text passes through here first.

#include <cstddef>
#include <string>
#include <string_view>

namespace redline {

/// The length (1–4) of the well-formed UTF-8 sequence at the start of `text`, or 0 when it does
/// not start with one (a stray continuation byte, a truncated sequence, an overlong form, a
/// surrogate or a code point above U+10FFFF: RFC 3629's table).
std::size_t utf8SequenceLength(std::string_view text);

/// `text` with each byte that is not part of a well-formed sequence replaced by U+FFFD, the
/// replacement character; well-formed text comes back unchanged.
std::string toValidUtf8(std::string_view text);

/// `text` made safe to print on one line of a terminal: control characters (newline, tab,
/// escape…) and bytes that are not well-formed UTF-8 written as C escapes (\n, \t, \x1b), and
/// anything past `max_bytes` cut and marked with "...".
std::string printableOneLine(std::string_view text, std::size_t max_bytes);

}  // namespace redline
