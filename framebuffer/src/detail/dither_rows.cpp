#include "detail/dither_rows.hpp"

#include <cmath>
#include <cstring>
#include <string>

#include "colourconv/fb/sample_rules.hpp"

namespace colourconv::fb::detail {

namespace {

float clamp01(float v) noexcept {
  return v > 0 ? (v < 1 ? v : 1.0f) : 0.0f;
}  // NaN → 0

bool is_fast_source(const PixelFormat& f) noexcept {
  if (f.packing != Packing::Bytes || f.sample != SampleType::Unsigned) return false;
  if (f.alpha == AlphaKind::Premultiplied || f.is_indexed()) return false;
  for (std::size_t i = 0; i < f.channel_count; ++i)
    if (f.fields[i].bits != 8) return false;
  return true;
}

// Field i's role in the output: a colour channel (0–2), alpha, or padding.
constexpr int kAlphaSlot = 3, kPadSlot = 4;

int output_slot(Channel c) noexcept {
  switch (c) {
    case Channel::R:
    case Channel::Grey:
      return 0;
    case Channel::G:
      return 1;
    case Channel::B:
      return 2;
    case Channel::A:
      return kAlphaSlot;
    default:
      return kPadSlot;
  }
}

void store_le(std::byte* p, std::uint32_t v, std::size_t bytes) noexcept {
  for (std::size_t i = 0; i < bytes; ++i) p[i] = static_cast<std::byte>(v >> (8 * i));
}

}  // namespace

EncodeTable::EncodeTable(const TransferFunction& tf) : tf_(tf) {
  for (int i = 0; i <= kOctaves * kPerOctave; ++i) {
    const double linear = std::ldexp(1.0 + static_cast<double>(i % kPerOctave) / kPerOctave,
                                     i / kPerOctave - kOctaves);
    nodes_.push_back(static_cast<float>(tf.encode(linear)));
  }
}

float EncodeTable::operator()(float linear) const noexcept {
  if (!(linear >= 0x1p-24f)) return static_cast<float>(tf_.encode(linear > 0 ? linear : 0.0f));
  if (linear >= 1.0f) return nodes_.back();
  std::uint32_t bits;
  std::memcpy(&bits, &linear, 4);
  // Exponent −24…−1 and the top 7 of the 23 mantissa bits make the node;
  // the other 16 bits are the fraction of the way to the next.
  const std::uint32_t octave = (bits >> 23) - (127 - kOctaves);
  const std::size_t i = octave * kPerOctave + ((bits >> 16) & (kPerOctave - 1));
  const float t = static_cast<float>(bits & 0xFFFF) * 0x1p-16f;
  return nodes_[i] + (nodes_[i + 1] - nodes_[i]) * t;
}

float to_domain(float encoded, const TransferFunction& tf, Domain domain) noexcept {
  const float v = clamp01(encoded);
  if (domain == Domain::Encoded) return v;
  return static_cast<float>(tf.decode(static_cast<double>(v)));
}

Result<RowSource> RowSource::make(ConstImageView image, int channels, Domain domain,
                                  LumaWeights luma, Domain luma_domain) {
  const PixelFormat& f = image.format();
  if (image.width() == 0 || image.height() == 0) return Error{"dithering needs a non-empty image"};
  if (f.is_indexed() && (image.palette() == nullptr || image.palette()->empty()))
    return Error{"the " + std::string(f.name) + " image to dither has no palette"};
  RowSource s;
  s.image_ = image;
  s.height_ = image.height();
  s.channels_ = channels;
  s.domain_ = domain;
  s.luma_domain_ = luma_domain;
  s.tf_ = image.space().transfer;
  const std::array<double, 3> w = luma_weights(image.space(), luma);
  for (int i = 0; i < 3; ++i) s.weights_[static_cast<std::size_t>(i)] = static_cast<float>(w[i]);
  s.has_alpha_ = f.has_alpha() || (f.is_indexed() && image.palette()->has_alpha());
  s.grey_source_ = f.is_grey();
  if (channels == 1 && !s.grey_source_ && domain == Domain::Encoded &&
      luma_domain == Domain::Linear)
    s.encode_ = EncodeTable(s.tf_);

  if (is_fast_source(f)) {
    s.fast_ = true;
    s.bytes_per_pixel_ = f.bytes_per_pixel();
    const Channel colour[3] = {s.grey_source_ ? Channel::Grey : Channel::R,
                               s.grey_source_ ? Channel::Grey : Channel::G,
                               s.grey_source_ ? Channel::Grey : Channel::B};
    for (std::size_t i = 0; i < 3; ++i) s.offset_[i] = f.field(colour[i])->shift / 8u;
    if (const ChannelField* a = f.field(Channel::A)) s.alpha_offset_ = a->shift / 8u;
    for (int c = 0; c < 256; ++c) {
      const float v = static_cast<float>(c) / 255.0f;  // code_to_float(c, 8), as convert() reads it
      s.domain8_[static_cast<std::size_t>(c)] = to_domain(v, s.tf_, domain);
      s.linear8_[static_cast<std::size_t>(c)] = to_domain(v, s.tf_, Domain::Linear);
    }
  } else {
    Result<Image> row = Image::make(image.width(), 1, formats::RGBA32F);
    if (!row) return row.error();
    row->set_space(image.space());
    s.row_ = std::move(*row);
  }
  return s;
}

// The grey of a colour, in the working domain: luminance from linear light
// (re-encoded through the table for the encoded domain), or luma from the
// encoded values, as ConvertOptions::luma_domain chooses. A fixed order of
// float operations, shared by both paths: the 8-bit path enters with the
// decoded values from its table, which are the same floats.
float RowSource::grey_from_linear(float r, float g, float b) const noexcept {
  const float Y = clamp01(weights_[0] * r + weights_[1] * g + weights_[2] * b);
  return domain_ == Domain::Linear ? Y : clamp01(encode_(Y));
}

float RowSource::grey_of(float r, float g, float b) const noexcept {
  if (luma_domain_ == Domain::Encoded)
    return to_domain(weights_[0] * clamp01(r) + weights_[1] * clamp01(g) + weights_[2] * clamp01(b),
                     tf_, domain_);
  return grey_from_linear(to_domain(r, tf_, Domain::Linear), to_domain(g, tf_, Domain::Linear),
                          to_domain(b, tf_, Domain::Linear));
}

Result<bool> RowSource::read_general(const std::byte* row) {
  const PixelFormat& f = image_.format();
  ImageLayout layout;
  layout.width = image_.width();
  layout.height = 1;
  layout.format = f;
  layout.stride = fb::row_bytes(f, image_.width());
  Result<ConstImageView> one = ConstImageView::make(std::span<const std::byte>(row, layout.stride),
                                                    layout, image_.space(), image_.palette());
  if (!one) return one.error();
  Result<ConvertReport> r = convert(*one, row_->view());
  if (!r) return r.error();
  return true;
}

Result<bool> RowSource::read(std::size_t y, float* wanted, float* alpha) {
  const std::size_t w = image_.width();
  const Result<const std::byte*> row = row_at(y);
  if (!row) return row.error();
  if (fast_) {
    const std::byte* p = *row;
    const std::size_t o0 = offset_[0], o1 = offset_[1], o2 = offset_[2], bpp = bytes_per_pixel_;
    const auto code = [](const std::byte* q) { return static_cast<std::size_t>(*q); };
    if (channels_ == 3) {
      for (std::size_t x = 0; x < w; ++x, p += bpp) {
        wanted[3 * x] = domain8_[code(p + o0)];
        wanted[3 * x + 1] = domain8_[code(p + o1)];
        wanted[3 * x + 2] = domain8_[code(p + o2)];
      }
    } else if (grey_source_) {
      for (std::size_t x = 0; x < w; ++x, p += bpp) wanted[x] = domain8_[code(p + o0)];
    } else if (luma_domain_ == Domain::Linear) {
      for (std::size_t x = 0; x < w; ++x, p += bpp)
        wanted[x] = grey_from_linear(linear8_[code(p + o0)], linear8_[code(p + o1)],
                                     linear8_[code(p + o2)]);
    } else {
      for (std::size_t x = 0; x < w; ++x, p += bpp)
        wanted[x] = grey_of(static_cast<float>(code(p + o0)) / 255.0f,
                            static_cast<float>(code(p + o1)) / 255.0f,
                            static_cast<float>(code(p + o2)) / 255.0f);
    }
    if (has_alpha_ && alpha) {
      const std::byte* q = *row + *alpha_offset_;
      for (std::size_t x = 0; x < w; ++x, q += bpp) alpha[x] = static_cast<float>(code(q)) / 255.0f;
    }
    return true;
  }
  Result<bool> ok = read_general(*row);
  if (!ok) return ok;
  const float* v = reinterpret_cast<const float*>(std::as_const(*row_).view().row(0));
  for (std::size_t x = 0; x < w; ++x, v += 4) {
    if (channels_ == 3) {
      for (int c = 0; c < 3; ++c)
        wanted[3 * x + static_cast<std::size_t>(c)] = to_domain(v[c], tf_, domain_);
    } else {
      wanted[x] = grey_source_ ? to_domain(v[0], tf_, domain_) : grey_of(v[0], v[1], v[2]);
    }
    if (has_alpha_ && alpha) alpha[x] = clamp01(v[3]);
  }
  return true;
}

Result<bool> RowSource::read_encoded_rgb(std::size_t y, float* rgb) {
  const std::size_t w = image_.width();
  const Result<const std::byte*> row = row_at(y);
  if (!row) return row.error();
  if (fast_) {
    const std::byte* p = *row;
    for (std::size_t x = 0; x < w; ++x, p += bytes_per_pixel_)
      for (std::size_t c = 0; c < 3; ++c)
        rgb[3 * x + c] = static_cast<float>(static_cast<unsigned>(p[offset_[c]])) / 255.0f;
    return true;
  }
  Result<bool> ok = read_general(*row);
  if (!ok) return ok;
  const float* v = reinterpret_cast<const float*>(std::as_const(*row_).view().row(0));
  for (std::size_t x = 0; x < w; ++x, v += 4)
    for (std::size_t c = 0; c < 3; ++c) rgb[3 * x + c] = clamp01(v[c]);
  return true;
}

RowSink::RowSink(ImageView out, std::array<const LevelSet*, 3> levels, int channels,
                 bool source_alpha)
    : out_(out), channels_(channels), source_alpha_(source_alpha) {
  const PixelFormat& f = out.format();
  if (f.is_indexed()) return;
  all_bytes8_ = f.packing == Packing::Bytes;
  for (std::size_t i = 0; i < f.channel_count; ++i) {
    const ChannelField& c = f.fields[i];
    Field field;
    field.slot = output_slot(c.channel);
    if (field.slot < kAlphaSlot && channels == 1) field.slot = 0;
    field.byte_offset = c.shift / 8u;
    field.bytes = c.bits / 8u;
    field.shift = f.packing == Packing::Word ? c.shift : 0;
    field.bits = c.bits;
    all_bytes8_ = all_bytes8_ && c.bits == 8;
    if (field.slot < kAlphaSlot) {
      const LevelSet& set = *levels[static_cast<std::size_t>(field.slot)];
      for (int k = 0; k < set.size(); ++k) field.value.push_back(set.code(k) << field.shift);
    }
    fields_.push_back(std::move(field));
  }
}

void RowSink::write_levels(std::size_t y, const std::uint16_t* k, const float* alpha) {
  std::byte* row = out_.row(consumer_ ? 0 : y);
  put_levels(row, k, alpha);
  if (consumer_) consumer_(y, row);
}

void RowSink::put_levels(std::byte* row, const std::uint16_t* k,
                         const float* alpha) const noexcept {
  const PixelFormat& f = out_.format();
  const std::size_t w = out_.width(), C = static_cast<std::size_t>(channels_);
  const bool have_alpha = source_alpha_ && alpha;
  // The code of field `field` for pixel x.
  const auto value = [&](const Field& field, std::size_t x) -> std::uint32_t {
    if (field.slot < kAlphaSlot)
      return field.value[k[x * C + static_cast<std::size_t>(field.slot)]];
    const std::uint32_t code = field.slot == kAlphaSlot && have_alpha
                                   ? float_to_code(alpha[x], field.bits)
                                   : max_code(field.bits);
    return code << field.shift;
  };
  if (f.packing == Packing::SubByte) {
    // One grey field, leftmost pixel in the high bits, a byte at a time; the
    // bits after the last pixel keep what they hold (never written).
    const std::vector<std::uint32_t>& codes = fields_[0].value;
    const unsigned bits = f.bits_per_pixel, per_byte = 8 / bits;
    for (std::size_t x0 = 0; x0 < w; x0 += per_byte) {
      unsigned byte = 0, mask = 0;
      for (unsigned i = 0; i < per_byte && x0 + i < w; ++i) {
        const unsigned shift = 8 - bits * (i + 1);
        byte |= codes[k[x0 + i]] << shift;
        mask |= max_code(static_cast<int>(bits)) << shift;
      }
      std::byte& b = row[x0 / per_byte];
      b = static_cast<std::byte>((static_cast<unsigned>(b) & ~mask) | byte);
    }
    return;
  }
  const std::size_t bpp = f.bytes_per_pixel();
  if (all_bytes8_) {
    for (const Field& field : fields_) {
      std::byte* p = row + field.byte_offset;
      if (field.slot < kAlphaSlot) {
        const std::uint32_t* table = field.value.data();
        const std::uint16_t* kk = k + field.slot;
        for (std::size_t x = 0; x < w; ++x, p += bpp, kk += C)
          *p = static_cast<std::byte>(table[*kk]);
      } else {
        for (std::size_t x = 0; x < w; ++x, p += bpp) *p = static_cast<std::byte>(value(field, x));
      }
    }
    return;
  }
  if (f.packing == Packing::Word) {
    for (std::size_t x = 0; x < w; ++x) {
      std::uint32_t word = 0;
      for (const Field& field : fields_) word |= value(field, x);
      store_le(row + x * bpp, word, bpp);
    }
    return;
  }
  for (std::size_t x = 0; x < w; ++x)
    for (const Field& field : fields_)
      store_le(row + x * bpp + field.byte_offset, value(field, x), field.bytes);
}

void RowSink::write_indices(std::size_t y, const std::uint8_t* index) {
  std::memcpy(out_.row(consumer_ ? 0 : y), index, out_.width());
  if (consumer_) consumer_(y, out_.row(0));
}

}  // namespace colourconv::fb::detail
