// The play window's Dear ImGui panels: a toolbar across the top (run controls, time,
// speed, view, save, record, help) and a side panel on the right (the selection and its
// actions, team error plots, the reference, links, faults, overlays, the log). The team
// view fills the rest, so no panel hides a robot.
#include "window/play_app.hpp"

#include <formsim/render/palette.hpp>

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace formsim::play {

namespace {

ImVec4 colour(render::Color c, float alpha = 1.0f) { return {c.r, c.g, c.b, alpha}; }

std::string format(const char* fmt, double a) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, a);
  return buffer;
}

const char* roleName(engine::Role role) {
  switch (role) {
    case engine::Role::kLeader: return "leader";
    case engine::Role::kIntelligent: return "intelligent follower";
    case engine::Role::kSimple: return "simple follower";
  }
  return "";
}

const char* linkStatusName(engine::LinkStatus s) {
  switch (s) {
    case engine::LinkStatus::kUp: return "up";
    case engine::LinkStatus::kDown: return "down";
    case engine::LinkStatus::kLost: return "lost";
    case engine::LinkStatus::kDelayed: return "delayed";
  }
  return "";
}

render::Color linkStatusColour(engine::LinkStatus s) {
  const render::Palette& p = render::defaultPalette();
  switch (s) {
    case engine::LinkStatus::kUp: return p.inkSecondary;
    case engine::LinkStatus::kDelayed: return p.linkDelayed;
    default: return p.linkDown;
  }
}

// A small filled square in a colour, as in the legend.
void swatch(render::Color c) {
  const float size = ImGui::GetTextLineHeight() * 0.8f;
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float dy = (ImGui::GetTextLineHeight() - size) * 0.5f;
  ImGui::GetWindowDrawList()->AddRectFilled({at.x, at.y + dy}, {at.x + size, at.y + dy + size},
                                            ImGui::GetColorU32(colour(c)), size * 0.25f);
  ImGui::Dummy({size, ImGui::GetTextLineHeight()});
  ImGui::SameLine();
}

// A button that is greyed out (and does nothing) when `enabled` is false.
bool button(const char* label, bool enabled = true, const ImVec2& size = {0, 0}) {
  ImGui::BeginDisabled(!enabled);
  const bool pressed = ImGui::Button(label, size);
  ImGui::EndDisabled();
  return pressed;
}

void tooltip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

}  // namespace

class PlayPanels {
 public:
  explicit PlayPanels(PlayApp& app) : a_(app), p_(render::defaultPalette()) {}

  void draw() {
    toolbar();
    sidePanel();
    toast();
    if (a_.showHelp_) help();
    // Hairlines between the toolbar, the team view and the panel.
    const ImGuiIO& io = ImGui::GetIO();
    ImDrawList* lines = ImGui::GetForegroundDrawList();
    const ImU32 border = ImGui::GetColorU32(colour(p_.cardBorder));
    lines->AddLine({0, a_.toolbarHeight_ - 0.5f}, {io.DisplaySize.x, a_.toolbarHeight_ - 0.5f}, border);
    const float x = io.DisplaySize.x - a_.panelWidth_ + 0.5f;
    lines->AddLine({x, a_.toolbarHeight_}, {x, io.DisplaySize.y}, border);
  }

 private:
  // The toolbar and the panel draw no background: the window is cleared to their white
  // first, which costs llvmpipe a memset instead of a textured, blended fill.
  static constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize |
                                             ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                             ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                             ImGuiWindowFlags_NoBackground;

  void separator() {
    ImGui::SameLine();
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const float h = ImGui::GetFrameHeight();
    ImGui::GetWindowDrawList()->AddLine({at.x + 4, at.y + 3}, {at.x + 4, at.y + h - 3}, ImGui::GetColorU32(colour(p_.cardBorder)));
    ImGui::Dummy({9, h});
    ImGui::SameLine();
  }

  void toolbar() {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos({0, 0});
    ImGui::SetNextWindowSize({io.DisplaySize.x, a_.toolbarHeight_});
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {10.0f * a_.ui_, (a_.toolbarHeight_ - ImGui::GetFrameHeight()) * 0.5f});
    ImGui::Begin("##toolbar", nullptr, kFixed | ImGuiWindowFlags_NoScrollbar);
    ImGui::PopStyleVar();

    ImGui::AlignTextToFramePadding();
    ImGui::PushFont(a_.fontBold_);
    ImGui::TextColored(colour(p_.leader), "formsim");
    ImGui::PopFont();
    ImGui::SameLine(0, 4);
    ImGui::TextColored(colour(p_.inkSecondary), "play");
    separator();

    const bool finished = a_.session_.finished();
    const float wide = ImGui::CalcTextSize("Resume").x + 2 * ImGui::GetStyle().FramePadding.x;
    if (button(a_.paused_ ? "Resume" : "Pause", !finished, {wide, 0})) a_.togglePause();
    tooltip("Space");
    ImGui::SameLine();
    if (button("Step", !finished)) a_.stepOnce();
    tooltip("S: one controller sample");
    ImGui::SameLine();
    if (ImGui::Button("Restart")) a_.restart();
    tooltip("R: from t = 0, without the live actions");
    separator();

    ImGui::AlignTextToFramePadding();
    ImGui::TextColored(colour(p_.inkSecondary), "Speed");
    ImGui::SameLine();
    if (ImGui::Button("-")) a_.changeSpeed(-1);
    ImGui::SameLine(0, 2);
    const std::string speed = format(a_.speed_ < 1 ? "%.2gx" : "%.0fx", a_.speed_);
    ImGui::PushStyleVar(ImGuiStyleVar_ButtonTextAlign, {0.5f, 0.5f});
    ImGui::Button(speed.c_str(), {ImGui::CalcTextSize("0.25x").x + 12.0f * a_.ui_, 0});
    ImGui::PopStyleVar();
    ImGui::SameLine(0, 2);
    if (ImGui::Button("+")) a_.changeSpeed(+1);
    tooltip("+ / -: 0.1x to 32x");
    separator();

    // Time, and how fast it really goes.
    const engine::Simulation& sim = a_.session_.simulation();
    const double t = a_.snapshot_.t, duration = sim.def().duration;
    ImGui::AlignTextToFramePadding();
    ImGui::PushFont(a_.fontBold_);
    ImGui::Text("t = %6.2f s", t);
    ImGui::PopFont();
    ImGui::SameLine();
    const float barWidth = 130.0f * a_.ui_;
    const std::string of = format("of %.0f s", duration);
    ImGui::PushStyleColor(ImGuiCol_PlotHistogram, colour(p_.leader.mix(p_.floor, 0.55f)));
    const float barHeight = ImGui::GetFrameHeight();
    ImGui::PushFont(a_.fontSmall_);
    ImGui::ProgressBar(duration > 0 ? static_cast<float>(t / duration) : 0.0f, {barWidth, barHeight}, of.c_str());
    ImGui::PopFont();
    ImGui::PopStyleColor();
    ImGui::SameLine();
    ImGui::AlignTextToFramePadding();
    if (a_.paused_ || finished) {
      ImGui::TextColored(colour(p_.inkMuted), finished ? "done" : "paused");
    } else if (a_.behind_) {
      ImGui::TextColored(colour(p_.linkDelayed), "%.1fx, behind", a_.achievedSpeed_);
    } else {
      ImGui::TextColored(colour(p_.inkMuted), "%.1fx", a_.achievedSpeed_);
    }
    tooltip("the speed reached: below the set speed when a frame cannot fit the samples owed");
    separator();

    bool follow = a_.follow_;
    if (ImGui::Checkbox("Follow", &follow)) a_.setFollow(follow);
    tooltip("F: follow the team, or keep the view where you put it");
    ImGui::SameLine();
    const bool recording = a_.recorder_.active();
    if (recording) ImGui::PushStyleColor(ImGuiCol_Text, colour(p_.linkDown));
    if (ImGui::Button(recording ? "Stop rec" : "Record")) a_.toggleRecording();
    if (recording) ImGui::PopStyleColor();
    tooltip(recording ? "V: stop and write the recording" : "V: record frames / mp4 of the live run");
    ImGui::SameLine();
    if (ImGui::Button("Save")) a_.pressKey("ctrl+s");
    tooltip("Ctrl+S: a scenario that replays this run exactly");
    ImGui::SameLine();
    if (ImGui::Button("Help")) a_.showHelp_ = !a_.showHelp_;
    tooltip("H: shortcuts");

    if (recording) {
      ImGui::SameLine();
      ImGui::AlignTextToFramePadding();
      ImGui::TextColored(colour(p_.linkDown), "\xe2\x97\x8f REC %lld frames", static_cast<long long>(a_.recorder_.frames()));
    }
    ImGui::End();
  }

  // The last message, at the top of the team view, fading out after a few seconds.
  void toast() {
    if (a_.status_.empty()) return;
    const double age = std::chrono::duration<double>(std::chrono::steady_clock::now() - a_.statusSince_).count();
    const float alpha = static_cast<float>(std::clamp(4.0 - age, 0.0, 1.0));
    if (alpha <= 0.0f) return;
    const ImGuiIO& io = ImGui::GetIO();
    const float sceneW = io.DisplaySize.x - a_.panelWidth_;
    ImGui::SetNextWindowPos({sceneW * 0.5f, a_.toolbarHeight_ + 10.0f * a_.ui_}, ImGuiCond_Always, {0.5f, 0.0f});
    ImGui::SetNextWindowBgAlpha(0.94f * alpha);
    ImGui::PushStyleVar(ImGuiStyleVar_Alpha, alpha);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 6.0f * a_.ui_);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {12.0f * a_.ui_, 6.0f * a_.ui_});
    ImGui::Begin("##toast", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoInputs |
                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
    ImGui::PushTextWrapPos(0.6f * sceneW);
    ImGui::TextColored(colour(a_.statusWarning_ ? p_.linkDown : p_.ink), "%s", a_.status_.c_str());
    ImGui::PopTextWrapPos();
    ImGui::End();
    ImGui::PopStyleVar(3);
  }

  void sidePanel() {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos({io.DisplaySize.x - a_.panelWidth_, a_.toolbarHeight_});
    ImGui::SetNextWindowSize({a_.panelWidth_, io.DisplaySize.y - a_.toolbarHeight_});
    ImGui::Begin("##panel", nullptr, kFixed);

    ImGui::PushFont(a_.fontBold_);
    ImGui::TextUnformatted(a_.scenario_.name.c_str());
    ImGui::PopFont();
    if (!a_.scenario_.description.empty()) {
      ImGui::PushFont(a_.fontSmall_);
      ImGui::PushStyleColor(ImGuiCol_Text, colour(p_.inkSecondary));
      ImGui::TextWrapped("%s", a_.scenario_.description.c_str());
      ImGui::PopStyleColor();
      ImGui::PopFont();
    }
    team();
    ImGui::Spacing();
    selection();
    errors();
    reference();
    links();
    faultList();
    overlays();
    logLines();
    ImGui::End();
  }

  void team() {
    int leaders = 0, intelligent = 0, simple = 0, lost = 0;
    for (const auto& r : a_.snapshot_.robots) {
      if (!r.present) continue;
      if (!r.alive) {
        ++lost;
        continue;
      }
      (r.role == engine::Role::kLeader ? leaders : r.role == engine::Role::kIntelligent ? intelligent : simple)++;
    }
    ImGui::PushFont(a_.fontSmall_);
    auto count = [&](render::Color c, int n, const char* what, bool last = false) {
      swatch(c);
      ImGui::TextColored(colour(p_.inkSecondary), "%d %s", n, what);
      if (!last) ImGui::SameLine(0, 10.0f * a_.ui_);
    };
    count(p_.leader, leaders, leaders == 1 ? "leader" : "leaders");
    count(p_.intelligent, intelligent, "intelligent");
    count(p_.simple, simple, "simple");
    count(p_.lost, lost, "lost", true);
    ImGui::PopFont();
  }

  void selection() {
    if (!ImGui::CollapsingHeader("Selection", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const auto& robots = a_.snapshot_.robots;
    if (a_.selectedRobot_ >= 0 && a_.selectedRobot_ < static_cast<int>(robots.size())) {
      const engine::SnapshotRobot& r = robots[a_.selectedRobot_];
      const engine::RobotRecord& rec = a_.session_.simulation().lastRecord().robots[a_.selectedRobot_];
      swatch(r.alive ? p_.role(r.role) : p_.lost);
      ImGui::PushFont(a_.fontBold_);
      ImGui::Text("Robot %d", r.id);
      ImGui::PopFont();
      ImGui::SameLine();
      ImGui::TextColored(colour(p_.inkSecondary), "%s%s%s", roleName(r.role), r.alive ? "" : ", lost",
                         r.isolated ? ", isolated" : "");
      ImGui::PushFont(a_.fontSmall_);
      ImGui::TextColored(colour(p_.inkSecondary), "estimation error %.2f cm   tracking error %.2f cm",
                         100.0 * rec.estimationError, 100.0 * rec.trackingError);
      ImGui::PopFont();

      const int index = a_.selectedRobot_;
      const bool lost = a_.session_.robotLost(index);
      const engine::Role role = a_.session_.intendedRole(index);
      const float third = (ImGui::GetContentRegionAvail().x - 2 * ImGui::GetStyle().ItemSpacing.x) / 3;
      if (button("Kill  K", !lost && r.present, {third, 0})) a_.actOnSelection(ActionKind::kKill);
      tooltip("robot_loss (halt) from the next sample");
      ImGui::SameLine();
      if (button("Restore  U", lost, {third, 0})) a_.actOnSelection(ActionKind::kRestore);
      tooltip("ends the robot_loss faults that hold it");
      ImGui::SameLine();
      if (button("Leader  L", role != engine::Role::kLeader, {third, 0})) a_.actOnSelection(ActionKind::kMakeLeader);
      tooltip("leader_add");
      const float half = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2;
      if (button("Intelligent  I", role != engine::Role::kIntelligent, {half, 0}))
        a_.actOnSelection(ActionKind::kMakeIntelligent);
      tooltip("leader_remove, follower_kind = intelligent");
      ImGui::SameLine();
      if (button("Simple  O", role != engine::Role::kSimple, {half, 0})) a_.actOnSelection(ActionKind::kMakeSimple);
      tooltip("leader_remove, follower_kind = simple");
      faultsOn(a_.session_.faultsOnRobot(index));
    } else if (a_.selectedLink_) {
      const LinkRef& link = *a_.selectedLink_;
      engine::LinkStatus state = engine::LinkStatus::kUp;
      for (const auto& e : a_.snapshot_.edges)
        if (e.graph == link.graph && robots[e.from].id == link.fromId && robots[e.to].id == link.toId) state = e.status;
      ImGui::PushFont(a_.fontBold_);
      ImGui::Text("Link %d \xe2\x86\x92 %d", link.fromId, link.toId);
      ImGui::PopFont();
      ImGui::SameLine();
      ImGui::TextColored(colour(p_.inkSecondary), "%s graph,", std::string(graphName(link.graph)).c_str());
      ImGui::SameLine();
      ImGui::TextColored(colour(linkStatusColour(state)), "%s", linkStatusName(state));
      const bool dropped = a_.session_.linkDropped(link);
      const float half = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2;
      if (button("Drop  D", !dropped, {half, 0})) a_.toggleSelectedLink();
      tooltip("link_dropout (window) on this link from the next sample");
      ImGui::SameLine();
      if (button("Restore  D", dropped, {half, 0})) a_.toggleSelectedLink();
      tooltip("ends the dropouts that hold it down");
      faultsOn(a_.session_.faultsOnLink(link));
    } else {
      ImGui::PushStyleColor(ImGuiCol_Text, colour(p_.inkSecondary));
      ImGui::TextWrapped("Click a robot or a link in the view (or press Tab). Drag the reference frame "
                         "\xce\xbe_d to move the formation; the team follows.");
      ImGui::PopStyleColor();
    }
  }

  void faultsOn(const std::vector<std::size_t>& indices) {
    if (indices.empty()) return;
    ImGui::PushFont(a_.fontSmall_);
    std::string list;
    for (std::size_t i : indices) list += (list.empty() ? "" : ", ") + a_.session_.scheduler().schedule()[i].def.id;
    ImGui::TextColored(colour(p_.linkDown), "faults: %s", list.c_str());
    ImGui::PopFont();
  }

  void errors() {
    if (!ImGui::CollapsingHeader("Team errors", ImGuiTreeNodeFlags_DefaultOpen)) return;
    static int windowChoice = 1;
    const double windows[] = {10.0, 30.0, 1e9};
    const double period = a_.session_.simulation().def().controllerPeriod();
    const auto count = static_cast<int>(a_.plotFormation_.size());
    const int shown = std::min(count, static_cast<int>(std::min(1e8, windows[windowChoice] / period)));
    const int first = count - shown;
    auto plot = [&](const char* id, const std::vector<float>& values, render::Color c, const char* label) {
      float top = 0.0f;
      for (int i = first; i < count; ++i) top = std::max(top, values[i]);
      top = std::max(top * 1.1f, 0.005f);
      const float now = count > 0 ? values[count - 1] : 0.0f;
      ImGui::PushFont(a_.fontSmall_);
      swatch(c);
      ImGui::TextUnformatted(label);
      const std::string values2 = format("now %.2f", 100.0 * now) + format("   max %.2f cm", 100.0 * top / 1.1);
      ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - ImGui::CalcTextSize(values2.c_str()).x);
      ImGui::TextUnformatted(values2.c_str());
      ImGui::PopFont();
      ImGui::PushStyleColor(ImGuiCol_PlotLines, colour(c));
      ImGui::PushStyleColor(ImGuiCol_FrameBg, colour(p_.floor));
      ImGui::PlotLines(id, shown > 0 ? values.data() + first : nullptr, shown, 0, nullptr, 0.0f, top,
                       {ImGui::GetContentRegionAvail().x, 48.0f * a_.ui_});
      ImGui::PopStyleColor(2);
    };
    plot("##formation", a_.plotFormation_, p_.formationSeries, "formation error");
    plot("##estimation", a_.plotEstimation_, p_.estimationSeries, "estimation error");
    ImGui::PushFont(a_.fontSmall_);
    ImGui::RadioButton("10 s", &windowChoice, 0);
    ImGui::SameLine();
    ImGui::RadioButton("30 s", &windowChoice, 1);
    ImGui::SameLine();
    ImGui::RadioButton("whole run", &windowChoice, 2);
    ImGui::PopFont();
  }

  void reference() {
    if (!ImGui::CollapsingHeader("Reference \xce\xbe_d", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const auto held = a_.session_.heldReference();
    const auto& xi = a_.snapshot_.reference.xi;
    ImGui::PushFont(a_.fontSmall_);
    if (a_.draggingReference_) {
      ImGui::TextColored(colour(p_.leader), "dragging to (%.2f, %.2f) m", a_.dragPoint_.x(), a_.dragPoint_.y());
    } else if (held) {
      ImGui::TextColored(colour(p_.inkSecondary), "held at (%.2f, %.2f) m, %.0f\xc2\xb0", held->position.x(),
                         held->position.y(), held->theta * 180.0 / 3.14159265358979);
    } else {
      ImGui::TextColored(colour(p_.inkSecondary), "on its trajectory, at (%.2f, %.2f) m, %.0f\xc2\xb0", xi.x(), xi.y(),
                         xi.z() * 180.0 / 3.14159265358979);
    }
    ImGui::PopFont();
    if (button("Back to the trajectory  G", held.has_value(), {ImGui::GetContentRegionAvail().x, 0}))
      a_.apply({ActionKind::kReleaseReference});
  }

  void links() {
    const auto& edges = a_.snapshot_.edges;
    const auto& robots = a_.snapshot_.robots;
    const std::string header = "Links (" + std::to_string(edges.size()) + ")###links";
    if (!ImGui::CollapsingHeader(header.c_str(), edges.size() <= 40 ? ImGuiTreeNodeFlags_DefaultOpen : 0)) return;
    static bool onlySelected = true;
    const int focus = a_.selectedRobot_;
    if (focus >= 0 || a_.selectedLink_) {
      ImGui::PushFont(a_.fontSmall_);
      ImGui::Checkbox("only the selected robot's", &onlySelected);
      ImGui::PopFont();
    }
    int focusId = focus >= 0 ? robots[focus].id : a_.selectedLink_ ? a_.selectedLink_->fromId : -1;
    std::vector<int> rows;
    for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
      const auto& edge = edges[e];
      if (onlySelected && focusId >= 0 && robots[edge.from].id != focusId && robots[edge.to].id != focusId) continue;
      rows.push_back(e);
    }
    const float rowHeight = ImGui::GetTextLineHeightWithSpacing();
    const float height = std::min(8.0f, static_cast<float>(rows.size()) + 0.5f) * rowHeight;
    ImGui::BeginChild("##linklist", {0, height}, true);
    ImGuiListClipper clipper;
    clipper.Begin(static_cast<int>(rows.size()));
    ImGui::PushFont(a_.fontSmall_);
    while (clipper.Step()) {
      for (int row = clipper.DisplayStart; row < clipper.DisplayEnd; ++row) {
        const auto& edge = edges[rows[row]];
        const LinkRef link{robots[edge.from].id, robots[edge.to].id, edge.graph};
        const bool selected = a_.selectedLink_ && *a_.selectedLink_ == link;
        char label[96];
        std::snprintf(label, sizeof label, "%3d \xe2\x86\x92 %-3d  %s##%d", link.fromId, link.toId,
                      edge.graph == engine::GraphKind::kEstimation ? "estimation" : "control", rows[row]);
        if (ImGui::Selectable(label, selected, 0, {ImGui::GetContentRegionAvail().x - 60.0f * a_.ui_, 0}))
          a_.selectLink(link);
        ImGui::SameLine();
        ImGui::TextColored(colour(linkStatusColour(edge.status)), "%s", linkStatusName(edge.status));
      }
    }
    ImGui::PopFont();
    ImGui::EndChild();
  }

  void faultList() {
    const auto& schedule = a_.session_.scheduler().schedule();
    const std::string header = "Faults (" + std::to_string(schedule.size()) + ")###faults";
    if (!ImGui::CollapsingHeader(header.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) return;
    if (schedule.empty()) {
      ImGui::PushFont(a_.fontSmall_);
      ImGui::TextColored(colour(p_.inkMuted), "none yet: kill a robot, drop a link, change a role");
      ImGui::PopFont();
      return;
    }
    ImGui::PushFont(a_.fontSmall_);
    const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_ScrollY |
                                  ImGuiTableFlags_SizingStretchProp;
    const float height = std::min(7.0f, static_cast<float>(schedule.size()) + 1.5f) * ImGui::GetFrameHeight();
    if (ImGui::BeginTable("##faults", 4, flags, {0, height})) {
      ImGui::TableSetupScrollFreeze(0, 1);
      ImGui::TableSetupColumn("fault", ImGuiTableColumnFlags_WidthStretch, 3.0f);
      ImGui::TableSetupColumn("from", ImGuiTableColumnFlags_WidthStretch, 1.2f);
      ImGui::TableSetupColumn("state", ImGuiTableColumnFlags_WidthStretch, 1.3f);
      ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("End").x + 12.0f);
      ImGui::TableHeadersRow();
      const std::int64_t k = a_.session_.nextSample();
      for (std::size_t i = 0; i < schedule.size(); ++i) {
        const faults::ScheduledFault& f = schedule[i];
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(f.def.id.c_str());
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(faults::faultKindName(f.def.kind)).c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%.2f s", f.tStart);
        ImGui::TableNextColumn();
        const bool inForce = a_.session_.inForce(i);
        if (f.cancelled()) {
          ImGui::TextColored(colour(p_.inkMuted), "cancelled");
        } else if (f.active && inForce) {
          ImGui::TextColored(colour(p_.linkDown), "active");
        } else if (f.startSample >= k) {
          ImGui::TextColored(colour(p_.inkSecondary), f.startSample == k ? "next sample" : "pending");
        } else {
          ImGui::TextColored(colour(p_.inkMuted), "ended");
        }
        ImGui::TableNextColumn();
        const bool open = !f.cancelled() && (f.endSample < 0 || f.endSample > k);
        if (open) {
          ImGui::PushID(static_cast<int>(i));
          if (ImGui::SmallButton("End")) {
            const ActionResult r = a_.session_.endFault(i);
            a_.status(r.message, !r.ok);
          }
          ImGui::PopID();
        }
      }
      ImGui::EndTable();
    }
    ImGui::PopFont();
  }

  void overlays() {
    if (!ImGui::CollapsingHeader("Overlays")) return;
    render::DrawOptions& d = a_.draw_;
    ImGui::PushFont(a_.fontSmall_);
    if (ImGui::BeginTable("##overlays", 2)) {
      auto box = [](const char* label, bool& value) {
        ImGui::TableNextColumn();
        ImGui::Checkbox(label, &value);
      };
      box("grid", d.grid);
      box("trails", d.trails);
      box("links", d.edges);
      box("reference frame", d.referenceFrame);
      box("estimated frames", d.estimatedFrames);
      box("hand / desired points", d.points);
      box("robot ids", d.labels);
      box("HUD", d.hud);
      box("error chart", d.chart);
      box("legend", d.legend);
      ImGui::EndTable();
    }
    ImGui::PopFont();
  }

  void logLines() {
    if (!ImGui::CollapsingHeader("Log", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::BeginChild("##log", {0, std::max(ImGui::GetContentRegionAvail().y, 80.0f * a_.ui_)}, true);
    ImGui::PushFont(a_.fontSmall_);
    for (const LogEntry& e : a_.log_) {
      ImGui::TextColored(colour(p_.inkMuted), "%7.2f", e.t);
      ImGui::SameLine();
      ImGui::PushStyleColor(ImGuiCol_Text, colour(e.warning ? p_.linkDown : p_.ink));
      ImGui::TextWrapped("%s", e.text.c_str());
      ImGui::PopStyleColor();
    }
    if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 1.0f) ImGui::SetScrollHereY(1.0f);
    ImGui::PopFont();
    ImGui::EndChild();
  }

  void help() {
    const ImGuiIO& io = ImGui::GetIO();
    const float sceneW = io.DisplaySize.x - a_.panelWidth_;
    ImGui::SetNextWindowPos({sceneW * 0.5f, a_.toolbarHeight_ + (io.DisplaySize.y - a_.toolbarHeight_) * 0.5f},
                            ImGuiCond_Always, {0.5f, 0.5f});
    ImGui::SetNextWindowBgAlpha(0.97f);
    ImGui::Begin("Keyboard and mouse", &a_.showHelp_,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
    if (ImGui::BeginTable("##keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
      for (const Shortcut& s : shortcuts()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::PushFont(a_.fontBold_);
        ImGui::TextUnformatted(s.keys);
        ImGui::PopFont();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.what);
      }
      ImGui::EndTable();
    }
    ImGui::PushFont(a_.fontSmall_);
    ImGui::TextColored(colour(p_.inkSecondary),
                       "Every action is a fault added to the running scheduler at the next sample;\n"
                       "Save writes a scenario that replays the run exactly.");
    ImGui::PopFont();
    ImGui::End();
  }

  PlayApp& a_;
  const render::Palette& p_;
};

void drawPanels(PlayApp& app) { PlayPanels(app).draw(); }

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
  list->PushClipRect({0, top / fbScale_}, {static_cast<float>(sceneWidth_) / fbScale_, static_cast<float>(fbHeight_) / fbScale_});
  const float ppm = static_cast<float>(cam.pixelsPerMetre()) / fbScale_;
  auto ring = [&](int index, render::Color c, float width) {
    const engine::SnapshotRobot& r = snapshot_.robots[index];
    const float radius = 0.5f * static_cast<float>(std::hypot(r.length, r.width)) * ppm + 5.0f * ui_;
    const ImVec2 at = toWindow(chassisCentre(r));
    list->AddCircle(at, radius + 1.5f * ui_, ImGui::GetColorU32(colour(p.floor, 0.9f)), 48, width + 3.0f * ui_);
    list->AddCircle(at, radius, ImGui::GetColorU32(colour(c)), 48, width);
  };
  if (hoveredRobot_ >= 0 && hoveredRobot_ != selectedRobot_) ring(hoveredRobot_, p.inkMuted, 1.5f * ui_);
  if (selectedRobot_ >= 0 && selectedRobot_ < static_cast<int>(snapshot_.robots.size()))
    ring(selectedRobot_, p.ink, 2.5f * ui_);
  if (selectedLink_) {
    const int from = session_.robotIndex(selectedLink_->fromId), to = session_.robotIndex(selectedLink_->toId);
    if (from >= 0 && to >= 0) {
      const engine::Vec2 a = chassisCentre(snapshot_.robots[from]), b = chassisCentre(snapshot_.robots[to]);
      const engine::Vec2 d = b - a;
      const engine::Vec2 control = 0.5 * (a + b) + (selectedLink_->graph == engine::GraphKind::kEstimation ? 0.16 : 0.0) *
                                                       engine::Vec2(d.y(), -d.x());
      ImVec2 points[17];
      for (int k = 0; k <= 16; ++k) {
        const double t = k / 16.0;
        points[k] = toWindow((1 - t) * (1 - t) * a + 2 * (1 - t) * t * control + t * t * b);
      }
      list->AddPolyline(points, 17, ImGui::GetColorU32(colour(p.newLeaderRing, 0.55f)), 0, 7.0f * ui_);
    }
  }
  // The reference handle: a ring when the pointer is near it or it is being dragged.
  if (draw_.referenceFrame) {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const ImVec2 at = toWindow(draggingReference_ ? dragPoint_ : engine::Vec2(snapshot_.reference.xi.head<2>()));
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
    ImGui::TextUnformatted(r.alive ? roleName(r.role) : "lost");
    ImGui::PushFont(fontSmall_);
    ImGui::Text("estimation error %.2f cm", 100.0 * rec.estimationError);
    ImGui::TextColored(colour(p.inkMuted), "click to select");
    ImGui::PopFont();
    ImGui::EndTooltip();
  }
}

}  // namespace formsim::play
