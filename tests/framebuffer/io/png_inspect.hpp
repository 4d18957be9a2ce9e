// libpng used directly by the tests, independently of the library's reader:
// what a PNG holds (header, PLTE, tRNS, colour chunks, rows as stored), and
// small PNGs with hand-picked colour chunks.
#pragma once

#include <png.h>

#include <array>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace colourconv::fb::test {

struct PngFacts {
  bool ok = false;
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, colour_type = 0;
  std::vector<png_color> plte;
  std::vector<png_byte> trns;  // empty: no tRNS
  bool srgb = false, iccp = false, chrm = false, gama = false;
  std::vector<std::vector<png_byte>> rows;  // as stored (packed, big-endian)
};

namespace png_detail {
inline void error(png_structp png, png_const_charp) {
  png_longjmp(png, 1);
}
inline void warning(png_structp, png_const_charp) {}

// Only trivially destructible locals here: a longjmp skips no destructor.
inline bool read(png_structp png, png_infop info, std::FILE* file, PngFacts* facts,
                 std::vector<png_bytep>* row_pointers) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_read_info(png, info);
  facts->width = png_get_image_width(png, info);
  facts->height = png_get_image_height(png, info);
  facts->bit_depth = png_get_bit_depth(png, info);
  facts->colour_type = png_get_color_type(png, info);
  png_colorp plte = nullptr;
  int n = 0;
  if (png_get_PLTE(png, info, &plte, &n) != 0) facts->plte.assign(plte, plte + n);
  png_bytep trns = nullptr;
  int t = 0;
  if (png_get_tRNS(png, info, &trns, &t, nullptr) != 0 && trns != nullptr)
    facts->trns.assign(trns, trns + t);
  facts->srgb = png_get_valid(png, info, PNG_INFO_sRGB) != 0;
  facts->iccp = png_get_valid(png, info, PNG_INFO_iCCP) != 0;
  facts->chrm = png_get_valid(png, info, PNG_INFO_cHRM) != 0;
  facts->gama = png_get_valid(png, info, PNG_INFO_gAMA) != 0;
  const png_size_t row = png_get_rowbytes(png, info);
  facts->rows.assign(facts->height, std::vector<png_byte>(row));
  row_pointers->resize(facts->height);
  for (png_uint_32 y = 0; y < facts->height; ++y) (*row_pointers)[y] = facts->rows[y].data();
  png_read_image(png, row_pointers->data());
  png_read_end(png, nullptr);
  return true;
}

struct Chunks {
  bool srgb = false;
  std::optional<std::array<double, 8>> chrm;  // wx, wy, rx, ry, gx, gy, bx, by
  std::optional<double> file_gamma;
  bool interlaced = false;                        // Adam7
  std::optional<std::array<png_uint_16, 3>> key;  // tRNS colour key (R, G, B)
};

inline bool write(png_structp png, png_infop info, std::FILE* file, const Chunks* chunks,
                  std::vector<png_bytep>* rows, png_uint_32 w, png_uint_32 h) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGB,
               chunks->interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (chunks->key) {
    png_color_16 key{};
    key.red = (*chunks->key)[0], key.green = (*chunks->key)[1], key.blue = (*chunks->key)[2];
    png_set_tRNS(png, info, nullptr, 0, &key);
  }
  if (chunks->srgb) png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  if (chunks->chrm) {
    const auto& c = *chunks->chrm;
    png_set_cHRM(png, info, c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]);
  }
  if (chunks->file_gamma) png_set_gAMA(png, info, *chunks->file_gamma);
  png_write_info(png, info);
  png_set_interlace_handling(png);
  png_write_image(png, rows->data());
  png_write_end(png, info);
  return true;
}
}  // namespace png_detail

inline PngFacts inspect_png(const std::filesystem::path& path) {
  PngFacts facts;
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return facts;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, png_detail::error,
                                           png_detail::warning);
  png_infop info = png_create_info_struct(png);
  std::vector<png_bytep> rows;
  facts.ok = png_detail::read(png, info, file, &facts, &rows);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(file);
  return facts;
}

// A w×h RGB888 PNG, pixel (x, y) = (40x, 60y, 128), with exactly the given
// chunks.
inline bool write_png_with_chunks(const std::filesystem::path& path, const png_detail::Chunks& c,
                                  png_uint_32 w = 4, png_uint_32 h = 3) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return false;
  std::vector<std::vector<png_byte>> pixels(h, std::vector<png_byte>(3 * w, 128));
  for (png_uint_32 y = 0; y < h; ++y)
    for (png_uint_32 x = 0; x < w; ++x)
      pixels[y][3 * x] = static_cast<png_byte>(40 * x),
                    pixels[y][3 * x + 1] = static_cast<png_byte>(60 * y);
  std::vector<png_bytep> rows;
  for (auto& r : pixels) rows.push_back(r.data());
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, png_detail::error,
                                            png_detail::warning);
  png_infop info = png_create_info_struct(png);
  const bool ok = png_detail::write(png, info, file, &c, &rows, w, h);
  png_destroy_write_struct(&png, &info);
  return std::fclose(file) == 0 && ok;
}

}  // namespace colourconv::fb::test
