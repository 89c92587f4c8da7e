#include "app/net/leaderboard_service.h"

#include <algorithm>

#include "core/utf8.h"

namespace redline {
namespace {

// Leaves room for printableOneLine's "..." under the decoder's limit on a reason.
std::string reasonText(const std::string& text) { return printableOneLine(text, board::kMaxReasonBytes - 8); }

}  // namespace

LeaderboardService::LeaderboardService(LapVerifier verifier, std::unique_ptr<RecordsBackend> records,
                                       std::function<double()> clock_s, LeaderboardServiceSettings settings)
    : verifier_(std::move(verifier)), records_(std::move(records)), clock_s_(std::move(clock_s)), settings_(settings) {
  if (settings_.verify_in_background) verifier_thread_ = std::thread([this] { verifierLoop(); });
}

LeaderboardService::~LeaderboardService() {
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    stopping_ = true;
  }
  queue_wake_.notify_all();
  if (verifier_thread_.joinable()) verifier_thread_.join();
}

void LeaderboardService::verifierLoop() {
  std::unique_lock<std::mutex> lock(queue_mutex_);
  for (;;) {
    queue_wake_.wait(lock, [this] { return stopping_ || !pending_.empty(); });
    if (stopping_) return;
    Pending job = std::move(pending_.front());
    pending_.pop_front();
    lock.unlock();
    std::vector<std::uint8_t> bytes = board::encode(verifyAndStore(job.driver, job.lap));
    lock.lock();
    ready_.push_back(Reply{job.client_id, std::move(bytes)});
  }
}

std::vector<LeaderboardService::Reply> LeaderboardService::takeReplies() {
  std::lock_guard<std::mutex> lock(queue_mutex_);
  return std::exchange(ready_, {});
}

LeaderboardCounters LeaderboardService::counters() const {
  std::lock_guard<std::mutex> lock(records_mutex_);
  return counters_;
}

bool LeaderboardService::take(std::optional<net::TokenBucket>& bucket, const RateLimit& limit) {
  if (!bucket) bucket.emplace(limit.per_s, limit.burst);
  return bucket->take(clock_s_());
}

std::optional<std::vector<std::uint8_t>> LeaderboardService::handle(std::uint32_t client_id,
                                                                     std::span<const std::uint8_t> message) {
  Client& client = clients_[client_id];
  if (!take(client.messages, settings_.messages)) {
    std::lock_guard<std::mutex> lock(records_mutex_);
    ++counters_.dropped;
    return std::nullopt;
  }
  Result<board::Message> decoded = board::decode(message);
  if (!decoded) {
    std::lock_guard<std::mutex> lock(records_mutex_);
    ++counters_.malformed;
    return board::encode(board::ErrorReply{board::Status::Malformed, reasonText(decoded.error().message())});
  }
  board::Message& m = decoded.value();
  if (const auto* h = std::get_if<board::Hello>(&m)) return board::encode(hello(client, client_id, *h));
  if (const auto* s = std::get_if<board::SubmitLap>(&m)) {
    const std::optional<board::Message> reply = submit(client_id, client, *s);
    if (!reply) return std::nullopt;  // verified in the background: takeReplies()
    return board::encode(*reply);
  }
  if (const auto* q = std::get_if<board::QueryBoard>(&m)) return board::encode(query(*q));
  std::lock_guard<std::mutex> lock(records_mutex_);
  ++counters_.malformed;
  return board::encode(board::ErrorReply{board::Status::Malformed, "a reply type sent to the server"});
}

board::Message LeaderboardService::hello(Client& c, std::uint32_t id, const board::Hello& m) {
  if (!c.driver.empty()) {
    return board::HelloReply{board::Status::AlreadyIdentified,
                             reasonText("this connection drives as '" + c.driver + "' until it closes")};
  }
  if (const auto held = holders_.find(m.driver); held != holders_.end() && held->second != id) {
    return board::HelloReply{board::Status::NameTaken, reasonText("'" + m.driver + "' is driving on another connection")};
  }
  if (const auto key = keys_.find(m.driver); key != keys_.end() && key->second != m.key) {
    return board::HelloReply{board::Status::NameTaken,
                             reasonText("'" + m.driver + "' was claimed on this server with another key")};
  }
  c.driver = m.driver;
  holders_[m.driver] = id;
  if (!m.key.empty()) keys_.emplace(m.driver, m.key);
  return board::HelloReply{board::Status::Ok, ""};
}

std::optional<board::Message> LeaderboardService::submit(std::uint32_t id, Client& c, const board::SubmitLap& m) {
  board::SubmitReply reply;
  reply.request = m.request;
  if (c.driver.empty()) {
    reply.status = board::Status::NotIdentified;
    reply.reason = "say who is driving (Hello) before submitting a lap";
    return reply;
  }
  if (!take(c.laps, settings_.laps)) {
    std::lock_guard<std::mutex> lock(records_mutex_);
    ++counters_.rate_limited;
    reply.status = board::Status::RateLimited;
    reply.reason = "too many laps at once; send it again later";
    return reply;
  }
  if (settings_.verify_in_background) {
    {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      pending_.push_back(Pending{id, c.driver, m});
    }
    queue_wake_.notify_all();
    return std::nullopt;
  }
  return verifyAndStore(c.driver, m);
}

board::SubmitReply LeaderboardService::verifyAndStore(const std::string& driver, const board::SubmitLap& m) {
  board::SubmitReply reply;
  reply.request = m.request;
  // The verifier is the background thread's alone when there is one, the loop's otherwise; the
  // records and counters are shared, and held only to store and rank, never while re-simulating,
  // so the loop answers queries while a lap is being verified.
  const LapSubmission submission{m.replay, static_cast<int>(m.lap), m.claimed_lap_s, m.claims_stock};
  const Verdict verdict = verifier_.verify(submission, driver);
  std::lock_guard<std::mutex> lock(records_mutex_);
  if (!verdict.accepted()) {
    ++counters_.refused;
    reply.status = board::Status::Refused;
    reply.refusal = static_cast<std::uint8_t>(verdict.refusal);
    reply.reason = reasonText(std::string(refusalName(verdict.refusal)) + ": " + verdict.reason);
    return reply;
  }
  // Committed before the reply exists: a lap acknowledged is a lap on disk.
  const Result<std::int64_t> stored = records_->insert(verdict.lap);
  if (!stored) {
    reply.status = board::Status::ServerError;
    reply.reason = reasonText("the lap was verified but could not be stored: " + stored.error().message());
    return reply;
  }
  ++counters_.accepted;
  reply.status = board::Status::Ok;
  const Result<std::vector<LeaderboardEntry>> board = records_->leaderboard({verdict.lap.track, false});
  if (board) {
    for (const LeaderboardEntry& e : board.value()) {
      if (e.lap.driver == driver) reply.rank = e.rank;
    }
  }
  char text[64];
  std::snprintf(text, sizeof text, "%.3f s", verdict.lap.lap_s);
  reply.reason = reasonText("lap " + std::to_string(m.lap) + " of " + verdict.lap.track + " in " + text + " stored");
  return reply;
}

Result<std::int64_t> LeaderboardService::storeRaced(const StoredLap& lap) {
  std::lock_guard<std::mutex> lock(records_mutex_);
  Result<std::int64_t> stored = records_->insert(lap);
  if (stored) ++counters_.raced;
  return stored;
}

board::Message LeaderboardService::query(const board::QueryBoard& m) {
  board::BoardReply reply;
  reply.request = m.request;
  reply.track = m.track;
  std::lock_guard<std::mutex> lock(records_mutex_);
  const Result<std::vector<LeaderboardEntry>> read = records_->leaderboard({m.track, m.stock_only});
  if (!read) {
    reply.status = board::Status::ServerError;
    reply.reason = reasonText(read.error().message());
    return reply;
  }
  for (const LeaderboardEntry& e : read.value()) {
    if (reply.entries.size() >= m.limit) break;
    board::BoardEntry b;
    b.rank = e.rank;
    b.driver = e.lap.driver;
    b.car = e.lap.car;
    b.model = e.lap.model;
    b.date = e.lap.date;
    b.lap_s = e.lap.lap_s;
    b.modified = e.lap.modified;
    b.setup_hash = e.lap.setup_hash;
    b.sectors_s = e.lap.sectors_s;
    b.sectors_s.resize(std::min<std::size_t>(b.sectors_s.size(), board::kMaxSectors));
    b.wall_hits = e.lap.wall_hits;
    b.lap = std::clamp(e.lap.lap, 1, static_cast<int>(board::kMaxLap));
    reply.entries.push_back(std::move(b));
  }
  return reply;
}

void LeaderboardService::disconnected(std::uint32_t client_id) {
  const auto c = clients_.find(client_id);
  if (c == clients_.end()) return;
  if (const auto held = holders_.find(c->second.driver); held != holders_.end() && held->second == client_id) {
    holders_.erase(held);
  }
  clients_.erase(c);
}

}  // namespace redline
