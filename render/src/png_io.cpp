#include <formsim/render/image.hpp>
#include <formsim/scenarios/output_files.hpp>

#include <png.h>
#include <zlib.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

namespace formsim::render {
namespace {

struct PngErrorState {
  std::string message;
};

void onPngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  if (state != nullptr) {
    state->message = message;
  }
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}

void appendBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

void flushNothing(png_structp) {}

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f != nullptr) {
      std::fclose(f);
    }
  }
};


// libpng reports errors by longjmp to the setjmp below. The calls that may jump are kept in
// these functions, which hold no C++ objects of their own, so that a jump skips no
// destructor and clobbers no local the caller still uses.

bool writeImage(png_structp png, png_infop info, int width, int height, const PngOptions& options,
                std::vector<std::uint8_t>& out, png_const_bytep* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, &out, appendBytes, flushNothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               options.alpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // Frames are written once and read rarely: fast compression, no row filters.
  png_set_compression_level(png, options.compressionLevel);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_compression_buffer_size(png, 1 << 17);
  png_write_info(png, info);
  if (!options.alpha) {
    png_set_filler(png, 0, PNG_FILLER_AFTER);  // drop the 4th byte of each pixel
  }
  png_write_image(png, const_cast<png_bytepp>(rows));
  png_write_end(png, nullptr);
  return true;
}

// Reads the header of a file whose 8 signature bytes were read, and sets up the
// transformations that hand back 8-bit RGBA whatever the file holds.
bool readInfo(png_structp png, png_infop info, std::FILE* file, int& width, int& height) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  width = static_cast<int>(png_get_image_width(png, info));
  height = static_cast<int>(png_get_image_height(png, info));
  return true;
}

bool readRows(png_structp png, png_bytep* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

}  // namespace

bool encodePng(std::span<const std::uint8_t> rgba, int width, int height, const PngOptions& options,
               std::vector<std::uint8_t>& out, std::string& error) {
  if (width <= 0 || height <= 0 || rgba.size() < static_cast<std::size_t>(width) * height * 4) {
    error = "image buffer does not match its size";
    return false;
  }
  out.clear();
  PngErrorState state;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, onPngError, onPngWarning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    error = "libpng could not allocate an encoder";
    return false;
  }
  std::vector<png_const_bytep> rows(static_cast<std::size_t>(height));
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y) {
    rows[static_cast<std::size_t>(y)] = rgba.data() + stride * y;
  }
  out.reserve(stride * height / 8);
  const bool written = writeImage(png, info, width, height, options, out, rows.data());
  png_destroy_write_struct(&png, &info);
  if (!written) {
    error = "PNG encoding failed: " + state.message;
    return false;
  }
  return true;
}

bool writePng(const std::filesystem::path& path, const Image& image, const PngOptions& options,
              std::string& error) {
  std::vector<std::uint8_t> bytes;
  if (!encodePng(image.rgba, image.width, image.height, options, bytes, error)) {
    return false;
  }
  // Whole or not at all, never through a link planted at a temporary name.
  return scenarios::writeFileAtomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), error);
}

bool readPng(const std::filesystem::path& path, Image& image, std::string& error) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) {
    error = "cannot open " + path.string() + ": " + std::strerror(errno);
    return false;
  }
  png_byte signature[8];
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    error = path.string() + " is not a PNG file";
    return false;
  }
  PngErrorState state;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, onPngError, onPngWarning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    error = "libpng could not allocate a decoder";
    return false;
  }
  int width = 0, height = 0;
  bool decoded = readInfo(png, info, file.get(), width, height);
  std::vector<png_bytep> rows;
  if (decoded) {
    image.resize(width, height);
    rows.resize(static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y) {
      rows[static_cast<std::size_t>(y)] =
          image.rgba.data() + static_cast<std::size_t>(y) * width * 4;
    }
    decoded = readRows(png, rows.data());
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (!decoded) {
    error = "cannot decode " + path.string() + ": " + state.message;
    return false;
  }
  return true;
}

}  // namespace formsim::render
