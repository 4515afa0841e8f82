#pragma once
// An RGBA8 image, top row first, and PNG files through libpng.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace formsim::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  ///< width*height*4 bytes, top row first

  void resize(int w, int h) {
    width = w;
    height = h;
    rgba.resize(static_cast<std::size_t>(w) * h * 4);
  }
  const std::uint8_t* pixel(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  }
};

struct PngOptions {
  int compressionLevel = 1;  ///< zlib 0..9; 1 is several times faster than the default for frames
  bool alpha = false;        ///< keep the alpha channel; frames are opaque, so RGB saves a quarter
};

/// Encodes `rgba` (width*height*4 bytes, top row first) as PNG bytes, rows unfiltered.
bool encodePng(std::span<const std::uint8_t> rgba, int width, int height, const PngOptions& options,
               std::vector<std::uint8_t>& out, std::string& error);
/// Encodes and writes a file.
bool writePng(const std::filesystem::path& path, const Image& image, const PngOptions& options,
              std::string& error);
/// Reads any PNG libpng understands into RGBA8.
bool readPng(const std::filesystem::path& path, Image& image, std::string& error);

}  // namespace formsim::render
