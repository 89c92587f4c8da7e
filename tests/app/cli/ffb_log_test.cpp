// `redline drive --ffb-log`: the force-feedback signal over a real race (shared/CLI.md), and
// the report's sign convention measured on it: over a lap of the default track the steering
// force follows the lateral g with correlation magnitude above 0.8, opposite in sign (the
// car pulls right in a right-hander, the force pushes the wheel left).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "scratch_dir.h"

namespace redline {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  return test::scratchDir("ffb");
}

int redline(const std::string& args) {
  const fs::path dir = scratch();
  const std::string cmd = "XDG_DATA_HOME=" + dir.string() + " " + std::string(REDLINE_BINARY) + " " + args +
                          " >" + (dir / "out").string() + " 2>" + (dir / "err").string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Csv {
  std::string header;
  std::vector<std::vector<double>> rows;
};

Csv readCsv(const fs::path& p) {
  Csv csv;
  std::ifstream in(p);
  std::getline(in, csv.header);
  for (std::string line; std::getline(in, line);) {
    std::vector<double>& row = csv.rows.emplace_back();
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
  }
  return csv;
}

// Pearson's r of columns a and b.
double correlation(const Csv& csv, std::size_t a, std::size_t b) {
  double n = 0, sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (const std::vector<double>& r : csv.rows) {
    n += 1;
    sa += r[a];
    sb += r[b];
    saa += r[a] * r[a];
    sbb += r[b] * r[b];
    sab += r[a] * r[b];
  }
  const double cov = sab - sa * sb / n, va = saa - sa * sa / n, vb = sbb - sb * sb / n;
  return cov / std::sqrt(va * vb);
}

TEST(FfbLog, SteeringForceFollowsLateralGWithTheReportsSignOverALap) {
  const fs::path csv_path = scratch() / "ffb.csv";
  ASSERT_EQ(redline("drive --laps 1 --ffb-log " + csv_path.string()), 0);
  const Csv csv = readCsv(csv_path);
  EXPECT_EQ(csv.header.rfind("t_s,lat_g,long_g,steer_force,throttle_force", 0), 0u);
  ASSERT_GT(csv.rows.size(), 60u * 30u);  // A lap is well over 30 s at 60 Hz.
  for (const std::vector<double>& r : csv.rows) {
    ASSERT_EQ(r.size(), 9u);
    ASSERT_LE(std::abs(r[3]), 1.0);
    ASSERT_LE(std::abs(r[4]), 1.0);
  }
  const double steer_vs_lat = correlation(csv, 3, 1);
  const double throttle_vs_long = correlation(csv, 4, 2);
  std::cout << "corr(steer_force, lat_g) = " << steer_vs_lat
            << ", corr(throttle_force, long_g) = " << throttle_vs_long << '\n';
  EXPECT_LT(steer_vs_lat, -0.8);
  EXPECT_LT(throttle_vs_long, -0.8);
  // Time runs forward at 60 Hz.
  EXPECT_NEAR(csv.rows[1][0] - csv.rows[0][0], 1.0 / 60.0, 1e-3);
}

TEST(FfbLog, AnUnwritablePathIsBadInputBeforeTheRace) {
  EXPECT_EQ(redline("drive --laps 1 --ffb-log /nonexistent/dir/f.csv"), 2);
  EXPECT_EQ(redline("drive --laps 1 --ffb-log " + scratch().string()), 2);
}

}  // namespace
}  // namespace redline
