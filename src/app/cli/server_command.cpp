#include "app/cli/server_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli/bad_input.h"
#include "app/cli/car_selection.h"
#include "app/cli/race_json.h"
#include "app/cli/race_results_text.h"
#include "app/cli/server_json.h"
#include "app/net/message_codec.h"
#include "app/net/race_server.h"
#include "app/records/lap_recorder.h"

namespace redline {

int runServerCommand(const ServerOptions& server, const CommonOptions& options) {
  if (options.model != "sim") {
    // The clients' AI plans for the sim model's car (app/net/race_client.cpp).
    return badInput(Error{"", 0, "--model", "sim (a LAN race is raced on the sim model)", "'" + options.model + "'"});
  }
  const std::string car_name = options.car;
  if (!net::validCarName(car_name)) {
    return badInput(Error{"", 0, "--car", "a stock car name (data/cars/NAME.toml), which every client has too", "'" + car_name + "'"});
  }
  const Result<SelectedCar> car = loadSelectedCarWithSource(options);
  if (!car) return badInput(car.error());
  const std::string track_name = options.track.empty() ? "default" : options.track;
  const Result<Track> track = loadSelectedTrack(track_name);
  if (!track) return badInput(track.error());

  net::ServerSettings settings;
  settings.port = static_cast<std::uint16_t>(server.port);
  settings.track = track_name;
  settings.car = car_name;
  settings.laps = server.laps;
  settings.opponents = server.opponents;
  settings.start_after_s = server.start_after_s;
  settings.min_clients = server.clients;
  if (server.clients + server.opponents > net::kMaxCars) {
    return badInput(Error{"", 0, "--clients", "clients + opponents <= " + std::to_string(net::kMaxCars),
                          std::to_string(server.clients) + " + " + std::to_string(server.opponents)});
  }
  std::unique_ptr<LeaderboardService> board;
  if (server.board) {
    LeaderboardServerOptions board_options = server.board_options;
    // A lap on the race's own track can be verified too, where it is a spec file of its own.
    if (std::filesystem::is_regular_file(track_name)) board_options.tracks.push_back(track_name);
    std::string describe;
    Result<std::unique_ptr<LeaderboardService>> opened = openLeaderboardService(board_options, &describe);
    if (!opened) return badInput(opened.error());
    board = std::move(opened.value());
    std::cerr << "redline server: the leaderboard's records: " << describe << std::endl;
  }
  for (int race_number = 0; server.races == 0 || race_number < server.races; ++race_number) {
    // Each race its own host: the last race's clients are gone, its lobby and its stats with them.
    settings.seed = options.seed + static_cast<std::uint64_t>(race_number);  // Another hold each race.
    net::RaceServer host(track.value(), car.value().settings, settings);
    if (const Result<bool> opened = host.open(); !opened) return badInput(opened.error());
    if (board) {
      LeaderboardService* service = board.get();
      host.setLeaderboardHook([service](std::uint32_t id, std::span<const std::uint8_t> m) { return service->handle(id, m); });
      host.setLeaderboardEvents(
          [service] {
            std::vector<std::pair<std::uint32_t, std::vector<std::uint8_t>>> out;
            for (LeaderboardService::Reply& r : service->takeReplies()) out.emplace_back(r.client_id, std::move(r.bytes));
            return out;
          },
          [service](std::uint32_t id) { service->disconnected(id); });
      // The race's own laps go on the board too, each as the field counts it (a server killed
      // mid-race keeps every lap stored before): every client's that it drove itself, a person's
      // at a window or a headless client's AI under its name, as `drive --server` submits one.
      // Not the server's own AI opponents': they are the field, not entrants of the board.
      RunIdentity run;
      run.car = car.value().id;
      run.model = "sim";
      run.setup_hash = car.value().setup_hash;
      run.modified = car.value().modified;
      run.track = track.value().name;
      host.setRacedLapHook([service, run](const net::RacedLap& raced) {
        RunIdentity who = run;
        who.driver = raced.driver;
        const Result<std::int64_t> stored = service->storeRaced(storedLap(who, raced.lap, raced.wall_hits));
        if (!stored) {
          std::cerr << "redline server: lap " << raced.lap.lap << " of " << raced.driver
                    << " could not be stored: " << stored.error().message() << std::endl;
        }
      });
    }
    std::cerr << "redline server: " << track.value().name << ", " << server.laps << " laps, race " << race_number + 1
              << ", listening on UDP port " << host.port() << std::endl;
    const RaceClassification race = host.run();
    if (options.json) {
      std::cout << jsonLine(serverJson(host, race, track.value().name, settings)) << std::endl;
    } else {
      std::cout << "server: race " << race_number + 1 << '\n' << raceResultsText(race) << std::flush;
    }
  }
  return kExitOk;
}

}  // namespace redline
