// Reader of [trajectory]: the desired formation state xi_d(t) that the leaders know.
#include "section_readers.hpp"

#include <algorithm>
#include <array>

namespace formsim::scenarios {

namespace {

using engine::TrajectoryKind;

struct KindInfo {
  TrajectoryKind kind;
  std::string_view name;
  std::vector<std::string_view> keys;  // the kind-specific keys that it uses
};

const std::array<std::string_view, 10> kKindSpecificKeys = {
    "speed",  "heading", "radius",    "clockwise",      "width",
    "height", "period",  "waypoints", "waypoint_times", "loop"};

const std::vector<KindInfo>& kinds() {
  static const std::vector<KindInfo> kKinds = {
      {TrajectoryKind::kStatic, "static", {}},
      {TrajectoryKind::kLine, "line", {"speed", "heading"}},
      {TrajectoryKind::kCircle, "circle", {"speed", "heading", "radius", "clockwise"}},
      {TrajectoryKind::kWaypoints, "waypoints", {"speed", "waypoints", "waypoint_times", "loop"}},
      {TrajectoryKind::kFigureEight, "figure_eight", {"heading", "width", "height", "period"}},
  };
  return kKinds;
}

void readWaypoints(TableReader& table, engine::TrajectoryDef& out) {
  DiagnosticSink& sink = table.sink();
  const toml::node* points = table.get("waypoints");
  if (points) {
    if (auto list = readVec2List(*points, table.pathOf("waypoints"), sink)) {
      out.waypoints = *list;
    }
  }
  const toml::array* times = table.array("waypoint_times");
  if (out.kind != TrajectoryKind::kWaypoints) {
    return;
  }
  if (!points) {
    table.require("waypoints");
    return;
  }
  if (points->is_array() && points->as_array()->empty()) {
    sink.error(points->source(), table.pathOf("waypoints"), "needs at least one waypoint");
  }
  if (times) {
    // Each time is an arrival time, so they must climb from t = 0 at the start.
    bool ok = true;
    double previous = 0.0;
    for (std::size_t i = 0; i < times->size(); ++i) {
      const std::string path = indexPath(table.pathOf("waypoint_times"), i);
      const auto t = readNumber(*times->get(i), path, sink, {.above = previous});
      ok = ok && t.has_value();
      if (t) {
        previous = *t;
      }
      out.waypointTimes.push_back(t.value_or(previous));
    }
    if (times->size() != out.waypoints.size() && !out.waypoints.empty()) {
      sink.error(times->source(), table.pathOf("waypoint_times"),
                 "has " + std::to_string(times->size()) + " times for " +
                     std::to_string(out.waypoints.size()) + " waypoints");
      ok = false;
    }
    if (!ok) {
      out.waypointTimes.clear();
    }
  }
  // A leg timed by speed needs a speed and a length; the return leg of a loop is timed
  // by speed even when waypoint_times are given.
  const bool speedTimed = !times || out.loop;
  if (speedTimed && !(out.speed > 0)) {
    sink.error(table.get("speed") ? table.get("speed")->source() : table.where(),
               table.pathOf("speed"),
               "must be > 0 to time the waypoint legs" +
                   std::string(times ? " (the return leg of a loop)" : ""));
  }
  if (!times) {
    engine::Vec2 from = out.start;
    for (std::size_t i = 0; i < out.waypoints.size(); ++i) {
      if (out.waypoints[i] == from) {
        sink.error(points->as_array()->get(i)->source(), indexPath(table.pathOf("waypoints"), i),
                   "is where the path already is; a leg timed by speed needs a length");
      }
      from = out.waypoints[i];
    }
  }
}

// [[trajectory.holds]]: where `formsim play` held the reference while it was dragged.
void readHolds(TableReader& table, engine::TrajectoryDef& out) {
  const toml::array* holds = table.array("holds");
  if (!holds) {
    return;
  }
  for (std::size_t i = 0; i < holds->size(); ++i) {
    const std::string path = indexPath(table.pathOf("holds"), i);
    const toml::table* entry = readTable(*holds->get(i), path, table.sink());
    if (!entry) {
      continue;
    }
    TableReader hold(entry, path, table.sink());
    engine::ReferenceHold def;
    if (hold.require("at")) {
      hold.number("at", def.t, kTime);
    }
    hold.boolean("release", def.release);
    if (!def.release) {
      hold.require("position");
    }
    hold.vec2("position", def.position);
    hold.number("theta", def.theta, within(engine::limits::kAngle));
    if (def.release) {
      hold.warnIgnored("position", "when release = true");
      hold.warnIgnored("theta", "when release = true");
    }
    hold.finish();
    out.holds.push_back(def);
  }
}

}  // namespace

engine::TrajectoryDef readTrajectory(TableReader& table) {
  engine::TrajectoryDef out;
  table.choice("kind", out.kind,
               {{"static", TrajectoryKind::kStatic},
                {"line", TrajectoryKind::kLine},
                {"circle", TrajectoryKind::kCircle},
                {"waypoints", TrajectoryKind::kWaypoints},
                {"figure_eight", TrajectoryKind::kFigureEight}});
  namespace limits = engine::limits;
  table.vec2("start", out.start);
  table.number("start_theta", out.startTheta, within(limits::kAngle));
  table.number("speed", out.speed, within(limits::kSpeed));
  table.number("heading", out.heading, within(limits::kAngle));
  table.number("radius", out.radius, within(limits::kLength));
  table.boolean("clockwise", out.clockwise);
  table.number("width", out.width, within(limits::kLength));
  table.number("height", out.height, within(limits::kLength));
  table.number("period", out.period, within(limits::kPeriod));
  table.boolean("loop", out.loop);
  readWaypoints(table, out);
  table.choice(
      "orientation", out.orientation,
      {{"rate", engine::OrientationMode::kRate}, {"tangent", engine::OrientationMode::kTangent}});
  table.number("rotation_rate", out.rotationRate, within(limits::kRate));
  readHolds(table, out);

  // Keys that the chosen kind does not use are most likely a mistake about the kind.
  const auto info = std::find_if(kinds().begin(), kinds().end(),
                                 [&](const KindInfo& k) { return k.kind == out.kind; });
  const std::string why = "when kind = \"" + std::string(info->name) + "\"";
  // A path at rest faces `heading` in tangent mode: there is no direction of travel.
  const bool headingFacesStatic =
      out.kind == TrajectoryKind::kStatic && out.orientation == engine::OrientationMode::kTangent;
  for (const std::string_view key : kKindSpecificKeys) {
    if (key == "heading" && headingFacesStatic) {
      continue;
    }
    if (std::find(info->keys.begin(), info->keys.end(), key) == info->keys.end()) {
      table.warnIgnored(key, why);
    }
  }
  if (out.kind == TrajectoryKind::kWaypoints && table.has("speed") && table.has("waypoint_times") &&
      !out.loop) {
    table.warnIgnored("speed", "when waypoint_times are given (and loop is false)");
  }
  if (out.orientation == engine::OrientationMode::kTangent) {
    table.warnIgnored("rotation_rate", "when orientation = \"tangent\"");
  }
  return out;
}

}  // namespace formsim::scenarios
