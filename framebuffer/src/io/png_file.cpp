#include "io/png_file.hpp"

#include <png.h>
#include <sys/stat.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <utility>

#include "io/atomic_file.hpp"
#include "io/png_idat.hpp"
#include "io/read_limits.hpp"

// libpng reports errors by longjmp. Every function below that calls setjmp
// holds only trivially destructible locals, and all C++ objects live in the
// caller's frame, so a longjmp never skips a destructor (C++ [csetjmp.syn]).

namespace colourconv::fb::io_detail {

namespace {

struct PngMessages {
  char error[256] = {};
  std::vector<std::string>* warnings = nullptr;
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* m = static_cast<PngMessages*>(png_get_error_ptr(png));
  std::snprintf(m->error, sizeof m->error, "%s", message != nullptr ? message : "unknown error");
  png_longjmp(png, 1);
}

void on_warning(png_structp png, png_const_charp message) {
  auto* m = static_cast<PngMessages*>(png_get_error_ptr(png));
  if (m->warnings == nullptr || message == nullptr) return;
  try {
    m->warnings->push_back(std::string("libpng: ") + message);
  } catch (...) {  // a lost warning is better than an exception through C
  }
}

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

class PngReader {
 public:
  PngReader(PngMessages* messages)
      : png_(png_create_read_struct(PNG_LIBPNG_VER_STRING, messages, on_error, on_warning)),
        info_(png_ ? png_create_info_struct(png_) : nullptr) {}
  ~PngReader() { png_destroy_read_struct(&png_, info_ ? &info_ : nullptr, nullptr); }
  PngReader(const PngReader&) = delete;
  PngReader& operator=(const PngReader&) = delete;
  png_structp png() const noexcept { return png_; }
  png_infop info() const noexcept { return info_; }
  bool ok() const noexcept { return png_ != nullptr && info_ != nullptr; }

 private:
  png_structp png_;
  png_infop info_;
};

class PngWriter {
 public:
  PngWriter(PngMessages* messages)
      : png_(png_create_write_struct(PNG_LIBPNG_VER_STRING, messages, on_error, on_warning)),
        info_(png_ ? png_create_info_struct(png_) : nullptr) {}
  ~PngWriter() { png_destroy_write_struct(&png_, info_ ? &info_ : nullptr); }
  PngWriter(const PngWriter&) = delete;
  PngWriter& operator=(const PngWriter&) = delete;
  png_structp png() const noexcept { return png_; }
  png_infop info() const noexcept { return info_; }
  bool ok() const noexcept { return png_ != nullptr && info_ != nullptr; }

 private:
  png_structp png_;
  png_infop info_;
};

// --- the setjmp frames --------------------------------------------------------------

bool read_header(png_structp png, png_infop info, std::FILE* file) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_read_info(png, info);
  return true;
}

// Returns the number of passes, or 0 on failure.
int start_rows(png_structp png, png_infop info, bool key_to_alpha, bool swap) {
  if (setjmp(png_jmpbuf(png))) return 0;
  if (key_to_alpha) {
    png_set_expand_gray_1_2_4_to_8(png);
    png_set_tRNS_to_alpha(png);
  }
  if (swap) png_set_swap(png);  // 16-bit samples little-endian, as ours are
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  return passes;
}

bool read_some_rows(png_structp png, png_bytepp rows, png_uint_32 count) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_rows(png, rows, nullptr, count);
  return true;
}

bool read_whole(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  return true;
}

bool read_end(png_structp png) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_end(png, nullptr);
  return true;
}

struct WriteArgs {
  std::FILE* file;
  png_uint_32 width, height;
  int bit_depth, colour_type;
  const PngColourTag* tag;
  const png_color* palette;
  int palette_size;
  const png_byte* trans;
  int trans_size;
};

bool write_header(png_structp png, png_infop info, const WriteArgs* a) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, a->file);
  png_set_IHDR(png, info, a->width, a->height, a->bit_depth, a->colour_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  const PngColourTag& tag = *a->tag;
  if (tag.srgb) {
    png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  } else {
    if (!tag.icc.empty())
      png_set_iCCP(png, info, tag.icc_name.c_str(), PNG_COMPRESSION_TYPE_BASE,
                   reinterpret_cast<png_const_bytep>(tag.icc.data()),
                   static_cast<png_uint_32>(tag.icc.size()));
    if (tag.chromaticities) {
      const std::array<xy, 4>& c = *tag.chromaticities;
      png_set_cHRM(png, info, c[3].x, c[3].y, c[0].x, c[0].y, c[1].x, c[1].y, c[2].x, c[2].y);
    }
    if (tag.file_gamma) png_set_gAMA(png, info, *tag.file_gamma);
  }
  if (a->palette_size > 0) png_set_PLTE(png, info, a->palette, a->palette_size);
  if (a->trans_size > 0) png_set_tRNS(png, info, a->trans, a->trans_size, nullptr);
  png_write_info(png, info);
  if (a->bit_depth == 16) png_set_swap(png);  // our samples are little-endian
  return true;
}

// The image data is made by PngIdatEncoder and written as IDAT chunks; the
// file then ends with IEND (no chunk follows the data: png_write_end would
// write only IEND, and refuses to when libpng has not made the IDATs itself).
bool write_chunks(png_structp png, const std::vector<std::span<const std::uint8_t>>& idat,
                  bool end) {
  if (setjmp(png_jmpbuf(png))) return false;
  // A chunk holds less than 2^31 bytes (PNG §5.3): a segment's bytes go in
  // chunks of at most 1 GiB.
  constexpr std::size_t kChunk = std::size_t{1} << 30;
  for (const std::span<const std::uint8_t> data : idat)
    for (std::size_t at = 0; at < data.size(); at += kChunk)
      png_write_chunk(png, reinterpret_cast<png_const_bytep>("IDAT"), data.data() + at,
                      std::min(kChunk, data.size() - at));
  if (end) png_write_chunk(png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
  return true;
}

// --- helpers -------------------------------------------------------------------------

Result<File> open_for_reading(const std::filesystem::path& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) return system_error(prefix(path) + "cannot open it", errno);
  return file;
}

PngInfo collect_info(png_structp png, png_infop info, std::vector<std::string> warnings) {
  PngInfo out;
  out.width = png_get_image_width(png, info);
  out.height = png_get_image_height(png, info);
  out.bit_depth = png_get_bit_depth(png, info);
  out.palette = png_get_color_type(png, info) == PNG_COLOR_TYPE_PALETTE;
  out.grey = png_get_color_type(png, info) == PNG_COLOR_TYPE_GRAY;
  out.trns = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
  out.warnings = std::move(warnings);
  PngColourChunks& c = out.colour;
  int intent = 0;
  c.srgb = png_get_sRGB(png, info, &intent) != 0;
  png_charp name = nullptr;
  int compression = 0;
  png_bytep profile = nullptr;
  png_uint_32 length = 0;
  if (png_get_iCCP(png, info, &name, &compression, &profile, &length) != 0 && profile != nullptr) {
    const auto* p = reinterpret_cast<const std::byte*>(profile);
    c.icc.emplace(p, p + length);
    c.icc_name = name != nullptr ? name : "";
  }
  double wx, wy, rx, ry, gx, gy, bx, by;
  if (png_get_cHRM(png, info, &wx, &wy, &rx, &ry, &gx, &gy, &bx, &by) != 0)
    c.chromaticities = std::array<xy, 4>{xy{rx, ry}, xy{gx, gy}, xy{bx, by}, xy{wx, wy}};
  double gamma = 0;
  if (png_get_gAMA(png, info, &gamma) != 0 && gamma > 0) c.file_gamma = gamma;
  return out;
}

std::string read_failure(const std::filesystem::path& path, const PngMessages& m) {
  return prefix(path) + "not a readable PNG (libpng: " + m.error + "); expected a PNG image";
}

}  // namespace

bool is_png_signature(const unsigned char* bytes, std::size_t size) {
  return size >= 8 && png_sig_cmp(bytes, 0, 8) == 0;
}

struct PngRowReader::State {
  std::filesystem::path path;
  File file;
  std::vector<std::string> warnings;
  PngMessages messages;
  PngReader reader{&messages};
  std::size_t row_bytes = 0;
  int depth = 0;
  std::optional<Image> whole;  // an interlaced image, decoded on the first read
  std::vector<png_bytep> pointers;
};

PngRowReader::PngRowReader(std::unique_ptr<State> state) : state_(std::move(state)) {}
PngRowReader::~PngRowReader() = default;

Result<std::unique_ptr<PngRowReader>> PngRowReader::open(const std::filesystem::path& path,
                                                         const ReadLimits& limits) {
  auto state = std::make_unique<State>();
  state->path = path;
  Result<File> file = open_for_reading(path);
  if (!file) return file.error();
  state->file = std::move(*file);
  state->messages.warnings = &state->warnings;
  if (!state->reader.ok()) return Error{prefix(path) + "libpng cannot start (out of memory)"};
  png_structp png = state->reader.png();
  png_infop info = state->reader.info();
  if (!read_header(png, info, state->file.get())) return Error{read_failure(path, state->messages)};
  PngInfo header = collect_info(png, info, {});
  if (Result<bool> ok = check_pixel_limit(path, header.width, header.height, limits); !ok)
    return ok.error();
  struct stat st {};
  if (::fstat(::fileno(state->file.get()), &st) == 0 && S_ISREG(st.st_mode)) {
    const unsigned bits = static_cast<unsigned>(png_get_channels(png, info)) *
                          static_cast<unsigned>(header.bit_depth);
    if (Result<bool> ok = check_deflate_bound(path, header.width, header.height, bits,
                                              static_cast<std::uint64_t>(st.st_size));
        !ok)
      return ok.error();
  }

  std::optional<Palette> palette;
  if (header.palette) {
    png_colorp plte = nullptr;
    int entries = 0;
    if (png_get_PLTE(png, info, &plte, &entries) == 0 || entries <= 0)
      return Error{prefix(path) + "a palette PNG without a PLTE chunk; expected its palette"};
    png_bytep trans = nullptr;
    int trans_count = 0;
    png_get_tRNS(png, info, &trans, &trans_count, nullptr);
    std::vector<Rgba8> colours(static_cast<std::size_t>(entries));
    for (int i = 0; i < entries; ++i)
      colours[static_cast<std::size_t>(i)] = {
          plte[i].red, plte[i].green, plte[i].blue,
          i < trans_count && trans != nullptr ? trans[i] : png_byte{255}};
    Result<Palette> made = Palette::make(std::move(colours));
    if (!made) return made.error().prefixed(prefix(path));
    palette = std::move(*made);
  }

  // The format of the rows libpng will give.
  using namespace formats;
  const int depth = header.bit_depth;
  const bool key = !header.palette && header.trns;  // a colour key: becomes alpha
  const bool wide = depth == 16;
  std::optional<PixelFormat> format;
  switch (png_get_color_type(png, info)) {
    case PNG_COLOR_TYPE_PALETTE: {
      const PixelFormat indexed[] = {INDEXED1, INDEXED2, INDEXED4, INDEXED8};
      format = indexed[depth == 1 ? 0 : depth == 2 ? 1 : depth == 4 ? 2 : 3];
      break;
    }
    case PNG_COLOR_TYPE_GRAY:
      if (key)
        format = wide ? GREYA1616 : GREYA88;
      else
        format = depth == 1   ? GREY1
                 : depth == 2 ? GREY2
                 : depth == 4 ? GREY4
                 : wide       ? GREY16
                              : GREY8;
      break;
    case PNG_COLOR_TYPE_GRAY_ALPHA:
      format = wide ? GREYA1616 : GREYA88;
      break;
    case PNG_COLOR_TYPE_RGB:
      format = key ? (wide ? RGBA16161616 : RGBA8888) : (wide ? RGB161616 : RGB888);
      break;
    case PNG_COLOR_TYPE_RGB_ALPHA:
      format = wide ? RGBA16161616 : RGBA8888;
      break;
    default:
      break;
  }
  if (!format)
    return Error{prefix(path) + "PNG colour type " + std::to_string(png_get_color_type(png, info)) +
                 " is not one of 0, 2, 3, 4, 6"};
  Result<ImageLayout> layout = make_layout(header.width, header.height, *format);
  if (!layout) return layout.error().prefixed(prefix(path));
  const int passes = start_rows(png, info, key, wide);
  if (passes == 0) return Error{read_failure(path, state->messages)};
  if (png_get_rowbytes(png, info) != layout->row_bytes())
    return Error{prefix(path) + "libpng gave rows of " +
                 std::to_string(png_get_rowbytes(png, info)) + " bytes, " +
                 std::to_string(layout->row_bytes()) + " expected for " +
                 std::string(format->name)};
  state->row_bytes = layout->row_bytes();
  state->depth = depth;
  if (passes > 1) {
    Result<Image> whole = Image::make_for_overwrite(*layout);
    if (!whole) return whole.error().prefixed(prefix(path));
    state->whole = std::move(*whole);
  }
  std::unique_ptr<PngRowReader> r(new PngRowReader(std::move(state)));
  r->info_ = std::move(header);
  r->format_ = *format;
  r->palette_ = std::move(palette);
  return r;
}

Result<bool> PngRowReader::read_rows(const ImageView& rows) {
  State& s = *state_;
  const std::size_t n = rows.height();
  if (next_row_ + n > info_.height || rows.width() != info_.width)
    return Error{prefix(s.path) + "rows asked for beyond the image"};
  png_structp png = s.reader.png();
  if (s.whole) {
    if (next_row_ == 0) {
      s.pointers.resize(info_.height);
      for (std::size_t y = 0; y < info_.height; ++y)
        s.pointers[y] = reinterpret_cast<png_bytep>(s.whole->view().row(y));
      if (!read_whole(png, s.pointers.data())) return Error{read_failure(s.path, s.messages)};
    }
    for (std::size_t y = 0; y < n; ++y)
      std::memcpy(rows.row(y), std::as_const(*s.whole).view().row(next_row_ + y), s.row_bytes);
  } else {
    s.pointers.resize(n);
    for (std::size_t y = 0; y < n; ++y) s.pointers[y] = reinterpret_cast<png_bytep>(rows.row(y));
    if (!read_some_rows(png, s.pointers.data(), static_cast<png_uint_32>(n)))
      return Error{read_failure(s.path, s.messages)};
  }
  if (palette_) {
    // Every index must name an entry (PNG 2nd ed. §11.2.3).
    const int depth = s.depth;
    for (std::size_t y = 0; y < n; ++y)
      for (std::size_t x = 0; x < info_.width; ++x) {
        const std::size_t bit = x * static_cast<std::size_t>(depth);
        const unsigned index = (static_cast<unsigned>(rows.row(y)[bit / 8]) >>
                                (8 - depth - static_cast<int>(bit % 8))) &
                               ((1u << depth) - 1);
        if (index >= palette_->size())
          return Error{prefix(s.path) + "pixel (" + std::to_string(x) + ", " +
                       std::to_string(next_row_ + y) + ") has index " + std::to_string(index) +
                       ", beyond the palette's " + std::to_string(palette_->size()) + " entries"};
      }
  }
  next_row_ += n;
  info_.warnings = s.warnings;
  return true;
}

Result<bool> PngRowReader::finish() {
  State& s = *state_;
  if (!read_end(s.reader.png())) return Error{read_failure(s.path, s.messages)};
  info_.warnings = s.warnings;
  return true;
}

Result<PngImage> read_png(const std::filesystem::path& path) {
  Result<std::unique_ptr<PngRowReader>> reader = PngRowReader::open(path);
  if (!reader) return reader.error();
  PngRowReader& r = **reader;
  Result<Image> image = Image::make(r.info().width, r.info().height, r.format());
  if (!image) return image.error().prefixed(prefix(path));
  if (Result<bool> ok = r.read_rows(image->view()); !ok) return ok.error();
  if (Result<bool> ok = r.finish(); !ok) return ok.error();
  if (r.palette()) image->set_palette(*r.palette());
  return PngImage{r.info(), std::move(*image)};
}

struct PngRowWriter::State {
  std::filesystem::path name;
  File file;
  PngMessages messages;
  PngWriter writer{&messages};
  std::size_t width = 0, height = 0, written = 0;
  std::optional<PngIdatEncoder> idat;
};

PngRowWriter::PngRowWriter(std::unique_ptr<State> state) : state_(std::move(state)) {}
PngRowWriter::~PngRowWriter() = default;

Result<std::unique_ptr<PngRowWriter>> PngRowWriter::create(const std::filesystem::path& file_path,
                                                           const std::filesystem::path& name,
                                                           std::size_t width, std::size_t height,
                                                           const PixelFormat& f, const Palette* p,
                                                           const PngColourTag& tag,
                                                           unsigned threads) {
  using namespace formats;
  int colour_type = 0, bit_depth = 0;
  if (f == GREY1 || f == GREY2 || f == GREY4 || f == GREY8 || f == GREY16)
    colour_type = PNG_COLOR_TYPE_GRAY, bit_depth = f.bits_per_pixel;
  else if (f == GREYA88 || f == GREYA1616)
    colour_type = PNG_COLOR_TYPE_GRAY_ALPHA, bit_depth = f.bits_per_pixel / 2;
  else if (f == RGB888 || f == RGB161616)
    colour_type = PNG_COLOR_TYPE_RGB, bit_depth = f.bits_per_pixel / 3;
  else if (f == RGBA8888 || f == RGBA16161616)
    colour_type = PNG_COLOR_TYPE_RGB_ALPHA, bit_depth = f.bits_per_pixel / 4;
  else if (f.is_indexed())
    colour_type = PNG_COLOR_TYPE_PALETTE, bit_depth = f.bits_per_pixel;
  else
    return Error{prefix(name) + std::string(f.name) + " has no PNG encoding"};

  png_color plte[256];
  png_byte trans[256];
  int palette_size = 0, trans_size = 0;
  if (f.is_indexed()) {
    if (p == nullptr || p->empty() || p->size() > (std::size_t{1} << bit_depth))
      return Error{prefix(name) + "an " + std::string(f.name) + " image needs a palette of 1 to " +
                   std::to_string(1 << bit_depth) + " entries"};
    palette_size = static_cast<int>(p->size());
    for (int i = 0; i < palette_size; ++i) {
      const Rgba8& e = (*p)[static_cast<std::size_t>(i)];
      plte[i] = {e.r, e.g, e.b};
      trans[i] = e.a;
      if (e.a != 255) trans_size = i + 1;  // tRNS may stop after the last translucent entry
    }
  }
  auto state = std::make_unique<State>();
  state->name = name;
  state->width = width, state->height = height;
  state->file.reset(std::fopen(file_path.c_str(), "wb"));
  if (!state->file) return system_error(prefix(name) + "cannot open it for writing", errno);
  if (!state->writer.ok()) return Error{prefix(name) + "libpng cannot start (out of memory)"};
  const WriteArgs args{state->file.get(),
                       static_cast<png_uint_32>(width),
                       static_cast<png_uint_32>(height),
                       bit_depth,
                       colour_type,
                       &tag,
                       plte,
                       palette_size,
                       trans,
                       trans_size};
  if (!write_header(state->writer.png(), state->writer.info(), &args))
    return Error{prefix(name) + "cannot write the PNG (libpng: " + state->messages.error + ")",
                 ErrorKind::System};
  // libpng's default filtering: none for palettes and bit depths below 8.
  const std::size_t bits = f.bits_per_pixel;
  state->idat.emplace((width * bits + 7) / 8, bits / 8, height,
                      colour_type != PNG_COLOR_TYPE_PALETTE && bit_depth >= 8, bit_depth == 16,
                      threads);
  return std::unique_ptr<PngRowWriter>(new PngRowWriter(std::move(state)));
}

Result<bool> PngRowWriter::write_rows(const ConstImageView& rows) {
  State& s = *state_;
  const std::size_t n = rows.height();
  if (s.written + n > s.height || rows.width() != s.width)
    return Error{prefix(s.name) + "rows given beyond the image"};
  for (std::size_t y = 0; y < n; ++y) s.idat->add_row(rows.row(y));
  s.written += n;
  const std::vector<std::span<const std::uint8_t>> idat = s.idat->output();
  if (s.idat->failed())
    return Error{prefix(s.name) + "cannot compress the PNG (out of memory)", ErrorKind::System};
  if (!write_chunks(s.writer.png(), idat, s.written == s.height))
    return Error{prefix(s.name) + "cannot write the PNG (libpng: " + s.messages.error + ")",
                 ErrorKind::System};
  return true;
}

Result<bool> PngRowWriter::finish() {
  State& s = *state_;
  if (s.written != s.height)
    return Error{prefix(s.name) + "the PNG ended after " + std::to_string(s.written) + " of " +
                 std::to_string(s.height) + " rows"};
  if (std::fclose(s.file.release()) != 0)
    return system_error(prefix(s.name) + "write error", errno);
  return true;
}

Result<bool> write_png(const std::filesystem::path& file_path, const std::filesystem::path& name,
                       const ConstImageView& image, const PngColourTag& tag) {
  Result<std::unique_ptr<PngRowWriter>> writer = PngRowWriter::create(
      file_path, name, image.width(), image.height(), image.format(), image.palette(), tag, 0);
  if (!writer) return writer.error();
  if (Result<bool> ok = (*writer)->write_rows(image); !ok) return ok.error();
  return (*writer)->finish();
}

}  // namespace colourconv::fb::io_detail
