#include "assets/car_loader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace redline {
namespace {

const std::string kPath = std::string(REDLINE_DATA_DIR) + "/cars/audi_r8.toml";

std::string shippedText() {
  std::ifstream in(kPath);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The shipped file with the first occurrence of `from` replaced by `to`.
std::string mutated(const std::string& from, const std::string& to) {
  std::string text = shippedText();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "the shipped car no longer contains: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// 1-based line of the first occurrence of `needle` in `text`.
int lineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

Error errorOf(const std::string& text) {
  const Result<CarSettings> r = parseCarToml(text, "bad.toml");
  EXPECT_FALSE(r.ok()) << "expected the loader to reject this file";
  return r.ok() ? Error{} : r.error();
}

}  // namespace

TEST(CarLoader, LoadsTheShippedR8WithTheReportsTable1) {
  const Result<CarSettings> r = loadCarFile(kPath);
  ASSERT_TRUE(r.ok()) << r.error().message();
  const CarSettings& car = r.value();
  EXPECT_EQ(car.id, "audi_r8");
  EXPECT_DOUBLE_EQ(car.spec.length_m, 4.42976);
  EXPECT_DOUBLE_EQ(car.spec.width_m, 2.02946);
  EXPECT_DOUBLE_EQ(car.spec.height_m, 1.25222);
  EXPECT_DOUBLE_EQ(car.chassis.mass_kg, 1564.89);
  EXPECT_DOUBLE_EQ(car.spec.power_hp, 420);
  EXPECT_DOUBLE_EQ(car.spec.peak_torque_Nm, 430);
  EXPECT_EQ(car.gearbox.forward_ratios, (std::vector<double>{4.37, 2.71, 1.88, 1.41, 1.13, 0.93}));
  EXPECT_DOUBLE_EQ(car.gearbox.final_drive, 3.46);
  EXPECT_DOUBLE_EQ(car.gearbox.reverse_ratio, 3.71);
  EXPECT_DOUBLE_EQ(car.front_wheel.rim_diameter_m, 0.4572);
  EXPECT_DOUBLE_EQ(car.front_wheel.rim_width_m, 0.2159);
  EXPECT_DOUBLE_EQ(car.rear_wheel.rim_width_m, 0.2667);
  EXPECT_DOUBLE_EQ(car.aero.drag_coefficient, 0.34);
  EXPECT_DOUBLE_EQ(car.aero.downforce_coefficient, 0.4);
  EXPECT_DOUBLE_EQ(car.aero.frontal_area_m2, 1.99);
  EXPECT_DOUBLE_EQ(car.aero.air_density_kg_m3, 1.2041);
  EXPECT_DOUBLE_EQ(car.classic.suspension.roll_influence, 1.0);
  // The tire's rolling radius, not the rim: 235/40 R18 and 285/35 R18 roll at about 0.32 m.
  EXPECT_NEAR(car.front_wheel.rolling_radius_m, 0.32, 0.01);
  EXPECT_NEAR(car.rear_wheel.rolling_radius_m, 0.325, 0.01);
  EXPECT_EQ(car.engine.torque_source, TorqueSource::Equation1);
}

TEST(CarLoader, NegativeMassNamesFileLineAndKey) {
  const std::string text = mutated("mass_kg = 1564.89", "mass_kg = -1564.89");
  const Error e = errorOf(text);
  EXPECT_EQ(e.file, "bad.toml");
  EXPECT_EQ(e.line, lineOf(text, "mass_kg = -1564.89"));
  EXPECT_EQ(e.key, "chassis.mass_kg");
  EXPECT_EQ(e.expected, "a number in [50, 60000] (kg)");
  EXPECT_EQ(e.got, "-1564.89");
  EXPECT_EQ(e.message().find('\n'), std::string::npos);  // One line.
}

TEST(CarLoader, ZeroRadius) {
  const Error e = errorOf(mutated("rolling_radius_m = 0.316", "rolling_radius_m = 0"));
  EXPECT_EQ(e.key, "wheels.front.rolling_radius_m");
}

TEST(CarLoader, NotToml) {
  const Error e = errorOf("this is [not toml\n");
  EXPECT_EQ(e.file, "bad.toml");
  EXPECT_EQ(e.line, 1);
  EXPECT_NE(e.expected.find("valid TOML"), std::string::npos);
}

TEST(CarLoader, MissingFile) {
  const Result<CarSettings> r = loadCarFile("/nonexistent/car.toml");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().file, "/nonexistent/car.toml");
  EXPECT_NE(r.error().expected.find("readable car file"), std::string::npos);
}

TEST(CarLoader, MissingKeyPointsAtItsTable) {
  const std::string text = mutated("wheelbase_m = 2.650", "");
  const Error e = errorOf(text);
  EXPECT_EQ(e.key, "chassis.wheelbase_m");
  EXPECT_EQ(e.line, lineOf(text, "[chassis]"));
  EXPECT_NE(e.got.find("missing"), std::string::npos);
}

TEST(CarLoader, WrongType) {
  const std::string text = mutated("final_drive = 3.46", "final_drive = \"3.46\"");
  const Error e = errorOf(text);
  EXPECT_EQ(e.key, "gearbox.final_drive");
  EXPECT_EQ(e.line, lineOf(text, "final_drive = \"3.46\""));
  EXPECT_NE(e.got.find("string"), std::string::npos);
}

TEST(CarLoader, GearRatiosMustDecrease) {
  const Error e = errorOf(mutated("[4.37, 2.71, 1.88, 1.41, 1.13, 0.93]", "[4.37, 2.71, 2.88, 1.41, 1.13, 0.93]"));
  EXPECT_EQ(e.key, "gearbox.ratios");
  EXPECT_NE(e.expected.find("decrease"), std::string::npos);
  EXPECT_NE(e.got.find("ratios[2]"), std::string::npos);
}

TEST(CarLoader, NegativeGearRatioNamesTheElement) {
  const Error e = errorOf(mutated("[4.37, 2.71, 1.88, 1.41, 1.13, 0.93]", "[4.37, 2.71, -1.88, 1.41, 1.13, 0.93]"));
  EXPECT_EQ(e.key, "gearbox.ratios[2]");
}

TEST(CarLoader, TorqueTableRpmMustIncrease) {
  const Error e = errorOf(mutated("[1000, 2000, 3000, 3500,", "[1000, 2000, 3000, 2500,"));
  EXPECT_EQ(e.key, "engine.torque_curve.rpm");
  EXPECT_NE(e.expected.find("increase"), std::string::npos);
}

TEST(CarLoader, TorqueTableLengthsMustMatch) {
  const Error e = errorOf(mutated("torque_Nm = [ 250,", "torque_Nm = ["));
  EXPECT_EQ(e.key, "engine.torque_curve.torque_Nm");
}

TEST(CarLoader, UnknownKeyIsATypoNotASilentDefault) {
  const std::string text = mutated("cg_height_m = 0.47", "cg_height_m = 0.47\ncg_hieght_m = 0.3");
  const Error e = errorOf(text);
  EXPECT_EQ(e.key, "chassis.cg_hieght_m");
  EXPECT_EQ(e.line, lineOf(text, "cg_hieght_m"));
}

TEST(CarLoader, AMisspeltKeyIsNamedAtItsOwnLine) {
  const std::string text = mutated("cg_height_m = 0.47", "cg_hieght_m = 0.47");
  const Error e = errorOf(text);
  EXPECT_EQ(e.key, "chassis.cg_height_m");
  EXPECT_EQ(e.line, lineOf(text, "cg_hieght_m"));
  EXPECT_NE(e.got.find("cg_hieght_m"), std::string::npos);
}

TEST(CarLoader, ShiftPointsThatWouldMakeTheAutomaticHunt) {
  const Error e = errorOf(mutated("downshift_rpm_per_ratio = 1000", "downshift_rpm_per_ratio = 2000"));
  EXPECT_EQ(e.key, "gearbox.downshift_rpm_per_ratio");
}

TEST(CarLoader, RestLengthOutsideItsBounds) {
  const Error e = errorOf(mutated("rest_length_m = 0.15", "rest_length_m = 0.5"));
  EXPECT_EQ(e.key, "classic.suspension.rest_length_m");
  EXPECT_EQ(e.expected, "a number in [0.08, 0.3] (m)");
}

TEST(CarLoader, SlideFrictionAboveGripIsRejected) {
  EXPECT_EQ(errorOf(mutated("slide_mu = 0.9\n", "slide_mu = 1.2\n")).key,
            "classic.friction.front.slide_mu");
  EXPECT_EQ(errorOf(mutated("slide_mu = 0.90\n", "slide_mu = 1.20\n")).key, "tires.front.slide_mu");
}

TEST(CarLoader, SimSpringTooSoftToHoldTheCar) {
  const Error e = errorOf(mutated("spring_N_per_m = 39000", "spring_N_per_m = 9000"));
  EXPECT_EQ(e.key, "sim.suspension.front.spring_N_per_m");
  EXPECT_NE(e.expected.find("static sag"), std::string::npos);
}

TEST(CarLoader, SubstepsMustBeAWholeNumber) {
  EXPECT_EQ(errorOf(mutated("substeps = 4", "substeps = 4.5")).key, "sim.substeps");
  EXPECT_EQ(errorOf(mutated("substeps = 4", "substeps = 0")).key, "sim.substeps");
}

TEST(CarLoader, AssistsAreBooleans) {
  const Error e = errorOf(mutated("abs = true", "abs = 1"));
  EXPECT_EQ(e.key, "sim.assists.abs");
  EXPECT_EQ(e.expected, "true or false");
}

TEST(CarLoader, SpringsTooSoftToHoldTheCar) {
  const Error e = errorOf(mutated("stiffness_per_kg = 28.0", "stiffness_per_kg = 2.0"));
  EXPECT_EQ(e.key, "classic.suspension.front");
  EXPECT_NE(e.expected.find("static sag"), std::string::npos);
}

TEST(CarLoader, UnknownLayout) {
  const Error e = errorOf(mutated("layout = \"awd\"", "layout = \"4wd\""));
  EXPECT_EQ(e.key, "drivetrain.layout");
  EXPECT_NE(e.expected.find("\"awd\""), std::string::npos);
}

TEST(CarLoader, MissingTable) {
  std::string text = shippedText();
  text = text.substr(0, text.find("[aero]"));
  EXPECT_EQ(errorOf(text).key, "aero");
}

}  // namespace redline

namespace redline {

TEST(CarLoader, TextOutsideAsciiIsRefusedOutsideStringsAndCommentsOnly) {
  // toml++ 3.3.0 reached __builtin_unreachable on `peak_μ = 1.0`; TOML 1.0's bare keys are ASCII.
  const std::string car = mutated("mass_kg = 1564.89", "mass_kg = 1564.89\npeak_\xCE\xBC = 1.0");
  const Error e = errorOf(car);
  EXPECT_EQ(e.line, lineOf(car, "peak_\xCE\xBC"));
  EXPECT_NE(e.expected.find("outside ASCII"), std::string::npos) << e.message();
  // In a string (the car's name), a comment or a multi-line string it is fine.
  EXPECT_TRUE(parseCarToml(mutated("mass_kg = 1564.89", "mass_kg = 1564.89 # Zo\xC3\xAB's"), "ok.toml").ok());
  const std::string named = mutated("name = \"Audi R8 4.2 FSI quattro (2008)\"", "name = \"Audi R8 \\\"Zo\xC3\xAB\\\" '\"");
  const Result<CarSettings> r = parseCarToml(named, "ok.toml");
  EXPECT_TRUE(r.ok()) << r.error().message();
}

}  // namespace redline

namespace redline {
namespace {

// The shipped file without its [chassis.outline] table: every line from the header to the next
// table's header dropped.
std::string withoutOutline() {
  std::string text = shippedText();
  const auto from = text.find("[chassis.outline]");
  const auto to = text.find("\n[", from + 1);
  EXPECT_NE(from, std::string::npos);
  if (from != std::string::npos && to != std::string::npos) text.erase(from, to + 1 - from);
  return text;
}

TEST(CarLoader, TheShippedR8HasItsOwnOutline) {
  const Result<CarSettings> r = parseCarToml(shippedText(), kPath);
  ASSERT_TRUE(r.ok()) << r.error().message();
  const BodyOutline& o = r.value().chassis.outline;
  ASSERT_EQ(o.body.size(), 11u);
  ASSERT_EQ(o.cabin.size(), 5u);
  EXPECT_DOUBLE_EQ(o.front_axle_from_nose_m, 0.997);
  EXPECT_DOUBLE_EQ(o.body.back().from_nose_m, 4.431);
  EXPECT_DOUBLE_EQ(o.cabin[1].roof_m, 1.24);
}

TEST(CarLoader, ACarWithoutAnOutlineGetsTheR8sStretchedToItsSize) {
  std::string text = withoutOutline();
  const auto at = text.find("body_length_m = 4.431");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 21, "body_length_m = 4.8");
  const Result<CarSettings> r = parseCarToml(text, "no_outline.toml");
  ASSERT_TRUE(r.ok()) << r.error().message();
  const BodyOutline& o = r.value().chassis.outline;
  EXPECT_NEAR(o.body.back().from_nose_m, 4.8, 1e-9);
  EXPECT_NEAR(o.front_axle_from_nose_m, 0.997 * 4.8 / kOutlineLengthM, 1e-9);
  EXPECT_NEAR(o.cabin[1].roof_m, 1.24, 1e-9);  // Same height: 1.252 m.
}

TEST(CarLoader, OutlineArraysMustHaveOneValuePerStation) {
  const Error e = errorOf(mutated("top_m        = [0.49,  0.59,", "top_m        = [0.59,"));
  EXPECT_EQ(e.key, "chassis.outline.bottom_m");
}

TEST(CarLoader, OutlineMustSpanTheBodyFromNoseToTail) {
  const Error e = errorOf(mutated("from_nose_m  = [0.000,", "from_nose_m  = [0.050,"));
  EXPECT_EQ(e.key, "chassis.outline.from_nose_m");
}

TEST(CarLoader, OutlineWiderThanTheBodyIsRefused) {
  const Error e = errorOf(mutated("half_width_m = [0.48,", "half_width_m = [1.48,"));
  EXPECT_EQ(e.key, "chassis.outline.half_width_m[0]");
}

TEST(CarLoader, ARoofWiderThanItsCabinIsRefused) {
  const Error e = errorOf(mutated("cabin_roof_half_width_m = [0.38,", "cabin_roof_half_width_m = [0.78,"));
  EXPECT_EQ(e.key, "chassis.outline.cabin_roof_half_width_m");
}

}  // namespace
}  // namespace redline
