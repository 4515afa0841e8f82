// The play window's input: the keyboard, the pointer (real or scripted), picking, and
// the timed script (core/input_script.hpp).
#include "window/play_app.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>
#include <cstdio>

namespace formsim::play {

void PlayApp::handleKeyboard() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  auto repeat = [](int key) { return ImGui::IsKeyPressed(key, true); };
  if (io.KeyCtrl) {
    if (pressed(GLFW_KEY_S)) pressKey("ctrl+s");
    if (pressed(GLFW_KEY_Q)) pressKey("ctrl+q");
    return;
  }
  if (pressed(GLFW_KEY_SPACE)) pressKey("space");
  if (repeat(GLFW_KEY_S) || repeat(GLFW_KEY_PERIOD)) pressKey("s");
  if (pressed(GLFW_KEY_EQUAL) || pressed(GLFW_KEY_KP_ADD)) pressKey("plus");
  if (pressed(GLFW_KEY_MINUS) || pressed(GLFW_KEY_KP_SUBTRACT)) pressKey("minus");
  if (pressed(GLFW_KEY_R)) pressKey("r");
  if (pressed(GLFW_KEY_F)) pressKey("f");
  if (pressed(GLFW_KEY_0) || pressed(GLFW_KEY_KP_0) || pressed(GLFW_KEY_HOME)) pressKey("0");
  if (pressed(GLFW_KEY_H) || pressed(GLFW_KEY_F1)) pressKey("h");
  if (pressed(GLFW_KEY_TAB)) pressKey("tab");
  if (pressed(GLFW_KEY_ESCAPE)) pressKey("escape");
  if (pressed(GLFW_KEY_K)) pressKey("k");
  if (pressed(GLFW_KEY_U)) pressKey("u");
  if (pressed(GLFW_KEY_L)) pressKey("l");
  if (pressed(GLFW_KEY_I)) pressKey("i");
  if (pressed(GLFW_KEY_O)) pressKey("o");
  if (pressed(GLFW_KEY_D)) pressKey("d");
  if (pressed(GLFW_KEY_G)) pressKey("g");
  if (pressed(GLFW_KEY_V)) pressKey("v");
}

void PlayApp::pressKey(const std::string& name) {
  if (name == "space")
    togglePause();
  else if (name == "s")
    stepOnce();
  else if (name == "plus")
    changeSpeed(+1);
  else if (name == "minus")
    changeSpeed(-1);
  else if (name == "r")
    restart();
  else if (name == "f")
    setFollow(!follow_);
  else if (name == "0")
    resetView();
  else if (name == "h")
    showHelp_ = !showHelp_;
  else if (name == "tab")
    selectNextRobot();
  else if (name == "escape")
    clearSelection();
  else if (name == "k")
    actOnSelection(ActionKind::kKill);
  else if (name == "u")
    actOnSelection(ActionKind::kRestore);
  else if (name == "l")
    actOnSelection(ActionKind::kMakeLeader);
  else if (name == "i")
    actOnSelection(ActionKind::kMakeIntelligent);
  else if (name == "o")
    actOnSelection(ActionKind::kMakeSimple);
  else if (name == "d")
    toggleSelectedLink();
  else if (name == "g")
    apply({ActionKind::kReleaseReference});
  else if (name == "v")
    toggleRecording();
  else if (name == "ctrl+s")
    saveScenario(options_.saveFile.empty() ? defaultSavePath() : options_.saveFile);
  else if (name == "ctrl+q")
    quit();
}

double PlayApp::pickTolerance(double pixels) {
  const double ppm = drawer_.camera().pixelsPerMetre();
  return ppm > 0 ? pixels * fbScale_ / ppm : 0.05;
}

engine::Vec2 PlayApp::sceneToWorld(float x, float y) { return drawer_.camera().toWorld({x, y}); }

// The pointer as the window sees it this frame: from ImGui's input, or, once a script
// has moved it, from the script (the same handling either way).
PlayApp::Pointer PlayApp::pointer() {
  const ImGuiIO& io = ImGui::GetIO();
  Pointer p;
  if (scriptPointer_) {
    p = *scriptPointer_;
    // A click lasts one frame; the position and the buttons held stay.
    scriptPointer_->clicked[0] = scriptPointer_->clicked[1] = scriptPointer_->clicked[2] = false;
    scriptPointer_->dx = scriptPointer_->dy = 0.0f;
    scriptPointer_->wheel = 0.0f;
    p.overUi = false;
    return p;
  }
  p.x = io.MousePos.x;
  p.y = io.MousePos.y;
  p.dx = io.MouseDelta.x;
  p.dy = io.MouseDelta.y;
  for (int b = 0; b < 3; ++b) {
    p.down[b] = ImGui::IsMouseDown(b);
    p.clicked[b] = ImGui::IsMouseClicked(b);
  }
  p.wheel = io.MouseWheel;
  p.ctrl = io.KeyCtrl;
  p.overUi = io.WantCaptureMouse;
  return p;
}

void PlayApp::scriptPointerEvent(const ScriptEvent& e) {
  if (!scriptPointer_) scriptPointer_ = Pointer{};
  Pointer& p = *scriptPointer_;
  if (e.command != ScriptCommand::kMouseUp) {
    const float x = static_cast<float>(e.x), y = static_cast<float>(e.y);
    if (p.x >= 0) {
      p.dx += x - p.x;
      p.dy += y - p.y;
    }
    p.x = x;
    p.y = y;
  }
  switch (e.command) {
    case ScriptCommand::kMouseDown:
      p.down[e.button] = true;
      p.clicked[e.button] = true;
      break;
    case ScriptCommand::kMouseUp:
      p.down[e.button] = false;
      break;
    case ScriptCommand::kWheel:
      p.wheel += static_cast<float>(e.speed);
      break;
    default:
      break;
  }
  mouseMoved_ = true;
}

void PlayApp::handleMouse() {
  const Pointer ptr = pointer();
  const float fx = ptr.x * fbScale_, fy = ptr.y * fbScale_ - static_cast<float>(sceneTop_);
  const bool inScene = ptr.x >= 0 && fx < static_cast<float>(sceneWidth_) && fy >= 0 &&
                       fy < static_cast<float>(sceneHeight_) && !ptr.overUi;
  const bool moved = ptr.dx != 0.0f || ptr.dy != 0.0f;
  const engine::Vec2 world = sceneToWorld(fx, fy);
  hoveredRobot_ = -1;
  if (moved) mouseMoved_ = true;
  if (inScene && mouseMoved_ && !draggingReference_ && !panning_) {
    const Pick hover = pickAt(snapshot_, world, {pickTolerance(3.0), 0.0, false});
    if (hover.kind == Pick::Kind::kRobot) hoveredRobot_ = hover.robot;
  }

  // Dragging the reference: a hold per sample while the pointer moves.
  if (draggingReference_) {
    if (moved) {
      dragPoint_ = world + dragOffset_;
      dragPending_ = true;
      if (paused_) dragReferenceTo(dragPoint_);
    }
    if (!ptr.down[0]) {
      draggingReference_ = false;
      if (dragPending_) dragReferenceTo(dragPoint_);
      char text[96];
      std::snprintf(text, sizeof text,
                    "reference held at (%.2f, %.2f) m; G gives it back to the trajectory",
                    dragPoint_.x(), dragPoint_.y());
      status(text);
    }
    return;
  }
  // Panning with the right or middle button.
  if (panning_) {
    if (moved) {
      const double ppm = drawer_.camera().pixelsPerMetre();
      camera_.centre.x() -= ptr.dx * fbScale_ / ppm;
      camera_.centre.y() += ptr.dy * fbScale_ / ppm;
      cameraDirty_ = true;
    }
    if (!ptr.down[1] && !ptr.down[2]) panning_ = false;
    return;
  }
  if (!inScene) return;
  if (ptr.clicked[1] || ptr.clicked[2]) {
    setFollow(false);
    panning_ = true;
    return;
  }
  if (ptr.wheel != 0.0f) {
    setFollow(false);
    // Zoom about the world point under the cursor.
    const render::Camera& cam = drawer_.camera();
    const double z = std::pow(1.15, static_cast<double>(ptr.wheel));
    const double ppm = cam.pixelsPerMetre() * z;
    const Eigen::Vector2f origin = cam.toPixel(cam.centre());
    camera_.width /= z;
    camera_.centre.x() = world.x() - (fx - origin.x()) / ppm;
    camera_.centre.y() = world.y() + (fy - origin.y()) / ppm;
    cameraDirty_ = true;
  }
  if (ptr.clicked[0]) {
    const double handle = draw_.referenceFrame ? pickTolerance(12.0) : 0.0;
    const Pick pick = pickAt(snapshot_, world, {pickTolerance(6.0), handle, draw_.edges});
    if (pick.kind == Pick::Kind::kReference || ptr.ctrl) {
      // Grabbed where it was clicked: the frame moves with the pointer, without a jump.
      draggingReference_ = true;
      dragPending_ = ptr.ctrl;
      const engine::Vec2 reference = snapshot_.reference.xi.head<2>();
      dragOffset_ = ptr.ctrl ? engine::Vec2::Zero() : engine::Vec2(reference - world);
      dragPoint_ = ptr.ctrl ? world : reference;
      dragTheta_ = snapshot_.reference.xi.z();
      if (dragPending_ && paused_) dragReferenceTo(dragPoint_);
      return;
    }
    clickAtWorld(world);
  }
}

void PlayApp::clickAtWorld(const engine::Vec2& point) {
  const Pick pick = pickAt(snapshot_, point, {pickTolerance(6.0), 0.0, draw_.edges});
  if (pick.kind == Pick::Kind::kRobot) {
    selectRobot(pick.robot);
  } else if (pick.kind == Pick::Kind::kLink) {
    selectLink(pick.link);
  } else {
    clearSelection();
  }
}

void PlayApp::dragReferenceTo(const engine::Vec2& point) {
  LiveAction hold{ActionKind::kHoldReference};
  hold.position = point;
  hold.theta = dragTheta_;
  session_.apply(hold);
  dragPending_ = false;
}

// --- the script -------------------------------------------------------------------

bool PlayApp::eventDue(const ScriptEvent& event) const {
  if (event.atFrame) return frame_ >= (event.relativeFrame ? lastEventFrame_ : 0) + event.frame;
  return session_.finished() ||
         session_.nextSampleTime() + engine::ReferenceTrajectory::kHoldTimeTolerance >= event.t;
}

void PlayApp::runScript(bool /*sampleBoundary*/) {
  while (nextEvent_ < script_.size() && eventDue(script_[nextEvent_]) && !quit_) {
    const ScriptEvent event = script_[nextEvent_++];
    lastEventFrame_ = frame_;
    runEvent(event);
    if (event.command == ScriptCommand::kKey && event.key == "space" && paused_)
      break;  // the rest waits
  }
}

void PlayApp::runEvent(const ScriptEvent& e) {
  switch (e.command) {
    case ScriptCommand::kKey:
      pressKey(e.key);
      break;
    case ScriptCommand::kClick:
      clickAtWorld({e.x, e.y});
      break;
    case ScriptCommand::kClickPx: {
      // Window pixels from the top left, as a person would click.
      const float fx = static_cast<float>(e.x) * fbScale_,
                  fy = static_cast<float>(e.y) * fbScale_ - static_cast<float>(sceneTop_);
      if (fx >= 0 && fx < static_cast<float>(sceneWidth_) && fy >= 0 &&
          fy < static_cast<float>(sceneHeight_)) {
        clickAtWorld(sceneToWorld(fx, fy));
      } else {
        status("script line " + std::to_string(e.line) + ": click_px is outside the team view",
               true);
      }
      break;
    }
    case ScriptCommand::kAction:
      apply(e.action);
      break;
    case ScriptCommand::kDrag:
      dragTheta_ = snapshot_.reference.xi.z();
      dragReferenceTo({e.x, e.y});
      break;
    case ScriptCommand::kSpeed:
      setSpeed(e.speed);
      break;
    case ScriptCommand::kSelect: {
      const int index = session_.robotIndex(e.robotId);
      if (index >= 0)
        selectRobot(index);
      else
        status("script line " + std::to_string(e.line) + ": no robot " + std::to_string(e.robotId),
               true);
      break;
    }
    case ScriptCommand::kSave:
      saveScenario(!e.file.empty()              ? e.file
                   : !options_.saveFile.empty() ? options_.saveFile
                                                : defaultSavePath());
      break;
    case ScriptCommand::kScreenshot:
      requestScreenshot(e.file);
      break;
    case ScriptCommand::kQuit:
      quit();
      break;
    case ScriptCommand::kMouseDown:
    case ScriptCommand::kMouseMove:
    case ScriptCommand::kMouseUp:
    case ScriptCommand::kWheel:
      scriptPointerEvent(e);
      break;
  }
}

}  // namespace formsim::play
