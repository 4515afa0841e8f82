// Marks drawn over the team view with ImGui's background list (drawn first, over the
// scene): the selection, the robot under the pointer with its tooltip, the selected
// link, and the reference handle.
#include "window/play_app.hpp"
#include "window/play_panels.hpp"

#include <formsim/render/palette.hpp>

#include <imgui.h>

#include <cmath>

namespace formsim::play {

using panels::colour;

// The selection, the hovered robot and the reference handle, drawn over the team view
// (ImGui's background list is drawn first, on top of the blitted scene).
void PlayApp::drawSelection() {
  const render::Palette& p = render::defaultPalette();
  ImDrawList* list = ImGui::GetBackgroundDrawList();
  const render::Camera& cam = drawer_.camera();
  const float top = static_cast<float>(sceneTop_);
  auto toWindow = [&](const engine::Vec2& world) {
    const Eigen::Vector2f px = cam.toPixel(world);
    return ImVec2(px.x() / fbScale_, (px.y() + top) / fbScale_);
  };
  list->PushClipRect({0, top / fbScale_}, {static_cast<float>(sceneWidth_) / fbScale_,
                                           static_cast<float>(fbHeight_) / fbScale_});
  const float ppm = static_cast<float>(cam.pixelsPerMetre()) / fbScale_;
  auto ring = [&](int index, render::Color c, float width) {
    const engine::SnapshotRobot& r = snapshot_.robots[index];
    const float radius =
        0.5f * static_cast<float>(std::hypot(r.length, r.width)) * ppm + 5.0f * ui_;
    const ImVec2 at = toWindow(chassisCentre(r));
    list->AddCircle(at, radius + 1.5f * ui_, ImGui::GetColorU32(colour(p.floor, 0.9f)), 48,
                    width + 3.0f * ui_);
    list->AddCircle(at, radius, ImGui::GetColorU32(colour(c)), 48, width);
  };
  if (hoveredRobot_ >= 0 && hoveredRobot_ != selectedRobot_)
    ring(hoveredRobot_, p.inkMuted, 1.5f * ui_);
  if (selectedRobot_ >= 0 && selectedRobot_ < static_cast<int>(snapshot_.robots.size()))
    ring(selectedRobot_, p.ink, 2.5f * ui_);
  if (selectedLink_) {
    const int from = session_.robotIndex(selectedLink_->fromId),
              to = session_.robotIndex(selectedLink_->toId);
    if (from >= 0 && to >= 0) {
      const engine::Vec2 a = chassisCentre(snapshot_.robots[from]),
                         b = chassisCentre(snapshot_.robots[to]);
      const engine::Vec2 d = b - a;
      const engine::Vec2 control =
          0.5 * (a + b) + (selectedLink_->graph == engine::GraphKind::kEstimation ? 0.16 : 0.0) *
                              engine::Vec2(d.y(), -d.x());
      ImVec2 points[17];
      for (int k = 0; k <= 16; ++k) {
        const double t = k / 16.0;
        points[k] = toWindow((1 - t) * (1 - t) * a + 2 * (1 - t) * t * control + t * t * b);
      }
      list->AddPolyline(points, 17, ImGui::GetColorU32(colour(p.newLeaderRing, 0.55f)), 0,
                        7.0f * ui_);
    }
  }
  // The reference handle: a ring when the pointer is near it or it is being dragged.
  if (draw_.referenceFrame) {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const ImVec2 at =
        toWindow(draggingReference_ ? dragPoint_ : engine::Vec2(snapshot_.reference.xi.head<2>()));
    const float dx = mouse.x - at.x, dy = mouse.y - at.y;
    if (draggingReference_ || (mouseMoved_ && dx * dx + dy * dy < 144.0f * ui_ * ui_)) {
      list->AddCircle(at, 11.0f * ui_, ImGui::GetColorU32(colour(p.leader)), 32, 2.0f * ui_);
      if (!draggingReference_) ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
    }
  }
  list->PopClipRect();

  // The robot under the pointer, named.
  if (hoveredRobot_ >= 0 && !draggingReference_) {
    const engine::SnapshotRobot& r = snapshot_.robots[hoveredRobot_];
    const engine::RobotRecord& rec = session_.simulation().lastRecord().robots[hoveredRobot_];
    ImGui::BeginTooltip();
    ImGui::PushFont(fontBold_);
    ImGui::Text("Robot %d", r.id);
    ImGui::PopFont();
    ImGui::SameLine();
    ImGui::TextUnformatted(r.alive ? roleTitle(r.role).c_str() : "lost");
    ImGui::PushFont(fontSmall_);
    ImGui::Text("estimation error %.2f cm", 100.0 * rec.estimationError);
    ImGui::TextColored(colour(p.inkMuted), "click to select");
    ImGui::PopFont();
    ImGui::EndTooltip();
  }
}

}  // namespace formsim::play
