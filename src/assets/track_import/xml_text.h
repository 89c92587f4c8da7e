#pragma once
// Text handling around an XML parser for files that only TORCS's own reader was written for:
// blanking what a strict parser would trip on, and turning byte offsets back into line numbers.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace redline {

/// `text` with its <!DOCTYPE ...> (internal subset included) and every entity reference other
/// than XML's five (&amp; &lt; &gt; &quot; &apos;) and character references (&#...;) replaced by
/// spaces. Newlines are kept and nothing moves, so an offset into the result is one into `text`.
/// TORCS's files declare external entities there (<!ENTITY default-surfaces SYSTEM "...">) and use
/// them in the body (&default-surfaces;); those are other files, which the caller does not read.
[[nodiscard]] std::string blankDoctypeAndEntities(std::string_view text);

/// The 1-based line of each byte offset in a text.
class LineIndex {
 public:
  explicit LineIndex(std::string_view text);
  [[nodiscard]] int lineOf(std::ptrdiff_t offset) const;

 private:
  std::vector<std::size_t> newlines_;  ///< Offsets of the '\n's, ascending.
};

}  // namespace redline
