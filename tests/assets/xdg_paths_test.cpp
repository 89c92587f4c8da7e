#include "assets/xdg_paths.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

namespace redline {
namespace {

namespace fs = std::filesystem;

// Sets an environment variable (or unsets it, for nullopt) for one test and restores it after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) {
      ::setenv(name, value->c_str(), 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(XdgPaths, AnAbsoluteXdgHomeIsUsed) {
  const ScopedEnv home("HOME", "/home/u");
  const ScopedEnv config("XDG_CONFIG_HOME", "/x/cfg");
  const ScopedEnv data("XDG_DATA_HOME", "/x/data");
  EXPECT_EQ(xdgRedlineDir(XdgBase::Config), fs::path("/x/cfg/redline"));
  EXPECT_EQ(xdgRedlineDir(XdgBase::Data), fs::path("/x/data/redline"));
}

// The spec: a relative path in these variables is invalid and ignored. settings.toml used to
// take a relative XDG_CONFIG_HOME (a folder relative to wherever the game was started).
TEST(XdgPaths, ARelativeOrEmptyXdgHomeIsIgnored) {
  const ScopedEnv home("HOME", "/home/u");
  for (const char* ignored : {"relative/cfg", "./cfg", ""}) {
    const ScopedEnv config("XDG_CONFIG_HOME", ignored);
    const ScopedEnv data("XDG_DATA_HOME", ignored);
    EXPECT_EQ(xdgRedlineDir(XdgBase::Config), fs::path("/home/u/.config/redline")) << '"' << ignored << '"';
    EXPECT_EQ(xdgRedlineDir(XdgBase::Data), fs::path("/home/u/.local/share/redline")) << '"' << ignored << '"';
  }
}

TEST(XdgPaths, UnsetFallsBackToHome) {
  const ScopedEnv home("HOME", "/home/u");
  const ScopedEnv config("XDG_CONFIG_HOME", std::nullopt);
  const ScopedEnv data("XDG_DATA_HOME", std::nullopt);
  EXPECT_EQ(xdgRedlineDir(XdgBase::Config), fs::path("/home/u/.config/redline"));
  EXPECT_EQ(xdgRedlineDir(XdgBase::Data), fs::path("/home/u/.local/share/redline"));
}

TEST(XdgPaths, NeitherGivesNoPath) {
  const ScopedEnv home("HOME", std::nullopt);
  const ScopedEnv config("XDG_CONFIG_HOME", "relative");
  const ScopedEnv data("XDG_DATA_HOME", std::nullopt);
  EXPECT_TRUE(xdgRedlineDir(XdgBase::Config).empty());
  EXPECT_TRUE(xdgRedlineDir(XdgBase::Data).empty());
  const ScopedEnv empty_home("HOME", "");
  EXPECT_TRUE(xdgRedlineDir(XdgBase::Data).empty());
}

}  // namespace
}  // namespace redline
