#pragma once
// The play window's state and the pieces of its frame, shared by play_window.cpp (the
// loop, input, pacing, script, drawing) and play_panels.cpp (the Dear ImGui panels).

#include "core/input_script.hpp"
#include "core/live_session.hpp"
#include "core/scene_picking.hpp"
#include "window/gl_surface.hpp"
#include "window/live_recorder.hpp"
#include "window/play_window.hpp"

#include <formsim/render/scene_drawer.hpp>
#include <formsim/render/scene_history.hpp>

#include <chrono>
#include <deque>
#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;
struct ImFont;

namespace formsim::play {

/// The window's GL function resolver (glfwGetProcAddress), as a render::GlProcLoader.
void* windowGlProc(const char* name);

/// Lines of the log kept for the panel.
inline constexpr std::size_t kLogLines = 400;

/// The speeds the +/- keys step through.
inline constexpr double kSpeeds[] = {0.1, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0};

/// One shortcut, for the keyboard handler and the help panel alike.
struct Shortcut {
  const char* keys;  ///< as shown
  const char* what;
};
const std::vector<Shortcut>& shortcuts();

class PlayApp {
 public:
  PlayApp(const scenarios::ScenarioDef& scenario, const PlayOptions& options);
  ~PlayApp();
  int run();

  // Commands: the keyboard, the buttons and the script all come here.
  void pressKey(const std::string& name);
  void togglePause();
  void stepOnce();
  void setSpeed(double speed);
  void changeSpeed(int direction);
  void restart();
  void setFollow(bool follow);
  void resetView();
  void apply(const LiveAction& action);
  void actOnSelection(ActionKind kind);
  void toggleSelectedLink();
  void selectRobot(int index);
  void selectLink(const LinkRef& link);
  void clearSelection();
  void selectNextRobot();
  void clickAtWorld(const engine::Vec2& point);
  void saveScenario(const std::string& file);
  void toggleRecording();
  void requestScreenshot(const std::string& file);
  void quit() { quit_ = true; }
  void status(const std::string& text, bool warning = false);

 private:
  friend class PlayPanels;

  /// The pointer in window coordinates (ImGui's, y down), and its buttons: left,
  /// right, middle.
  struct Pointer {
    float x = -1.0f, y = -1.0f;
    float dx = 0.0f, dy = 0.0f;
    bool down[3] = {false, false, false};
    bool clicked[3] = {false, false, false};
    float wheel = 0.0f;
    bool ctrl = false;
    bool overUi = false;  // over a panel: the team view does not get it
  };
  Pointer pointer();
  void scriptPointerEvent(const ScriptEvent& event);

  bool init(std::string& error);
  void shutdown();
  void frame(double wallDt);
  void layout();
  void handleKeyboard();
  void handleMouse();
  void runScript(bool sampleBoundary);
  void runEvent(const ScriptEvent& event);
  bool eventDue(const ScriptEvent& event) const;
  void simulate(double wallDt);
  bool advanceOne();
  void afterSample();
  void dragReferenceTo(const engine::Vec2& point);
  void drawScene();
  void drawSelection();
  void takeScreenshot();
  void printStats() const;
  void finishRecording();
  double pickTolerance(double pixels);  // non-const: SceneDrawer::camera() is
  engine::Vec2 sceneToWorld(float x, float y);
  void applyCamera();
  std::string defaultSavePath() const;

  // What runs.
  const scenarios::ScenarioDef& scenario_;
  PlayOptions options_;
  LiveSession session_;
  std::vector<ScriptEvent> script_;
  std::size_t nextEvent_ = 0;
  long lastEventFrame_ = 0;  // the frame the last script event ran in

  // The window and what draws in it.
  GLFWwindow* window_ = nullptr;
  render::SceneDrawer drawer_;
  SceneSurface surface_;
  LiveRecorder recorder_;
  render::SceneHistory history_;
  engine::WorldSnapshot snapshot_;
  render::DrawOptions draw_;
  render::DrawOptions drawnOptions_;  // what the team view was last drawn with
  bool sceneDirty_ = true;
  bool sceneDrawnThisFrame_ = false;
  int drawnWidth_ = 0, drawnHeight_ = 0;  // px, the team view's size when last drawn
  bool copyValid_ = false;                // the off-screen copy holds the current team view
  unsigned recentRedraws_ = 0;            // a bit per frame, the last 8: the view changed
  ImFont* fontRegular_ = nullptr;
  ImFont* fontBold_ = nullptr;
  ImFont* fontSmall_ = nullptr;
  bool imguiReady_ = false;

  // Layout, framebuffer pixels; the team view is the rectangle left of the panel and
  // below the toolbar.
  int fbWidth_ = 0, fbHeight_ = 0;
  float fbScale_ = 1.0f;  // framebuffer px per window coordinate
  float ui_ = 1.0f;       // size of the panels' text
  float toolbarHeight_ = 0.0f, panelWidth_ = 0.0f;
  int sceneWidth_ = 0, sceneHeight_ = 0;
  int sceneTop_ = 0;

  // The camera: following the team, or fixed where the user put it.
  bool follow_ = true;
  render::CameraSettings camera_;
  bool cameraDirty_ = true;
  bool matchView_ = false;  // entering fixed mode: keep the follow camera's view

  // Pacing.
  bool paused_ = false;
  double speed_ = 1.0;
  double accumulator_ = 0.0;  // s of simulated time owed
  int stepsRequested_ = 0;
  double achievedSpeed_ = 0.0;
  bool behind_ = false;
  std::deque<std::pair<double, double>> speedWindow_;  // (wall s, simulated s) per frame

  // Selection and dragging.
  int selectedRobot_ = -1;
  std::optional<LinkRef> selectedLink_;
  int hoveredRobot_ = -1;
  bool draggingReference_ = false;
  engine::Vec2 dragPoint_{0.0, 0.0};
  engine::Vec2 dragOffset_{0.0, 0.0};  // m, from the pointer to the reference it grabbed
  bool dragPending_ = false;           // the drag point moved since the last hold
  double dragTheta_ = 0.0;
  bool panning_ = false;

  // Team error history for the plots (per sample).
  std::vector<float> plotFormation_, plotEstimation_;

  // Panels and messages.
  bool showHelp_ = false;
  std::deque<LogEntry> log_;
  std::string status_;
  bool statusWarning_ = false;
  std::chrono::steady_clock::time_point statusSince_;
  std::optional<Pointer> scriptPointer_;  // set once a script moves the pointer
  bool mouseMoved_ = false;  // no hover until the pointer has moved (Xvfb's sits mid-screen)
  std::string linkFilter_;

  // Frame bookkeeping.
  long frame_ = 0;
  bool quit_ = false;
  std::string screenshotRequest_;
  std::vector<double> frameSeconds_;
  // s spent per frame in each phase: simulation, team view, panels, swap; and whether
  // the team view was redrawn in that frame.
  struct FramePhases {
    double simulate = 0.0, scene = 0.0, panels = 0.0, swap = 0.0;
    double cpu = 0.0;  // s of this process's CPU time (all threads) when the frame began
    bool redrawn = false;
  };
  std::vector<FramePhases> phases_;
  std::chrono::steady_clock::time_point started_;
  int exitCode_ = 0;
};

/// The ImGui panels: toolbar, side panel, help (play_panels.cpp).
void drawPanels(PlayApp& app);
/// The ImGui look, from render's palette, and the fonts (play_theme.cpp). False when no
/// font file is found (ImGui's own font is used then).
bool applyTheme(float scale, ImFont*& regular, ImFont*& bold, ImFont*& small);

}  // namespace formsim::play
