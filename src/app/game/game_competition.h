#pragma once
// The competition side of the game window (issue 7): the driver's name (asked once, then kept in
// settings.toml), the lap records and the ghost (game_records.h), the live lap delta on the HUD,
// the telemetry panel (T), the results screen when the player quits, and the session saved as
// a replay (--record, or the results screen's button). game_window.cpp holds one and calls it
// from a few hook lines; everything it draws is ImGui over the frame.

#include <SDL.h>

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/cli/common_options.h"
#include "app/net/board_submitter.h"
#include "app/records/game_records.h"
#include "app/game/session_replay.h"
#include "render/render_settings.h"
#include "sim/track/track.h"
#include "ui/hud.h"
#include "ui/name_prompt.h"
#include "ui/telemetry_window.h"

namespace redline {

struct CompetitionOptions {
  std::string name;    ///< --name; empty: settings.toml's, else the prompt.
  std::string db;      ///< --db; empty: $XDG_DATA_HOME/redline/records.db.
  std::string record;  ///< --record: save the session as a replay here on quitting.
  bool ask_name = true;  ///< Ask for a name where none is known (not under --autopilot).
  std::string server;  ///< --server HOST:PORT: each lap also goes to this leaderboard server.
  /// `name` is kept in settings.toml as the driver's (not split screen's other players' names).
  bool remember_name = true;
};

class GameCompetition {
 public:
  /// A bad --name, --db or --record is the Error (exit 2); a bad ghost file is a warning.
  static Result<GameCompetition> open(const CompetitionOptions& options, const CommonOptions& common,
                                      const Track& track);

  /// A new session (the start, a restart, another from the menu): its laps and results anew.
  void startSession(const GameSession& session, bool modified) {
    records_.startSession(session, modified);
    showing_results_ = results_shown_ = race_results_ = false;
  }
  void afterTick(const GameSession& session, const std::optional<LapRecord>& lap) {
    records_.afterTick(session, lap);
    if (submitter_) submitLap(session, lap);
  }
  [[nodiscard]] const std::string& driver() const { return records_.driver(); }
  /// Keys of its own (T: telemetry); true when the key was one.
  bool handleKey(SDL_Scancode key);
  /// The sim waits while the name is asked for or the results are up (but not a race's: its
  /// other cars race on to the flag behind them).
  [[nodiscard]] bool blocking() const { return asking_name_ || (showing_results_ && !race_results_); }
  [[nodiscard]] bool showingResults() const { return showing_results_; }

  /// Whether the ghost of the best lap is raced (the time trial) or not (practice, a race).
  void showGhost(bool shown) { ghost_shown_ = shown; }
  /// The ghost cars to draw this frame (none or one).
  std::span<const GhostPose> ghosts(const GameSession& session);
  /// After the frame is drawn, with its statistics.
  void countFrame(const FrameStats& stats) { ghost_frames_ += stats.ghosts_drawn > 0 ? 1 : 0; }
  /// The lap deltas (stored best, session best) and why this lap will not count, onto the HUD.
  void fillHud(const GameSession& session, HudData& hud) const {
    hud.delta_s = records_.deltaS(session);
    hud.best_lap_s = records_.sessionBestS();  // BEST as the results screen has it (laps that count).
    hud.session_delta_s = records_.sessionDeltaS(session);
    hud.not_counted = records_.notCounted(session);
    hud.not_counted_age_s = session.timeS() - session.lastResetS();
  }
  /// The name prompt, the telemetry panel and the results screen, inside an ImGui frame; true
  /// when the player has closed the results (the game ends).
  bool drawUi(const GameSession& session);

  /// The player asked to quit: true to quit now, false when the results screen opens first.
  bool requestQuit(const GameSession& session);
  /// A race's results: the classification as it stands (kept up to date while the others race
  /// on to the flag) above the player's laps; the sim runs on behind them.
  void openRaceResults(const GameSession& session);
  /// At the end: --record's replay, and the warnings. Returns the exit code (1 when --record's
  /// replay could not be saved).
  int finish(const GameSession& session);
  /// ,"key":value pairs for play's --json line.
  [[nodiscard]] std::string jsonFields(const GameSession& session) const;

 private:
  GameCompetition(CompetitionOptions options, GameRecords records, SessionSource source, bool ask_name);
  void printWarnings();
  /// play --server: the lap just completed, with the session's replay up to it, to the server.
  void submitLap(const GameSession& session, const std::optional<LapRecord>& lap);
  [[nodiscard]] std::string boardJson() const;
  /// Saves the session as a replay at `path`; the note says how it went.
  bool saveReplay(const GameSession& session, const std::string& path, std::string& note);

  CompetitionOptions options_;
  GameRecords records_;
  SessionSource source_;
  NamePrompt prompt_;
  bool asking_name_ = false;
  bool telemetry_ = false;
  TelemetryZoom telemetry_zoom_;
  bool showing_results_ = false;
  bool results_shown_ = false;
  bool race_results_ = false;
  bool ghost_shown_ = true;
  ResultsData results_;
  std::vector<GhostPose> ghost_poses_;
  long ghost_frames_ = 0;
  bool ghost_loaded_ = false;  // A ghost file was there and usable at the start.
  std::shared_ptr<BoardSubmitter> submitter_;  // play --server (shared: the competition is moved)
  bool claims_stock_ = false;                  // the car file is the shipped one
  bool told_not_replayable_ = false;
};

}  // namespace redline
