#include "app/game/game_competition.h"

#include <imgui.h>

#include <iostream>
#include <system_error>

#include "app/cli/car_selection.h"
#include "app/records/lap_recorder.h"
#include "app/game/race_view.h"
#include "app/records/records_path.h"
#include "app/settings/settings_file.h"
#include "assets/io/regular_file.h"
#include "assets/records/content_hash.h"
#include "assets/records/driver_name.h"
#include "assets/records/replay_file.h"
#include "ui/telemetry_panel.h"

namespace redline {

namespace {

constexpr int kTopList = 10;  // Entries of the results screen's top list.

// An output path whose folder is missing would only fail when the session ends; say so first.
std::optional<Error> unwritableOutputPath(const std::string& file, const std::string& key) {
  const std::filesystem::path path(file);
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    return Error{file, 0, key, "a file path in an existing directory", "no directory " + dir.string()};
  }
  if (std::filesystem::is_directory(path, ec)) return Error{file, 0, key, "a file path", "a directory"};
  return std::nullopt;
}

void rememberName(const std::string& name) {
  const std::filesystem::path path = defaultSettingsPath();
  if (path.empty()) return;
  LoadedSettings loaded = loadSettings(path);
  if (loaded.settings.driver_name == name) return;
  loaded.settings.driver_name = name;
  if (const Result<bool> saved = saveSettings(path, loaded.settings); !saved) {
    std::cerr << "redline: the driver name is not remembered: " << saved.error().message() << '\n';
  }
}

}  // namespace

Result<GameCompetition> GameCompetition::open(const CompetitionOptions& options, const CommonOptions& common,
                                              const Track& track) {
  std::string driver;
  if (!options.name.empty()) {
    const Result<std::string> name = validDriverName(options.name);
    if (!name) return name.error();
    driver = name.value();
  } else if (const std::filesystem::path path = defaultSettingsPath(); !path.empty()) {
    // Only the name is wanted here; the game's devices (GameIo) read the same file and report its
    // warnings, once.
    driver = loadSettings(path).settings.driver_name;
  }
  // Under the autopilot nobody can answer the prompt: its laps go under its own name.
  if (driver.empty() && !options.ask_name) driver = "Autopilot";
  if (!options.record.empty()) {
    if (std::optional<Error> e = unwritableOutputPath(options.record, "--record")) return *e;
  }
  std::optional<ServerAddress> server;
  if (!options.server.empty()) {
    const Result<ServerAddress> address = parseServerAddress(options.server, "--server");
    if (!address) return address.error();
    server = address.value();
  }
  const Result<std::filesystem::path> db = recordsDatabasePath(options.db, true);
  if (!db) return db.error();
  const Result<SelectedCar> car = loadSelectedCarWithSource(common);
  if (!car) return car.error();
  const Result<VehicleModel> model = selectedModel(common);
  if (!model) return model.error();
  const Result<std::string> spec = readWholeFile(selectedTrackPath(common.track), "a track spec");
  if (!spec) return spec.error();

  GameRecordsSetup setup;
  setup.run = RunIdentity{driver, car.value().id, modelName(model.value()), car.value().setup_hash,
                          car.value().modified, track.name};
  setup.track_hash = contentHash(spec.value());
  setup.lap_length_m = track.centerline.length();
  setup.db = db.value();
  setup.ghost_dir = defaultGhostDir();
  Result<GameRecords> records = GameRecords::open(setup);
  if (!records) return records.error();
  SessionSource source{common.track, setup.track_hash, common.car, car.value().toml, setup.run.model, common.seed};
  if (!options.name.empty() && options.remember_name) rememberName(driver);
  GameCompetition c(options, std::move(records.value()), std::move(source), driver.empty());
  c.ghost_loaded_ = c.records_.best().has_value();
  c.claims_stock_ = !car.value().modified;
  if (server) c.submitter_ = std::make_shared<BoardSubmitter>(*server);
  c.printWarnings();
  return c;
}

GameCompetition::GameCompetition(CompetitionOptions options, GameRecords records, SessionSource source,
                                 bool ask_name)
    : options_(std::move(options)), records_(std::move(records)), source_(std::move(source)), asking_name_(ask_name) {}

void GameCompetition::printWarnings() {
  for (const std::string& w : records_.takeNewWarnings()) std::cerr << "redline: " << w << '\n';
}

bool GameCompetition::handleKey(SDL_Scancode key) {
  if (blocking()) return false;
  if (key == SDL_SCANCODE_T) {
    telemetry_ = !telemetry_;
    return true;
  }
  // The panel's zoom: - wider (out to the whole lap), + (=) narrower.
  if (telemetry_ && (key == SDL_SCANCODE_MINUS || key == SDL_SCANCODE_KP_MINUS)) {
    telemetry_zoom_.out();
    return true;
  }
  if (telemetry_ && (key == SDL_SCANCODE_EQUALS || key == SDL_SCANCODE_KP_PLUS)) {
    telemetry_zoom_.in();
    return true;
  }
  return false;
}

std::span<const GhostPose> GameCompetition::ghosts(const GameSession& session) {
  ghost_poses_.clear();
  if (!ghost_shown_) return ghost_poses_;
  if (const std::optional<GhostPose> pose = records_.ghostPose(session)) ghost_poses_.push_back(*pose);
  return ghost_poses_;
}

bool GameCompetition::drawUi(const GameSession& session) {
  printWarnings();
  if (asking_name_) {
    if (const std::optional<std::string> name = prompt_.draw()) {
      records_.setDriver(*name);
      rememberName(*name);
      asking_name_ = false;
    }
    return false;
  }
  if (telemetry_ && !showing_results_) {
    drawTelemetryPanel(records_.currentLap(), records_.bestLap(), session.lapLengthM(), telemetry_zoom_);
  }
  if (!showing_results_) return false;
  if (race_results_) results_.race = raceResults(session);
  switch (drawResultsScreen(results_, session.replayable() && !session.inputs().empty())) {
    case ResultsAction::Close: showing_results_ = false; return true;
    case ResultsAction::SaveReplay: {
      const std::filesystem::path records = defaultRecordsPath();
      std::string stamp = utcNowIso8601();
      for (char& ch : stamp) ch = ch == ':' ? '-' : ch;
      std::string note;
      if (records.empty()) {
        note = "replay not saved: neither $XDG_DATA_HOME nor $HOME is set";
      } else {
        const std::filesystem::path dir = records.parent_path() / "replays";
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        saveReplay(session, (dir / ("session-" + stamp + ".rlr")).string(), note);
      }
      results_.notes.push_back(note);
      std::cerr << "redline: " << note << '\n';
      return false;
    }
    case ResultsAction::None: return false;
  }
  return false;
}

bool GameCompetition::requestQuit(const GameSession& session) {
  if (results_shown_) return true;
  results_ = records_.results(kTopList);
  // Quit before the flag: the race as it stood (the window has retired the player's car).
  if (session.race() != nullptr) results_.race = raceResults(session);
  results_shown_ = showing_results_ = true;
  return false;
}

void GameCompetition::openRaceResults(const GameSession& session) {
  if (showing_results_) return;
  results_ = records_.results(kTopList);
  results_.race = raceResults(session);
  results_shown_ = showing_results_ = race_results_ = true;
}

bool GameCompetition::saveReplay(const GameSession& session, const std::string& path, std::string& note) {
  if (!session.replayable()) {
    note = "replay not saved to " + path +
           ": the car was tuned or reset by hand during the session, and a replay carries only the inputs";
    return false;
  }
  if (const Result<bool> w = writeReplayFile(path, sessionReplay(session, source_)); !w) {
    note = "replay not saved: " + w.error().message();
    return false;
  }
  note = "replay saved to " + path + " (redline play --replay " + path + ")";
  return true;
}

void GameCompetition::submitLap(const GameSession& session, const std::optional<LapRecord>& lap) {
  for (const std::string& line : submitter_->takeNotes()) std::cerr << "redline: " << line << '\n';
  if (!lap) return;
  if (!session.replayable()) {
    // The server re-simulates a lap from its replay, and this session has none (opponents, a
    // tune or a reset by hand: game_session.h).
    if (!told_not_replayable_) {
      std::cerr << "redline: laps of this session are not sent to the leaderboard server: it cannot be "
                   "replayed (opponents, a tuned car or a reset by hand)\n";
    }
    told_not_replayable_ = true;
    return;
  }
  if (records_.driver().empty()) return;  // Nobody has said who is driving yet.
  submitter_->submit(records_.driver(), sessionReplay(session, source_), lap->lap, lap->time_s, claims_stock_);
}

int GameCompetition::finish(const GameSession& session) {
  if (submitter_) {
    // The last lap's answer before the game ends (the submitter waits a minute at most).
    submitter_->drain(60);
    for (const std::string& line : submitter_->takeNotes()) std::cerr << "redline: " << line << '\n';
  }
  printWarnings();
  if (options_.record.empty()) return kExitOk;
  std::string note;
  const bool saved = saveReplay(session, options_.record, note);
  std::cerr << "redline: " << note << '\n';
  return saved ? kExitOk : kExitRuntime;
}

std::string GameCompetition::jsonFields(const GameSession& session) const {
  int stored = 0;
  for (const SessionLap& l : records_.sessionLaps()) stored += l.stored ? 1 : 0;
  return ",\"ghost_loaded\":" + std::string(ghost_loaded_ ? "true" : "false") +
         ",\"ghost_frames\":" + std::to_string(ghost_frames_) +
         ",\"laps\":" + std::to_string(records_.sessionLaps().size()) + ",\"laps_stored\":" + std::to_string(stored) +
         ",\"ghosts_written\":" + std::to_string(records_.ghostsWritten()) +
         ",\"sim_time_s\":" + std::to_string(session.timeS()) +
         ",\"waiting_for_name\":" + (asking_name_ ? "true" : "false") + boardJson();
}

std::string GameCompetition::boardJson() const {
  if (!submitter_) return "";
  const BoardSubmitterCounts n = submitter_->counts();
  return ",\"board\":{\"submitted\":" + std::to_string(n.submitted) + ",\"accepted\":" + std::to_string(n.accepted) +
         ",\"refused\":" + std::to_string(n.refused) + ",\"failed\":" + std::to_string(n.failed) + "}";
}

}  // namespace redline
