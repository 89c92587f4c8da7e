// Fuzzes opening the lap records database (assets/records/lap_store.h) and reading it: the
// input is written as the database file. SQLite reads the file; the store decides whether it
// is its own. A file it refuses must be left exactly as it was (docs/design.md, "Lap records").
#include <cstddef>
#include <cstdint>
#include <string>

#include "assets/records/lap_store.h"
#include "fuzz_support.h"

using namespace redline;

namespace {

template <class T>
void checkRead(const Result<T>& r) {
  if (!r) fuzz::checkOneLine(r.error());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::ScratchFile file("records.db");
  const std::string_view bytes = fuzz::asText(data, size);
  file.write(bytes);
  {
    Result<LapStore> store = LapStore::open(file.path(), LapStore::Mode::ExistingOnly, "--db");
    if (!store) {
      // The promise about the player's file comes first: a message is only a message.
      fuzz::check(file.read() == bytes, "a refused database is left exactly as it was", store.error().message());
      fuzz::checkOneLine(store.error());
    } else {
      checkRead(store.value().allLaps());
      checkRead(store.value().leaderboard({"Greeble City", false}));
      checkRead(store.value().leaderboard({"Greeble City", true}));
      (void)store.value().integrityCheck();
    }
  }
  file.remove({"-wal", "-shm", "-journal"});
  return 0;
}
