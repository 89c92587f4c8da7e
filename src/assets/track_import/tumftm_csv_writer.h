#pragma once
// Writes a centreline in the TUMFTM racetrack database's CSV format (github.com/TUMFTM/
// racetrack-database): a '#' header, then one point per line in driving order, the lap closing
// from the last point back to the first (which is not repeated). TUMFTM's four columns, then the
// two extension columns Redline's reader takes (issue 18):
//   # x_m,y_m,w_tr_right_m,w_tr_left_m,z_m,banking_deg
// w_tr_right_m / w_tr_left_m: distance from the centreline to the road's right / left edge,
// looking along the direction of travel; banking_deg: cross slope, left edge up.

#include <string>
#include <vector>

#include "assets/tumftm_csv.h"

namespace redline {

inline constexpr const char* kTumftmExtendedHeader = "# x_m,y_m,w_tr_right_m,w_tr_left_m,z_m,banking_deg";

/// The file's text: the header and one line per row, millimetres and thousandths of a degree.
[[nodiscard]] std::string tumftmCsvText(const std::vector<TumftmCsvRow>& rows);

}  // namespace redline
