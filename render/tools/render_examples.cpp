// Writes the example images of docs/rendering.md from the synthetic scenes:
//   formsim_render_examples OUT_DIR
// -> OUT_DIR/frame_box_faults.png, frame_box_new_leader.png, frame_grid_100.png,
//    figure_synthetic.png (and the made-up run it plots, OUT_DIR/synthetic_run/).

#include <formsim/render/image.hpp>
#include <formsim/render/offscreen_context.hpp>
#include <formsim/render/plot.hpp>
#include <formsim/render/scene_drawer.hpp>
#include <formsim/render/synthetic_scene.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

using namespace formsim::render;

namespace {

bool frame(OffscreenContext& context, SceneDrawer& drawer, const SyntheticSceneOptions& options,
           const std::filesystem::path& out, std::string& error) {
  drawer.camera().reset();
  drawer.draw(syntheticSnapshot(options), context.width(), context.height());
  Image image;
  image.width = context.width();
  image.height = context.height();
  const auto pixels = context.finishFrame();
  image.rgba.assign(pixels.begin(), pixels.end());
  PngOptions png;
  png.compressionLevel = 9;
  return writePng(out, image, png, error);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out);
  std::string error;
  OffscreenContext context;
  SceneDrawer drawer;
  if (!context.create(1280, 720, error) || !drawer.init(&OffscreenContext::procAddress, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  const std::string device = context.description();
  SyntheticSceneOptions box;
  box.t = 12.0;
  bool ok = frame(context, drawer, box, out / "frame_box_faults.png", error);
  box.t = 34.0;
  ok = ok && frame(context, drawer, box, out / "frame_box_new_leader.png", error);
  SyntheticSceneOptions grid;
  grid.robots = 100;
  grid.t = 12.0;
  grid.name = "grid_100_robots";
  ok = ok && frame(context, drawer, grid, out / "frame_grid_100.png", error);
  drawer.release();
  ok = ok && writeSyntheticRun(out / "synthetic_run", box, 0.05, error);
  ok = ok && plotRun(out / "synthetic_run", out / "figure_synthetic.png", error);
  if (!ok) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote examples to %s (%s)\n", out.c_str(), device.c_str());
  return 0;
}
