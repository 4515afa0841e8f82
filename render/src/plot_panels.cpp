#include "plot_panels.hpp"

#include "scene_layers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace formsim::render {
namespace {

constexpr Color kPlotGrid = Color::hex(0xE7EAEF);
constexpr Color kAxis = Color::hex(0x9AA3AF);

struct Range {
  double lo = std::numeric_limits<double>::infinity(),
         hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) {
      return;
    }
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

void panelTitle(Canvas& c, const FigureStyle& s, PanelBox box, const char* title) {
  c.text({box.left, box.top}, title,
         {18.0f * s.scale, s.palette.ink, FontFace::kBold, HAlign::kLeft, VAlign::kTop});
}

/// Grid, axis lines, tick labels and axis labels around `area`.
void axesFrame(Canvas& c, const FigureStyle& s, const PlotArea& area, double xStep, double yStep,
               const char* xLabel, const char* yLabel) {
  const float k = s.scale;
  const TextStyle tick{14.0f * k, s.palette.inkSecondary, FontFace::kRegular, HAlign::kCentre,
                       VAlign::kTop};
  const int xd = decimalsFor(xStep), yd = decimalsFor(yStep);
  for (double x : ticks(area.x0, area.x1, xStep)) {
    const float px = std::round(area.map(x, area.y0).x()) + 0.5f;
    c.line({px, area.top}, {px, area.bottom}, {1.0f, kPlotGrid, Cap::kButt});
    c.line({px, area.bottom}, {px, area.bottom + 5.0f * k}, {1.2f * k, kAxis, Cap::kButt});
    c.text({px, area.bottom + 8.0f * k}, formatTick(x, xd), tick);
  }
  TextStyle yTick = tick;
  yTick.h = HAlign::kRight;
  yTick.v = VAlign::kMiddle;
  for (double y : ticks(area.y0, area.y1, yStep)) {
    const float py = std::round(area.map(area.x0, y).y()) + 0.5f;
    c.line({area.left, py}, {area.right, py},
           {1.0f, y == 0.0 ? kAxis.mix(kPlotGrid, 0.4f) : kPlotGrid, Cap::kButt});
    c.line({area.left - 5.0f * k, py}, {area.left, py}, {1.2f * k, kAxis, Cap::kButt});
    c.text({area.left - 9.0f * k, py}, formatTick(y, yd), yTick);
  }
  c.line({area.left, area.top}, {area.left, area.bottom}, {1.2f * k, kAxis, Cap::kButt});
  c.line({area.left, area.bottom}, {area.right, area.bottom}, {1.2f * k, kAxis, Cap::kButt});
  c.text({0.5f * (area.left + area.right), area.bottom + 32.0f * k}, xLabel,
         {15.0f * k, s.palette.ink, FontFace::kRegular, HAlign::kCentre, VAlign::kTop});
  // The y label sits above its axis, reading left to right.
  c.text({area.left - 9.0f * k, area.top - 14.0f * k}, yLabel,
         {15.0f * k, s.palette.ink, FontFace::kRegular, HAlign::kLeft, VAlign::kBottom});
}

void faultBands(Canvas& c, const FigureStyle& s, const RunData& run, const PlotArea& area) {
  const TextStyle label{12.0f * s.scale, s.palette.linkDown, FontFace::kRegular, HAlign::kLeft,
                        VAlign::kTop};
  std::vector<float> rowEnd;  // right end of the last label in each row, so labels never overlap
  for (const auto& f : run.faults) {
    const double t0 = std::clamp(f.tStart, area.x0, area.x1);
    const double t1 = f.tEnd < 0.0 ? area.x1 : std::clamp(f.tEnd, area.x0, area.x1);
    if (t1 < t0) {
      continue;
    }
    const float xa = area.map(t0, 0).x(), xb = std::max(area.map(t1, 0).x(), xa + 2.0f);
    c.rect({xa, area.top}, {xb, area.bottom}, s.palette.faultShade);
    const float x = xa + 4.0f * s.scale, width = c.measure(f.label, label.size);
    if (x + width > area.right) {
      continue;
    }
    std::size_t row = 0;
    while (row < rowEnd.size() && rowEnd[row] > x) {
      ++row;
    }
    if (row >= 4) {
      continue;
    }
    if (row == rowEnd.size()) {
      rowEnd.push_back(0.0f);
    }
    rowEnd[row] = x + width + 8.0f * s.scale;
    c.text({x, area.top + (4.0f + 16.0f * static_cast<float>(row)) * s.scale}, f.label, label);
  }
}

std::size_t sampleAtOrBefore(const std::vector<double>& t, double at) {
  const auto it = std::upper_bound(t.begin(), t.end(), at + 1e-9);
  return it == t.begin() ? 0 : static_cast<std::size_t>(it - t.begin() - 1);
}

}  // namespace

Color robotColor(const RunData& run, const Palette& palette, std::size_t i) {
  static constexpr Color kColors[] = {
      Color::hex(0x2F6DB5), Color::hex(0xE07B1A), Color::hex(0x2E9E5B), Color::hex(0x8A5CC2),
      Color::hex(0xC2478A), Color::hex(0x8C6B4F), Color::hex(0x1B9AAA), Color::hex(0x9A9A2E),
      Color::hex(0x5B6675), Color::hex(0x243C73)};
  if (run.robots.size() > kMaxDistinctRobots) {
    const std::string& role = run.robots[i].role;
    return role == "leader"        ? palette.leader
           : role == "intelligent" ? palette.intelligent
                                   : palette.simple;
  }
  return kColors[i % std::size(kColors)];
}

void drawFigureHeader(Canvas& c, const FigureStyle& s, const RunData& run, float top, float left,
                      float right) {
  const float k = s.scale;
  c.text({left, top}, run.scenario,
         {24.0f * k, s.palette.ink, FontFace::kBold, HAlign::kLeft, VAlign::kTop});
  const std::string sub =
      std::to_string(run.robots.size()) + (run.robots.size() == 1 ? " robot" : " robots") +
      "  ·  t = " + formatNumber(run.tStart, 1) + " – " +
      formatNumber(std::max(run.tEnd, run.duration), 1) + " s" +
      (run.faults.empty() ? "" : "  ·  " + std::to_string(run.faults.size()) + " faults");
  c.text({left, top + 36.0f * k}, sub,
         {15.0f * k, s.palette.inkMuted, FontFace::kRegular, HAlign::kLeft, VAlign::kTop});

  // Legend, right-aligned, wrapping onto more rows when the entries do not fit.
  const TextStyle label{14.0f * k, s.palette.inkSecondary, FontFace::kRegular, HAlign::kLeft,
                        VAlign::kMiddle};
  struct Entry {
    std::string text;
    Color color;
    bool band;
  };
  std::vector<Entry> entries;
  if (run.robots.size() > kMaxDistinctRobots) {
    // A large team: one entry per role present.
    for (const char* role : {"leader", "intelligent", "simple"}) {
      const auto it = std::find_if(run.robots.begin(), run.robots.end(),
                                   [&](const auto& r) { return r.role == role; });
      if (it == run.robots.end()) {
        continue;
      }
      const auto count = std::count_if(run.robots.begin(), run.robots.end(),
                                       [&](const auto& r) { return r.role == role; });
      entries.push_back(
          {std::string(role) + " (" + std::to_string(count) + ")",
           robotColor(run, s.palette, static_cast<std::size_t>(it - run.robots.begin())), false});
    }
  } else {
    for (std::size_t i = 0; i < run.robots.size(); ++i) {
      const auto& r = run.robots[i];
      entries.push_back({"robot " + r.id + (r.role.empty() ? "" : " (" + r.role + ")"),
                         robotColor(run, s.palette, i), false});
    }
  }
  if (!run.faults.empty()) {
    entries.push_back({"fault window", s.palette.faultShade, true});
  }
  const float gap = 22.0f * k, swatch = 22.0f * k;
  const float maxWidth = 0.58f * (right - left);
  std::vector<std::vector<std::size_t>> rows(1);
  std::vector<float> rowWidth(1, 0.0f);
  std::vector<float> widths;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const float w = c.measure(entries[i].text, label.size) + swatch + 6.0f * k;
    widths.push_back(w);
    if (!rows.back().empty() && rowWidth.back() + gap + w > maxWidth) {
      rows.emplace_back();
      rowWidth.push_back(0.0f);
    }
    rowWidth.back() += (rows.back().empty() ? 0.0f : gap) + w;
    rows.back().push_back(i);
  }
  for (std::size_t row = 0; row < rows.size(); ++row) {
    const float y = top + (12.0f + 26.0f * static_cast<float>(row)) * k;
    float x = right - rowWidth[row];
    for (std::size_t i : rows[row]) {
      const Entry& e = entries[i];
      if (e.band) {
        c.rect({x, y - 7.0f * k}, {x + swatch, y + 7.0f * k}, e.color, 2.0f * k);
      } else {
        c.line({x, y}, {x + swatch, y}, {2.6f * k, e.color, Cap::kRound});
      }
      c.text({x + swatch + 6.0f * k, y}, e.text, label);
      x += widths[i] + gap;
    }
  }
}

void drawTrajectoryPanel(Canvas& c, const FigureStyle& s, const RunData& run, PanelBox box) {
  const float k = s.scale;
  panelTitle(c, s, box, "(a) Hand-point trajectories");
  PlotArea area;
  area.left = box.left + 72.0f * k;
  area.right = box.right - 12.0f * k;
  area.top = box.top + 64.0f * k;
  area.bottom = box.bottom - 62.0f * k;

  Range xr, yr;
  const double bodyReach = 0.5 * std::hypot(s.settings.robotLength, s.settings.robotWidth);
  for (const auto& r : run.robots) {
    for (std::size_t i = 0; i < r.t.size(); ++i) {
      xr.add(r.handX[i]);
      yr.add(r.handY[i]);
      xr.add(r.x[i] - bodyReach);
      xr.add(r.x[i] + bodyReach);
      yr.add(r.y[i] - bodyReach);
      yr.add(r.y[i] + bodyReach);
    }
  }
  if (!xr.valid()) {
    return;
  }
  // Equal scales on both axes: a circle must look like a circle.
  const double pad = 0.06 * std::max(xr.hi - xr.lo, yr.hi - yr.lo) + 0.05;
  double dx = xr.hi - xr.lo + 2 * pad, dy = yr.hi - yr.lo + 2 * pad;
  const double w = area.right - area.left, h = area.bottom - area.top;
  const double ppm = std::min(w / dx, h / dy);
  dx = w / ppm;
  dy = h / ppm;
  const double cx = 0.5 * (xr.lo + xr.hi), cy = 0.5 * (yr.lo + yr.hi);
  area.x0 = cx - 0.5 * dx;
  area.x1 = cx + 0.5 * dx;
  area.y0 = cy - 0.5 * dy;
  area.y1 = cy + 0.5 * dy;
  const double step = niceStep(std::max(dx, dy) / 7.0);
  axesFrame(c, s, area, step, step, "x (m)", "y (m)");

  c.setClip(area.clip());
  for (std::size_t i = 0; i < run.robots.size(); ++i) {
    const auto& r = run.robots[i];
    std::vector<Point> points;
    points.reserve(r.t.size());
    for (std::size_t j = 0; j < r.t.size(); ++j) {
      if (!std::isfinite(r.handX[j]) || !std::isfinite(r.handY[j])) {
        continue;
      }
      const Point p = area.map(r.handX[j], r.handY[j]);
      if (points.empty() || (p - points.back()).squaredNorm() > 0.36f) {
        points.push_back(p);
      }
    }
    // Many robots: thin, light paths, so that the team's sweep shows and not a tangle.
    const bool many = run.robots.size() > kMaxDistinctRobots;
    c.polyline(
        points,
        {(many ? 1.0f : 1.8f) * k,
         robotColor(run, s.palette, i).withAlpha(many ? 0.45f : 0.9f).over(Color::hex(0xFFFFFF)),
         Cap::kRound});
  }

  // The robots at three instants, each group labelled with its time.
  const RobotShape shape{s.settings.robotLength, s.settings.robotWidth, 0.10, 0.26};
  std::vector<Point> groupCentres;
  std::vector<float> groupTops;
  std::vector<double> groupTimes;
  for (int snap = 0; snap < 3; ++snap) {
    const double at = run.tStart + (std::max(run.tEnd, run.duration) - run.tStart) * snap / 3.0;
    float groupTop = std::numeric_limits<float>::infinity();
    Point groupCentre(0.0f, 0.0f);
    int count = 0;
    for (std::size_t i = 0; i < run.robots.size(); ++i) {
      const auto& r = run.robots[i];
      if (r.t.empty() || r.t.front() > at + 1e-9) {
        continue;
      }
      const std::size_t j = sampleAtOrBefore(r.t, at);
      if (!std::isfinite(r.x[j]) || !std::isfinite(r.y[j])) {
        continue;
      }
      const Point centre = area.map(r.x[j], r.y[j]);
      drawRobotBody(c, s.palette, centre, r.heading[j], static_cast<float>(ppm), shape,
                    robotColor(run, s.palette, i), !r.alive[j], k);
      groupTop = std::min(groupTop, centre.y() - static_cast<float>(bodyReach * ppm));
      groupCentre += centre;
      ++count;
    }
    if (count == 0) {
      continue;
    }
    groupCentres.push_back(groupCentre / static_cast<float>(count));
    groupTops.push_back(groupTop);
    groupTimes.push_back(at);
  }
  // Hand points and time labels over all the robots.
  c.nextLayer();
  for (int snap = 0; snap < 3; ++snap) {
    const double at = run.tStart + (std::max(run.tEnd, run.duration) - run.tStart) * snap / 3.0;
    for (std::size_t i = 0; i < run.robots.size(); ++i) {
      const auto& r = run.robots[i];
      if (r.t.empty() || r.t.front() > at + 1e-9) {
        continue;
      }
      const std::size_t j = sampleAtOrBefore(r.t, at);
      if (std::isfinite(r.handX[j])) {
        c.disc(area.map(r.handX[j], r.handY[j]), 3.0f * k, s.palette.ink, Color::hex(0xFFFFFF),
               1.0f * k);
      }
    }
  }
  for (std::size_t g = 0; g < groupCentres.size(); ++g) {
    const Point groupCentre = groupCentres[g];
    const float groupTop = groupTops[g];
    const double at = groupTimes[g];
    c.text({groupCentre.x(), groupTop - 8.0f * k}, "t = " + formatTick(at, 1) + " s",
           {13.0f * k, s.palette.ink, FontFace::kBold, HAlign::kCentre, VAlign::kBottom,
            Color::hex(0xFFFFFF, 0.85f)});
  }
  c.setClip({});
}

void drawTimePanel(Canvas& c, const FigureStyle& s, const RunData& run, PanelBox box,
                   const char* title, const char* yLabel, const std::vector<TimeSeries>& series,
                   double scale, bool fromZero) {
  const float k = s.scale;
  panelTitle(c, s, box, title);
  PlotArea area;
  area.left = box.left + 72.0f * k;
  area.right = box.right - 12.0f * k;
  area.top = box.top + 64.0f * k;
  area.bottom = box.bottom - 62.0f * k;
  // The whole run: the records stop one sample short of the duration.
  area.x0 = run.tStart;
  area.x1 = std::max(run.tEnd, run.duration);
  if (area.x1 <= area.x0) {
    area.x1 = area.x0 + 1.0;
  }

  Range yr;
  if (fromZero) {
    yr.add(0.0);
  }
  for (const auto& ts : series) {
    for (double v : *ts.v) {
      yr.add(v * scale);
    }
  }
  if (!yr.valid()) {
    axesFrame(c, s, area, niceStep((area.x1 - area.x0) / 8.0), 1.0, "time (s)", yLabel);
    c.text({0.5f * (area.left + area.right), 0.5f * (area.top + area.bottom)},
           "not in this run's timeseries.csv",
           {15.0f * k, s.palette.inkMuted, FontFace::kRegular, HAlign::kCentre, VAlign::kMiddle});
    return;
  }
  if (yr.hi - yr.lo < 1e-9) {
    yr.hi = yr.lo + (fromZero ? 1.0 : 0.5), yr.lo -= fromZero ? 0.0 : 0.5;
  }
  const double yStep = niceStep((yr.hi - yr.lo) / 6.0);
  area.y0 = fromZero ? 0.0 : std::floor(yr.lo / yStep - 1e-9) * yStep;
  area.y1 = std::ceil(yr.hi / yStep - 1e-9) * yStep;
  if (area.y1 <= area.y0) {
    area.y1 = area.y0 + yStep;
  }

  faultBands(c, s, run, area);
  axesFrame(c, s, area, niceStep((area.x1 - area.x0) / 8.0), yStep, "time (s)", yLabel);
  c.setClip(area.clip());
  const bool many = series.size() > kMaxDistinctRobots;
  for (const auto& ts : series) {
    plotSeries(c, area, *ts.t, *ts.v,
               {(many ? 1.0f : 1.7f) * k, many ? ts.color.withAlpha(0.5f) : ts.color, Cap::kRound},
               scale);
  }
  c.setClip({});
}

}  // namespace formsim::render
