// The PNG that carries a heat map, decoded again by hand, independently of the libpng that
// wrote it: signature, chunk order and CRCs, header, palette, transparency and the pixel
// indices; and the node-to-pixel orientation of heat and category maps.
#include <catch2/catch.hpp>

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/report/plot/heat_map_image.h"
#include "analysis/report/plot/png_image.h"

namespace eglider::plot {
namespace {

std::uint32_t read_u32(const std::vector<std::uint8_t>& bytes, std::size_t at) {
  return (std::uint32_t{bytes[at]} << 24) | (std::uint32_t{bytes[at + 1]} << 16) |
         (std::uint32_t{bytes[at + 2]} << 8) | bytes[at + 3];
}

// Chunk type -> data, checking each chunk's CRC on the way. The zlib stream may be split over
// several IDAT chunks (libpng writes 8 KiB each); they are joined in order.
std::map<std::string, std::vector<std::uint8_t>> chunks_of(const std::vector<std::uint8_t>& png) {
  const std::vector<std::uint8_t> signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  REQUIRE(png.size() >= 8);
  REQUIRE(std::vector<std::uint8_t>(png.begin(), png.begin() + 8) == signature);
  std::map<std::string, std::vector<std::uint8_t>> chunks;
  std::vector<std::string> order;
  std::size_t at = 8;
  while (at + 12 <= png.size()) {
    const std::uint32_t length = read_u32(png, at);
    REQUIRE(at + 12 + length <= png.size());
    const std::string type(png.begin() + at + 4, png.begin() + at + 8);
    const auto data_begin = png.begin() + at + 8;
    std::vector<std::uint8_t>& data = chunks[type];
    CHECK((data.empty() || type == "IDAT"));  // only IDAT may repeat
    data.insert(data.end(), data_begin, data_begin + length);
    if (order.empty() || order.back() != type) {
      order.push_back(type);
    }
    CHECK(read_u32(png, at + 8 + length) == crc32(0L, png.data() + at + 4, 4 + length));
    at += 12 + length;
  }
  CHECK(at == png.size());
  // IHDR first, PLTE before tRNS and IDAT, the IDATs in one run, IEND last.
  REQUIRE(order.size() >= 4);
  CHECK(order.front() == "IHDR");
  CHECK(order[1] == "PLTE");
  CHECK(order[order.size() - 2] == "IDAT");
  CHECK(std::count(order.begin(), order.end(), "IDAT") == 1);
  CHECK(order.back() == "IEND");
  return chunks;
}

// The filter-type byte and the palette indices of every row, inflated from the IDAT data.
std::vector<std::uint8_t> inflated_rows(const std::vector<std::uint8_t>& deflated, int width,
                                        int height) {
  std::vector<std::uint8_t> rows(static_cast<std::size_t>(height) * (width + 1));
  uLongf size = rows.size();
  REQUIRE(uncompress(rows.data(), &size, deflated.data(), deflated.size()) == Z_OK);
  CHECK(size == rows.size());
  return rows;
}

TEST_CASE("an indexed image round-trips through its PNG encoding") {
  const IndexedImage image{3, 2, {0, 1, 2, 2, 1, 0}, {{255, 0, 0}, {0, 255, 0}, {1, 2, 3}}, 1};
  const auto chunks = chunks_of(encode_png(image));
  const auto& header = chunks.at("IHDR");
  CHECK(read_u32(header, 0) == 3);
  CHECK(read_u32(header, 4) == 2);
  CHECK(header[8] == 8);  // bit depth
  CHECK(header[9] == 3);  // palette colour
  CHECK(chunks.at("PLTE") == std::vector<std::uint8_t>{255, 0, 0, 0, 255, 0, 1, 2, 3});
  CHECK(chunks.at("tRNS") == std::vector<std::uint8_t>{255, 0});
  CHECK(chunks.count("IEND") == 1);

  CHECK(inflated_rows(chunks.at("IDAT"), 3, 2) ==
        std::vector<std::uint8_t>{0, 0, 1, 2, 0, 2, 1, 0});
}

// Large enough, and noisy enough, that the zlib stream spans several IDAT chunks.
TEST_CASE("a large indexed image round-trips through several IDAT chunks") {
  IndexedImage image;
  image.width = 301;
  image.height = 257;
  for (int i = 0; i < 256; ++i) {
    image.palette.push_back({static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(255 - i), 7});
  }
  image.transparent_index = 255;
  std::uint32_t state = 12345;
  for (int i = 0; i < image.width * image.height; ++i) {
    state = state * 1664525u + 1013904223u;  // a fixed LCG: the same image on every run
    image.pixels.push_back(static_cast<std::uint8_t>(state >> 24));
  }
  const auto chunks = chunks_of(encode_png(image));
  CHECK(read_u32(chunks.at("IHDR"), 0) == 301);
  CHECK(read_u32(chunks.at("IHDR"), 4) == 257);
  CHECK(chunks.at("PLTE").size() == 3 * 256);
  CHECK(chunks.at("tRNS").size() == 256);
  CHECK(chunks.at("tRNS").back() == 0);
  const std::vector<std::uint8_t> rows = inflated_rows(chunks.at("IDAT"), 301, 257);
  for (int row = 0; row < image.height; ++row) {
    const auto begin = rows.begin() + static_cast<std::ptrdiff_t>(row) * (image.width + 1);
    CHECK(*begin == 0);  // filter type None
    CHECK(std::vector<std::uint8_t>(begin + 1, begin + 1 + image.width) ==
          std::vector<std::uint8_t>(image.pixels.begin() + row * image.width,
                                    image.pixels.begin() + (row + 1) * image.width));
  }
}

TEST_CASE("an opaque image has no transparency chunk") {
  const IndexedImage image{1, 1, {0}, {{9, 9, 9}}, -1};
  CHECK(chunks_of(encode_png(image)).count("tRNS") == 0);
}

TEST_CASE("inconsistent images are refused") {
  CHECK_THROWS_AS(encode_png(IndexedImage{2, 2, {0, 0, 0}, {{0, 0, 0}}, -1}),
                  std::invalid_argument);
  CHECK_THROWS_AS(encode_png(IndexedImage{1, 1, {1}, {{0, 0, 0}}, -1}), std::invalid_argument);
}

TEST_CASE("a libpng error comes back as std::runtime_error") {
  // libpng refuses rows of more than a million pixels.
  const IndexedImage wide{1000001, 1, std::vector<std::uint8_t>(1000001, 0), {{1, 2, 3}}, -1};
  CHECK_THROWS_AS(encode_png(wide), std::runtime_error);
  // And the encoder works again after the error.
  CHECK(chunks_of(encode_png(IndexedImage{1, 1, {0}, {{9, 9, 9}}, -1})).count("IDAT") == 1);
}

TEST_CASE("base64 pads to whole groups of four") {
  CHECK(base64({}).empty());
  CHECK(base64({'M'}) == "TQ==");
  CHECK(base64({'M', 'a'}) == "TWE=");
  CHECK(base64({'M', 'a', 'n'}) == "TWFu");
  CHECK(base64({0xff, 0xfe, 0xfd, 0x00}) == "//79AA==");
}

TEST_CASE("a heat map's image puts the grid's top row first and NaN transparent") {
  HeatMapMark map;
  map.grid = {0.0, 1.0, 0.0, 1.0, 2, 2, {0.0, 1.0, 2.0, std::nan("")}};  // rows y = 0, y = 1
  const IndexedImage image = heat_map_image(map, false, true);
  REQUIRE(image.palette.size() == 256);
  CHECK(image.palette.front() == viridis(0.0));
  CHECK(image.palette[254] == viridis(1.0));
  CHECK(image.transparent_index == 255);
  // Range 0..2: the top image row is grid row 1 (2, NaN), then grid row 0 (0, 1).
  CHECK(image.pixels == std::vector<std::uint8_t>{254, 255, 0, 127});
}

TEST_CASE("a banded heat map gets one palette entry per band and a NaN colour") {
  HeatMapMark map;
  map.grid = {0.0, 1.0, 0.0, 1.0, 2, 2, {-5.0, 0.5, 1.5, std::nan("")}};
  map.band_levels = {0.0, 1.0, 2.0};
  map.nan_color = kGrey;
  const IndexedImage image = heat_map_image(map, false, false);
  REQUIRE(image.palette.size() == 3);
  CHECK(image.palette[0] == band_color(0, 2));
  CHECK(image.palette[2] == kGrey);
  CHECK(image.transparent_index == -1);
  CHECK(image.pixels == std::vector<std::uint8_t>{0, 0, 1, 2});  // below the first level: band 0
}

TEST_CASE("a category map leaves NaN and unknown classes transparent") {
  CategoryMapMark map;
  map.grid = {0.0, 1.0, 0.0, 1.0, 2, 2, {0.0, 2.0, std::nan(""), 7.0}};
  map.category_colors = {okabe_ito(0), okabe_ito(1), okabe_ito(2)};
  const IndexedImage image = category_map_image(map, true, false);
  CHECK(image.transparent_index == 3);
  CHECK(image.pixels == std::vector<std::uint8_t>{2, 0, 3, 3});  // columns mirrored
}

}  // namespace
}  // namespace eglider::plot
