#include "analysis/report/plot/png_image.h"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <new>
#include <stdexcept>

namespace eglider::plot {
namespace {

void validate(const IndexedImage& image) {
  if (image.width < 1 || image.height < 1) {
    throw std::invalid_argument("png: the image needs at least one pixel");
  }
  if (image.pixels.size() != static_cast<std::size_t>(image.width) * image.height) {
    throw std::invalid_argument("png: pixel count differs from width x height");
  }
  if (image.palette.empty() || image.palette.size() > 256) {
    throw std::invalid_argument("png: the palette needs 1 to 256 colours");
  }
  for (const std::uint8_t index : image.pixels) {
    if (index >= image.palette.size()) {
      throw std::invalid_argument("png: a pixel indexes past the palette");
    }
  }
  if (image.transparent_index >= static_cast<int>(image.palette.size())) {
    throw std::invalid_argument("png: the transparent index is past the palette");
  }
}

// What libpng's callbacks share with encode_png: plain data only, since libpng leaves them by
// longjmp.
struct PngSink {
  std::vector<std::uint8_t>* out = nullptr;
  char error[200] = {};
};

PngSink* sink_of(png_structp png) {
  return static_cast<PngSink*>(png_get_io_ptr(png));
}

// libpng's error callback must not return: it keeps the message and jumps back to write_png.
// The sink reaches it as the error pointer, which is set from png_create_write_struct on (the
// io pointer only later).
void on_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<PngSink*>(png_get_error_ptr(png));
  std::strncpy(sink->error, message, sizeof sink->error - 1);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}  // nothing libpng warns about applies here

// No exception may leave a callback into C code: an allocation failure becomes a libpng error,
// raised after the catch block has ended.
void append(png_structp png, png_bytep data, png_size_t length) {
  bool out_of_memory = false;
  try {
    sink_of(png)->out->insert(sink_of(png)->out->end(), data, data + length);
  } catch (const std::bad_alloc&) {
    out_of_memory = true;
  }
  if (out_of_memory) {
    png_error(png, "out of memory for the encoded image");
  }
}

void flush_nothing(png_structp) {}

// The libpng calls, in a frame of their own that holds no C++ object: an error longjmps back to
// the setjmp here, skipping only libpng's frames and this one's callees. Everything with a
// destructor lives in encode_png, which calls this. False on a libpng error (the message is in
// the sink).
bool write_png(png_structp png, png_infop info, PngSink* sink, const IndexedImage& image,
               const png_color* palette, const png_byte* alpha, int alpha_count, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) {
    return false;
  }
  png_set_write_fn(png, sink, append, flush_nothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_PALETTE,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_PLTE(png, info, palette, static_cast<int>(image.palette.size()));
  if (alpha_count > 0) {
    png_set_tRNS(png, info, alpha, alpha_count, nullptr);
  }
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_compression_level(png, Z_BEST_COMPRESSION);
  png_set_rows(png, info, rows);
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  return true;
}

// png_destroy_write_struct on every way out of encode_png.
struct PngWriter {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngWriter() { png_destroy_write_struct(&png, &info); }
};

}  // namespace

std::vector<std::uint8_t> encode_png(const IndexedImage& image) {
  validate(image);
  std::vector<png_color> palette;
  for (const Color color : image.palette) {
    palette.push_back({color.r, color.g, color.b});
  }
  // Alpha for entries 0 .. transparent_index; later entries stay opaque.
  std::vector<png_byte> alpha;
  if (image.transparent_index >= 0) {
    alpha.assign(static_cast<std::size_t>(image.transparent_index) + 1, 255);
    alpha.back() = 0;
  }
  // libpng reads the rows and never writes them.
  std::vector<png_bytep> rows;
  for (int row = 0; row < image.height; ++row) {
    rows.push_back(const_cast<png_bytep>(image.pixels.data()) +
                   static_cast<std::ptrdiff_t>(row) * image.width);
  }
  std::vector<std::uint8_t> png;
  PngSink sink;
  sink.out = &png;

  PngWriter writer;
  writer.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  if (writer.png == nullptr) {
    throw std::runtime_error("png: libpng could not start an encoder");
  }
  writer.info = png_create_info_struct(writer.png);
  if (writer.info == nullptr) {
    throw std::runtime_error("png: libpng could not start an encoder");
  }
  if (!write_png(writer.png, writer.info, &sink, image, palette.data(), alpha.data(),
                 static_cast<int>(alpha.size()), rows.data())) {
    throw std::runtime_error(std::string("png: libpng could not encode the image: ") + sink.error);
  }
  return png;
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string text;
  text.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t count = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t group = static_cast<std::uint32_t>(bytes[i]) << 16;
    if (count > 1) {
      group |= static_cast<std::uint32_t>(bytes[i + 1]) << 8;
    }
    if (count > 2) {
      group |= bytes[i + 2];
    }
    for (std::size_t k = 0; k < 4; ++k) {
      text += k <= count ? kDigits[(group >> (18 - 6 * k)) & 0x3f] : '=';
    }
  }
  return text;
}

}  // namespace eglider::plot
