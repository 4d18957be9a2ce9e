// Image files through the library's own entry point, read_image: the first
// byte picks the name's extension (which decides Targa, and which reader a
// file without a signature reaches), the rest is the file. Every reader is
// reached — PNG and palette BMP are the library's own, the others go
// through the OpenImageIO module — under a pixel limit of 2²⁰ so that
// inputs stay small. An image is read or refused in one line.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "colourconv/fb/io/image_file.hpp"
#include "fuzz_check.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace colourconv;
  static const char* const extensions[] = {".png", ".bmp", ".gif", ".tif", ".jpg",
                                           ".exr", ".tga", ".ppm", ".psd", ".hdr"};
  fuzz::Input in(data, size);
  const char* ext = extensions[in.byte() % std::size(extensions)];
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("colourconv-fuzz-" + std::to_string(::getpid()) + ext);
  const std::span<const std::uint8_t> bytes = in.rest();
  if (std::FILE* f = std::fopen(file.c_str(), "wb")) {
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
  } else {
    return 0;
  }
  Result<fb::ImageFile> image = fb::read_image(file, fb::ReadLimits{std::uint64_t{1} << 20});
  if (!image) {
    fuzz::check_one_line(image.error());
    // Without the module every file but PNG and palette BMP would be refused
    // unread, and the target would fuzz nothing of the others.
    fuzz::check(image.error().message.find("needs the OpenImageIO module") == std::string::npos,
                "the OpenImageIO module is found");
  }
  std::error_code ignored;
  std::filesystem::remove(file, ignored);
  return 0;
}
