#pragma once
// The centerline of an imported track, as `redline track build` writes it:
//   index,x_m,y_m,z_m,distance_m,half_width_m   (a header, then one point per line, in order)

#include <filesystem>
#include <vector>

#include "core/error.h"
#include "core/vec3.h"

namespace redline {

/// The points; with `half_widths_m`, also each line's half_width_m (the sixth column) where every
/// line has one, else it is left empty (a centerline written without widths).
Result<std::vector<Vec3>> readCenterlineCsv(const std::filesystem::path& file, const Error& where,
                                            std::vector<double>* half_widths_m = nullptr);

}  // namespace redline
