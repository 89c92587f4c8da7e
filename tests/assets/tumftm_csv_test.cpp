// The TUMFTM racetrack CSV reader: what it reads back, and every bad file an Error naming the
// file, the line and the column.

#include "assets/tumftm_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "scratch_dir.h"

namespace redline {
namespace {

constexpr const char* kHeader = "# x_m,y_m,w_tr_right_m,w_tr_left_m\n";

// `count` rows round a circle of radius 100 m, widths 4 m right and 5 m left, in the file's format.
std::string circle(int count, const std::string& header = kHeader, const std::string& eol = "\n") {
  std::string text = header;
  for (int i = 0; i < count; ++i) {
    const double a = 2 * M_PI * i / count;
    char row[96];
    std::snprintf(row, sizeof row, "%.6f,%.6f,4.000,5.000", 100 * std::cos(a), 100 * std::sin(a));
    text += row + eol;
  }
  return text;
}

Error errorOf(const std::string& text) {
  const Result<TumftmCsv> csv = parseTumftmCsv(text, "t.csv");
  EXPECT_FALSE(csv.ok()) << "expected the file to be refused";
  return csv.ok() ? Error{} : csv.error();
}

// `text` with line `line` (1-based) replaced by `with`.
std::string replaceLine(std::string text, int line, const std::string& with) {
  std::size_t at = 0;
  for (int i = 1; i < line; ++i) at = text.find('\n', at) + 1;
  const std::size_t end = text.find('\n', at);
  return text.replace(at, end - at, with);
}

}  // namespace

TEST(TumftmCsv, ReadsEveryRowBackAsWritten) {
  const Result<TumftmCsv> csv = parseTumftmCsv(circle(40), "t.csv");
  ASSERT_TRUE(csv.ok()) << csv.error().message();
  ASSERT_EQ(csv.value().rows.size(), 40u);
  EXPECT_FALSE(csv.value().has_z);
  EXPECT_FALSE(csv.value().has_banking);
  for (int i = 0; i < 40; ++i) {
    const TumftmCsvRow& r = csv.value().rows[static_cast<std::size_t>(i)];
    const double a = 2 * M_PI * i / 40;
    EXPECT_NEAR(r.x_m, 100 * std::cos(a), 1e-6);
    EXPECT_NEAR(r.y_m, 100 * std::sin(a), 1e-6);
    EXPECT_EQ(r.w_right_m, 4.0);
    EXPECT_EQ(r.w_left_m, 5.0);
  }
}

TEST(TumftmCsv, ReadsTheHeightAndBankingExtensionColumns) {
  std::string text = "# x_m,y_m,w_tr_right_m,w_tr_left_m,z_m,banking_deg\n";
  for (int i = 0; i < 12; ++i) text += std::to_string(10 * i) + ",0,5,5," + std::to_string(i) + ",2.5\n";
  const Result<TumftmCsv> csv = parseTumftmCsv(text, "t.csv");
  ASSERT_TRUE(csv.ok()) << csv.error().message();
  EXPECT_TRUE(csv.value().has_z);
  EXPECT_TRUE(csv.value().has_banking);
  EXPECT_EQ(csv.value().rows[7].z_m, 7.0);
  EXPECT_EQ(csv.value().rows[7].banking_deg, 2.5);
}

TEST(TumftmCsv, WindowsLineEndsAreRead) {
  const Result<TumftmCsv> crlf = parseTumftmCsv(circle(20, "# x_m,y_m,w_tr_right_m,w_tr_left_m\r\n", "\r\n"), "t.csv");
  ASSERT_TRUE(crlf.ok()) << crlf.error().message();
  EXPECT_EQ(crlf.value().rows.size(), 20u);
  EXPECT_EQ(crlf.value().rows[3].w_left_m, 5.0);
}

TEST(TumftmCsv, AMissingColumnInTheHeaderIsNamed) {
  const Error e = errorOf(circle(20, "# x_m,y_m,w_tr_right_m\n"));
  EXPECT_EQ(e.file, "t.csv");
  EXPECT_EQ(e.line, 1);
  EXPECT_EQ(e.key, "w_tr_left_m");
}

TEST(TumftmCsv, AnUnknownColumnIsNamed) {
  const Error e = errorOf(circle(20, "# x_m,y_m,w_tr_right_m,w_tr_left_m,speed\n"));
  EXPECT_EQ(e.line, 1);
  EXPECT_EQ(e.key, "speed");
}

TEST(TumftmCsv, AMissingValueIsItsLineAndColumn) {
  const Error e = errorOf(replaceLine(circle(20), 6, "1.0,2.0,3.0"));
  EXPECT_EQ(e.line, 6);
  EXPECT_EQ(e.key, "w_tr_left_m");
}

TEST(TumftmCsv, NotANumberIsItsLineAndColumn) {
  for (const char* bad : {"nan", "inf", "", "1.5m", "0x"}) {
    const Error e = errorOf(replaceLine(circle(20), 4, std::string("1.0,") + bad + ",3.0,3.0"));
    EXPECT_EQ(e.line, 4) << bad;
    EXPECT_EQ(e.key, "y_m") << bad;
  }
}

TEST(TumftmCsv, ValuesOutOfBoundsAreRefused) {
  const Error far = errorOf(replaceLine(circle(20), 3, "50001,0,4,4"));
  EXPECT_EQ(far.line, 3);
  EXPECT_EQ(far.key, "x_m");
  const Error narrow = errorOf(replaceLine(circle(20), 5, "0,0,1.5,4"));
  EXPECT_EQ(narrow.key, "w_tr_right_m");
  const Error wide = errorOf(replaceLine(circle(20), 5, "0,0,4,61"));
  EXPECT_EQ(wide.key, "w_tr_left_m");
  const Error extra = errorOf(replaceLine(circle(20), 5, "0,0,4,4,9"));
  EXPECT_EQ(extra.line, 5);
}

TEST(TumftmCsv, TooFewRowsAreRefused) {
  const Error e = errorOf(circle(static_cast<int>(kMinTumftmRows) - 1));
  EXPECT_NE(e.expected.find("at least"), std::string::npos) << e.message();
  EXPECT_TRUE(parseTumftmCsv(circle(static_cast<int>(kMinTumftmRows)), "t.csv").ok());
}

TEST(TumftmCsv, ALapLongerThanAnyCircuitIsRefused) {
  // From x = −30 km to +30 km along y = 0 and back along y = 10 m, rows 12 km apart: 120 km round.
  std::string text = kHeader;
  for (int i = 0; i < 12; ++i) text += std::to_string(12000 * (i < 6 ? i : 11 - i) - 30000) + "," + (i < 6 ? "0" : "10") + ",5,5\n";
  const Error e = errorOf(text);
  EXPECT_NE(e.expected.find("100 km"), std::string::npos) << e.message();
}

TEST(TumftmCsv, OnlyARegularFileIsRead) {
  const std::filesystem::path dir = test::scratchDir("tumftm_csv_test");
  const Result<TumftmCsv> directory = readTumftmCsv(dir);
  ASSERT_FALSE(directory.ok());
  EXPECT_NE(directory.error().message().find(dir.string()), std::string::npos) << directory.error().message();
  EXPECT_FALSE(readTumftmCsv(dir / "missing.csv").ok());
}

}  // namespace redline
