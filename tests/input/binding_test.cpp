#include "input/binding.h"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

namespace redline {
namespace {

TEST(Binding, TextRoundTrips) {
  for (const std::string text : {"key:Left", "button:a", "axis:leftx-", "axis:righttrigger+",
                                 "button:rightshoulder@030000005e0400008e02000014010000", "pedal:axis2-@abc"}) {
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

TEST(Binding, AssigningABindingTakesItFromEveryOtherControl) {
  std::vector<ControlBindings> b = defaultBindings();
  const Binding c = *bindingFromText("key:C");  // The camera's by default.
  assignBinding(b, Control::Clutch, c);
  assignBinding(b, Control::Clutch, c);  // Twice: still once.
  for (const ControlBindings& cb : b) {
    const auto n = std::count(cb.sources.begin(), cb.sources.end(), c);
    EXPECT_EQ(n, cb.control == Control::Clutch ? 1 : 0) << controlName(cb.control);
    if (cb.control == Control::Camera) {
      EXPECT_EQ(bindingText(cb.sources.at(0)), "button:y");
    }
  }
  std::vector<ControlBindings> none;
  assignBinding(none, Control::Throttle, *bindingFromText("axis:axis2+@wheel"));
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(none[0].control, Control::Throttle);
}

}  // namespace
}  // namespace redline
