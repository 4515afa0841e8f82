// The strip chart in the frame's corner: formation and estimation error of the team
// over the whole run so far, with the fault windows shaded and a cursor at "now".

#include "axes.hpp"
#include "scene_layers.hpp"

#include <algorithm>
#include <cmath>

namespace formsim::render {

void drawStripChart(SceneContext& s, const OverlayLayout& layout) {
  if (!layout.chart) {
    return;
  }
  Canvas& c = s.canvas;
  const Palette& p = s.palette;
  const float ui = s.ui;
  const auto& snap = s.snapshot;
  const auto& h = s.history;
  drawCard(c, p, layout.chartMin, layout.chartMax, ui);  // opens a layer for the chart

  const float pad = 12.0f * ui;
  const float top = layout.chartMin.y() + pad;
  c.text({layout.chartMin.x() + pad, top}, "Team error (cm)",
         {12.5f * ui, p.ink, FontFace::kBold, HAlign::kLeft, VAlign::kTop});
  // Series keys on the title line, right-aligned.
  const TextStyle key{11.0f * ui, p.inkSecondary, FontFace::kRegular, HAlign::kRight,
                      VAlign::kMiddle};
  float x = layout.chartMax.x() - pad;
  const float keyY = top + 7.0f * ui;
  for (auto [name, color] :
       {std::pair{"estimation", p.estimationSeries}, std::pair{"formation", p.formationSeries}}) {
    x -= c.text({x, keyY}, name, key) + 6.0f * ui;
    c.line({x - 14.0f * ui, keyY}, {x, keyY}, {2.2f * ui, color, Cap::kRound});
    x -= 26.0f * ui;
  }

  // Data ranges: the whole run on x, so the curve grows instead of scrolling.
  const double tEnd = std::max({snap.duration, snap.t, h.t.empty() ? 0.0 : h.t.back(), 1e-3});
  double yMax = 0.0;
  const std::size_t n = std::min({h.t.size(), h.formationError.size(), h.estimationError.size()});
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isfinite(h.formationError[i])) {
      yMax = std::max(yMax, h.formationError[i]);
    }
    if (std::isfinite(h.estimationError[i])) {
      yMax = std::max(yMax, h.estimationError[i]);
    }
  }
  yMax = std::max(yMax * 100.0 * 1.08, 0.5);  // cm, at least half a centimetre of scale
  const double yStep = niceStep(yMax / 3.5);
  yMax = std::ceil(yMax / yStep - 1e-9) * yStep;

  PlotArea area;
  area.left = layout.chartMin.x() + pad + 28.0f * ui;
  area.right = layout.chartMax.x() - pad;
  area.top = top + 24.0f * ui;
  area.bottom = layout.chartMax.y() - pad - 16.0f * ui;
  area.x0 = 0.0;
  area.x1 = tEnd;
  area.y0 = 0.0;
  area.y1 = yMax;

  for (const auto& f : snap.faults) {
    const double t0 = std::clamp(f.tStart, 0.0, tEnd),
                 t1 = f.tEnd < 0.0 ? tEnd : std::clamp(f.tEnd, 0.0, tEnd);
    if (t1 <= t0 && f.tEnd >= 0.0) {
      continue;
    }
    const float xa = area.map(t0, 0).x(), xb = std::max(area.map(t1, 0).x(), xa + 1.5f);
    c.pixelRect({xa, area.top}, {xb, area.bottom}, p.faultShade);
  }

  const TextStyle tickStyle{10.0f * ui, p.inkMuted, FontFace::kRegular, HAlign::kRight,
                            VAlign::kMiddle};
  const int yDecimals = decimalsFor(yStep);
  for (double v : ticks(0.0, yMax, yStep)) {
    const float py = std::round(area.map(0, v).y());
    c.pixelRect({area.left, py}, {area.right, py + 1.0f},
                v == 0.0 ? p.cardBorder.mix(p.inkMuted, 0.3f) : p.gridMinor);
    c.text({area.left - 6.0f * ui, py + 0.5f}, formatTick(v, yDecimals), tickStyle);
  }
  const double tStep = niceStep(tEnd / 5.0);
  TextStyle tStyle = tickStyle;
  tStyle.h = HAlign::kCentre;
  tStyle.v = VAlign::kTop;
  const int tDecimals = decimalsFor(tStep);
  for (double t : ticks(0.0, tEnd, tStep)) {
    const Point at = area.map(t, 0.0);
    tStyle.h = t == 0.0 ? HAlign::kLeft
                        : (area.right - at.x() < 12.0f * ui ? HAlign::kRight : HAlign::kCentre);
    c.text({at.x(), area.bottom + 4.0f * ui}, formatTick(t, tDecimals) + " s", tStyle);
  }

  c.setClip(area.clip());
  plotSeries(c, area, h.t, h.estimationError, {1.6f * ui, p.estimationSeries, Cap::kRound}, 100.0);
  plotSeries(c, area, h.t, h.formationError, {1.6f * ui, p.formationSeries, Cap::kRound}, 100.0);
  c.setClip({});
  // "Now": a dashed cursor over the plot.
  const float now = std::round(area.map(std::clamp(snap.t, 0.0, tEnd), 0).x()) + 0.5f;
  c.line({now, area.top - 2.0f * ui}, {now, area.bottom},
         {1.0f, p.inkSecondary, Cap::kButt, 3.0f * ui, 2.0f * ui});
}

}  // namespace formsim::render
