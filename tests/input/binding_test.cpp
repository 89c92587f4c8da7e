#include "input/binding.h"

#include <set>

#include <gtest/gtest.h>

namespace redline {
namespace {

TEST(Binding, TextRoundTrips) {
  for (const std::string text : {"key:Left", "button:a", "axis:leftx-", "axis:righttrigger+",
                                 "button:rightshoulder@030000005e0400008e02000014010000"}) {
    const std::optional<Binding> b = bindingFromText(text);
    ASSERT_TRUE(b) << text;
    EXPECT_EQ(bindingText(*b), text);
  }
  const Binding axis = *bindingFromText("axis:leftx-");
  EXPECT_EQ(axis.kind, SourceKind::Axis);
  EXPECT_EQ(axis.code, "leftx");
  EXPECT_EQ(axis.direction, AxisDirection::Negative);
}

TEST(Binding, MalformedTextIsRefused) {
  for (const std::string text : {"", "Left", "key:", "axis:leftx", "axis:+", "pedal:x", "button:a@"}) {
    EXPECT_FALSE(bindingFromText(text)) << text;
  }
}

TEST(Binding, DefaultsCoverEveryControlOnceWithNoKeyUsedTwice) {
  const std::vector<ControlBindings> d = defaultBindings();
  std::set<Control> controls;
  std::set<std::string> sources;
  for (const ControlBindings& c : d) {
    EXPECT_TRUE(controls.insert(c.control).second);
    EXPECT_FALSE(c.sources.empty());
    for (const Binding& b : c.sources) EXPECT_TRUE(sources.insert(bindingText(b)).second) << bindingText(b);
  }
  EXPECT_EQ(controls.size(), static_cast<std::size_t>(Control::kCount));
  for (std::size_t i = 0; i < static_cast<std::size_t>(Control::kCount); ++i) {
    const auto c = static_cast<Control>(i);
    EXPECT_EQ(controlFromName(controlName(c)), c);
  }
}

}  // namespace
}  // namespace redline
