#include "assets/track_import/imported_spec_writer.h"

#include <gtest/gtest.h>

#include "assets/track_import/tumftm_csv_writer.h"

namespace redline {
namespace {

TEST(ImportedSpecWriter, WritesTheTrackTableNamingTheCsv) {
  ImportedSpec spec;
  spec.name = "Corkscrew";
  spec.centerline_file = "corkscrew.csv";
  spec.road_width_m = 12;
  spec.comments = {"First line.", "Second\nline."};
  const std::string toml = importedSpecToml(spec);
  EXPECT_EQ(toml,
            "# First line.\n"
            "# Second line.\n"
            "\n[track]\n"
            "name = \"Corkscrew\"\n"
            "road_width_m = 12.000   # Nominal; the CSV has the width at every point.\n"
            "wall_height_m = 5.000\n"
            "sectors = 3\n"
            "centerline_tumftm = \"corkscrew.csv\"\n");
}

TEST(ImportedSpecWriter, EscapesQuotesBackslashesAndControlCharacters) {
  ImportedSpec spec;
  spec.name = "Say \"hi\" \\ to\tme";
  spec.centerline_file = "a.csv";
  const std::string toml = importedSpecToml(spec);
  EXPECT_NE(toml.find("name = \"Say \\\"hi\\\" \\\\ to\\u0009me\"\n"), std::string::npos) << toml;
}

TEST(TumftmCsvWriter, WritesTheHeaderAndMillimetres) {
  const std::string csv = tumftmCsvText({{1.23456, -2.0, 5.0, 4.5, 0.0001, -0.0002}, {0, 0, 1, 1, 2, 3.14159}});
  EXPECT_EQ(csv,
            "# x_m,y_m,w_tr_right_m,w_tr_left_m,z_m,banking_deg\n"
            "1.235,-2.000,5.000,4.500,0.000,0.000\n"
            "0.000,0.000,1.000,1.000,2.000,3.142\n");
}

}  // namespace
}  // namespace redline
