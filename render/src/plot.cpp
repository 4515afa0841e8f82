#include <formsim/render/image.hpp>
#include <formsim/render/offscreen_context.hpp>
#include <formsim/render/plot.hpp>
#include <formsim/render/scene_drawer.hpp>

#include "canvas_renderer.hpp"
#include "font_atlas.hpp"
#include "plot_panels.hpp"
#include "run_data.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace formsim::render {

bool plotRun(const std::filesystem::path& runDir, const std::filesystem::path& outPng,
             std::string& error, const PlotSettings& settings) {
  RunData run;
  if (!loadRun(runDir, settings.handOffset, run, error)) {
    return false;
  }
  // A robot that is not alive has no estimate worth plotting: gaps, not a runaway line.
  for (auto& r : run.robots) {
    for (std::size_t i = 0; i < r.t.size(); ++i) {
      if (r.alive[i]) {
        continue;
      }
      r.estimationErrorM[i] = std::nan("");
      r.estimationErrorRad[i] = std::nan("");
    }
  }

  FontAtlas atlas;
  std::vector<std::filesystem::path> fontDirs = settings.fontDirs;
  for (auto& d : defaultFontDirs()) {
    fontDirs.push_back(std::move(d));
  }
  if (!atlas.open(fontDirs, error)) {
    return false;
  }
  OffscreenContext context;
  if (!context.create(settings.width, settings.height, error)) {
    return false;
  }
  CanvasRenderer renderer;
  if (!renderer.init(&OffscreenContext::procAddress, error)) {
    return false;
  }

  Canvas c(&atlas);
  const Palette& palette = defaultPalette();
  c.reset(settings.width, settings.height, Color::hex(0xFFFFFF));
  const float k =
      std::clamp(std::min(settings.width / 1600.0f, settings.height / 1200.0f), 0.4f, 4.0f);
  const FigureStyle style{palette, settings, k};
  const float margin = 36.0f * k, header = 96.0f * k, gutter = 28.0f * k;
  drawFigureHeader(c, style, run, 26.0f * k, margin, settings.width - margin);

  // A 2 x 2 grid of panels below the header.
  const float top = header + 12.0f * k;
  const float panelW = (settings.width - 2 * margin - gutter) / 2.0f;
  const float panelH = (settings.height - top - margin - gutter) / 2.0f;
  const auto box = [&](int col, int row) {
    const float l = margin + col * (panelW + gutter), t = top + row * (panelH + gutter);
    return PanelBox{l, t, l + panelW, t + panelH};
  };

  drawTrajectoryPanel(c, style, run, box(0, 0));
  std::vector<TimeSeries> formation;
  if (run.hasFormation) {
    formation.push_back({&run.teamT, &run.formationError, palette.ink});
  }
  drawTimePanel(c, style, run, box(1, 0), "(b) Relative position (formation) error", "error (cm)",
                formation, 100.0, true);
  std::vector<TimeSeries> position, orientation;
  for (std::size_t i = 0; i < run.robots.size(); ++i) {
    const auto& r = run.robots[i];
    const Color color = robotColor(run, palette, i);
    if (run.hasEstimationM) {
      position.push_back({&r.t, &r.estimationErrorM, color});
    }
    if (run.hasEstimationRad) {
      orientation.push_back({&r.t, &r.estimationErrorRad, color});
    }
  }
  drawTimePanel(c, style, run, box(0, 1), "(c) Virtual-centre position estimation error",
                "error (cm)", position, 100.0, true);
  drawTimePanel(c, style, run, box(1, 1), "(d) Orientation estimation error", "error (rad)",
                orientation, 1.0, false);

  renderer.render(c);
  Image image;
  image.width = settings.width;
  image.height = settings.height;
  const auto pixels = context.finishFrame();
  image.rgba.assign(pixels.begin(), pixels.end());
  renderer.release();

  // Written beside the target and renamed, so a reader never sees half a figure.
  if (const auto parent = outPng.parent_path(); !parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
  }
  const std::filesystem::path partial =
      outPng.string() + ".partial-" + std::to_string(::getpid()) + ".png";
  PngOptions png;
  png.compressionLevel = 6;  // one figure, kept: worth a smaller file
  if (!writePng(partial, image, png, error)) {
    std::error_code ec;
    std::filesystem::remove(partial, ec);
    return false;
  }
  std::error_code ec;
  std::filesystem::rename(partial, outPng, ec);
  if (ec) {
    error = "cannot rename " + partial.string() + " to " + outPng.string() + ": " + ec.message();
    std::filesystem::remove(partial, ec);
    return false;
  }
  return true;
}

}  // namespace formsim::render
