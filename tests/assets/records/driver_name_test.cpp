#include "assets/records/driver_name.h"

#include <gtest/gtest.h>

#include <vector>

namespace redline {

TEST(DriverName, OrdinaryNamesAreAccepted) {
  for (const std::string& name : std::vector<std::string>{"Alice", "AI", "Jean-Éric Vergne", "佐藤琢磨", "x",
                                                        std::string(32, 'a'), "Zo\xc3\xab"}) {
    const Result<std::string> r = validDriverName(name);
    EXPECT_TRUE(r.ok()) << name << ": " << r.error().message();
  }
}

TEST(DriverName, ThirtyTwoCharactersNotBytes) {
  std::string name;
  for (int i = 0; i < 32; ++i) name += "\xc3\xab";  // ë: two bytes, one character.
  EXPECT_TRUE(validDriverName(name).ok());
  EXPECT_FALSE(validDriverName(name + "e").ok());
  EXPECT_FALSE(validDriverName(std::string(33, 'a')).ok());
}

TEST(DriverName, BadNamesSayWhatWasExpected) {
  for (const std::string& name : {std::string(""), std::string("Al\tice"), std::string("Bob\n"),
                                 std::string(" Alice"), std::string("Alice "), std::string("\x7f"),
                                 std::string("\xc3"), std::string("\xff\xfe"),
                                 std::string("\xc0\xaf"), std::string("\xed\xa0\x80"),
                                 std::string("a\0b", 3)}) {
    const Result<std::string> r = validDriverName(name);
    ASSERT_FALSE(r.ok()) << "accepted '" << name << "'";
    EXPECT_EQ(r.error().key, "--name");
    EXPECT_NE(r.error().expected.find("1 to 32 printable characters"), std::string::npos);
  }
}

}  // namespace redline
