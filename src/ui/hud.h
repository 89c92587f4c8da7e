#pragma once
// The heads-up display over the scene (report 7.2), drawn with ImGui's foreground draw list so
// that it costs a few hundred vertices and no windows: speed, gear and an rpm dial with its red
// zone bottom right; lap, times, distance and place on the lap top left; frame rate top right;
// WRONG WAY across the middle when it applies; in a race, the position, gaps, start lights and
// a minimap of every car. Needs a current ImGui frame.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ui/minimap.h"

namespace redline {

/// How a sector time compares (the colours of timing screens).
enum class SectorMark {
  Slower,        ///< Yellow: slower than the driver's own best of the session.
  PersonalBest,  ///< Green: the driver's best of the session.
  SessionBest,   ///< Purple: the best of anyone in the session.
};

struct HudSector {
  double time_s = 0;
  SectorMark mark = SectorMark::Slower;
};

/// One car on the minimap: its place in the world (m) and its colour.
struct HudMapCar {
  float x_m = 0, y_m = 0;
  std::array<float, 3> colour{1, 1, 1};
  bool player = false;
};

/// What a race adds to the HUD (none in practice or a time trial).
struct HudRace {
  int position = 1;            ///< 1-based, by distance raced.
  int cars = 1;
  int laps = 1;                ///< The race's length in laps.
  std::optional<double> gap_ahead_s, gap_behind_s;
  std::string ahead_name, behind_name;
  /// Red start lights lit, 0..5; −1 once they are out (and before the sequence).
  int lights_lit = -1;
  bool lights_out_flash = false;  ///< The lights have just gone out ("GO").
  bool blue_flag = false;         ///< A car about to lap the player is close behind.
  bool chequered = false;         ///< The leader has taken the flag.
  bool finished = false;          ///< The player has.
};

struct HudData {
  double distance_m = 0;        ///< Odometer since the start (m).
  double lap_distance_m = 0;    ///< Position along the lap (m).
  double lap_length_m = 0;
  int lap = 1;                  ///< The lap being driven, 1-based.
  double speed_kmh = 0;
  bool mph = false;             ///< Show the speed in mph (settings: units = "mph").
  std::optional<double> best_lap_s;
  /// Now against the best lap at the same distance (s; negative: ahead); empty without one.
  std::optional<double> delta_s;
  double lap_time_s = 0;
  double rpm = 0;
  double redline_rpm = 8250;    ///< Where the dial's red zone starts (the limiter).
  int gear = 0;                 ///< −1 R, 0 N, 1..N.
  double fps = 0;
  bool wrong_way = false;
  bool stuck_hint = false;      ///< Stuck with the throttle held: "Backspace: back on the road".

  /// Now against the session's best lap at the same distance (s); empty without one.
  std::optional<double> session_delta_s;
  /// This lap's sectors so far (and the last lap's until the first is done), marked.
  std::vector<HudSector> sectors;
  /// Why this lap will not count ("car reset"); empty while it does. `not_counted_new_s`: how
  /// long ago that happened (s), so the HUD can say it loudly at first.
  std::string not_counted;
  double not_counted_age_s = 0;
  /// A line for the middle of the screen ("JUMP START: +5 s"), empty for none.
  std::string message;
  std::optional<HudRace> race;
  /// The track's minimap; null: none. The caller's (made once per track), not a copy each frame.
  const Minimap* minimap = nullptr;
  std::vector<HudMapCar> map_cars;
  /// The driver's name, shown at the top of the HUD (split screen: whose viewport it is);
  /// empty: none.
  std::string driver_name;
};

/// Where the HUD is laid out: a rectangle of the window in ImGui's pixels, x right and y down
/// from the window's top-left corner (split screen: one player's viewport).
struct HudViewport {
  float x = 0, y = 0, w = 0, h = 0;
};

/// The speed as the HUD shows it: in the player's units, with their label.
struct HudSpeed {
  double value = 0;
  const char* unit = "km/h";
};
HudSpeed hudSpeed(const HudData& hud);

/// A distance as the HUD shows it: km or miles by the player's units, m or ft below a kilometre
/// or a mile ("1.24 mi", "820 ft", "3.10 km", "640 m").
std::string hudDistance(double metres, bool imperial);

void drawHud(const HudData& hud);
/// The HUD laid out within `viewport`, every part placed and sized from its corners.
void drawHud(const HudData& hud, const HudViewport& viewport);
/// The HUD with nothing in the middle of the screen (the start lights, the banners): a menu,
/// the results or the controls overlay is there, and the HUD is drawn over every window.
void clearHudMiddle(HudData& hud);

}  // namespace redline
