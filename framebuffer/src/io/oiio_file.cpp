#include "io/oiio_file.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstring>

#include "io/atomic_file.hpp"

namespace colourconv::fb::io_detail {

namespace {

namespace oiio = OIIO;

// OpenImageIO's messages may span lines; ours are one line.
std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text.empty() ? "no reason given" : text;
}

// The error of a failed call, from the object or else from the library's
// per-thread slot (which is cleared by reading it, so it never leaks into a
// later message).
template <typename T>
std::string error_of(const T* object) {
  std::string e = object != nullptr ? object->geterror() : std::string();
  const std::string global = oiio::geterror();
  if (e.empty()) e = global;
  return one_line(e);
}

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

std::string channel_list(const oiio::ImageSpec& spec) {
  std::string s;
  for (int i = 0; i < spec.nchannels; ++i) {
    if (i != 0) s += ", ";
    s += i < static_cast<int>(spec.channelnames.size())
             ? spec.channelnames[static_cast<std::size_t>(i)]
             : std::string("?");
  }
  return s;
}

enum class Depth { U8, U16, Half, Float };

PixelFormat format_for(int channels, Depth depth, bool premultiplied) {
  using namespace formats;
  switch (channels) {
    case 1:
      return depth == Depth::U8 ? GREY8 : depth == Depth::U16 ? GREY16 : GREY32F;
    case 2:
      return depth == Depth::U8    ? GREYA88
             : depth == Depth::U16 ? GREYA1616
                                   : (premultiplied ? RGBA32F_PRE : RGBA32F);
    case 3:
      return depth == Depth::U8     ? RGB888
             : depth == Depth::U16  ? RGB161616
             : depth == Depth::Half ? RGB16F
                                    : RGB32F;
    default:
      if (premultiplied)
        return depth == Depth::U8     ? RGBA8888_PRE
               : depth == Depth::U16  ? RGBA16161616_PRE
               : depth == Depth::Half ? RGBA16F_PRE
                                      : RGBA32F_PRE;
      return depth == Depth::U8     ? RGBA8888
             : depth == Depth::U16  ? RGBA16161616
             : depth == Depth::Half ? RGBA16F
                                    : RGBA32F;
  }
}

// Our samples are little-endian, OpenImageIO's in native order: swapped on a
// big-endian machine (either way).
void swap_on_big_endian(std::byte* data, std::size_t bytes, std::size_t sample_size) {
  if constexpr (std::endian::native == std::endian::big) {
    for (std::size_t i = 0; i + sample_size <= bytes; i += sample_size)
      std::reverse(data + i, data + i + sample_size);
  } else {
    (void)data, (void)bytes, (void)sample_size;
  }
}

}  // namespace

Result<OiioRead> read_with_oiio(const std::filesystem::path& path) {
  oiio::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // straight alpha stays straight
  auto in = oiio::ImageInput::open(path.string(), &config);
  if (!in)
    return Error{prefix(path) + "not an image OpenImageIO can read (" +
                 error_of<oiio::ImageInput>(nullptr) +
                 "); expected a PNG, TIFF, JPEG, OpenEXR, BMP, Targa or other image file"};
  OiioRead out;
  out.format = in->format_name();
  const oiio::ImageSpec spec = in->spec();
  if (spec.deep)
    return Error{prefix(path) +
                 "a deep image (samples at several depths per pixel); expected a "
                 "flat image"};
  const int channels = spec.nchannels;
  const bool has_alpha = channels == 2 || channels == 4;
  if (channels < 1 || channels > 4 ||
      (channels == 4 && spec.alpha_channel != 3 &&
       !(spec.channelnames.size() == 4 && (equal_ignoring_case(spec.channelnames[3], "A") ||
                                           equal_ignoring_case(spec.channelnames[3], "alpha")))))
    return Error{prefix(path) + std::to_string(channels) + " channels (" + channel_list(spec) +
                 ") are unsupported; expected 1 (grey), 2 (grey, alpha), 3 (RGB) or 4 (RGBA)"};
  if (spec.width <= 0 || spec.height <= 0 || spec.depth > 1)
    return Error{prefix(path) + "a " + std::to_string(spec.width) + "x" +
                 std::to_string(spec.height) + "x" + std::to_string(spec.depth) +
                 " image is unsupported; expected a 2D image"};

  Depth depth = Depth::Float;
  oiio::TypeDesc type = oiio::TypeDesc::FLOAT;
  const bool mixed =
      !spec.channelformats.empty() &&
      std::any_of(spec.channelformats.begin(), spec.channelformats.end(),
                  [&](const oiio::TypeDesc& t) { return t != spec.channelformats[0]; });
  if (!mixed) {
    switch (spec.format.basetype) {
      case oiio::TypeDesc::UINT8:
        depth = Depth::U8, type = oiio::TypeDesc::UINT8;
        break;
      case oiio::TypeDesc::UINT16:
        depth = Depth::U16, type = oiio::TypeDesc::UINT16;
        break;
      case oiio::TypeDesc::HALF:
        // No half grey format: one-channel (and grey + alpha) half is read as float.
        if (channels >= 3) depth = Depth::Half, type = oiio::TypeDesc::HALF;
        break;
      case oiio::TypeDesc::FLOAT:
        break;
      default:
        out.notes.push_back(prefix(path) + std::string(spec.format.c_str()) +
                            " samples were read as float");
        break;
    }
  } else {
    out.notes.push_back(prefix(path) + "channels of different sample types were read as float");
  }

  // Associated alpha: OpenEXR always; TIFF unless its ExtraSamples say
  // unassociated (then OpenImageIO, asked to, leaves it and says so);
  // every other format OpenImageIO reads holds straight alpha.
  const bool said_unassociated = spec.get_int_attribute("oiio:UnassociatedAlpha", 0) != 0;
  const bool premultiplied =
      has_alpha && !said_unassociated && (out.format == "openexr" || out.format == "tiff");

  // There is no pre-multiplied grey + alpha format: that becomes RGBA32F_PRE.
  if (channels == 2 && premultiplied) depth = Depth::Float, type = oiio::TypeDesc::FLOAT;
  const auto w = static_cast<std::size_t>(spec.width), h = static_cast<std::size_t>(spec.height);
  const PixelFormat format = format_for(channels, depth, premultiplied);
  Result<Image> image = Image::make(w, h, format);
  if (!image) return Error{prefix(path) + image.error().message};
  const std::size_t sample = type.size();
  if (channels == 2 && depth == Depth::Float) {
    // Grey + alpha in float: read as two channels, widen to RGBA.
    std::vector<float> ga(2 * w * h);
    if (!in->read_image(0, 0, 0, channels, type, ga.data()))
      return Error{prefix(path) + "cannot read its pixels (" + error_of(in.get()) + ")"};
    const ImageView v = image->view();
    for (std::size_t y = 0; y < h; ++y) {
      auto* row = reinterpret_cast<float*>(v.row(y));
      for (std::size_t x = 0; x < w; ++x) {
        const float g = ga[2 * (y * w + x)], a = ga[2 * (y * w + x) + 1];
        row[4 * x] = row[4 * x + 1] = row[4 * x + 2] = g;
        row[4 * x + 3] = a;
      }
    }
  } else {
    const auto stride = static_cast<oiio::stride_t>(image->layout().stride);
    if (!in->read_image(0, 0, 0, channels, type, image->bytes().data(), oiio::AutoStride, stride))
      return Error{prefix(path) + "cannot read its pixels (" + error_of(in.get()) + ")"};
    swap_on_big_endian(image->bytes().data(), image->bytes().size(), sample);
  }
  out.image = std::move(*image);
  // A reader may succeed and still have something to say (libjpeg's
  // "premature end of data", for one).
  if (in->has_error()) out.notes.push_back(prefix(path) + "OpenImageIO: " + error_of(in.get()));

  if (const oiio::ParamValue* p = spec.find_attribute("ICCProfile");
      p != nullptr && p->type().basetype == oiio::TypeDesc::UINT8 && p->datasize() > 0) {
    const auto* bytes = static_cast<const std::byte*>(p->data());
    out.icc.emplace(bytes, bytes + p->datasize());
  }
  if (const oiio::ParamValue* p = spec.find_attribute("chromaticities");
      p != nullptr && p->type().basetype == oiio::TypeDesc::FLOAT &&
      p->type().numelements() * p->type().aggregate == 8) {
    const auto* c = static_cast<const float*>(p->data());
    out.chromaticities =
        std::array<xy, 4>{xy{c[0], c[1]}, xy{c[2], c[3]}, xy{c[4], c[5]}, xy{c[6], c[7]}};
  }
  out.colour_space = spec.get_string_attribute("oiio:ColorSpace");
  if (const int orientation = spec.get_int_attribute("Orientation", 1); orientation != 1)
    out.notes.push_back(prefix(path) + "its Exif orientation " + std::to_string(orientation) +
                        " was not applied; the pixels are as stored");
  if (spec.x != 0 || spec.y != 0 || spec.full_width != spec.width ||
      spec.full_height != spec.height)
    out.notes.push_back(prefix(path) + "only its data window was read (" +
                        std::to_string(spec.width) + "x" + std::to_string(spec.height) + " at " +
                        std::to_string(spec.x) + "," + std::to_string(spec.y) + ")");
  if (in->seek_subimage(1, 0))
    out.notes.push_back(prefix(path) + "only the first of its images was read");
  oiio::geterror();  // a failed seek leaves a message behind
  in->close();
  return out;
}

Result<bool> write_with_oiio(const std::filesystem::path& file, const std::filesystem::path& name,
                             const ConstImageView& image, const OiioWrite& how) {
  const PixelFormat& f = image.format();
  if (f.packing != Packing::Bytes)
    return Error{prefix(name) + std::string(f.name) + " cannot be written by OpenImageIO"};
  oiio::TypeDesc type;
  const unsigned bits = f.fields[0].bits;
  if (f.sample == SampleType::Unsigned && bits == 8)
    type = oiio::TypeDesc::UINT8;
  else if (f.sample == SampleType::Unsigned && bits == 16)
    type = oiio::TypeDesc::UINT16;
  else if (f.sample == SampleType::Half)
    type = oiio::TypeDesc::HALF;
  else if (f.sample == SampleType::Float)
    type = oiio::TypeDesc::FLOAT;
  else
    return Error{prefix(name) + std::string(f.name) + " cannot be written by OpenImageIO"};
  const int channels = f.channel_count;
  const char* const grey_names[] = {"Y", "A"};
  const char* const rgb_names[] = {"R", "G", "B", "A"};
  for (int i = 0; i < channels; ++i) {
    const Channel expected =
        f.is_grey()
            ? (i == 0 ? Channel::Grey : Channel::A)
            : (i < 3 ? std::array{Channel::R, Channel::G, Channel::B}[static_cast<std::size_t>(i)]
                     : Channel::A);
    if (f.fields[static_cast<std::size_t>(i)].channel != expected)
      return Error{prefix(name) + std::string(f.name) + "'s channel order cannot be written"};
  }

  oiio::ImageSpec spec(static_cast<int>(image.width()), static_cast<int>(image.height()), channels,
                       type);
  spec.channelnames.clear();
  for (int i = 0; i < channels; ++i)
    spec.channelnames.emplace_back(f.is_grey() ? grey_names[i] : rgb_names[i]);
  spec.alpha_channel = f.has_alpha() ? channels - 1 : -1;
  if (f.alpha == AlphaKind::Straight) spec.attribute("oiio:UnassociatedAlpha", 1);
  if (how.format == "tiff" && f.sample == SampleType::Half) spec.attribute("tiff:half", 1);
  if (how.format == "jpeg") spec.attribute("CompressionQuality", how.jpeg_quality);
  if (!how.icc.empty())
    spec.attribute("ICCProfile",
                   oiio::TypeDesc(oiio::TypeDesc::UINT8, static_cast<int>(how.icc.size())),
                   how.icc.data());
  if (how.chromaticities) {
    const std::array<xy, 4>& c = *how.chromaticities;
    const float v[8] = {static_cast<float>(c[0].x), static_cast<float>(c[0].y),
                        static_cast<float>(c[1].x), static_cast<float>(c[1].y),
                        static_cast<float>(c[2].x), static_cast<float>(c[2].y),
                        static_cast<float>(c[3].x), static_cast<float>(c[3].y)};
    spec.attribute("chromaticities", oiio::TypeDesc(oiio::TypeDesc::FLOAT, 8), v);
  }
  spec.attribute("Software", "colourconv");

  auto out = oiio::ImageOutput::create(how.format);
  if (!out)
    return Error{prefix(name) + "OpenImageIO has no " + how.format + " writer (" +
                 error_of<oiio::ImageOutput>(nullptr) + ")"};
  if (!out->open(file.string(), spec))
    return Error{prefix(name) + "cannot write it (" + error_of(out.get()) + ")"};
  const std::size_t row_bytes = image.layout().row_bytes();
  std::vector<std::byte> row(row_bytes);
  for (std::size_t y = 0; y < image.height(); ++y) {
    std::memcpy(row.data(), image.row(y), row_bytes);
    swap_on_big_endian(row.data(), row.size(), type.size());
    if (!out->write_scanline(static_cast<int>(y), 0, type, row.data()))
      return Error{prefix(name) + "cannot write it (" + error_of(out.get()) + ")"};
  }
  if (!out->close())
    return Error{prefix(name) + "cannot finish writing it (" + error_of(out.get()) + ")"};
  return true;
}

}  // namespace colourconv::fb::io_detail
