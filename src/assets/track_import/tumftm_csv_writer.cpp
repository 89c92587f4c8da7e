#include "assets/track_import/tumftm_csv_writer.h"

#include <cstdio>

namespace redline {

std::string tumftmCsvText(const std::vector<TumftmCsvRow>& rows) {
  std::string out = kTumftmExtendedHeader;
  out += '\n';
  out.reserve(out.size() + rows.size() * 56);
  char line[160];
  for (const TumftmCsvRow& r : rows) {
    // "%.3f" of -0.0004 is "-0.000": written as 0 so that a file reads as it means.
    auto tidy = [](double v) { return v > -0.0005 && v < 0.0005 ? 0.0 : v; };
    std::snprintf(line, sizeof line, "%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n", tidy(r.x_m), tidy(r.y_m), tidy(r.w_right_m),
                  tidy(r.w_left_m), tidy(r.z_m), tidy(r.banking_deg));
    out += line;
  }
  return out;
}

}  // namespace redline
