#include <formsim/render/figure.hpp>
#include <formsim/render/image.hpp>
#include <formsim/render/offscreen_context.hpp>
#include <formsim/render/scene_drawer.hpp>

#include <formsim/scenarios/output_files.hpp>

#include "canvas_renderer.hpp"
#include "vector_output.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

namespace formsim::render {
namespace {

/// The canvas drawn by the GL renderer in an off-screen context of its size.
bool rasterise(const Canvas& canvas, Image& image, std::string& error) {
  OffscreenContext context;
  if (!context.create(canvas.width(), canvas.height(), error)) {
    return false;
  }
  CanvasRenderer renderer;
  if (!renderer.init(&OffscreenContext::procAddress, error)) {
    return false;
  }
  renderer.render(canvas);
  image.width = canvas.width();
  image.height = canvas.height();
  const auto pixels = context.finishFrame();
  image.rgba.assign(pixels.begin(), pixels.end());
  renderer.release();
  return true;
}

// The figure's file, whole, in memory: one figure is at most a few megabytes, and the
// bytes then go through the one safe way formsim writes files.
bool encode(const Canvas& canvas, FigureFormat format, std::string& out, std::string& error) {
  switch (format) {
    case FigureFormat::kPng: {
      Image image;
      PngOptions png;
      png.compressionLevel = 6;  // one figure, kept: worth a smaller file
      std::vector<std::uint8_t> bytes;
      if (!rasterise(canvas, image, error) || !encodePng(image.rgba, image.width, image.height, png, bytes, error)) {
        return false;
      }
      out.assign(bytes.begin(), bytes.end());
      return true;
    }
    case FigureFormat::kSvg:
      out = svgDocument(canvas);
      return true;
    case FigureFormat::kPdf:
      return pdfDocument(canvas, out, error);
  }
  return false;
}

}  // namespace

std::optional<FigureFormat> figureFormatFor(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") {
    return FigureFormat::kPng;
  }
  if (ext == ".svg") {
    return FigureFormat::kSvg;
  }
  if (ext == ".pdf") {
    return FigureFormat::kPdf;
  }
  return std::nullopt;
}

Figure::Figure() : atlas_(std::make_unique<FontAtlas>()), canvas_(atlas_.get()) {}
Figure::~Figure() = default;

bool Figure::open(int width, int height, Color background, std::string& error,
                  const std::vector<std::filesystem::path>& fontDirs) {
  std::vector<std::filesystem::path> dirs = fontDirs;
  for (auto& d : defaultFontDirs()) {
    dirs.push_back(std::move(d));
  }
  if (!atlas_->open(dirs, error)) {
    return false;
  }
  canvas_.reset(width, height, background);
  return true;
}

bool Figure::write(const std::filesystem::path& path, std::string& error) const {
  const auto format = figureFormatFor(path);
  if (!format) {
    error = "cannot tell the format of " + path.string() + ": name it .png, .svg or .pdf";
    return false;
  }
  std::string bytes;
  if (!encode(canvas_, *format, bytes, error)) return false;
  return scenarios::writeFileAtomically(path, bytes, error);
}

}  // namespace formsim::render
