// Animated GIFs read back with giflib itself: frame count, each frame's
// local colour table equal to its palette, the indices untouched, the loop
// extension, transparency, and the errors.
#include "colourconv/fb/io/gif_animation.hpp"

#include <gif_lib.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

namespace colourconv::fb {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("colourconv-gif-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

Palette ramp(std::size_t n, std::uint8_t shift) {
  std::vector<Rgba8> e;
  for (std::size_t i = 0; i < n; ++i)
    e.push_back({static_cast<std::uint8_t>(i * 16 + shift), static_cast<std::uint8_t>(255 - i),
                 static_cast<std::uint8_t>(i ^ shift), 255});
  return *Palette::make(e);
}

TEST(GifAnimation, FramesCarryTheirOwnPalettesOverTheSameIndices) {
  Image image = *Image::make(13, 7, formats::INDEXED4);
  std::mt19937 rng(5);
  for (std::size_t y = 0; y < 7; ++y)
    for (std::size_t x = 0; x < 13; x += 2)
      image.view().row(y)[x / 2] = static_cast<std::byte>(rng() & 0xFF);
  image.set_palette(ramp(16, 0));
  const std::vector<Palette> frames = {ramp(16, 0), ramp(16, 3), ramp(16, 7)};
  const fs::path path = scratch("frames.gif");
  ASSERT_TRUE(write_gif_animation(path, image.view(), frames, 12));

  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  ASSERT_NE(gif, nullptr);
  ASSERT_EQ(DGifSlurp(gif), GIF_OK);
  ASSERT_EQ(gif->ImageCount, 3);
  EXPECT_EQ(gif->SWidth, 13);
  EXPECT_EQ(gif->SHeight, 7);
  for (int k = 0; k < 3; ++k) {
    const SavedImage& frame = gif->SavedImages[k];
    ASSERT_NE(frame.ImageDesc.ColorMap, nullptr);
    for (int i = 0; i < 16; ++i) {
      const GifColorType c = frame.ImageDesc.ColorMap->Colors[i];
      EXPECT_EQ(c.Red, frames[k][i].r);
      EXPECT_EQ(c.Green, frames[k][i].g);
      EXPECT_EQ(c.Blue, frames[k][i].b);
    }
    for (std::size_t y = 0; y < 7; ++y)
      for (std::size_t x = 0; x < 13; ++x) {
        const unsigned byte = static_cast<unsigned>(image.view().row(y)[x / 2]);
        const unsigned want = x % 2 ? byte & 0xF : byte >> 4;
        ASSERT_EQ(frame.RasterBits[y * 13 + x], want);
      }
    GraphicsControlBlock control;
    ASSERT_EQ(DGifSavedExtensionToGCB(gif, k, &control), GIF_OK);
    EXPECT_EQ(control.DelayTime, 12);
    EXPECT_EQ(control.TransparentColor, NO_TRANSPARENT_COLOR);
  }
  // The loop extension comes before the first frame.
  bool loops = false;
  for (int i = 0; i < gif->SavedImages[0].ExtensionBlockCount; ++i) {
    const ExtensionBlock& b = gif->SavedImages[0].ExtensionBlocks[i];
    if (b.Function == APPLICATION_EXT_FUNC_CODE && b.ByteCount == 11 &&
        std::string(reinterpret_cast<const char*>(b.Bytes), 11) == "NETSCAPE2.0")
      loops = true;
  }
  EXPECT_TRUE(loops);
  DGifCloseFile(gif, &error);
  fs::remove_all(path.parent_path());
}

TEST(GifAnimation, AnEntryWithAlphaZeroIsTheTransparentIndex) {
  Image image = *Image::make(4, 4, formats::INDEXED8);
  std::vector<Rgba8> e = {{0, 0, 0, 255}, {9, 9, 9, 0}, {255, 255, 255, 255}};
  const std::vector<Palette> frames = {*Palette::make(e)};
  const fs::path path = scratch("transparent.gif");
  ASSERT_TRUE(write_gif_animation(path, image.view(), frames));
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  ASSERT_NE(gif, nullptr);
  ASSERT_EQ(DGifSlurp(gif), GIF_OK);
  GraphicsControlBlock control;
  ASSERT_EQ(DGifSavedExtensionToGCB(gif, 0, &control), GIF_OK);
  EXPECT_EQ(control.TransparentColor, 1);
  DGifCloseFile(gif, &error);
  fs::remove_all(path.parent_path());
}

TEST(GifAnimation, ErrorsLeaveNoFileBehind) {
  Image image = *Image::make(4, 4, formats::INDEXED8);
  image.view().row(2)[1] = std::byte{5};
  const fs::path path = scratch("bad.gif");
  const std::vector<Palette> short_palette = {ramp(3, 0)};
  const auto r = write_gif_animation(path, image.view(), short_palette);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("index 5"), std::string::npos) << r.error().message;
  std::vector<Rgba8> half = {{0, 0, 0, 128}, {0, 0, 0, 255}, {0, 0, 0, 255},
                             {0, 0, 0, 255}, {0, 0, 0, 255}, {0, 0, 0, 255}};
  const std::vector<Palette> translucent = {*Palette::make(half)};
  EXPECT_FALSE(write_gif_animation(path, image.view(), translucent));
  Image rgb = *Image::make(4, 4, formats::RGB888);
  EXPECT_FALSE(write_gif_animation(path, rgb.view(), short_palette));
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_empty(path.parent_path()));
  fs::remove_all(path.parent_path());
}

}  // namespace
}  // namespace colourconv::fb
