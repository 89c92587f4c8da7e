// The main() that turns a libFuzzer harness into an ordinary test (docs/design.md, "Fuzzing"):
// every file under the directories given (the seed corpus, the regressions), and every file
// given, goes through LLVMFuzzerTestOneInput once, in name order. A broken invariant aborts, and the test fails;
// so does finding no input at all, which would be a test that cannot fail.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path arg = argv[i];
    std::error_code ec;
    if (std::filesystem::is_regular_file(arg, ec)) {
      files.push_back(arg);  // One input, as a fuzzer's crash file is reproduced.
      continue;
    }
    if (!std::filesystem::is_directory(arg, ec)) {
      // A target may have no regressions yet; its seed corpus is checked by the count below.
      std::fprintf(stderr, "replay_corpus: %s: no such file or directory, skipped\n", arg.c_str());
      continue;
    }
    for (const auto& entry : std::filesystem::recursive_directory_iterator(arg)) {
      if (entry.is_regular_file() && entry.path().filename().string().front() != '.') files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::fprintf(stderr, "replay_corpus: no inputs found\n");
    return 1;
  }
  for (const std::filesystem::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (!in.good() && !in.eof()) {
      std::fprintf(stderr, "replay_corpus: %s: cannot be read\n", file.c_str());
      return 1;
    }
    std::fprintf(stderr, "replay_corpus: %s (%zu bytes)\n", file.c_str(), bytes.size());
    // libFuzzer hands the harness a buffer of exactly the input's size; so does this, so that
    // ASan sees a read past the end here as it would there.
    std::vector<std::uint8_t> buffer(bytes.begin(), bytes.end());
    LLVMFuzzerTestOneInput(buffer.data(), buffer.size());
  }
  std::fprintf(stderr, "replay_corpus: %zu inputs, no invariant broken\n", files.size());
  return 0;
}
