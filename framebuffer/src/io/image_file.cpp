#include "colourconv/fb/io/image_file.hpp"

#include "colourconv/fb/io/image_stream.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "colourconv/fb/io/icc_profile.hpp"
#include "colourconv/printable.hpp"
#include "detail/format_table.hpp"
#include "detail/pixel_codec.hpp"
#include "io/atomic_file.hpp"
#include "io/bmp_file.hpp"
#include "io/jpeg_file.hpp"
#include "io/oiio_file.hpp"
#include "io/png_file.hpp"
#include "io/raw_file.hpp"
#include "io/read_limits.hpp"
#include "io/space_match.hpp"

namespace colourconv::fb {

namespace {

using io_detail::prefix;
using io_detail::system_error;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// --- the colour space of a file being read ------------------------------------------

struct SpaceFound {
  RgbSpace space;
  SpaceSource source = SpaceSource::Untagged;
  std::string detail;
};

void append(std::vector<std::string>& to, std::vector<std::string> from) {
  for (std::string& s : from) to.push_back(std::move(s));
}

std::optional<SpaceFound> space_from_profile(const std::vector<std::byte>& icc,
                                             const PixelFormat& pixels,
                                             const std::filesystem::path& path,
                                             std::vector<std::string>& notes) {
  Result<IccReading> reading = space_from_icc(icc);
  if (!reading) {
    notes.push_back(prefix(path) +
                    "its embedded ICC profile was ignored: " + reading.error().message);
    return std::nullopt;
  }
  for (const std::string& n : reading->notes) notes.push_back(prefix(path) + n);
  if (reading->grey && !pixels.is_grey())
    notes.push_back(prefix(path) + "a grey ICC profile on colour pixels; sRGB primaries assumed");
  return SpaceFound{reading->space, SpaceSource::IccProfile,
                    reading->description.empty()
                        ? std::string("ICC profile (no description)")
                        : "ICC profile '" + printable(reading->description, 80) + "'"};
}

std::optional<SpaceFound> space_from_png_chunks(const io_detail::PngColourChunks& c,
                                                const PixelFormat& pixels,
                                                const std::filesystem::path& path,
                                                std::vector<std::string>& notes) {
  if (c.icc)
    if (auto found = space_from_profile(*c.icc, pixels, path, notes)) return found;
  if (c.srgb) return SpaceFound{sRGB_space(), SpaceSource::PngSrgb, "sRGB chunk"};
  if (!c.chromaticities && !c.file_gamma) return std::nullopt;
  const RgbSpace& srgb = sRGB_space();
  const std::array<xy, 4> p = c.chromaticities
                                  ? *c.chromaticities
                                  : std::array<xy, 4>{srgb.red, srgb.green, srgb.blue, srgb.white};
  TransferFunction transfer(TransferKind::sRGB);
  if (c.file_gamma)
    transfer = io_detail::transfer_from_gamma(1 / *c.file_gamma);
  else
    notes.push_back(prefix(path) + "a cHRM chunk without gAMA; the sRGB transfer function assumed");
  const std::string what = c.chromaticities && c.file_gamma ? "cHRM and gAMA"
                           : c.chromaticities               ? "cHRM"
                                                            : "gAMA";
  Result<io_detail::SpaceMatch> match =
      io_detail::identify_space(p[0], p[1], p[2], p[3], io_detail::sample_decode(transfer), what);
  if (!match) {
    notes.push_back(prefix(path) + "its " + what +
                    " chunks were ignored: " + match.error().message);
    return std::nullopt;
  }
  for (const std::string& n : match->notes) notes.push_back(prefix(path) + n);
  return SpaceFound{match->space, SpaceSource::PngChromaticities, what + " chunks"};
}

// OpenImageIO's colour-space names (its documentation, "Color information
// metadata", and the OCIO built-in names it uses).
std::optional<RgbSpace> space_from_oiio_name(const std::string& name) {
  const std::string n = lower(name);
  const char* builtin = nullptr;
  if (n == "srgb" || n == "srgb_rec709_scene" || n == "srgb_tx" || n == "srgb - texture")
    builtin = "srgb";
  else if (n == "linear" || n == "lin_srgb" || n == "lin_rec709" || n == "scene_linear" ||
           n == "linear rec.709 (srgb)")
    builtin = "rec709-linear";
  else if (n == "rec709")
    builtin = "rec709";
  else if (n == "adobergb" || n == "adobe rgb")
    builtin = "adobe-rgb";
  else if (n == "rec2020")
    builtin = "rec2020";
  else if (n == "lin_rec2020")
    builtin = "rec2020-linear";
  else if (n == "displayp3" || n == "display p3" || n == "p3-d65")
    builtin = "display-p3";
  if (builtin != nullptr) {
    if (Result<RgbSpace> s = rgb_space_by_name(builtin)) return *s;
    return std::nullopt;
  }
  for (const char* gamma_prefix : {"gammacorrected", "gamma"}) {
    const std::string p = gamma_prefix;
    if (n.rfind(p, 0) == 0 && n.size() > p.size()) {
      char* end = nullptr;
      const double g = std::strtod(n.c_str() + p.size(), &end);
      if (end != nullptr && *end == 0 && g >= 0.1 && g <= 10) {
        const RgbSpace& s = sRGB_space();
        Result<RgbSpace> space = rgb_space_by_name(io_detail::custom_space_name(
            s.red, s.green, s.blue, s.white, io_detail::transfer_from_gamma(g)));
        if (space) return *space;
      }
    }
  }
  return std::nullopt;
}

std::optional<SpaceFound> space_from_oiio(const io_detail::OiioRead& r,
                                          const std::filesystem::path& path,
                                          std::vector<std::string>& notes) {
  if (r.icc)
    if (auto found = space_from_profile(*r.icc, r.image.format(), path, notes)) return found;
  if (r.format == "openexr") {
    if (r.chromaticities) {
      const std::array<xy, 4>& c = *r.chromaticities;
      Result<io_detail::SpaceMatch> match = io_detail::identify_space(
          c[0], c[1], c[2], c[3], io_detail::sample_decode(TransferFunction()),
          "the OpenEXR chromaticities");
      if (match) {
        for (const std::string& n : match->notes) notes.push_back(prefix(path) + n);
        return SpaceFound{match->space, SpaceSource::ExrChromaticities, "chromaticities attribute"};
      }
      notes.push_back(prefix(path) + "its chromaticities were ignored: " + match.error().message);
    }
    if (Result<RgbSpace> s = rgb_space_by_name("rec709-linear"))
      return SpaceFound{*s, SpaceSource::ExrDefault, "OpenEXR default (Rec.709 primaries, linear)"};
  }
  // OpenImageIO labels every PNM "Rec709" from the Netpbm specification's
  // wording, not from anything in the file; PPMs in the wild (ImageMagick's,
  // netpbm's own converters) hold sRGB, the default for an untagged file.
  if (!r.colour_space.empty() && r.format != "pnm") {
    if (std::optional<RgbSpace> s = space_from_oiio_name(r.colour_space))
      return SpaceFound{*s, SpaceSource::OiioColourSpace,
                        "OpenImageIO colour space '" + r.colour_space + "'"};
    notes.push_back(prefix(path) + "OpenImageIO's colour space '" + r.colour_space +
                    "' is not one colourconv knows; sRGB assumed");
  }
  return std::nullopt;
}

// --- writing --------------------------------------------------------------------------

Error packed_format_error(const PixelFormat& f) {
  return Error{std::string(f.name) +
               " is a raw frame-buffer format, which no image file type holds: write it with "
               "--raw (write_raw), or convert it to " +
               std::string(unpacked_format(f).name) + " first"};
}

Error needs_palette(const PixelFormat& f) {
  return Error{"the " + std::string(f.name) + " image has no palette; expected one to write it"};
}

int palette_bits(std::size_t entries, bool two_bit) {
  if (entries <= 2) return 1;
  if (entries <= 4 && two_bit) return 2;
  if (entries <= 16) return 4;
  return 8;
}

PixelFormat indexed_format(int bits) {
  using namespace formats;
  return bits == 1 ? INDEXED1 : bits == 2 ? INDEXED2 : bits == 4 ? INDEXED4 : INDEXED8;
}

bool pure_power(const TransferFunction& t, double& gamma) {
  switch (t.kind()) {
    case TransferKind::linear:
      gamma = 1;
      return true;
    case TransferKind::gamma:
      gamma = t.gamma();
      return true;
    case TransferKind::adobe_RGB:
      gamma = 563.0 / 256.0;
      return true;
    case TransferKind::BT1886:
      gamma = 2.4;
      return true;
    default:
      return false;
  }
}

// The iCCP profile name: 1–79 printable Latin-1 characters (PNG §11.3.3.3).
std::string icc_chunk_name(const std::string& space_name) {
  std::string n;
  for (char c : space_name)
    if (c >= 32 && c < 127 && !(c == ' ' && (n.empty() || n.back() == ' '))) n += c;
  while (!n.empty() && n.back() == ' ') n.pop_back();
  if (n.size() > 79) n.resize(79);
  return n.empty() ? "ICC profile" : n;
}

// Indices beyond the palette, named by pixel with rows counted from `first_row`.
Result<bool> check_indices(const ConstImageView& v, std::size_t first_row) {
  const PixelFormat& f = v.format();
  const detail::RowCodec& codec = detail::row_codec(f);
  const std::size_t size = v.palette()->size();
  std::vector<std::uint8_t> indices(v.width());
  for (std::size_t y = 0; y < v.height(); ++y) {
    codec.unpack_indices(f, v.row(y), v.width(), indices.data());
    for (std::size_t x = 0; x < v.width(); ++x)
      if (indices[x] >= size)
        return detail::index_beyond_palette(indices[x], x, first_row + y, size);
  }
  return true;
}

}  // namespace

std::string_view file_type_name(FileType type) noexcept {
  switch (type) {
    case FileType::PNG:
      return "PNG";
    case FileType::TIFF:
      return "TIFF";
    case FileType::JPEG:
      return "JPEG";
    case FileType::OpenEXR:
      return "OpenEXR";
    case FileType::BMP:
      return "BMP";
    case FileType::TGA:
      return "TGA";
  }
  return "?";
}

Result<FileType> file_type_by_extension(const std::filesystem::path& path) {
  const std::string ext = lower(path.extension().string());
  if (ext == ".png") return FileType::PNG;
  if (ext == ".tif" || ext == ".tiff") return FileType::TIFF;
  if (ext == ".jpg" || ext == ".jpeg") return FileType::JPEG;
  if (ext == ".exr") return FileType::OpenEXR;
  if (ext == ".bmp") return FileType::BMP;
  if (ext == ".tga") return FileType::TGA;
  return Error{prefix(path) +
               (ext.empty() ? std::string("no file extension")
                            : "unknown image file type '" + path.extension().string() + "'") +
               "; expected .png, .tif, .tiff, .jpg, .jpeg, .exr, .bmp or .tga (raw frame "
               "buffers are written with --raw)"};
}

PixelFormat unpacked_format(const PixelFormat& f) noexcept {
  if (f.packing != Packing::Word) return f;
  bool deep = false;
  for (std::size_t i = 0; i < f.channel_count; ++i)
    deep = deep || (f.fields[i].channel != Channel::X && f.fields[i].bits > 8);
  if (f.has_alpha()) return deep ? formats::RGBA16161616 : formats::RGBA8888;
  return deep ? formats::RGB161616 : formats::RGB888;
}

Result<PixelFormat> file_pixel_format(FileType type, const PixelFormat& f, const Palette* palette) {
  using namespace formats;
  if (f.packing == Packing::Word) return packed_format_error(f);
  if (f.is_indexed() && (palette == nullptr || palette->empty())) return needs_palette(f);
  const bool alpha = f.is_indexed() ? palette->has_alpha() : f.has_alpha();
  const bool pre = f.alpha == AlphaKind::Premultiplied;
  const int bits = f.is_float() ? 0 : f.fields[0].bits;  // unsigned sample bits
  const bool half = f.sample == SampleType::Half, single = f.sample == SampleType::Float;
  const std::string type_name(file_type_name(type));
  switch (type) {
    case FileType::PNG:
      if (f.is_indexed()) return indexed_format(palette_bits(palette->size(), true));
      if (f.is_grey() && !alpha) return bits >= 1 && bits <= 8 ? f : GREY16;
      if (f.is_grey()) return bits == 8 ? GREYA88 : GREYA1616;
      if (!alpha) return bits == 8 ? RGB888 : RGB161616;
      return bits == 8 ? RGBA8888 : RGBA16161616;
    case FileType::TIFF:
      if (f.is_indexed()) return alpha ? RGBA8888 : RGB888;
      if (f.is_grey() && !alpha) return bits == 16 ? GREY16 : single ? GREY32F : GREY8;
      if (f.is_grey()) return bits == 8 ? GREYA88 : GREYA1616;
      if (!alpha) return bits == 8 ? RGB888 : bits == 16 ? RGB161616 : half ? RGB16F : RGB32F;
      if (pre)
        return bits == 8    ? RGBA8888_PRE
               : bits == 16 ? RGBA16161616_PRE
               : half       ? RGBA16F_PRE
                            : RGBA32F_PRE;
      return bits == 8 ? RGBA8888 : bits == 16 ? RGBA16161616 : half ? RGBA16F : RGBA32F;
    case FileType::JPEG:
      if (alpha)
        return Error{type_name + " holds no alpha channel, and " + std::string(f.name) +
                     (f.is_indexed() ? " has a translucent palette entry" : " has alpha") +
                     ": write .png, .tif or .exr, or drop the alpha first (convert to " +
                     (f.is_grey() ? "GREY8" : "RGB888") + ")"};
      return f.is_grey() ? GREY8 : RGB888;
    case FileType::OpenEXR:
      if (f.is_grey() && !alpha) return GREY32F;
      if (!alpha) return bits == 8 || half || f.is_indexed() ? RGB16F : RGB32F;
      return bits == 8 || half || f.is_indexed() ? RGBA16F_PRE : RGBA32F_PRE;
    case FileType::BMP:
      if (f.is_indexed()) {
        if (alpha)
          return Error{"BMP palettes hold no alpha, and this " + std::string(f.name) +
                       " palette has translucent entries: write .png, or make the palette "
                       "opaque first"};
        return indexed_format(palette_bits(palette->size(), false));
      }
      if (f.is_grey() && !alpha) return bits == 1 ? GREY1 : bits == 2 || bits == 4 ? GREY4 : GREY8;
      return alpha ? RGBA8888 : RGB888;
    case FileType::TGA:
      if (f.is_indexed()) return alpha ? RGBA8888 : RGB888;
      if (f.is_grey()) return alpha ? GREYA88 : GREY8;
      return alpha ? RGBA8888 : RGB888;
  }
  return Error{"unknown file type"};
}

// Float and half samples that are NaN or ±Inf, counted as rows are read:
// conversions do not refuse them (integer formats take NaN as 0 and ±Inf as
// the ends of their range; a float output keeps NaN, and a change of space
// spreads it to the pixel's other channels), so the reader says they are
// there rather than letting them pass unseen.
struct NonFiniteSamples {
  std::uint64_t count = 0;
  std::size_t x = 0, y = 0;  // the first

  void add(const ConstImageView& rows, std::size_t first_row) {
    const PixelFormat& f = rows.format();
    if (f.sample == SampleType::Unsigned) return;
    const bool half = f.sample == SampleType::Half;
    const std::size_t bytes = half ? 2 : 4, per_pixel = f.bits_per_pixel / 8;
    for (std::size_t y = 0; y < rows.height(); ++y) {
      const std::byte* row = rows.row(y);
      for (std::size_t i = 0; i + bytes <= rows.layout().row_bytes(); i += bytes) {
        // The samples are little-endian in memory.
        std::uint32_t v = 0;
        if constexpr (std::endian::native == std::endian::little) {
          std::memcpy(&v, row + i, bytes);
        } else {
          for (std::size_t k = 0; k < bytes; ++k)
            v |= static_cast<std::uint32_t>(row[i + k]) << (8 * k);
        }
        const bool non_finite = half ? (v & 0x7C00) == 0x7C00 : (v & 0x7F800000) == 0x7F800000;
        if (non_finite && count++ == 0) this->x = i / per_pixel, this->y = first_row + y;
      }
    }
  }
  std::string note() const {
    return std::to_string(count) + (count == 1 ? " sample is" : " samples are") +
           " NaN or ±Inf (the first in pixel (" + std::to_string(x) + ", " + std::to_string(y) +
           ")): integer formats take NaN as 0 and ±Inf as the ends of their range, float ones "
           "keep NaN";
  }
};

struct ImageReader::State {
  std::filesystem::path path;
  ImageDescription description;
  std::size_t width = 0, height = 0, next = 0;
  std::string format;
  SpaceSource space_source = SpaceSource::Untagged;
  std::string space_detail;
  std::vector<std::string> notes;
  std::unique_ptr<io_detail::PngRowReader> png;  // PNG, row by row
  std::optional<Image> whole;                    // other files, decoded whole
  io_detail::RawRows raw;                        // raw dumps in linear order
  NonFiniteSamples non_finite;

  // After `rows` (from row `first`) are read: the count, and its note once
  // the last row is in.
  void read(const ConstImageView& rows, std::size_t first) {
    non_finite.add(rows, first);
    if (first + rows.height() == height && non_finite.count != 0)
      notes.push_back(prefix(path) + non_finite.note());
  }
};

ImageReader::ImageReader(std::unique_ptr<State> state) : state_(std::move(state)) {}
ImageReader::ImageReader(ImageReader&&) noexcept = default;
ImageReader& ImageReader::operator=(ImageReader&&) noexcept = default;
ImageReader::~ImageReader() = default;

Result<ImageReader> ImageReader::open(const std::filesystem::path& path, const ReadLimits& limits) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return Error{prefix(path) + "is a folder; expected an image file"};
  unsigned char head[64] = {};
  std::size_t got = 0;
  std::uint64_t file_bytes = 0;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) return system_error(prefix(path) + "cannot open it", errno);
    in.read(reinterpret_cast<char*>(head), sizeof head);
    got = static_cast<std::size_t>(in.gcount());
    in.clear();
    in.seekg(0, std::ios::end);
    const std::streamoff end = in.tellg();
    file_bytes = end > 0 ? static_cast<std::uint64_t>(end) : got;
  }
  if (got == 0) return Error{prefix(path) + "empty file; expected an image"};

  auto s = std::make_unique<State>();
  s->path = path;
  std::optional<SpaceFound> found;
  if (io_detail::is_png_signature(head, got)) {
    Result<std::unique_ptr<io_detail::PngRowReader>> png =
        io_detail::PngRowReader::open(path, limits);
    if (!png) return png.error();
    s->png = std::move(*png);
    s->format = "png";
    s->description.format = s->png->format();
    if (s->png->palette()) s->description.palette = std::make_shared<Palette>(*s->png->palette());
    s->width = s->png->info().width, s->height = s->png->info().height;
    for (const std::string& w : s->png->info().warnings) s->notes.push_back(prefix(path) + w);
    found = space_from_png_chunks(s->png->info().colour, s->png->format(), path, s->notes);
  } else {
    if (Result<bool> ok = io_detail::check_header_claims(path, head, got, file_bytes, limits); !ok)
      return ok.error();
    if (io_detail::is_palette_bmp(head, got)) {
      Result<Image> image = io_detail::read_palette_bmp(path);
      if (!image) return image.error();
      s->whole = std::move(*image);
      s->format = "bmp";
    } else {
      Result<io_detail::OiioRead> r = io_detail::read_with_oiio(path, limits);
      if (!r) return r.error();
      append(s->notes, std::move(r->notes));
      found = space_from_oiio(*r, path, s->notes);
      s->whole = std::move(r->image);
      s->format = r->format;
    }
    s->description = ImageDescription::of(std::as_const(*s->whole).view());
    s->width = s->whole->width(), s->height = s->whole->height();
  }
  if (found) {
    s->description.space = found->space;
    s->space_source = found->source;
    s->space_detail = std::move(found->detail);
  } else {
    s->description.space = sRGB_space();
    s->space_source = SpaceSource::Untagged;
    s->space_detail = "untagged (sRGB assumed)";
  }
  if (s->whole) s->whole->set_space(s->description.space);
  return ImageReader(std::move(s));
}

Result<ImageReader> ImageReader::open_raw(const std::filesystem::path& path,
                                          const ImageLayout& layout, std::uint64_t offset) {
  auto s = std::make_unique<State>();
  s->path = path;
  s->format = "raw";
  s->space_detail = "raw (sRGB unless told)";
  if (layout.order.kind == ScanOrderKind::Linear) {
    Result<io_detail::RawRows> rows = io_detail::RawRows::open(path, layout, offset);
    if (!rows) return rows.error();
    s->raw = std::move(*rows);
  } else {
    Result<Image> image = read_raw(path, layout, offset);
    if (!image) return image.error();
    s->whole = std::move(*image);
  }
  s->description.format = layout.format;
  s->width = layout.width, s->height = layout.height;
  // Bytes after the image (and its last row's padding) are allowed — a dump
  // of a larger memory, a trailer — but said: they are also what a wrong
  // width, format or stride leaves over.
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const ImageLayout laid =
      *make_layout(layout.width, layout.height, layout.format, layout.stride, layout.order);
  const std::uint64_t used = offset + laid.stride * laid.height;
  if (!ec && size > used)
    s->notes.push_back(prefix(path) + std::to_string(size - used) +
                       " bytes after the image were not read (" + describe_layout(laid) +
                       (offset != 0 ? " at offset " + std::to_string(offset) : std::string()) +
                       " is " + std::to_string(used - offset) + " bytes)");
  return ImageReader(std::move(s));
}

std::size_t ImageReader::width() const noexcept {
  return state_->width;
}
std::size_t ImageReader::height() const noexcept {
  return state_->height;
}
const ImageDescription& ImageReader::description() const noexcept {
  return state_->description;
}
void ImageReader::set_space(const RgbSpace& space) {
  state_->description.space = space;
  if (state_->whole) state_->whole->set_space(space);
}
void ImageReader::set_palette(const Palette& palette) {
  state_->description.palette = std::make_shared<const Palette>(palette);
  if (state_->whole) state_->whole->set_palette(palette);
}
const std::string& ImageReader::format_name() const noexcept {
  return state_->format;
}
SpaceSource ImageReader::space_source() const noexcept {
  return state_->space_source;
}
const std::string& ImageReader::space_detail() const noexcept {
  return state_->space_detail;
}
const std::vector<std::string>& ImageReader::notes() const noexcept {
  return state_->notes;
}

Result<bool> ImageReader::read_rows(const ImageView& rows) {
  State& s = *state_;
  const std::size_t n = rows.height();
  if (!detail::same_layout(rows.format(), s.description.format) || rows.width() != s.width ||
      s.next + n > s.height)
    return Error{prefix(s.path) + "rows asked for that the image does not have"};
  if (s.png) {
    const std::size_t warned = s.png->info().warnings.size();
    Result<bool> ok = s.png->read_rows(rows);
    if (ok && s.next + n == s.height) ok = s.png->finish();
    const std::vector<std::string>& warnings = s.png->info().warnings;
    for (std::size_t i = warned; i < warnings.size(); ++i)
      s.notes.push_back(prefix(s.path) + warnings[i]);
    if (!ok) return ok.error();
  } else if (s.whole) {
    const std::size_t bytes = s.whole->layout().row_bytes();
    for (std::size_t y = 0; y < n; ++y)
      std::memcpy(rows.row(y), std::as_const(*s.whole).view().row(s.next + y), bytes);
  } else {
    for (std::size_t y = 0; y < n; ++y)
      if (Result<bool> ok = s.raw.read_row(rows.row(y)); !ok) return ok.error();
  }
  s.read(rows, s.next);
  s.next += n;
  return true;
}

Result<Image> ImageReader::read_rest() {
  State& s = *state_;
  if (s.whole && s.next == 0) {
    s.next = s.height;
    Image image = std::move(*s.whole);
    s.whole.reset();
    s.read(std::as_const(image).view(), 0);
    return image;
  }
  Result<Image> image = Image::make_for_overwrite(
      ImageLayout{s.width, s.height - s.next, 0, s.description.format, {}});
  if (!image) return image.error().prefixed(prefix(s.path));
  image->set_space(s.description.space);
  if (s.description.palette) image->set_palette(*s.description.palette);
  if (Result<bool> ok = read_rows(image->view()); !ok) return ok.error();
  return image;
}

Result<ImageFile> read_image(const std::filesystem::path& path, const ReadLimits& limits) {
  Result<ImageReader> reader = ImageReader::open(path, limits);
  if (!reader) return reader.error();
  Result<Image> image = reader->read_rest();
  if (!image) return image.error();
  ImageFile file;
  file.image = std::move(*image);
  file.format = reader->format_name();
  file.space_source = reader->space_source();
  file.space_detail = reader->space_detail();
  file.notes = reader->notes();
  return file;
}

struct ImageWriter::State {
  std::filesystem::path path;
  FileType type = FileType::PNG;
  ImageDescription stored;
  std::size_t width = 0, height = 0, written = 0;
  WriteReport report;
  std::optional<io_detail::TempFile> temp;
  io_detail::OiioWrite oiio;
  std::unique_ptr<io_detail::PngRowWriter> png;  // PNG, row by row
  std::optional<Image> whole;                    // other types: gathered, written at finish
  std::optional<io_detail::RawRowWriter> raw;    // raw dumps
  bool is_raw = false;
  bool completed = false;  // complete() succeeded: the temporary awaits commit()
};

ImageWriter::ImageWriter(std::unique_ptr<State> state) : state_(std::move(state)) {}
ImageWriter::ImageWriter(ImageWriter&&) noexcept = default;
ImageWriter& ImageWriter::operator=(ImageWriter&&) noexcept = default;
ImageWriter::~ImageWriter() = default;

Result<ImageWriter> ImageWriter::create(const std::filesystem::path& path, std::size_t width,
                                        std::size_t height, const ImageDescription& image,
                                        const WriteOptions& options) {
  FileType type;
  if (options.type) {
    type = *options.type;
  } else {
    Result<FileType> t = file_type_by_extension(path);
    if (!t) return t.error();
    type = *t;
  }
  if (width == 0 || height == 0) return Error{prefix(path) + "the image to write is empty"};
  if (options.jpeg_quality < 1 || options.jpeg_quality > 100)
    return Error{prefix(path) + "JPEG quality " + std::to_string(options.jpeg_quality) +
                 " is out of range; expected 1 to 100"};
  const Palette* palette = image.format.is_indexed() ? image.palette.get() : nullptr;
  Result<PixelFormat> target = file_pixel_format(type, image.format, palette);
  if (!target) return target.error().prefixed(prefix(path));
  if (Result<ImageLayout> layout = make_layout(width, height, *target); !layout)
    return layout.error().prefixed(prefix(path));

  // The space the file's values are in.
  RgbSpace space = image.space;
  if (type == FileType::OpenEXR) {
    if (!space.transfer.is_linear()) space = io_detail::linear_form(space);
  } else if ((type == FileType::BMP || type == FileType::TGA) && options.tag_space &&
             !same_encoding(space, sRGB_space())) {
    if (!io_detail::same_primaries(space, sRGB_space()))
      return Error{prefix(path) + std::string(file_type_name(type)) +
                   " files cannot record a colour space, and " + space.name +
                   " is not sRGB (it would be read back as sRGB): convert the image to srgb "
                   "first, or write .png, .tif or .jpg, which carry an ICC profile"};
    space = sRGB_space();  // same primaries: re-encoded, no gamut lost
  }

  auto s = std::make_unique<State>();
  s->path = path;
  s->type = type;
  s->width = width, s->height = height;
  s->stored = {*target, space, target->is_indexed() ? image.palette : nullptr};
  s->report.type = type;
  s->report.format = *target;

  // What the file says about its colours.
  io_detail::PngColourTag png_tag;
  s->oiio.jpeg_quality = options.jpeg_quality;
  s->report.space_tag = "none";
  if (options.tag_space) {
    const bool srgb = same_encoding(space, sRGB_space());
    if (type == FileType::PNG && srgb) {
      png_tag.srgb = true;
      s->report.space_tag = "sRGB chunk";
    } else if (type == FileType::PNG || type == FileType::TIFF || type == FileType::JPEG) {
      // Grey pixels may carry only a grey profile (ICC.1 §7.2.6; libpng enforces it).
      const bool grey = target->is_grey();
      Result<std::vector<std::byte>> icc =
          icc_profile_from_space(space, grey ? IccData::Grey : IccData::RGB);
      if (!icc) return icc.error().prefixed(prefix(path));
      if (type == FileType::PNG) {
        png_tag.icc = std::move(*icc);
        png_tag.icc_name = icc_chunk_name(space.name);
        s->report.space_tag = "iCCP";
        if (double gamma = 0; pure_power(space.transfer, gamma)) {
          if (!grey)
            png_tag.chromaticities =
                std::array<xy, 4>{space.red, space.green, space.blue, space.white};
          png_tag.file_gamma = 1 / gamma;
          s->report.space_tag = grey ? "iCCP + gAMA" : "iCCP + cHRM + gAMA";
        }
      } else {
        s->oiio.icc = std::move(*icc);
        s->report.space_tag = "ICC profile";
      }
    } else if (type == FileType::OpenEXR) {
      s->oiio.chromaticities = std::array<xy, 4>{space.red, space.green, space.blue, space.white};
      s->report.space_tag = "chromaticities";
    }
  }

  Result<io_detail::TempFile> temp = io_detail::TempFile::create(path);
  if (!temp) return temp.error();
  s->temp.emplace(std::move(*temp));
  if (type == FileType::PNG) {
    Result<std::unique_ptr<io_detail::PngRowWriter>> png =
        io_detail::PngRowWriter::create(s->temp->path(), path, width, height, *target,
                                        s->stored.palette.get(), png_tag, options.convert.threads);
    if (!png) return png.error();
    s->png = std::move(*png);
  } else {
    Result<Image> whole = Image::make(width, height, *target);
    if (!whole) return whole.error().prefixed(prefix(path));
    whole->set_space(space);
    if (s->stored.palette) whole->set_palette(*s->stored.palette);
    s->whole = std::move(*whole);
  }
  return ImageWriter(std::move(s));
}

Result<ImageWriter> ImageWriter::create_raw(const std::filesystem::path& path,
                                            const ImageLayout& layout, const RgbSpace& space,
                                            std::shared_ptr<const Palette> palette, RawWrite mode) {
  auto s = std::make_unique<State>();
  s->path = path;
  s->is_raw = true;
  s->width = layout.width, s->height = layout.height;
  s->stored = {layout.format, space, layout.format.is_indexed() ? std::move(palette) : nullptr};
  s->report.format = layout.format;
  s->report.space_tag = "none";
  if (layout.order.kind == ScanOrderKind::Linear || mode == RawWrite::Tight) {
    Result<io_detail::RawRowWriter> raw = io_detail::RawRowWriter::create(path, layout, mode);
    if (!raw) return raw.error();
    s->raw.emplace(std::move(*raw));
  } else {
    Result<Image> whole = Image::make(layout);
    if (!whole) return whole.error().prefixed(prefix(path));
    s->whole = std::move(*whole);
  }
  return ImageWriter(std::move(s));
}

const ImageDescription& ImageWriter::stored() const noexcept {
  return state_->stored;
}
std::size_t ImageWriter::width() const noexcept {
  return state_->width;
}
std::size_t ImageWriter::height() const noexcept {
  return state_->height;
}

Result<bool> ImageWriter::write_rows(const ConstImageView& rows) {
  State& s = *state_;
  const std::size_t n = rows.height();
  if (!detail::same_layout(rows.format(), s.stored.format) || rows.width() != s.width ||
      s.written + n > s.height)
    return Error{prefix(s.path) + "rows given that the image does not have"};
  if (s.stored.format.is_indexed())
    if (Result<bool> ok = check_indices(rows, s.written); !ok)
      return ok.error().prefixed(prefix(s.path));
  Result<bool> ok = true;
  if (s.png) {
    ok = s.png->write_rows(rows);
  } else if (s.whole) {
    const std::size_t bytes = rows.layout().row_bytes();
    for (std::size_t y = 0; y < n; ++y)
      std::memcpy(s.whole->view().row(s.written + y), rows.row(y), bytes);
  } else {
    for (std::size_t y = 0; ok && y < n; ++y) ok = s.raw->write_row(rows.row(y));
  }
  if (!ok) return ok.error();
  s.written += n;
  return true;
}

namespace {

// At least the header and the rows of uncompressed pixels: BMP's 54 bytes
// and rows padded to 4 bytes, Targa's 18 and rows as they are.
Result<bool> check_uncompressed_size(const std::filesystem::path& file,
                                     const std::filesystem::path& name, FileType type,
                                     const ConstImageView& pixels) {
  const std::size_t bytes = pixels.format().bits_per_pixel / 8, w = pixels.width();
  const std::size_t least = type == FileType::BMP ? 54 + (w * bytes + 3) / 4 * 4 * pixels.height()
                                                  : 18 + w * bytes * pixels.height();
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) return system_error(prefix(name) + "cannot check the written file", ec.value());
  if (size < least)
    return Error{prefix(name) + "the file came out short (" + std::to_string(size) +
                     " bytes of at least " + std::to_string(least) +
                     "): the disk is full or a file-size limit was reached",
                 ErrorKind::System};
  return true;
}

}  // namespace

Result<WriteReport> ImageWriter::finish() {
  Result<WriteReport> report = complete();
  if (!report) return report;
  if (state_->is_raw) return report;  // committed as it was completed
  if (Result<bool> committed = commit(); !committed) return committed.error();
  return report;
}

Result<bool> ImageWriter::commit() {
  State& s = *state_;
  if (s.is_raw) return Error{prefix(s.path) + "a raw dump is committed as it is completed"};
  if (!s.completed) return Error{prefix(s.path) + "the file is not complete"};
  return s.temp->commit();
}

Result<WriteReport> ImageWriter::complete() {
  State& s = *state_;
  if (s.written != s.height)
    return Error{prefix(s.path) + "only " + std::to_string(s.written) + " of " +
                 std::to_string(s.height) + " rows were given"};
  if (s.is_raw) {
    if (s.whole) {
      Result<std::size_t> done = write_raw(s.path, std::as_const(*s.whole).view());
      if (!done) return done.error();
    } else if (Result<bool> done = s.raw->commit(); !done) {
      return done.error();
    }
    return s.report;
  }
  Result<bool> written = true;
  if (s.png) {
    written = s.png->finish();
  } else {
    const ConstImageView pixels = std::as_const(*s.whole).view();
    const std::filesystem::path& file = s.temp->path();
    switch (s.type) {
      case FileType::BMP:
        if (pixels.format().bits_per_pixel <= 8) {
          written = io_detail::write_palette_bmp(file, s.path, pixels);
          break;
        }
        s.oiio.format = "bmp";
        written = io_detail::write_with_oiio(file, s.path, pixels, s.oiio);
        break;
      case FileType::JPEG:
        written = io_detail::write_jpeg(file, s.path, pixels, s.oiio.jpeg_quality, s.oiio.icc);
        break;
      case FileType::TIFF:
      case FileType::OpenEXR:
      case FileType::TGA:
        s.oiio.format = s.type == FileType::TIFF      ? "tiff"
                        : s.type == FileType::OpenEXR ? "openexr"
                                                      : "targa";
        written = io_detail::write_with_oiio(file, s.path, pixels, s.oiio);
        break;
      case FileType::PNG:
        break;
    }
  }
  if (!written) return written.error();  // the temporary goes with `temp`
  // OpenImageIO's BMP and Targa writers report success when their writes
  // fail (a full disk, a file-size limit): a file shorter than its header
  // and uncompressed pixels is such a write, and is not committed.
  if (s.type == FileType::BMP || s.type == FileType::TGA)
    if (Result<bool> whole =
            check_uncompressed_size(s.temp->path(), s.path, s.type, std::as_const(*s.whole).view());
        !whole)
      return whole.error();
  s.completed = true;
  return s.report;
}

namespace {

// write_image up to the rename: the writer, completed, and its report.
Result<std::pair<ImageWriter, WriteReport>> write_completed(const std::filesystem::path& path,
                                                            ConstImageView image,
                                                            const WriteOptions& options) {
  if (image.data() == nullptr || image.width() == 0)
    return Error{prefix(path) + "the image to write is empty"};
  Result<ImageWriter> writer = ImageWriter::create(path, image.width(), image.height(),
                                                   ImageDescription::of(image), options);
  if (!writer) return writer.error();
  const ImageDescription& stored = writer->stored();
  std::optional<Image> converted;
  ConstImageView pixels = image;
  const bool convert_first = !detail::same_layout(stored.format, image.format()) ||
                             !same_encoding(stored.space, image.space());
  if (convert_first) {
    Result<Image> dst = Image::make(image.width(), image.height(), stored.format);
    if (!dst) return dst.error().prefixed(prefix(path));
    dst->set_space(stored.space);
    if (stored.palette) dst->set_palette(*stored.palette);
    Result<ConvertReport> c = convert(image, dst->view(), options.convert);
    if (!c) return c.error().prefixed(prefix(path));
    converted = std::move(*dst);
    pixels = std::as_const(*converted).view();
  }
  if (pixels.layout().order.kind == ScanOrderKind::Linear) {
    if (Result<bool> ok = writer->write_rows(pixels); !ok) return ok.error();
  } else {
    for (std::size_t y = 0; y < pixels.height(); ++y) {
      const Result<ConstImageView> row = ConstImageView::make(
          std::span(pixels.row(y), pixels.layout().row_bytes()),
          *make_layout(pixels.width(), 1, pixels.format()), pixels.space(), pixels.palette());
      if (!row) return row.error();
      if (Result<bool> ok = writer->write_rows(*row); !ok) return ok.error();
    }
  }
  Result<WriteReport> report = writer->complete();
  if (!report) return report.error();
  report->converted = convert_first;
  return std::pair(std::move(*writer), *report);
}

}  // namespace

Result<WriteReport> write_image(const std::filesystem::path& path, ConstImageView image,
                                const WriteOptions& options) {
  Result<std::pair<ImageWriter, WriteReport>> done = write_completed(path, image, options);
  if (!done) return done.error();
  if (Result<bool> committed = done->first.commit(); !committed) return committed.error();
  return done->second;
}

Result<WriteReport> ImageFileGroup::add(const std::filesystem::path& path, ConstImageView image,
                                        const WriteOptions& options) {
  Result<std::pair<ImageWriter, WriteReport>> done = write_completed(path, image, options);
  if (!done) return done.error();
  pending_.push_back(std::move(done->first));
  return done->second;
}

Result<bool> ImageFileGroup::commit() {
  for (ImageWriter& w : pending_)
    if (Result<bool> committed = w.commit(); !committed) return committed.error();
  pending_.clear();
  return true;
}

}  // namespace colourconv::fb
