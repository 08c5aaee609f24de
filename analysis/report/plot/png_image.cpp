#include "analysis/report/plot/png_image.h"

#include <zlib.h>

#include <algorithm>
#include <stdexcept>

namespace eglider::plot {
namespace {

void put_u32(std::vector<std::uint8_t>* out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) {
    out->push_back(static_cast<std::uint8_t>(value >> shift));
  }
}

// length, type, data, CRC-32 of type and data.
void put_chunk(std::vector<std::uint8_t>* out, const char* type,
               const std::vector<std::uint8_t>& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t type_at = out->size();
  out->insert(out->end(), type, type + 4);
  out->insert(out->end(), data.begin(), data.end());
  const uLong crc = crc32(0L, out->data() + type_at, static_cast<uInt>(4 + data.size()));
  put_u32(out, static_cast<std::uint32_t>(crc));
}

std::vector<std::uint8_t> deflated_rows(const IndexedImage& image) {
  std::vector<std::uint8_t> raw;
  raw.reserve(static_cast<std::size_t>(image.height) * (image.width + 1));
  for (int row = 0; row < image.height; ++row) {
    raw.push_back(0);  // filter type None
    const auto begin = image.pixels.begin() + static_cast<std::ptrdiff_t>(row) * image.width;
    raw.insert(raw.end(), begin, begin + image.width);
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::uint8_t> deflated(size);
  if (compress2(deflated.data(), &size, raw.data(), static_cast<uLong>(raw.size()),
                Z_BEST_COMPRESSION) != Z_OK) {
    throw std::runtime_error("png: zlib could not compress the image");
  }
  deflated.resize(size);
  return deflated;
}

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

}  // namespace

std::vector<std::uint8_t> encode_png(const IndexedImage& image) {
  validate(image);
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

  std::vector<std::uint8_t> header;
  put_u32(&header, static_cast<std::uint32_t>(image.width));
  put_u32(&header, static_cast<std::uint32_t>(image.height));
  // bit depth 8, colour type 3 (palette), deflate, adaptive filtering, no interlace
  header.insert(header.end(), {8, 3, 0, 0, 0});
  put_chunk(&png, "IHDR", header);

  std::vector<std::uint8_t> palette;
  for (const Color color : image.palette) {
    palette.insert(palette.end(), {color.r, color.g, color.b});
  }
  put_chunk(&png, "PLTE", palette);

  if (image.transparent_index >= 0) {
    // Alpha for entries 0 .. transparent_index; later entries stay opaque.
    std::vector<std::uint8_t> alpha(static_cast<std::size_t>(image.transparent_index) + 1, 255);
    alpha.back() = 0;
    put_chunk(&png, "tRNS", alpha);
  }
  put_chunk(&png, "IDAT", deflated_rows(image));
  put_chunk(&png, "IEND", {});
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
