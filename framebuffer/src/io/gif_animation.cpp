#include "colourconv/fb/io/gif_animation.hpp"

#include <gif_lib.h>

#include <algorithm>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"

namespace colourconv::fb {

namespace {

struct GifCloser {
  GifFileType* gif = nullptr;
  ~GifCloser() {
    if (gif != nullptr) EGifCloseFile(gif, nullptr);
  }
};

// giflib fails a write only on the file (the frames are checked first).
Error gif_error(const std::filesystem::path& path, const char* what, int code) {
  return Error{io_detail::prefix(path) + what + ": " + GifErrorString(code), ErrorKind::System};
}

// The index of the pixel at x in a row of an indexed format.
std::uint8_t index_at(const PixelFormat& f, const std::byte* row, std::size_t x) {
  if (f.packing != Packing::SubByte) return static_cast<std::uint8_t>(row[x]);
  const std::size_t bit = x * f.bits_per_pixel;
  return static_cast<std::uint8_t>(
      (static_cast<unsigned>(row[bit / 8]) >> (8 - f.bits_per_pixel - bit % 8)) &
      ((1u << f.bits_per_pixel) - 1));
}

}  // namespace

Result<bool> write_gif_animation(const std::filesystem::path& path, ConstImageView indices,
                                 std::span<const Palette> palettes, int delay_centiseconds) {
  const PixelFormat& f = indices.format();
  if (!f.is_indexed())
    return Error{io_detail::prefix(path) + "an animated GIF needs an indexed image, not " +
                 std::string(f.name)};
  if (palettes.empty()) return Error{io_detail::prefix(path) + "an animation needs a frame"};
  if (indices.width() > 65535 || indices.height() > 65535)
    return Error{io_detail::prefix(path) + "GIF holds at most 65535x65535 pixels"};
  if (delay_centiseconds < 0 || delay_centiseconds > 65535)
    return Error{io_detail::prefix(path) + "a GIF frame delay is 0-65535 centiseconds"};

  // The rows as bytes of indices, checked against every palette.
  const std::size_t w = indices.width(), h = indices.height();
  std::vector<GifByteType> pixels(w * h);
  std::uint8_t largest = 0;
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x)
      largest = std::max(largest, pixels[y * w + x] = index_at(f, indices.row(y), x));
  for (std::size_t k = 0; k < palettes.size(); ++k) {
    if (palettes[k].size() <= largest)
      return Error{io_detail::prefix(path) + "frame " + std::to_string(k) + "'s palette has " +
                   std::to_string(palettes[k].size()) + " entries, but the image uses index " +
                   std::to_string(largest)};
    for (const Rgba8& e : palettes[k].entries())
      if (e.a != 0 && e.a != 255)
        return Error{io_detail::prefix(path) + "GIF has no partial transparency (frame " +
                     std::to_string(k) + " has an entry with alpha " + std::to_string(e.a) + ")"};
  }

  Result<io_detail::TempFile> temp = io_detail::TempFile::create(path);
  if (!temp) return temp.error();
  {
    int code = 0;
    GifCloser out{EGifOpenFileName(temp->path().c_str(), false, &code)};
    if (out.gif == nullptr) return gif_error(path, "cannot write", code);
    EGifSetGifVersion(out.gif, true);  // GIF89a: extensions
    const int width = static_cast<int>(w), height = static_cast<int>(h);
    if (EGifPutScreenDesc(out.gif, width, height, 8, 0, nullptr) == GIF_ERROR)
      return gif_error(path, "screen descriptor", out.gif->Error);
    // Loop forever: NETSCAPE2.0, sub-block 1, loop count 0.
    const GifByteType netscape[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
    const GifByteType loop[] = {1, 0, 0};
    if (EGifPutExtensionLeader(out.gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(out.gif, sizeof netscape, netscape) == GIF_ERROR ||
        EGifPutExtensionBlock(out.gif, sizeof loop, loop) == GIF_ERROR ||
        EGifPutExtensionTrailer(out.gif) == GIF_ERROR)
      return gif_error(path, "loop extension", out.gif->Error);

    for (const Palette& palette : palettes) {
      // Colour tables hold 2^k entries, 2 ≤ 2^k ≤ 256.
      int size = 2;
      while (size < static_cast<int>(palette.size())) size *= 2;
      std::vector<GifColorType> colours(static_cast<std::size_t>(size));
      int transparent = NO_TRANSPARENT_COLOR;
      for (std::size_t i = 0; i < palette.size(); ++i) {
        colours[i] = {palette[i].r, palette[i].g, palette[i].b};
        if (palette[i].a == 0 && transparent == NO_TRANSPARENT_COLOR)
          transparent = static_cast<int>(i);
      }
      GraphicsControlBlock control{};
      control.DisposalMode = DISPOSE_DO_NOT;
      control.UserInputFlag = false;
      control.DelayTime = delay_centiseconds;
      control.TransparentColor = transparent;
      GifByteType extension[4];
      const std::size_t length = EGifGCBToExtension(&control, extension);
      ColorMapObject* map = GifMakeMapObject(size, colours.data());
      if (map == nullptr) return Error{io_detail::prefix(path) + "out of memory"};
      const bool ok = EGifPutExtension(out.gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(length),
                                       extension) != GIF_ERROR &&
                      EGifPutImageDesc(out.gif, 0, 0, width, height, false, map) != GIF_ERROR;
      GifFreeMapObject(map);
      if (!ok) return gif_error(path, "frame", out.gif->Error);
      for (std::size_t y = 0; y < h; ++y)
        if (EGifPutLine(out.gif, &pixels[y * w], width) == GIF_ERROR)
          return gif_error(path, "frame rows", out.gif->Error);
    }
    int close_code = 0;
    GifFileType* gif = out.gif;
    out.gif = nullptr;
    if (EGifCloseFile(gif, &close_code) == GIF_ERROR)
      return gif_error(path, "cannot finish", close_code);
  }
  Result<bool> committed = temp->commit();
  if (!committed) return committed.error();
  return true;
}

}  // namespace colourconv::fb
