// The main menu driven by a pad, end to end: SDL 2.26's virtual joystick attached as a game
// controller, read by Dear ImGui's SDL backend (imgui_impl_sdl: the first controller's d-pad and
// A become ImGui's gamepad navigation), and the menu as the game window draws it. The window is
// SDL's (the dummy or offscreen driver, no GL: the backend needs only its size); nothing is
// rendered. Skipped, saying why, where SDL cannot start its video or controller subsystems.
#include "app/game/main_menu.h"

#include <SDL.h>
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_impl_sdl.h>

#include <cstdlib>

#include "app/virtual_pad.h"

namespace redline {
namespace {

class MainMenuPadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("SDL_VIDEODRIVER", "dummy", 0);  // Where the suite's own (offscreen) is not set.
    // SDL drops a pad's input while none of the process's windows has the keyboard focus, as a
    // hidden test window never has; the game's window has it while a player uses the menu.
    SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
    if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER) != 0) {
      GTEST_SKIP() << "no SDL video or controllers: " << SDL_GetError();
    }
    index_ = test::attachVirtualPad();
    ASSERT_GE(index_, 0) << SDL_GetError();
    ASSERT_TRUE(SDL_IsGameController(index_)) << "SDL did not map its virtual game controller";
    controller_ = SDL_GameControllerOpen(index_);
    ASSERT_NE(controller_, nullptr) << SDL_GetError();
    window_ = SDL_CreateWindow("menu", 0, 0, 1280, 720, SDL_WINDOW_HIDDEN);
    ASSERT_NE(window_, nullptr) << SDL_GetError();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    // As the game window sets them (game_window.cpp).
    io.ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard | ImGuiConfigFlags_NavEnableGamepad;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // Builds the font atlas a frame needs.
    ASSERT_TRUE(ImGui_ImplSDL2_InitForOpenGL(window_, nullptr));
    backend_ = true;
  }
  void TearDown() override {
    if (backend_) ImGui_ImplSDL2_Shutdown();
    if (ImGui::GetCurrentContext() != nullptr) ImGui::DestroyContext();
    if (window_ != nullptr) SDL_DestroyWindow(window_);
    if (controller_ != nullptr) SDL_GameControllerClose(controller_);
    if (index_ >= 0) SDL_JoystickDetachVirtual(index_);
    SDL_Quit();
  }

  /// One frame of the menu as the game loop runs it: events, the backend's frame (which reads
  /// the pad), the menu.
  MainMenuAction frame(MainMenu& menu) {
    SDL_GameControllerUpdate();
    SDL_Event e;
    while (SDL_PollEvent(&e)) ImGui_ImplSDL2_ProcessEvent(&e);
    ImGui_ImplSDL2_NewFrame();
    ImGui::NewFrame();
    const MainMenuAction a = menu.draw();
    ImGui::Render();
    return a;
  }
  /// `button` pressed for a frame and let go for a few: one press, as a thumb gives it.
  MainMenuAction press(MainMenu& menu, SDL_GameControllerButton button) {
    SDL_Joystick* j = SDL_GameControllerGetJoystick(controller_);
    SDL_JoystickSetVirtualButton(j, button, SDL_PRESSED);
    MainMenuAction a = frame(menu);
    SDL_JoystickSetVirtualButton(j, button, SDL_RELEASED);
    for (int k = 0; k < 3 && a == MainMenuAction::None; ++k) a = frame(menu);
    return a;
  }
  static MainMenu menu() { return MainMenu({"greeble_city", "hill_circuit"}, {"audi_r8"}, 0, 0, RaceSetup{}); }

  int index_ = -1;
  SDL_GameController* controller_ = nullptr;
  SDL_Window* window_ = nullptr;
  bool backend_ = false;
};

// The menu opens with its first button picked: A starts a race.
TEST_F(MainMenuPadTest, APressedOnTheOpenMenuStartsARace) {
  MainMenu m = menu();
  for (int k = 0; k < 3; ++k) ASSERT_EQ(frame(m), MainMenuAction::None) << "nothing pressed, nothing chosen";
  EXPECT_EQ(press(m, SDL_CONTROLLER_BUTTON_A), MainMenuAction::Start);
  EXPECT_EQ(m.setup().mode, GameMode::Race);
}

// The d-pad moves down the buttons: twice down and A is Practice.
TEST_F(MainMenuPadTest, TheDpadMovesDownTheButtonsAndAPicksOne) {
  MainMenu m = menu();
  for (int k = 0; k < 3; ++k) frame(m);
  EXPECT_EQ(press(m, SDL_CONTROLLER_BUTTON_DPAD_DOWN), MainMenuAction::None);
  EXPECT_EQ(press(m, SDL_CONTROLLER_BUTTON_DPAD_DOWN), MainMenuAction::None);
  EXPECT_EQ(press(m, SDL_CONTROLLER_BUTTON_A), MainMenuAction::Start);
  EXPECT_EQ(m.setup().mode, GameMode::Practice);
}

// Down stays in the buttons' column all the way: four downs from Race are Settings. (With the
// options' rows shorter than the buttons', the third went to an option level with Practice's
// lower edge: Dear ImGui 1.86's nearest-item scoring; main_menu.cpp's kRowH.)
TEST_F(MainMenuPadTest, DownStaysInTheButtonsColumn) {
  MainMenu m = menu();
  for (int k = 0; k < 3; ++k) frame(m);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(press(m, SDL_CONTROLLER_BUTTON_DPAD_DOWN), MainMenuAction::None) << k;
  EXPECT_EQ(press(m, SDL_CONTROLLER_BUTTON_A), MainMenuAction::Settings);
}

// Right crosses to the options and left comes back to the button it left: right, left, down, A
// from Race is the time trial.
TEST_F(MainMenuPadTest, RightCrossesToTheOptionsAndLeftComesBack) {
  MainMenu m = menu();
  for (int k = 0; k < 3; ++k) frame(m);
  EXPECT_EQ(press(m, SDL_CONTROLLER_BUTTON_DPAD_RIGHT), MainMenuAction::None);
  EXPECT_EQ(press(m, SDL_CONTROLLER_BUTTON_DPAD_LEFT), MainMenuAction::None);
  EXPECT_EQ(press(m, SDL_CONTROLLER_BUTTON_DPAD_DOWN), MainMenuAction::None);
  EXPECT_EQ(press(m, SDL_CONTROLLER_BUTTON_A), MainMenuAction::Start);
  EXPECT_EQ(m.setup().mode, GameMode::Trial);
}

}  // namespace
}  // namespace redline
