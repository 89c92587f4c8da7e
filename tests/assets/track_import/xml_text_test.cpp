#include "assets/track_import/xml_text.h"

#include <gtest/gtest.h>

namespace redline {
namespace {

TEST(XmlText, BlanksTheDoctypeAndUnknownEntitiesKeepingOffsetsAndLines) {
  const std::string text =
      "<?xml version=\"1.0\"?>\n"
      "<!DOCTYPE params SYSTEM \"p.dtd\" [\n"
      "<!-- it's a comment with a > in it -->\n"
      "<!ENTITY default-surfaces SYSTEM \"../surfaces.xml\">\n"
      "]>\n"
      "<params>&default-surfaces; a &amp; b &lt; &#65; &#x42;</params>\n";
  const std::string out = blankDoctypeAndEntities(text);
  ASSERT_EQ(out.size(), text.size());
  EXPECT_EQ(out.find("DOCTYPE"), std::string::npos);
  EXPECT_EQ(out.find("ENTITY"), std::string::npos);
  EXPECT_EQ(out.find("default-surfaces"), std::string::npos);
  // XML's own entities and character references stay for the parser.
  EXPECT_NE(out.find("a &amp; b &lt; &#65; &#x42;"), std::string::npos);
  // Every newline where it was: lines are the file's.
  for (std::size_t i = 0; i < text.size(); ++i) EXPECT_EQ(text[i] == '\n', out[i] == '\n') << i;
  EXPECT_EQ(out.find("<params>"), text.find("<params>"));
}

TEST(XmlText, LeavesAnUnclosedDoctypeForTheParserToReport) {
  const std::string text = "<!DOCTYPE params [ <!ENTITY a \"b\">\n<params/>";
  EXPECT_EQ(blankDoctypeAndEntities(text), text);
}

TEST(XmlText, LineIndexCountsFromOne) {
  const LineIndex lines("ab\ncd\n\nef");
  EXPECT_EQ(lines.lineOf(0), 1);
  EXPECT_EQ(lines.lineOf(2), 1);  // The newline ends its own line.
  EXPECT_EQ(lines.lineOf(3), 2);
  EXPECT_EQ(lines.lineOf(6), 3);
  EXPECT_EQ(lines.lineOf(7), 4);
  EXPECT_EQ(lines.lineOf(-1), 0);  // No offset (pugixml's for a null node).
}

}  // namespace
}  // namespace redline
