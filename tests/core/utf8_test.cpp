#include "core/utf8.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace redline {

TEST(Utf8, WellFormedTextIsUnchanged) {
  for (const std::string s : {"", "Ann", "Zoë", "東京", "🏁 flag", "\x7f"}) EXPECT_EQ(toValidUtf8(s), s);
}

TEST(Utf8, EachBadByteBecomesAReplacementCharacter) {
  const std::string fffd = "\xEF\xBF\xBD";
  EXPECT_EQ(toValidUtf8("An\xFFn"), "An" + fffd + "n");
  EXPECT_EQ(toValidUtf8("\xC3"), fffd);                   // Truncated two-byte sequence.
  EXPECT_EQ(toValidUtf8("\xC0\xAF"), fffd + fffd);        // Overlong '/'.
  EXPECT_EQ(toValidUtf8("\xED\xA0\x80"), fffd + fffd + fffd);  // A UTF-16 surrogate.
  EXPECT_EQ(toValidUtf8("\xF4\x90\x80\x80"), fffd + fffd + fffd + fffd);  // Past U+10FFFF.
  EXPECT_EQ(toValidUtf8("\x80" "abc"), fffd + "abc");     // A stray continuation byte.
}

TEST(Utf8, PrintableOneLineEscapesWhatATerminalWouldObey) {
  EXPECT_EQ(printableOneLine("a\nb\tc\rd", 100), "a\\nb\\tc\\rd");
  EXPECT_EQ(printableOneLine("\x1b[2J", 100), "\\x1b[2J");
  EXPECT_EQ(printableOneLine("Zo\xC3\xAB \xFF", 100), "Zo\xC3\xAB \\xff");
  EXPECT_EQ(printableOneLine("abcdefgh", 4), "abcd...");
}

TEST(Utf8, AnErrorMessageIsOneLineWhateverItQuotes) {
  const Error e{"a\nb.toml", 3, "key\n", "x\ny", std::string(1000, '\n')};
  const std::string m = e.message();
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  EXPECT_LT(m.size(), 400u) << "what was found is cut short";
}

}  // namespace redline
