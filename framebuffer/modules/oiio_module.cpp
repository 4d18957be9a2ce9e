// libcolourconv-oiio.so: image files through OpenImageIO, behind the C
// interface of io/oiio_module_abi.hpp. The library opens it on first use
// (io/oiio_file.cpp); everything here is OpenImageIO's side of that: opening
// the file, choosing the sample type the pixels are read in, the attributes
// that carry colour, and writing. Messages are one line without the path,
// which the library puts in front.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "io/oiio_module_abi.hpp"

// OpenImageIO 2.4's decode_icc_profile, which every reader of an embedded ICC
// profile calls from inside ImageInput::open (TIFF, JPEG, PSD, JPEG 2000), reads
// past the end of the profile when one tag's offset or size is wrong: it
// checks offset + size in 32 bits, which wraps, and subtracts 8 or 12 from a
// text tag's size without checking it, so a single bad entry in the tag table
// is a read gigabytes away and the process ends in SIGSEGV before any pixel is
// read. (Later releases check each span; the 2.4 series Debian ships does not.)
//
// The function only copies the profile's header fields and text tags into
// "ICCProfile:…" attributes, which colourconv never reads: it takes the
// profile's bytes from the "ICCProfile" attribute, set before the call, and
// reads them with Little CMS. So this module defines the function itself, as
// one that reads nothing. The module is the first object of the group dlopen
// loads it with, and OpenImageIO calls the function through its PLT, so the
// dynamic linker binds OpenImageIO's calls to this definition; the
// command-line tests open a TIFF and a JPEG whose profile has a tag offset of
// 2³² − 16 to show it. A program that has itself linked OpenImageIO before
// opening the module keeps OpenImageIO's own definition (it is found first,
// in the global scope).
OIIO_NAMESPACE_BEGIN
__attribute__((visibility("default"))) bool decode_icc_profile(cspan<uint8_t> iccdata,
                                                               ImageSpec& spec, std::string& error);
bool decode_icc_profile(cspan<uint8_t> /*iccdata*/, ImageSpec& /*spec*/, std::string& error) {
  error = "colourconv reads ICC profiles with Little CMS, not here";
  return false;
}
OIIO_NAMESPACE_END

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

// What a reader said during a read: its first message, with the count of the
// rest (libtiff says the same thing once per strip), and without the file's
// name, which OpenImageIO's JPEG reader appends in brackets and the library
// puts in front.
std::string summary_of(std::string all, std::string_view path) {
  const std::string named = " (\"" + std::string(path) + "\")";
  for (std::size_t at; (at = all.find(named)) != std::string::npos;) all.erase(at, named.size());
  std::size_t lines = 0;
  std::string first;
  for (std::size_t start = 0; start < all.size();) {
    std::size_t end = all.find('\n', start);
    if (end == std::string::npos) end = all.size();
    if (end > start) {
      if (lines++ == 0) first = all.substr(start, end - start);
    }
    start = end + 1;
  }
  first = one_line(first);
  if (lines > 1) first += "; " + std::to_string(lines - 1) + " more like it";
  return first;
}

// Everything the reader said (reading clears it).
std::string said_by(oiio::ImageInput& in) {
  std::string all = in.geterror();
  if (all.empty()) all = oiio::geterror();
  return all;
}

std::string read_error_of(oiio::ImageInput& in, std::string_view path) {
  return summary_of(said_by(in), path);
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

// Our samples are little-endian, OpenImageIO's in native order: swapped on a
// big-endian machine (either way).
void swap_on_big_endian(unsigned char* data, std::size_t bytes, std::size_t sample_size) {
  if constexpr (std::endian::native == std::endian::big) {
    for (std::size_t i = 0; i + sample_size <= bytes; i += sample_size)
      std::reverse(data + i, data + i + sample_size);
  } else {
    (void)data, (void)bytes, (void)sample_size;
  }
}

// Whether libjpeg's warnings, which OpenImageIO reports as errors of a read
// it calls successful, say the data ends before the image does: the rows
// after that point are not the file's (libjpeg fills them with grey). Its
// other warnings (jerror.h: extraneous bytes before a marker, a bad Huffman
// code it resynchronised after, …) are about damage it decoded through. Every
// other reader reporting an error after a read means pixels it did not read
// (libtiff's "Read error at scanline …").
bool jpeg_data_ends_early(std::string_view said) {
  return said.find("Premature end of JPEG file") != std::string_view::npos ||   // JWRN_JPEG_EOF
         said.find("premature end of data segment") != std::string_view::npos;  // JWRN_HIT_MARKER
}

oiio::TypeDesc type_of(colourconv_oiio_sample sample) {
  switch (sample) {
    case colourconv_oiio_uint8:
      return oiio::TypeDesc::UINT8;
    case colourconv_oiio_uint16:
      return oiio::TypeDesc::UINT16;
    case colourconv_oiio_half:
      return oiio::TypeDesc::HALF;
    case colourconv_oiio_float:
      break;
  }
  return oiio::TypeDesc::FLOAT;
}

class Reader {
 public:
  explicit Reader(const colourconv_oiio_reader& r) : r_(r) {}
  void put(colourconv_oiio_item item, const std::string& text) const {
    r_.put(r_.context, item, text.data(), text.size());
  }
  int fail(const std::string& why) const {
    put(colourconv_oiio_error, why);
    return 0;
  }
  unsigned char* pixels(const colourconv_oiio_layout& layout, std::ptrdiff_t& stride) const {
    return r_.pixels(r_.context, &layout, &stride);
  }
  void chromaticities(const float xy[8]) const { r_.chromaticities(r_.context, xy); }

 private:
  const colourconv_oiio_reader& r_;
};

// Pixels are read as the nearest sample type we store: 1 channel GREY8/16/32F,
// 2 GREYA88/1616 (float: widened to RGBA float), 3 RGB and 4 RGBA in 8, 16,
// half and float, pre-multiplied where the file's alpha is associated
// (OpenEXR always; TIFF when its ExtraSamples says so). Other sample types
// (32-bit integers, doubles, signed) are read as float.
int read(const char* path, const Reader& reader) {
  oiio::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // straight alpha stays straight
  auto in = oiio::ImageInput::open(path, &config);
  if (!in)
    return reader.fail("not an image OpenImageIO can read (" + error_of<oiio::ImageInput>(nullptr) +
                       "); expected a PNG, TIFF, JPEG, OpenEXR, BMP, Targa or other image file");
  const std::string format = in->format_name();
  reader.put(colourconv_oiio_format, format);
  const oiio::ImageSpec spec = in->spec();
  if (spec.deep)
    return reader.fail("a deep image (samples at several depths per pixel); expected a flat image");
  const int channels = spec.nchannels;
  const bool has_alpha = channels == 2 || channels == 4;
  if (channels < 1 || channels > 4 ||
      (channels == 4 && spec.alpha_channel != 3 &&
       !(spec.channelnames.size() == 4 && (equal_ignoring_case(spec.channelnames[3], "A") ||
                                           equal_ignoring_case(spec.channelnames[3], "alpha")))))
    return reader.fail(std::to_string(channels) + " channels (" + channel_list(spec) +
                       ") are unsupported; expected 1 (grey), 2 (grey, alpha), 3 (RGB) or 4 "
                       "(RGBA)");
  if (spec.width <= 0 || spec.height <= 0 || spec.depth > 1)
    return reader.fail("a " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + "x" +
                       std::to_string(spec.depth) + " image is unsupported; expected a 2D image");

  colourconv_oiio_sample sample = colourconv_oiio_float;
  const bool mixed =
      !spec.channelformats.empty() &&
      std::any_of(spec.channelformats.begin(), spec.channelformats.end(),
                  [&](const oiio::TypeDesc& t) { return t != spec.channelformats[0]; });
  if (!mixed) {
    switch (spec.format.basetype) {
      case oiio::TypeDesc::UINT8:
        sample = colourconv_oiio_uint8;
        break;
      case oiio::TypeDesc::UINT16:
        sample = colourconv_oiio_uint16;
        break;
      case oiio::TypeDesc::HALF:
        // No half grey format: one-channel (and grey + alpha) half is read as float.
        if (channels >= 3) sample = colourconv_oiio_half;
        break;
      case oiio::TypeDesc::FLOAT:
        break;
      default:
        reader.put(colourconv_oiio_note,
                   std::string(spec.format.c_str()) + " samples were read as float");
        break;
    }
  } else {
    reader.put(colourconv_oiio_note, "channels of different sample types were read as float");
  }

  // Associated alpha: OpenEXR always; TIFF unless its ExtraSamples say
  // unassociated (then OpenImageIO, asked to, leaves it and says so);
  // every other format OpenImageIO reads holds straight alpha.
  const bool said_unassociated = spec.get_int_attribute("oiio:UnassociatedAlpha", 0) != 0;
  const bool premultiplied =
      has_alpha && !said_unassociated && (format == "openexr" || format == "tiff");

  // There is no pre-multiplied grey + alpha format, and no float one: those
  // are widened to RGBA float.
  if (channels == 2 && premultiplied) sample = colourconv_oiio_float;
  const bool widen = channels == 2 && sample == colourconv_oiio_float;
  const colourconv_oiio_layout layout{spec.width, spec.height, widen ? 4 : channels, sample,
                                      !has_alpha      ? colourconv_oiio_no_alpha
                                      : premultiplied ? colourconv_oiio_premultiplied
                                                      : colourconv_oiio_straight};
  std::ptrdiff_t stride = 0;
  unsigned char* const pixels = reader.pixels(layout, stride);
  if (pixels == nullptr) return 0;
  const oiio::TypeDesc type = type_of(sample);
  const auto w = static_cast<std::size_t>(spec.width), h = static_cast<std::size_t>(spec.height);
  if (widen) {
    // Grey + alpha in float: read as two channels, widen to RGBA.
    std::vector<float> ga(2 * w * h);
    if (!in->read_image(0, 0, 0, channels, type, ga.data()))
      return reader.fail("cannot read its pixels (" + read_error_of(*in, path) + ")");
    for (std::size_t y = 0; y < h; ++y) {
      auto* row = reinterpret_cast<float*>(pixels + static_cast<std::ptrdiff_t>(y) * stride);
      for (std::size_t x = 0; x < w; ++x) {
        const float g = ga[2 * (y * w + x)], a = ga[2 * (y * w + x) + 1];
        row[4 * x] = row[4 * x + 1] = row[4 * x + 2] = g;
        row[4 * x + 3] = a;
      }
    }
  } else {
    if (!in->read_image(0, 0, 0, channels, type, pixels, oiio::AutoStride, stride))
      return reader.fail("cannot read its pixels (" + read_error_of(*in, path) + ")");
    const std::size_t row_bytes = w * static_cast<std::size_t>(channels) * type.size();
    for (std::size_t y = 0; y < h; ++y)
      swap_on_big_endian(pixels + static_cast<std::ptrdiff_t>(y) * stride, row_bytes, type.size());
  }
  // A read that succeeds may still report what its decoder said on the way.
  if (in->has_error()) {
    // Every message counts, not only the first the summary quotes: a cut
    // JPEG may warn of extraneous bytes before it runs out.
    const std::string all = said_by(*in), said = summary_of(all, path);
    if (format == "jpeg" && !jpeg_data_ends_early(all))
      reader.put(colourconv_oiio_note, "OpenImageIO: " + said);
    else
      return reader.fail("its data ends early or is damaged (" + said +
                         "); expected a complete file");
  }

  if (const oiio::ParamValue* p = spec.find_attribute("ICCProfile");
      p != nullptr && p->type().basetype == oiio::TypeDesc::UINT8 && p->datasize() > 0)
    reader.put(colourconv_oiio_icc_profile,
               std::string(static_cast<const char*>(p->data()), p->datasize()));
  if (const oiio::ParamValue* p = spec.find_attribute("chromaticities");
      p != nullptr && p->type().basetype == oiio::TypeDesc::FLOAT &&
      p->type().numelements() * p->type().aggregate == 8)
    reader.chromaticities(static_cast<const float*>(p->data()));
  reader.put(colourconv_oiio_colour_space, spec.get_string_attribute("oiio:ColorSpace"));
  if (const int orientation = spec.get_int_attribute("Orientation", 1); orientation != 1)
    reader.put(colourconv_oiio_note, "its Exif orientation " + std::to_string(orientation) +
                                         " was not applied; the pixels are as stored");
  if (spec.x != 0 || spec.y != 0 || spec.full_width != spec.width ||
      spec.full_height != spec.height)
    reader.put(colourconv_oiio_note,
               "only its data window was read (" + std::to_string(spec.width) + "x" +
                   std::to_string(spec.height) + " at " + std::to_string(spec.x) + "," +
                   std::to_string(spec.y) + ")");
  if (in->seek_subimage(1, 0))
    reader.put(colourconv_oiio_note, "only the first of its images was read");
  oiio::geterror();  // a failed seek leaves a message behind
  in->close();
  return 1;
}

// `how.layout` is grey (1 channel), grey + alpha (2), RGB (3) or RGBA (4).
int write(const colourconv_oiio_writing& how, std::string& error) {
  const colourconv_oiio_layout& layout = how.layout;
  const oiio::TypeDesc type = type_of(layout.sample);
  const int channels = layout.channels;
  const bool grey = channels <= 2;
  const char* const grey_names[] = {"Y", "A"};
  const char* const rgb_names[] = {"R", "G", "B", "A"};
  const std::string format = how.format;

  oiio::ImageSpec spec(layout.width, layout.height, channels, type);
  spec.channelnames.clear();
  for (int i = 0; i < channels; ++i)
    spec.channelnames.emplace_back(grey ? grey_names[i] : rgb_names[i]);
  spec.alpha_channel = layout.alpha != colourconv_oiio_no_alpha ? channels - 1 : -1;
  if (layout.alpha == colourconv_oiio_straight) spec.attribute("oiio:UnassociatedAlpha", 1);
  if (format == "tiff" && layout.sample == colourconv_oiio_half) spec.attribute("tiff:half", 1);
  if (format == "jpeg") spec.attribute("CompressionQuality", how.jpeg_quality);
  if (how.icc_size > 0)
    spec.attribute("ICCProfile",
                   oiio::TypeDesc(oiio::TypeDesc::UINT8, static_cast<int>(how.icc_size)),
                   how.icc_profile);
  if (how.chromaticities != nullptr)
    spec.attribute("chromaticities", oiio::TypeDesc(oiio::TypeDesc::FLOAT, 8), how.chromaticities);
  spec.attribute("Software", "colourconv");

  auto out = oiio::ImageOutput::create(format);
  if (!out) {
    error =
        "OpenImageIO has no " + format + " writer (" + error_of<oiio::ImageOutput>(nullptr) + ")";
    return 0;
  }
  if (!out->open(how.path, spec)) {
    error = "cannot write it (" + error_of(out.get()) + ")";
    return 0;
  }
  const std::size_t row_bytes =
      static_cast<std::size_t>(layout.width) * static_cast<std::size_t>(channels) * type.size();
  std::vector<unsigned char> row(row_bytes);
  for (int y = 0; y < layout.height; ++y) {
    std::memcpy(row.data(), how.rows[y], row_bytes);
    swap_on_big_endian(row.data(), row.size(), type.size());
    if (!out->write_scanline(y, 0, type, row.data())) {
      error = "cannot write it (" + error_of(out.get()) + ")";
      return 0;
    }
  }
  if (!out->close()) {
    error = "cannot finish writing it (" + error_of(out.get()) + ")";
    return 0;
  }
  return 1;
}

int read_entry(const char* path, const colourconv_oiio_reader* r) {
  const Reader reader(*r);
  try {
    return read(path, reader);
  } catch (const std::exception& e) {
    return reader.fail(std::string("OpenImageIO failed: ") + e.what());
  } catch (...) {
    return reader.fail("OpenImageIO failed");
  }
}

int write_entry(const colourconv_oiio_writing* image, const colourconv_oiio_error_sink* sink) {
  std::string error;
  int ok = 0;
  try {
    ok = write(*image, error);
  } catch (const std::exception& e) {
    error = std::string("OpenImageIO failed: ") + e.what();
  } catch (...) {
    error = "OpenImageIO failed";
  }
  if (!ok) sink->put(sink->context, error.data(), error.size());
  return ok;
}

constexpr colourconv_oiio_module kModule{colourconv::fb::io_detail::kOiioModuleAbi, read_entry,
                                         write_entry};

}  // namespace

extern "C" __attribute__((visibility("default"))) const colourconv_oiio_module*
colourconv_oiio_module_v1(void) {
  return &kModule;
}
