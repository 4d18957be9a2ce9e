// ReadLimits and the checks of a file's claimed size against its bytes:
// each hostile file below is a few dozen bytes that claims an image of
// hundreds of megabytes to gigabytes, and must be refused before anything
// is allocated for it — while a real file near each bound still reads.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "colourconv/fb/io/image_file.hpp"
#include "colourconv/fb/io/image_stream.hpp"
#include "framebuffer/io/io_test_support.hpp"
#include "png_bytes.hpp"

namespace colourconv::fb {
namespace {

using namespace formats;
using test::TempDir;

void put_le16(std::string& s, std::uint32_t v) {
  s += static_cast<char>(v);
  s += static_cast<char>(v >> 8);
}
void put_le32(std::string& s, std::uint32_t v) {
  put_le16(s, v & 0xFFFF);
  put_le16(s, v >> 16);
}

// An 8-bit RGB PNG of width × height whose one IDAT chunk is `idat`.
std::string rgb_png(std::uint32_t width, std::uint32_t height, const std::string& idat) {
  namespace png = colourconv::test;
  return png::rgb_png_start(width, height) + png::png_chunk("IDAT", idat) +
         png::png_chunk("IEND", "");
}

std::string deflated(const std::string& raw) {
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string out(size, '\0');
  EXPECT_EQ(
      compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()), 9),
      Z_OK);
  out.resize(size);
  return out;
}

std::filesystem::path write(const TempDir& dir, const std::string& name, const std::string& bytes) {
  const std::filesystem::path p = dir / name;
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

std::string error_of(const std::filesystem::path& p, const ReadLimits& limits = {}) {
  Result<ImageFile> r = read_image(p, limits);
  EXPECT_FALSE(r) << p;
  return r ? std::string() : r.error().message;
}

TEST(ReadLimits, AnImageOverThePixelLimitIsRefusedAndOneAtItIsRead) {
  TempDir dir;
  // 64 × 64 = 4096 pixels, a real file.
  const Image image = test::pattern_image(RGB888, 64, 64);
  for (const std::string name : {"a.png", "a.tif", "a.bmp", "a.tga"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(write_image(dir / name, image.view()));
    EXPECT_TRUE(read_image(dir / name, ReadLimits{4096}));
    const std::string e = error_of(dir / name, ReadLimits{4095});
    EXPECT_EQ(e, (dir / name).string() +
                     ": 64x64 is 4096 pixels, more than the limit of 4095; expected a smaller "
                     "image, or a higher pixel limit");
    EXPECT_FALSE(ImageReader::open(dir / name, ReadLimits{4095}));
  }
}

TEST(ReadLimits, APngClaimingGigapixelsIsRefusedFromItsHeader) {
  TempDir dir;
  // 57 bytes claiming 40000 × 40000 RGB (4.8 GB): the pixel limit.
  const auto huge = write(dir, "huge.png", rgb_png(40000, 40000, ""));
  EXPECT_NE(error_of(huge).find("40000x40000 is 1600000000 pixels, more than the limit of "
                                "268435456"),
            std::string::npos);
  // Under a limit raised past it, the deflate bound: 57 bytes inflate to at
  // most 58 824.
  EXPECT_NE(error_of(huge, ReadLimits{std::uint64_t{1} << 40})
                .find("claims 40000x40000 pixels of 24 bits in a file of 57 bytes, which deflate "
                      "cannot expand to more than 58824 bytes"),
            std::string::npos);
  // 16000 × 16000 (under the limit) from 1000 deflated zero bytes.
  const auto big = write(dir, "big.png", rgb_png(16000, 16000, deflated(std::string(1000, '\0'))));
  EXPECT_NE(error_of(big).find("which deflate cannot expand"), std::string::npos);
}

// Zeros deflate close to the 1032:1 bound (colourconv's writer, deflating
// strips on several threads, reaches about 900:1 on them), so a real file of
// them is the check's hardest honest case: 4096² grey read back whole.
TEST(ReadLimits, AFileNearTheDeflateBoundIsRead) {
  TempDir dir;
  Result<Image> zeros = Image::make(4096, 4096, GREY8);
  ASSERT_TRUE(zeros);
  ASSERT_TRUE(write_image(dir / "zeros.png", zeros->view()));
  const std::uintmax_t bytes = std::filesystem::file_size(dir / "zeros.png");
  EXPECT_LT(bytes, 4096u * 4096u / 500) << "the file is not near the bound: the test proves little";
  Result<ImageFile> back = read_image(dir / "zeros.png");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->image.width(), 4096u);
}

TEST(ReadLimits, AGifScreenOverTheLimitIsRefusedBeforeOpenImageIoAllocatesIt) {
  TempDir dir;
  // Header, a 65535 × 65535 logical screen, no colour table, trailer: 14 bytes.
  std::string gif = "GIF89a";
  put_le16(gif, 65535);
  put_le16(gif, 65535);
  gif += std::string("\x00\x00\x00;", 4);
  const auto p = write(dir, "huge.gif", gif);
  EXPECT_EQ(error_of(p), p.string() +
                             ": 65535x65535 is 4294836225 pixels, more than the limit of "
                             "268435456; expected a smaller image, or a higher pixel limit");
}

TEST(ReadLimits, UncompressedBmpAndTargaMustHoldTheirRows) {
  TempDir dir;
  // A 24-bit BMP of 12000 × 12000 (432 MB) in 822 bytes.
  std::string bmp = "BM";
  put_le32(bmp, 822);
  put_le32(bmp, 0);
  put_le32(bmp, 54);
  for (const std::uint32_t v : {40u, 12000u, 12000u}) put_le32(bmp, v);
  put_le16(bmp, 1);
  put_le16(bmp, 24);
  for (int i = 0; i < 6; ++i) put_le32(bmp, 0);
  bmp.resize(822, '\0');
  const auto b = write(dir, "huge.bmp", bmp);
  EXPECT_EQ(error_of(b), b.string() +
                             ": ends early: 822 bytes, 432000054 expected for an uncompressed BMP "
                             "of 12000x12000 pixels of 24 bits");
  // A 32-bit Targa of 10000 × 10000 (400 MB) in 100 bytes.
  std::string tga(18, '\0');
  tga[2] = 2;  // uncompressed true-colour
  tga[12] = static_cast<char>(10000 & 0xFF), tga[13] = static_cast<char>(10000 >> 8);
  tga[14] = tga[12], tga[15] = tga[13];
  tga[16] = 32;
  tga.resize(100, '\0');
  const auto t = write(dir, "huge.tga", tga);
  EXPECT_EQ(error_of(t), t.string() +
                             ": ends early: 100 bytes, 400000018 expected for an uncompressed "
                             "Targa of 10000x10000 pixels of 32 bits");
  // A real BMP cut by one byte, and a real Targa cut to half (its last 521
  // bytes are OpenImageIO's extension area and footer, not rows).
  const Image image = test::pattern_image(RGBA8888, 64, 64);
  for (const std::string name : {"cut.bmp", "cut.tga"}) {
    ASSERT_TRUE(write_image(dir / name, image.view()));
    const std::uintmax_t size = std::filesystem::file_size(dir / name);
    std::filesystem::resize_file(dir / name, name == "cut.bmp" ? size - 1 : size / 2);
    EXPECT_NE(error_of(dir / name).find("ends early"), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace colourconv::fb
