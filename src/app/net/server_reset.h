#pragma once
// How a client tells that the race server put its car back on the road (RaceField::putBack):
// the predicted car, corrected from a snapshot, moved farther than any tick's driving could.

namespace redline {

/// A predicted position this far from the last one: the server put the car back on the road
/// (m), and the AI driving it eases onto its line from there (AiDriver::rejoin). Used by the
/// headless client (race_client.cpp) and the window's autopilot (net_window_thread.cpp).
inline constexpr double kServerResetJumpM = 8;

}  // namespace redline
