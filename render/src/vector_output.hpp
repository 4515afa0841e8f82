#pragma once
// Vector output of a Canvas (vector_scene.hpp says how shapes become paths): SVG written
// by hand, because cairo's SVG surface turns text into glyph outlines and the point of
// SVG here is text a reader can search and a journal can restyle; PDF through cairo,
// which embeds the font subset the glyphs come from.

#include <formsim/render/canvas.hpp>

#include <filesystem>
#include <string>

namespace formsim::render {

/// The canvas as an SVG document, one user unit per pixel: shapes as paths, text as
/// <text> elements in DejaVu Sans anchored where the canvas put them.
std::string svgDocument(const Canvas& canvas);

/// The canvas as a one-page PDF at 96 px to the inch (0.75 pt per px), with the canvas's
/// font embedded and every glyph where the canvas laid it out, in `out`. False with a
/// message when cairo or the font fails.
bool pdfDocument(const Canvas& canvas, std::string& out, std::string& error);

}  // namespace formsim::render
