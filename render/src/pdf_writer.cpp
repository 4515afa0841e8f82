// PDF of a canvas through cairo: the vector items as cairo paths, and text as glyphs of
// the canvas's own font file, placed at the canvas's pen positions, with the string and
// its clusters attached so that the PDF's text can be selected and searched.

#include "vector_output.hpp"
#include "vector_scene.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H
#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo.h>

#include <array>
#include <memory>

namespace formsim::render {
namespace {

/// cairo keeps font faces in caches that may outlive this call, and each holds an FT_Face
/// of this library, so the library is made once and lives as long as the process.
FT_Library freetype() {
  static FT_Library library = [] {
    FT_Library l = nullptr;
    return FT_Init_FreeType(&l) == 0 ? l : nullptr;
  }();
  return library;
}

/// A cairo face for a font file; the FT_Face is freed when cairo lets go of the face.
cairo_font_face_t* fontFace(const std::filesystem::path& file, std::string& error) {
  FT_Face face = nullptr;
  if (freetype() == nullptr || FT_New_Face(freetype(), file.c_str(), 0, &face) != 0) {
    error = "cannot open the font " + file.string() + " for the PDF";
    return nullptr;
  }
  cairo_font_face_t* cairoFace = cairo_ft_font_face_create_for_ft_face(face, 0);
  static cairo_user_data_key_t key;
  if (cairo_font_face_set_user_data(cairoFace, &key, face, [](void* f) {
        FT_Done_Face(static_cast<FT_Face>(f));
      }) != CAIRO_STATUS_SUCCESS) {
    cairo_font_face_destroy(cairoFace);
    FT_Done_Face(face);
    error = "cairo cannot hold the font " + file.string();
    return nullptr;
  }
  return cairoFace;
}

void tracePath(cairo_t* cr, const std::vector<PathOp>& path) {
  cairo_new_path(cr);
  for (const PathOp& op : path) {
    switch (op.kind) {
      case PathOp::Kind::kMove:
        cairo_move_to(cr, op.x, op.y);
        break;
      case PathOp::Kind::kLine:
        cairo_line_to(cr, op.x, op.y);
        break;
      case PathOp::Kind::kArc:
        cairo_arc(cr, op.x, op.y, op.r, op.a0, op.a1);
        break;
      case PathOp::Kind::kClose:
        cairo_close_path(cr);
        break;
    }
  }
}

void source(cairo_t* cr, Color c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void strokeItem(cairo_t* cr, const VectorItem& item) {
  tracePath(cr, item.path);
  source(cr, item.color);
  cairo_set_line_width(cr, item.width);
  cairo_set_line_cap(cr, item.roundCap ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  if (item.gap > 0.0f) {
    const double pattern[2] = {item.dash, item.gap};
    cairo_set_dash(cr, pattern, 2, item.dashOffset);
  } else {
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  cairo_stroke(cr);
}

/// The run's glyphs as cairo shapes them from its string, moved to the canvas's pen
/// positions (one glyph per code point in DejaVu Sans; otherwise cairo's own advances
/// from the anchor are kept).
void textItem(cairo_t* cr, const Canvas& canvas, const TextRun& run) {
  const std::string_view text = canvas.runText(run);
  const auto pens = canvas.runPens(run);
  cairo_set_font_size(cr, run.size);
  source(cr, run.color);
  cairo_scaled_font_t* font = cairo_get_scaled_font(cr);
  cairo_glyph_t* glyphs = nullptr;
  cairo_text_cluster_t* clusters = nullptr;
  int glyphCount = 0, clusterCount = 0;
  cairo_text_cluster_flags_t flags{};
  const double x0 = pens.empty() ? run.anchor.x() : pens.front();
  if (cairo_scaled_font_text_to_glyphs(font, x0, run.anchor.y(), text.data(),
                                       static_cast<int>(text.size()), &glyphs, &glyphCount,
                                       &clusters, &clusterCount, &flags) != CAIRO_STATUS_SUCCESS) {
    return;
  }
  if (static_cast<std::size_t>(glyphCount) == pens.size()) {
    for (int i = 0; i < glyphCount; ++i) {
      glyphs[i].x = pens[static_cast<std::size_t>(i)];
    }
  }
  cairo_show_text_glyphs(cr, text.data(), static_cast<int>(text.size()), glyphs, glyphCount,
                         clusters, clusterCount, flags);
  cairo_glyph_free(glyphs);
  cairo_text_cluster_free(clusters);
}

struct CairoDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
  void operator()(cairo_t* c) const { cairo_destroy(c); }
  void operator()(cairo_font_face_t* f) const { cairo_font_face_destroy(f); }
};

using FontFaces = std::array<std::unique_ptr<cairo_font_face_t, CairoDeleter>, 2>;

/// The scene's items in order, each under its clip.
void drawItems(cairo_t* cr, const Canvas& canvas, const VectorScene& scene,
               const FontFaces& faces) {
  int clip = -1;
  for (const VectorItem& item : scene.items) {
    if (item.clip != clip) {
      cairo_reset_clip(cr);
      if (item.clip >= 0) {
        const ClipRect& c = scene.clips[static_cast<std::size_t>(item.clip)];
        cairo_rectangle(cr, c.x, c.y, c.width, c.height);
        cairo_clip(cr);
      }
      clip = item.clip;
    }
    switch (item.kind) {
      case VectorItem::Kind::kFill:
        tracePath(cr, item.path);
        source(cr, item.color);
        cairo_set_fill_rule(cr, item.evenOdd ? CAIRO_FILL_RULE_EVEN_ODD : CAIRO_FILL_RULE_WINDING);
        cairo_fill(cr);
        break;
      case VectorItem::Kind::kStroke:
        strokeItem(cr, item);
        break;
      case VectorItem::Kind::kText: {
        const TextRun& run = canvas.textRuns()[item.textRun];
        cairo_set_font_face(cr, faces[static_cast<int>(run.face)].get());
        textItem(cr, canvas, run);
        break;
      }
    }
  }
}

// cairo hands the document over in pieces; they go to memory, and the caller writes the
// whole through the one safe path for files.
cairo_status_t appendPdfBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

bool pdfDocument(const Canvas& canvas, std::string& out, std::string& error) {
  const VectorScene scene = vectorScene(canvas);
  FontFaces faces;
  if (canvas.atlas() != nullptr && !canvas.textRuns().empty()) {
    for (FontFace face : {FontFace::kRegular, FontFace::kBold}) {
      faces[static_cast<int>(face)].reset(fontFace(canvas.atlas()->fontFile(face), error));
      if (!faces[static_cast<int>(face)]) {
        return false;
      }
    }
  }
  constexpr double kPointsPerPixel = 0.75;  // 96 px to the inch
  out.clear();
  std::unique_ptr<cairo_surface_t, CairoDeleter> surface(cairo_pdf_surface_create_for_stream(
      appendPdfBytes, &out, scene.width * kPointsPerPixel, scene.height * kPointsPerPixel));
  std::unique_ptr<cairo_t, CairoDeleter> context(cairo_create(surface.get()));
  cairo_t* cr = context.get();
  cairo_scale(cr, kPointsPerPixel, kPointsPerPixel);
  source(cr, scene.background);
  cairo_paint(cr);

  drawItems(cr, canvas, scene, faces);
  const cairo_status_t drawn = cairo_status(cr);
  context.reset();
  cairo_surface_finish(surface.get());
  if (drawn != CAIRO_STATUS_SUCCESS) {
    error = std::string("cannot draw the PDF: ") + cairo_status_to_string(drawn);
    return false;
  }
  if (const cairo_status_t status = cairo_surface_status(surface.get());
      status != CAIRO_STATUS_SUCCESS) {
    error = std::string("cannot make the PDF: ") + cairo_status_to_string(status);
    return false;
  }
  return true;
}

}  // namespace formsim::render
