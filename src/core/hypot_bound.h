#pragma once
// A cheap first look before std::hypot where only magnitudes above a bound matter (a friction
// circle, a slip limit). glibc's hypot costs tens of nanoseconds, and in the tire's substeps it
// is nearly always well inside its bound; there the sum of squares says so. The margin (1e-9)
// is millions of times the rounding of x² + y² and of bound², so wherever this says "within",
// hypot(x, y) ≤ bound holds exactly and the caller's result is the same bit for bit as
// computing hypot. Overflow, NaN and a zero bound all answer false (ask hypot).

namespace redline {

[[nodiscard]] inline bool withinBound(double x, double y, double bound) {
  constexpr double kMargin = 1.0 - 1e-9;
  return x * x + y * y < bound * bound * kMargin;
}

}  // namespace redline
