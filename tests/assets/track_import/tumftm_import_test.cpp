// The TUMFTM import: the files it writes build the same track as the source, a bad file writes
// nothing, and an existing spec is kept without --force.

#include "assets/track_import/tumftm_import.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "assets/track_builder.h"
#include "assets/track_spec.h"
#include "scratch_dir.h"

namespace redline {
namespace {

namespace fs = std::filesystem;

const fs::path kBrandsHatch = fs::path(REDLINE_DATA_DIR) / "tracks" / "tumftm" / "BrandsHatch.csv";

}  // namespace

TEST(TumftmImport, TheWrittenSpecBuildsTheCircuit) {
  const fs::path out = test::scratchDir("tumftm_import_test", true) / "written";
  const Result<TumftmImported> done = importTumftmTrack({kBrandsHatch, out, "", false});
  ASSERT_TRUE(done.ok()) << done.error().message();
  EXPECT_EQ(done.value().name, "BrandsHatch");
  EXPECT_EQ(done.value().rows, 781);
  EXPECT_TRUE(fs::exists(out / "BrandsHatch.csv"));
  const Result<TrackSpec> spec = loadTrackSpec(out / "BrandsHatch.toml");
  ASSERT_TRUE(spec.ok()) << spec.error().message();
  EXPECT_EQ(spec.value().centerline_tumftm, out / "BrandsHatch.csv");
  const Result<Track> track = buildTrack(spec.value());
  ASSERT_TRUE(track.ok()) << track.error().message();
  // The database gives 3905 m for its reference line; the road's middle is a little longer.
  EXPECT_NEAR(track.value().centerline.length(), 3905, 20);
  EXPECT_NEAR(done.value().length_m, track.value().centerline.length(), 1e-9);
  // Brands Hatch is 7.5 to 12.1 m wide in the database (README); smoothing trims the extremes.
  EXPECT_NEAR(done.value().min_width_m, 7.5, 0.3);
  EXPECT_NEAR(done.value().max_width_m, 12.1, 0.5);
}

TEST(TumftmImport, AnExistingSpecIsKeptWithoutForce) {
  const fs::path out = test::scratchDir("tumftm_import_test", true) / "twice";
  ASSERT_TRUE(importTumftmTrack({kBrandsHatch, out, "bh", false}).ok());
  const Result<TumftmImported> again = importTumftmTrack({kBrandsHatch, out, "bh", false});
  ASSERT_FALSE(again.ok());
  EXPECT_EQ(again.error().key, "--force");
  EXPECT_TRUE(importTumftmTrack({kBrandsHatch, out, "bh", true}).ok());
}

TEST(TumftmImport, ABadFileWritesNothing) {
  const fs::path dir = test::scratchDir("tumftm_import_test", true);
  const fs::path bad = dir / "bad.csv";
  std::ofstream(bad) << "# x_m,y_m,w_tr_right_m,w_tr_left_m\n0,0,5,5\n1,0,5\n";
  const Result<TumftmImported> done = importTumftmTrack({bad, dir / "out", "", false});
  ASSERT_FALSE(done.ok());
  EXPECT_EQ(done.error().file, bad.string());
  EXPECT_EQ(done.error().line, 3);
  EXPECT_EQ(done.error().key, "w_tr_left_m");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(TumftmImport, ANameThatIsNotAFileNameIsRefused) {
  const fs::path out = test::scratchDir("tumftm_import_test", true) / "named";
  for (const char* name : {"../up", ".hidden", "a b", "x/y"}) {
    const Result<TumftmImported> done = importTumftmTrack({kBrandsHatch, out, name, false});
    ASSERT_FALSE(done.ok()) << name;
    EXPECT_EQ(done.error().key, "--name");
  }
}

}  // namespace redline
