// The SDL audio output on SDL's dummy driver (no sound card, no window): it opens, SDL pulls
// buffers from the synth on its own thread, and it closes cleanly. Skipped, saying why, where
// SDL cannot start its audio subsystem at all.

#include "audio/sdl_audio_output.h"

#include <cstdlib>

#include <gtest/gtest.h>

namespace redline {
namespace {

TEST(SdlAudioOutput, PlaysTheSynthOnTheDummyDriver) {
  ::setenv("SDL_AUDIODRIVER", "dummy", 1);
  if (SDL_Init(SDL_INIT_AUDIO) != 0) GTEST_SKIP() << "SDL audio could not start: " << SDL_GetError();
  {
    SdlAudioOutput out;
    ASSERT_TRUE(out.open()) << out.error();
    EXPECT_GT(out.sampleRateHz(), 0);
    out.setInputs({3000, 0.5, 0.1, 30});
    // The dummy driver calls back at the real-time rate: wait (bounded) for a few buffers.
    for (int i = 0; i < 500 && out.callbacks() < 3; ++i) SDL_Delay(10);
    EXPECT_GE(out.callbacks(), 3);
  }
  SDL_Quit();
}

}  // namespace
}  // namespace redline
