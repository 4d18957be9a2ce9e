#include "detail/dither_rows.hpp"

#include <cmath>
#include <cstring>
#include <string>

#include "colourconv/fb/sample_rules.hpp"
#include "detail/pixel_codec.hpp"

namespace colourconv::fb::detail {

namespace {

float clamp01(float v) noexcept {
  return v > 0 ? (v < 1 ? v : 1.0f) : 0.0f;
}  // NaN → 0

// Sources read through the codec's integer row and tables of their codes:
// unsigned codes of at most 8 bits a colour sample (an indexed row's colours
// are its palette's 8-bit entries), not pre-multiplied (the general path
// divides by alpha in float).
bool reads_by_table(const PixelFormat& f) noexcept {
  if (f.is_float() || f.alpha == AlphaKind::Premultiplied) return false;
  const std::array<int, 4> bits = integer_bits(f);
  return bits[0] <= 8 && bits[1] <= 8 && bits[2] <= 8;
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

  if (reads_by_table(f)) {
    s.codec_ = &row_codec(f);
    s.codes_.resize(4 * image.width());
    const std::array<int, 4> bits = integer_bits(f);
    s.alpha_bits_ = bits[3];
    for (std::size_t c = 0; c < 3; ++c) {
      SlotTables& t = s.tables_[c];
      for (std::uint32_t code = 0; code <= max_code(bits[c]); ++code) {
        const float v = code_to_float(code, bits[c]);  // as convert() reads it
        t.encoded[code] = v;
        t.domain[code] = to_domain(v, s.tf_, domain);
        t.linear[code] = to_domain(v, s.tf_, Domain::Linear);
      }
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

Result<bool> RowSource::unpack_codes(std::size_t y, const std::byte* row) {
  const PixelFormat& f = image_.format();
  const std::size_t w = image_.width();
  const std::size_t bad = codec_->unpack_integer(f, image_.palette(), row, w, codes_.data());
  if (bad == kAllIndicesValid) return true;
  std::vector<std::uint8_t> indices(bad + 1);
  codec_->unpack_indices(f, row, bad + 1, indices.data());
  return index_beyond_palette(indices[bad], bad, y, image_.palette()->size());
}

Result<bool> RowSource::read(std::size_t y, float* wanted, float* alpha) {
  const std::size_t w = image_.width();
  const Result<const std::byte*> row = row_at(y);
  if (!row) return row.error();
  if (codec_) {
    if (Result<bool> ok = unpack_codes(y, *row); !ok) return ok;
    const std::uint32_t* p = codes_.data();
    const SlotTables &r = tables_[0], &g = tables_[1], &b = tables_[2];
    if (channels_ == 3) {
      for (std::size_t x = 0; x < w; ++x, p += 4) {
        wanted[3 * x] = r.domain[p[0]];
        wanted[3 * x + 1] = g.domain[p[1]];
        wanted[3 * x + 2] = b.domain[p[2]];
      }
    } else if (grey_source_) {
      for (std::size_t x = 0; x < w; ++x, p += 4) wanted[x] = r.domain[p[0]];
    } else if (luma_domain_ == Domain::Linear) {
      for (std::size_t x = 0; x < w; ++x, p += 4)
        wanted[x] = grey_from_linear(r.linear[p[0]], g.linear[p[1]], b.linear[p[2]]);
    } else {
      for (std::size_t x = 0; x < w; ++x, p += 4)
        wanted[x] = grey_of(r.encoded[p[0]], g.encoded[p[1]], b.encoded[p[2]]);
    }
    if (has_alpha_ && alpha) {
      p = codes_.data() + 3;
      for (std::size_t x = 0; x < w; ++x, p += 4) alpha[x] = code_to_float(*p, alpha_bits_);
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
  if (codec_) {
    if (Result<bool> ok = unpack_codes(y, *row); !ok) return ok;
    const std::uint32_t* p = codes_.data();
    for (std::size_t x = 0; x < w; ++x, p += 4)
      for (std::size_t c = 0; c < 3; ++c) rgb[3 * x + c] = tables_[c].encoded[p[c]];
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
    : out_(out), codec_(&row_codec(out.format())), source_alpha_(source_alpha) {
  const PixelFormat& f = out.format();
  if (f.is_indexed()) return;
  bits_ = integer_bits(f);
  channels_ = channels;
  for (std::size_t c = 0; c < 3; ++c) levels_[c] = levels[channels == 1 ? 0 : c];
  codes_.resize(4 * out.width());
}

void RowSink::write_levels(std::size_t y, const std::uint16_t* k, const float* alpha) {
  std::byte* row = out_.row(consumer_ ? 0 : y);
  const std::size_t w = out_.width(), C = static_cast<std::size_t>(channels_);
  std::uint32_t* p = codes_.data();
  for (std::size_t x = 0; x < w; ++x, p += 4, k += C)
    for (std::size_t c = 0; c < 3; ++c) p[c] = levels_[c]->code(k[C == 1 ? 0 : c]);
  // Alpha as read, at the output's bits; opaque without.
  const int abits = bits_[3];
  p = codes_.data() + 3;
  if (source_alpha_ && alpha)
    for (std::size_t x = 0; x < w; ++x, p += 4) *p = float_to_code(alpha[x], abits);
  else
    for (std::size_t x = 0; x < w; ++x, p += 4) *p = max_code(abits);
  codec_->pack_integer(out_.format(), bits_, codes_.data(), w, row);
  if (consumer_) consumer_(y, row);
}

void RowSink::write_indices(std::size_t y, const std::uint8_t* index) {
  std::byte* row = out_.row(consumer_ ? 0 : y);
  codec_->pack_indices(out_.format(), index, out_.width(), row);
  if (consumer_) consumer_(y, row);
}

}  // namespace colourconv::fb::detail
