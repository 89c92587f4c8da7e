#pragma once
// The body's outline, the shape that meets walls and other cars: its side and plan views as
// stations along the car, and the greenhouse (windscreen, roof, engine cover) set in above the
// belt line. Heights are above the ground in the car's design geometry, all in metres. The
// defaults are the Audi R8's (data/cars/audi_r8.toml says where each comes from); a car file
// without an outline gets them stretched to its own length, width and height (scaledTo).

#include <vector>

namespace redline {

/// One section of the lower body: full width up to the belt (window) line.
struct BodyStation {
  double from_nose_m = 0;  ///< Back from the nose (m).
  double bottom_m = 0;     ///< The underside above the ground (m): the splitter and diffuser rise at the ends.
  double top_m = 0;        ///< The side's top, fenders / belt line / haunches, above the ground (m).
  double half_width_m = 0; ///< Half the body's width there (m).
};

/// One section of the greenhouse: from the belt line up to the roof, narrower than the body.
struct CabinStation {
  double from_nose_m = 0;       ///< Back from the nose (m).
  double roof_m = 0;            ///< The top on the centre line above the ground (m).
  double base_half_width_m = 0; ///< Half its width at the belt line (m).
  double roof_half_width_m = 0; ///< Half the width of its top (m).
};

struct BodyOutline {
  double front_axle_from_nose_m = 0.997;  ///< The front overhang (m).
  std::vector<BodyStation> body{{0.000, 0.27, 0.49, 0.48}, {0.133, 0.19, 0.59, 0.81}, {0.443, 0.13, 0.69, 0.92},
                                {0.997, 0.12, 0.80, 0.952}, {1.595, 0.12, 0.93, 0.933}, {2.216, 0.12, 0.95, 0.919},
                                {3.323, 0.12, 0.995, 0.947}, {3.766, 0.12, 1.00, 0.950}, {4.120, 0.16, 0.99, 0.933},
                                {4.342, 0.305, 0.94, 0.84}, {4.431, 0.46, 0.80, 0.49}};
  std::vector<CabinStation> cabin{{1.298, 0.90, 0.763, 0.38}, {2.149, 1.24, 0.717, 0.37}, {2.747, 1.23, 0.731, 0.38},
                                  {3.633, 1.07, 0.780, 0.40}, {3.988, 1.025, 0.796, 0.41}};

  /// This outline stretched from `from` (length, width, height of the car it was read off) to a
  /// car of `length_m`, `width_m`, `height_m`; the front overhang stretches with the length.
  [[nodiscard]] BodyOutline scaledTo(double from_length_m, double from_width_m, double from_height_m,
                                     double length_m, double width_m, double height_m) const;
  /// The body's top (m above the ground) at `from_nose_m`, linear between stations.
  [[nodiscard]] double topAt(double from_nose_m) const;
};

/// The car the default outline was read off: the R8's length, width and height (m).
inline constexpr double kOutlineLengthM = 4.431, kOutlineWidthM = 1.904, kOutlineHeightM = 1.252;

}  // namespace redline
