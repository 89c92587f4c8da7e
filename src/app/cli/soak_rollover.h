#pragma once
// `redline test soak-rollover --sequences N [--seed S] [--track T]`: random keyboard-style
// steering sequences (taps, holds, reversals) at 60-250 km/h on the shipped tracks, counting
// rollovers. The keys go through the game's own keyboard ramp (input/keyboard_ramp.h, its default
// rates, without speed-sensitive steering: the hardest case), so the car sees what a player's
// keyboard gives it.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "app/cli/common_options.h"
#include "app/cli/result_json.h"
#include "sim/track/track.h"
#include "sim/vehicle/car_settings.h"
#include "sim/vehicle/vehicle_model.h"

namespace redline {

/// One sequence's key presses as the ramp turns them into steer inputs, one a tick at `tick_hz`,
/// from `seed` (the same seed, the same sequence). `events_out`, where given, gets a short
/// description ("tap L 0.12s, hold R 0.80s, ...").
std::vector<float> keyboardSteerSequence(std::uint64_t seed, int tick_hz, double duration_s,
                                         std::string* events_out = nullptr);

/// Runs `sequences` sequences (with `seed`) of `car` on `model` on `built`, the tracks that
/// `tracks` (names or paths, as the JSON lists them) name, in the same order; returns the JSON.
/// `only` >= 0 runs sequence `only` alone (the same start and keys as in the full soak: every
/// sequence's random draws are still made), and `trace`, where given, gets its ticks
/// (steer_sequence_trace.h), a header line first.
Json runSoakRollover(int sequences, std::uint64_t seed, const std::vector<std::string>& tracks,
                     const std::vector<Track>& built, const CarSettings& car, VehicleModel model,
                     int only = -1, std::ostream* trace = nullptr);

/// `only` < 0: every sequence; `trace_path` empty: no trace.
int runSoakRolloverCommand(int sequences, const CommonOptions& options, int only = -1,
                           const std::string& trace_path = {});

}  // namespace redline
