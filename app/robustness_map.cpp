#include "robustness_map.hpp"

#include "atomic_file.hpp"

#ifdef FORMSIM_HAVE_MAP
#include <ft2build.h>
#include FT_FREETYPE_H
#include <png.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace formsim::app {

#ifndef FORMSIM_HAVE_MAP

bool writeRobustnessMap(const scenarios::RobustnessCells&, const std::string&, const std::string&, std::string& error) {
  error = "this formsim was built without libpng and FreeType";
  return false;
}

#else

namespace {

using Rgb = std::array<std::uint8_t, 3>;

// Viridis at five stops: dark violet (0 % pass) to yellow (100 %); readable in grey and
// by people with red-green colour blindness.
Rgb rampColour(double rate) {
  static const double kStops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  const double x = std::clamp(rate, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(x));
  const double f = x - i;
  Rgb c{};
  for (int k = 0; k < 3; ++k) c[k] = static_cast<std::uint8_t>(std::lround(kStops[i][k] + f * (kStops[i + 1][k] - kStops[i][k])));
  return c;
}

struct Canvas {
  int width, height;
  std::vector<std::uint8_t> rgb;
  Canvas(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 255) {}
  void blend(int x, int y, const Rgb& c, double alpha) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
    for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(std::lround(p[k] + alpha * (c[k] - p[k])));
  }
  void fill(int x0, int y0, int w, int h, const Rgb& c) {
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x) blend(x, y, c, 1.0);
  }
  void frame(int x0, int y0, int w, int h, const Rgb& c) {
    fill(x0, y0, w, 1, c);
    fill(x0, y0 + h - 1, w, 1, c);
    fill(x0, y0, 1, h, c);
    fill(x0 + w - 1, y0, 1, h, c);
  }
};

std::vector<std::uint32_t> codePoints(const std::string& text) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    int extra = c < 0x80 ? 0 : c < 0xE0 ? 1 : c < 0xF0 ? 2 : 3;
    std::uint32_t cp = extra == 0 ? c : extra == 1 ? (c & 0x1F) : extra == 2 ? (c & 0x0F) : (c & 0x07);
    for (int k = 1; k <= extra && i + k < text.size(); ++k) cp = (cp << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3F);
    out.push_back(cp);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

class Font {
 public:
  ~Font() {
    if (face_) FT_Done_Face(face_);
    if (library_) FT_Done_FreeType(library_);
  }
  bool open(std::string& error) {
    if (FT_Init_FreeType(&library_) != 0) {
      error = "FreeType does not start";
      return false;
    }
    std::vector<std::filesystem::path> places;
#ifdef FORMSIM_ASSET_DIR
    places.emplace_back(std::filesystem::path(FORMSIM_ASSET_DIR) / "fonts");
#endif
    for (const char* dir : {"/usr/share/fonts/truetype/dejavu", "/usr/share/fonts/TTF", "/usr/share/fonts/dejavu",
                            "/usr/local/share/fonts", "/usr/share/fonts/truetype"})
      places.emplace_back(dir);
    for (const auto& dir : places)
      if (FT_New_Face(library_, (dir / "DejaVuSans.ttf").c_str(), 0, &face_) == 0) return true;
    error = "font DejaVuSans.ttf not found (install fonts-dejavu-core)";
    return false;
  }
  int width(const std::string& text, int size) {
    FT_Set_Pixel_Sizes(face_, 0, static_cast<FT_UInt>(size));
    long w = 0;
    for (std::uint32_t cp : codePoints(text))
      if (FT_Load_Char(face_, cp, FT_LOAD_DEFAULT) == 0) w += face_->glyph->advance.x >> 6;
    return static_cast<int>(w);
  }
  /// Draws `text` with its baseline at y; `align` 0 left, 1 centre, 2 right of x.
  void draw(Canvas& canvas, const std::string& text, int x, int y, int size, const Rgb& colour, int align = 0) {
    if (align) x -= width(text, size) * align / 2;
    FT_Set_Pixel_Sizes(face_, 0, static_cast<FT_UInt>(size));
    for (std::uint32_t cp : codePoints(text)) {
      if (FT_Load_Char(face_, cp, FT_LOAD_RENDER) != 0) continue;
      const FT_GlyphSlot g = face_->glyph;
      for (unsigned row = 0; row < g->bitmap.rows; ++row)
        for (unsigned col = 0; col < g->bitmap.width; ++col) {
          const std::uint8_t a = g->bitmap.buffer[row * static_cast<unsigned>(g->bitmap.pitch) + col];
          if (a) canvas.blend(x + g->bitmap_left + static_cast<int>(col), y - g->bitmap_top + static_cast<int>(row),
                              colour, a / 255.0);
        }
      x += static_cast<int>(g->advance.x >> 6);
    }
  }

 private:
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
};

bool encodePng(const Canvas& canvas, std::string& out, std::string& error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    error = "libpng does not start";
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    error = "libpng failed to encode the map";
    return false;
  }
  png_set_write_fn(
      png, &out,
      [](png_structp p, png_bytep data, png_size_t n) {
        static_cast<std::string*>(png_get_io_ptr(p))->append(reinterpret_cast<const char*>(data), n);
      },
      nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(canvas.width), static_cast<png_uint_32>(canvas.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < canvas.height; ++y)
    png_write_row(png, const_cast<png_bytep>(&canvas.rgb[static_cast<std::size_t>(y) * canvas.width * 3]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// The text, shortened with an ellipsis to fit `maxWidth` px.
std::string fit(Font& font, const std::string& text, int size, int maxWidth) {
  if (font.width(text, size) <= maxWidth) return text;
  std::string base = text;
  while (!base.empty()) {
    while (!base.empty() && (static_cast<unsigned char>(base.back()) & 0xC0) == 0x80) base.pop_back();
    if (!base.empty()) base.pop_back();  // the character's first byte
    if (font.width(base + "\u2026", size) <= maxWidth) break;
  }
  return base + "\u2026";
}

}  // namespace

bool writeRobustnessMap(const scenarios::RobustnessCells& cells, const std::string& title, const std::string& pngPath,
                        std::string& error) {
  Font font;
  if (!font.open(error)) return false;
  const Rgb ink{30, 30, 30}, grey{205, 205, 205}, white{255, 255, 255};
  const int nx = static_cast<int>(cells.xLabels.size()), ny = static_cast<int>(cells.yLabels.size());
  const int cell = std::clamp(720 / std::max(nx, ny), 36, 110);
  int yLabelWidth = 0;
  for (const std::string& l : cells.yLabels) yLabelWidth = std::max(yLabelWidth, font.width(l, 14));
  yLabelWidth = std::min(yLabelWidth, 220);
  const int left = 30 + yLabelWidth, top = 90, legendWidth = 150, bottom = 80;
  const int width = std::max(left + nx * cell + legendWidth, 480), height = top + ny * cell + bottom;
  Canvas canvas(width, height);

  font.draw(canvas, fit(font, title, 18, width - 20), 12, 30, 18, ink);
  font.draw(canvas, "pass rate of the runs in each cell (passed / runs)", 12, 54, 13, ink);
  if (!cells.yName.empty()) font.draw(canvas, fit(font, cells.yName, 14, left + 60), 12, top - 10, 14, ink);

  for (int y = 0; y < ny; ++y) {
    // The first y label at the bottom, as on a plot.
    const int py = top + (ny - 1 - y) * cell;
    font.draw(canvas, fit(font, cells.yLabels[static_cast<std::size_t>(y)], 14, yLabelWidth), left - 8,
              py + cell / 2 + 5, 14, ink, 2);
    for (int x = 0; x < nx; ++x) {
      const auto [passed, runs] = cells.cells[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
      const int px = left + x * cell;
      const double rate = runs > 0 ? static_cast<double>(passed) / runs : 0.0;
      const Rgb colour = runs > 0 ? rampColour(rate) : grey;
      canvas.fill(px, py, cell, cell, colour);
      canvas.frame(px, py, cell, cell, white);
      const double luminance = 0.299 * colour[0] + 0.587 * colour[1] + 0.114 * colour[2];
      const Rgb text = luminance > 140 ? ink : white;
      if (runs > 0) {
        char percent[16], counts[32];
        std::snprintf(percent, sizeof percent, "%.0f%%", 100.0 * rate);
        std::snprintf(counts, sizeof counts, "%d/%d", passed, runs);
        font.draw(canvas, percent, px + cell / 2, py + cell / 2 + (cell >= 50 ? 0 : 5), cell >= 50 ? 15 : 12, text, 1);
        if (cell >= 50) font.draw(canvas, counts, px + cell / 2, py + cell / 2 + 17, 11, text, 1);
      } else {
        font.draw(canvas, "no runs", px + cell / 2, py + cell / 2 + 4, 10, ink, 1);
      }
    }
  }
  for (int x = 0; x < nx; ++x)
    font.draw(canvas, fit(font, cells.xLabels[static_cast<std::size_t>(x)], 13, cell - 4), left + x * cell + cell / 2,
              top + ny * cell + 20, 13, ink, 1);
  font.draw(canvas, fit(font, cells.xName, 14, nx * cell), left + nx * cell / 2, top + ny * cell + 48, 14, ink, 1);

  // The legend: the colour ramp from 0 % (bottom) to 100 % (top), and the "no runs" grey.
  const int lx = left + nx * cell + 30, barHeight = std::max(100, std::min(ny * cell, 260));
  for (int i = 0; i < barHeight; ++i) canvas.fill(lx, top + i, 22, 1, rampColour(1.0 - static_cast<double>(i) / (barHeight - 1)));
  canvas.frame(lx, top, 22, barHeight, ink);
  font.draw(canvas, "100%", lx + 28, top + 6, 12, ink);
  font.draw(canvas, "50%", lx + 28, top + barHeight / 2 + 4, 12, ink);
  font.draw(canvas, "0%", lx + 28, top + barHeight, 12, ink);
  canvas.fill(lx, top + barHeight + 14, 22, 14, grey);
  font.draw(canvas, "no runs", lx + 28, top + barHeight + 26, 12, ink);

  std::string png;
  if (!encodePng(canvas, png, error)) return false;
  return writeFileAtomically(pngPath, png, error);
}

#endif

}  // namespace formsim::app
