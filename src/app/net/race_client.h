#pragma once
// A headless LAN race client (`redline drive --connect`, docs/design.md "LAN races"): it joins a
// `redline server`, says it is ready, and its AI drives its car from the server's snapshots,
// one DriverInput per tick at the fixed 240 Hz, sent in batches (the last 8 every 4 ticks, so a
// lost packet loses no tick). The AI drives its car as predicted here from those inputs
// (own_car_prediction.h), corrected by the snapshots, and sees the other cars carried forward
// to the same instant. It ends with the server's classification.

#include <atomic>
#include <cstdint>
#include <string>

#include "app/net/own_car_prediction.h"
#include "core/error.h"
#include "sim/race/race_control.h"

namespace redline::net {

struct ClientSettings {
  std::string connect;  ///< HOST:PORT
  std::string name = "Bot";
  double connect_timeout_s = 10;
  /// The server gone silent this long mid-race (no snapshot) is a lost race (s).
  double silence_timeout_s = 15;
};

struct ClientOutcome {
  RaceClassification race;  ///< The server's, as it sent it.
  int grid = 0;             ///< This client's car (0-based).
  std::string name;
  std::string track;
  double ping_ms = 0;       ///< The median round trip of its pings (ms).
  std::int64_t snapshots = 0;
  std::int64_t inputs_sent = 0;
  /// Its car's prediction against the server's snapshots (own_car_prediction.h): how often the
  /// two disagreed, by how much, and the times the AI rejoined its line after a jump.
  PredictionStats prediction;
  int rejoins = 0;
  /// Ticks skipped, the client more than 0.25 s behind its clock (its thread starved of CPU).
  std::int64_t skipped_ticks = 0;
  /// Times a snapshot showed its car put back on the road in neutral, and the prediction was too.
  int put_back_in_neutral = 0;
};

class RaceClient {
 public:
  explicit RaceClient(ClientSettings settings) : settings_(std::move(settings)) {}
  /// Joins, races, returns the results; an Error (one line) for a refusal, a server that never
  /// answered or went away. `stop` set: returns at once with an Error (the test's kill).
  Result<ClientOutcome> run(const std::atomic<bool>* stop = nullptr);

 private:
  ClientSettings settings_;
};

}  // namespace redline::net
