#include "io/oiio_file.hpp"

#include <array>
#include <cctype>
#include <cstdint>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "colourconv/fb/io/image_file.hpp"
#include "io/atomic_file.hpp"
#include "io/module_loader.hpp"
#include "io/oiio_module_abi.hpp"
#include "io/read_limits.hpp"

namespace colourconv::fb::io_detail {

namespace {

// The module, opened the first time it is needed; a failure is kept, so
// every later call gives the same message without searching again.
const Result<const colourconv_oiio_module*>& oiio_module() {
  static const Result<const colourconv_oiio_module*> module =
      []() -> Result<const colourconv_oiio_module*> {
    Result<void*> handle = open_module(kOiioModuleFile);
    if (!handle) return handle.error();
    Result<void*> entry = module_symbol(*handle, kOiioModuleEntry);
    if (!entry) return entry.error();
    using Entry = const colourconv_oiio_module* (*)();
    const colourconv_oiio_module* m =
        reinterpret_cast<Entry>(reinterpret_cast<std::uintptr_t>(*entry))();
    if (m == nullptr || m->abi != kOiioModuleAbi)
      return Error{std::string(kOiioModuleFile) + " is of another version (interface " +
                   std::to_string(m == nullptr ? 0 : m->abi) + ", expected " +
                   std::to_string(kOiioModuleAbi) + ")"};
    return m;
  }();
  return module;
}

// "reading TIFF needs the OpenImageIO module libcolourconv-oiio.so: <why>".
Result<const colourconv_oiio_module*> need_module(const std::filesystem::path& name,
                                                  const std::string& what) {
  const Result<const colourconv_oiio_module*>& m = oiio_module();
  if (m) return *m;
  return Error{prefix(name) + what + " needs the OpenImageIO module " + kOiioModuleFile + ": " +
                   m.error().message,
               ErrorKind::System};
}

// The file type a read is for, as the user would name it: the known one of
// the extension, else the extension itself.
std::string reading_what(const std::filesystem::path& path) {
  if (Result<FileType> type = file_type_by_extension(path))
    return "reading " + std::string(file_type_name(*type));
  std::string ext = path.extension().string();
  if (ext.size() < 2) return "reading this file";
  std::string upper;
  for (char c : ext.substr(1))
    upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return "reading " + upper;
}

std::string writing_what(const std::string& format) {
  const std::string name = format == "tiff"      ? "TIFF"
                           : format == "jpeg"    ? "JPEG"
                           : format == "openexr" ? "OpenEXR"
                           : format == "bmp"     ? "BMP"
                           : format == "targa"   ? "TGA"
                                                 : format;
  return "writing " + name;
}

std::optional<PixelFormat> format_for(const colourconv_oiio_layout& l) {
  using namespace formats;
  const bool pre = l.alpha == colourconv_oiio_premultiplied;
  const colourconv_oiio_sample s = l.sample;
  const bool u8 = s == colourconv_oiio_uint8, u16 = s == colourconv_oiio_uint16,
             half = s == colourconv_oiio_half;
  switch (l.channels) {
    case 1:
      if (half) return std::nullopt;
      return u8 ? GREY8 : u16 ? GREY16 : GREY32F;
    case 2:
      if (pre || !(u8 || u16)) return std::nullopt;
      return u8 ? GREYA88 : GREYA1616;
    case 3:
      return u8 ? RGB888 : u16 ? RGB161616 : half ? RGB16F : RGB32F;
    case 4:
      if (pre) return u8 ? RGBA8888_PRE : u16 ? RGBA16161616_PRE : half ? RGBA16F_PRE : RGBA32F_PRE;
      return u8 ? RGBA8888 : u16 ? RGBA16161616 : half ? RGBA16F : RGBA32F;
    default:
      return std::nullopt;
  }
}

// What the module's calls during a read build up.
struct Reading {
  const std::filesystem::path& path;
  const ReadLimits& limits;
  OiioRead out;
  std::string module_error;
  std::optional<Error> error;  // ours, which wins over the module's

  void fail(std::string message) noexcept {
    try {
      if (!error) error = Error{prefix(path) + std::move(message)};
    } catch (...) {
    }
  }
};

void put(void* context, colourconv_oiio_item item, const char* data, std::size_t size) noexcept {
  auto& r = *static_cast<Reading*>(context);
  try {
    const std::string text(data, size);
    switch (item) {
      case colourconv_oiio_error:
        r.module_error = text;
        break;
      case colourconv_oiio_note:
        r.out.notes.push_back(prefix(r.path) + text);
        break;
      case colourconv_oiio_format:
        r.out.format = text;
        break;
      case colourconv_oiio_colour_space:
        r.out.colour_space = text;
        break;
      case colourconv_oiio_icc_profile: {
        const auto* bytes = reinterpret_cast<const std::byte*>(data);
        r.out.icc.emplace(bytes, bytes + size);
        break;
      }
    }
  } catch (const std::exception& e) {
    r.fail(e.what());
  }
}

unsigned char* pixels(void* context, const colourconv_oiio_layout* layout,
                      std::ptrdiff_t* stride) noexcept {
  auto& r = *static_cast<Reading*>(context);
  try {
    const std::optional<PixelFormat> format = format_for(*layout);
    if (!format || layout->width <= 0 || layout->height <= 0) {
      r.fail("the OpenImageIO module asked for pixels colourconv has no format for (" +
             std::to_string(layout->channels) + " channels, sample type " +
             std::to_string(layout->sample) + ")");
      return nullptr;
    }
    const auto width = static_cast<std::size_t>(layout->width),
               height = static_cast<std::size_t>(layout->height);
    if (Result<bool> ok = check_pixel_limit(r.path, width, height, r.limits); !ok) {
      r.error = ok.error();
      return nullptr;
    }
    Result<Image> image = Image::make_for_overwrite(ImageLayout{width, height, 0, *format, {}});
    if (!image) {
      r.error = image.error().prefixed(prefix(r.path));
      return nullptr;
    }
    r.out.image = std::move(*image);
    *stride = static_cast<std::ptrdiff_t>(r.out.image.layout().stride);
    return reinterpret_cast<unsigned char*>(r.out.image.bytes().data());
  } catch (const std::exception& e) {
    r.fail(e.what());
    return nullptr;
  }
}

void chromaticities(void* context, const float c[8]) noexcept {
  auto& r = *static_cast<Reading*>(context);
  r.out.chromaticities =
      std::array<xy, 4>{xy{c[0], c[1]}, xy{c[2], c[3]}, xy{c[4], c[5]}, xy{c[6], c[7]}};
}

void put_error(void* context, const char* data, std::size_t size) noexcept {
  try {
    static_cast<std::string*>(context)->assign(data, size);
  } catch (...) {
  }
}

}  // namespace

Result<OiioRead> read_with_oiio(const std::filesystem::path& path, const ReadLimits& limits) {
  Result<const colourconv_oiio_module*> module = need_module(path, reading_what(path));
  if (!module) return module.error();
  Reading r{path, limits, {}, {}, {}};
  const colourconv_oiio_reader reader{&r, put, pixels, chromaticities};
  const std::string file = path.string();
  const bool ok = (*module)->read(file.c_str(), &reader) != 0;
  if (r.error) return *r.error;
  if (!ok) return Error{prefix(path) + r.module_error};
  return std::move(r.out);
}

Result<bool> write_with_oiio(const std::filesystem::path& file, const std::filesystem::path& name,
                             const ConstImageView& image, const OiioWrite& how) {
  const PixelFormat& f = image.format();
  if (f.packing != Packing::Bytes)
    return Error{prefix(name) + std::string(f.name) + " cannot be written by OpenImageIO"};
  colourconv_oiio_sample sample;
  const unsigned bits = f.fields[0].bits;
  if (f.sample == SampleType::Unsigned && bits == 8)
    sample = colourconv_oiio_uint8;
  else if (f.sample == SampleType::Unsigned && bits == 16)
    sample = colourconv_oiio_uint16;
  else if (f.sample == SampleType::Half)
    sample = colourconv_oiio_half;
  else if (f.sample == SampleType::Float)
    sample = colourconv_oiio_float;
  else
    return Error{prefix(name) + std::string(f.name) + " cannot be written by OpenImageIO"};
  const int channels = f.channel_count;
  for (int i = 0; i < channels; ++i) {
    const Channel expected =
        f.is_grey()
            ? (i == 0 ? Channel::Grey : Channel::A)
            : (i < 3 ? std::array{Channel::R, Channel::G, Channel::B}[static_cast<std::size_t>(i)]
                     : Channel::A);
    if (f.fields[static_cast<std::size_t>(i)].channel != expected)
      return Error{prefix(name) + std::string(f.name) + "'s channel order cannot be written"};
  }
  Result<const colourconv_oiio_module*> module = need_module(name, writing_what(how.format));
  if (!module) return module.error();

  std::vector<const unsigned char*> rows(image.height());
  for (std::size_t y = 0; y < rows.size(); ++y)
    rows[y] = reinterpret_cast<const unsigned char*>(image.row(y));
  std::array<float, 8> c{};
  if (how.chromaticities)
    for (std::size_t i = 0; i < 4; ++i) {
      c[2 * i] = static_cast<float>((*how.chromaticities)[i].x);
      c[2 * i + 1] = static_cast<float>((*how.chromaticities)[i].y);
    }
  const std::string path = file.string();
  const colourconv_oiio_writing writing{
      path.c_str(),
      how.format.c_str(),
      {static_cast<std::int32_t>(image.width()), static_cast<std::int32_t>(image.height()),
       channels, sample,
       f.alpha == AlphaKind::Straight        ? colourconv_oiio_straight
       : f.alpha == AlphaKind::Premultiplied ? colourconv_oiio_premultiplied
                                             : colourconv_oiio_no_alpha},
      rows.data(),
      reinterpret_cast<const unsigned char*>(how.icc.data()),
      how.icc.size(),
      how.chromaticities ? c.data() : nullptr,
      how.jpeg_quality};
  std::string error;
  const colourconv_oiio_error_sink sink{&error, put_error};
  // The pixels and the format are checked above: what fails now is the file.
  if ((*module)->write(&writing, &sink) == 0) return Error{prefix(name) + error, ErrorKind::System};
  return true;
}

}  // namespace colourconv::fb::io_detail
