#include "colourconv/fb/quantise.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <string>
#include <unordered_set>

#include "colourconv/difference/delta_e.hpp"
#include "colourconv/name_table.hpp"
#include "detail/match_coordinates.hpp"
#include "detail/quantisers.hpp"
#include "detail/rgb888.hpp"
#include "detail/strips.hpp"
#include "detail/weighted_select.hpp"

namespace colourconv::fb {
namespace {

using detail::WeightedColour;

constexpr std::uint32_t pack(const Rgba8& c) noexcept {
  return static_cast<std::uint32_t>(c.r) << 16 | static_cast<std::uint32_t>(c.g) << 8 | c.b;
}
constexpr Rgba8 unpack(std::uint32_t p) noexcept {
  return {static_cast<std::uint8_t>(p >> 16), static_cast<std::uint8_t>(p >> 8),
          static_cast<std::uint8_t>(p), 255};
}

constexpr std::size_t kBlock = 8192;  // colours per block of parallel work

// Least-significant-digit radix sort of 24-bit colour codes held in the bits
// from `shift` up (three passes of 8 bits; stable, so what lies below
// `shift` — a pixel's number — keeps its order within a colour).
template <class T>
void radix_sort_codes(std::vector<T>& items, int shift) {
  std::vector<T> scratch(items.size());
  for (int digit = shift; digit < shift + 24; digit += 8) {
    std::size_t start[257] = {};
    for (T v : items) ++start[((v >> digit) & 0xFF) + 1];
    for (int d = 0; d < 256; ++d) start[d + 1] += start[d];
    for (T v : items) scratch[start[(v >> digit) & 0xFF]++] = v;
    items.swap(scratch);
  }
}

// The image's distinct colours, in code order, with their pixel counts and
// their coordinates (found on `threads` workers). With `pixels`, also every
// pixel's number (y · width + x) in order of colour: code << 40 | number.
struct Histogram {
  std::vector<WeightedColour> colours;
  std::vector<std::uint64_t> pixels;  // empty unless asked for
};

constexpr int kPixelBits = 40;

Histogram histogram(ConstImageView rgb, const detail::MatchCoordinates& m, bool with_pixels,
                    unsigned threads) {
  const std::size_t count = rgb.width() * rgb.height();
  Histogram h;
  std::vector<std::uint32_t> codes;
  const auto code_of = [&](std::size_t i) {
    return with_pixels ? static_cast<std::uint32_t>(h.pixels[i] >> kPixelBits) : codes[i];
  };
  if (with_pixels) {
    h.pixels.resize(count);
    std::size_t at = 0;
    for (std::size_t y = 0; y < rgb.height(); ++y) {
      const std::byte* row = rgb.row(y);
      for (std::size_t x = 0; x < rgb.width(); ++x, ++at)
        h.pixels[at] = std::uint64_t{detail::pack_rgb(row + 3 * x)} << kPixelBits | at;
    }
    radix_sort_codes(h.pixels, kPixelBits);
  } else {
    codes.resize(count);
    std::size_t at = 0;
    for (std::size_t y = 0; y < rgb.height(); ++y) {
      const std::byte* row = rgb.row(y);
      for (std::size_t x = 0; x < rgb.width(); ++x) codes[at++] = detail::pack_rgb(row + 3 * x);
    }
    radix_sort_codes(codes, 0);
  }
  std::size_t distinct = count == 0 ? 0 : 1;
  for (std::size_t i = 1; i < count; ++i) distinct += code_of(i) != code_of(i - 1);
  h.colours.reserve(distinct);
  for (std::size_t i = 0; i < count;) {
    const std::uint32_t code = code_of(i);
    std::size_t j = i + 1;
    while (j < count && code_of(j) == code) ++j;
    h.colours.push_back({{}, code, static_cast<double>(j - i)});
    i = j;
  }
  std::vector<WeightedColour>& out = h.colours;
  detail::run_strips(
      (out.size() + kBlock - 1) / kBlock, threads, [&](std::size_t b0, std::size_t b1) {
        for (std::size_t i = b0 * kBlock; i < std::min(out.size(), b1 * kBlock); ++i) {
          const Rgba8 c = unpack(out[i].packed);
          out[i].x = m.from8(c.r, c.g, c.b);
        }
      });
  return h;
}

// Each distinct colour's palette entry: NearestColour's answer from the
// colours' own coordinates (the k-d tree search, without its table of every
// 8-bit colour, which a photograph's scattered colours would fill cell by
// cell for a few colours each).
std::vector<std::uint8_t> nearest_entries(std::span<const WeightedColour> colours,
                                          const Palette& palette, const RgbSpace& space,
                                          MatchSpace match, unsigned threads) {
  const NearestColour nearest(palette, space, match);
  std::vector<std::uint8_t> out(colours.size());
  detail::run_strips(
      (colours.size() + kBlock - 1) / kBlock, threads, [&](std::size_t b0, std::size_t b1) {
        for (std::size_t i = b0 * kBlock; i < std::min(colours.size(), b1 * kBlock); ++i) {
          const Rgba8 c = unpack(colours[i].packed);
          out[i] = nearest.nearest8(c.r, c.g, c.b, colours[i].x);
        }
      });
  return out;
}

// The colours merged into cells of 2^kCellBits codes a side: one point per
// occupied cell, at the weighted mean of its colours' coordinates, weighing
// their pixels (in cell order; `packed` is the cell's first colour). Used
// when there are at least kMinCells cells a centre and the merge at least
// halves the points.
constexpr int kCellBits = 2;
constexpr std::size_t kMinCells = 8;
std::vector<WeightedColour> merge_into_cells(std::span<const WeightedColour> colours) {
  constexpr int bits = 8 - kCellBits;
  std::vector<std::uint32_t> slot(std::size_t{1} << (3 * bits), UINT32_MAX);
  struct Sum {
    std::uint32_t packed;
    double weight, x[3];
  };
  std::vector<Sum> sums;
  for (const WeightedColour& c : colours) {
    const std::uint32_t p = c.packed;
    const std::uint32_t cell = (p >> (16 + kCellBits)) << (2 * bits) |
                               ((p >> (8 + kCellBits)) & ((1u << bits) - 1)) << bits |
                               ((p >> kCellBits) & ((1u << bits) - 1));
    if (slot[cell] == UINT32_MAX) {
      slot[cell] = static_cast<std::uint32_t>(sums.size());
      sums.push_back({p, 0, {0, 0, 0}});
    }
    Sum& s = sums[slot[cell]];
    s.weight += c.weight;
    for (int a = 0; a < 3; ++a) s.x[a] += c.weight * c.x[a];
  }
  std::vector<WeightedColour> out;
  out.reserve(sums.size());
  for (std::uint32_t index : slot) {
    if (index == UINT32_MAX) continue;
    const Sum& s = sums[index];
    out.push_back({{static_cast<float>(s.x[0] / s.weight), static_cast<float>(s.x[1] / s.weight),
                    static_cast<float>(s.x[2] / s.weight)},
                   s.packed,
                   s.weight});
  }
  return out;
}

// Generated entries in order of lightness, then code.
void sort_by_lightness(std::vector<Rgba8>& entries, const detail::MatchCoordinates& m) {
  std::stable_sort(entries.begin(), entries.end(), [&](const Rgba8& a, const Rgba8& b) {
    const float la = m.from8(a.r, a.g, a.b)[0], lb = m.from8(b.r, b.g, b.b)[0];
    return la < lb || (la == lb && pack(a) < pack(b));
  });
}

// The quality report: every distinct colour's CIEDE2000 to its entry,
// weighted by its pixels. The differences are found on `threads` workers;
// the sums run in colour order on one thread.
QuantiseQuality measure(std::span<const WeightedColour> colours,
                        std::span<const std::uint8_t> entries, const Palette& palette,
                        const RgbSpace& space, unsigned threads) {
  const detail::Lab8 lab(space);
  std::vector<Lab> entry_lab;
  for (const Rgba8& e : palette.entries()) entry_lab.push_back(lab(pack(e)));
  struct Sample {
    double delta_e, weight;
  };
  std::vector<Sample> samples(colours.size());
  detail::run_strips(
      (colours.size() + kBlock - 1) / kBlock, threads, [&](std::size_t b0, std::size_t b1) {
        for (std::size_t i = b0 * kBlock; i < std::min(colours.size(), b1 * kBlock); ++i) {
          const WeightedColour& c = colours[i];
          const std::uint8_t e = entries[i];
          const double d =
              pack(palette[e]) == c.packed ? 0.0 : delta_E_2000(lab(c.packed), entry_lab[e]);
          samples[i] = {d, c.weight};
        }
      });
  QuantiseQuality q;
  q.distinct_colours = colours.size();
  if (colours.empty()) return q;
  double total = 0, sum = 0, max = 0;
  for (const Sample& s : samples)
    total += s.weight, sum += s.weight * s.delta_e, max = std::max(max, s.delta_e);
  q.mean_delta_E_2000 = sum / total;
  q.max_delta_E_2000 = max;
  // Nearest rank: the ⌈0.95 n⌉-th smallest pixel value.
  const auto pixels = static_cast<std::uint64_t>(total);
  const std::uint64_t rank = (95 * pixels + 99) / 100;
  q.p95_delta_E_2000 = detail::weighted_select(
                           samples.begin(), samples.end(), static_cast<double>(rank),
                           [](const Sample& x, const Sample& y) { return x.delta_e < y.delta_e; },
                           [](const Sample& x) { return x.weight; })
                           ->delta_e;
  return q;
}

}  // namespace

Result<QuantiseMethod> quantise_method_by_name(std::string_view name) {
  static constexpr NameTable<QuantiseMethod, 3> kMethods{
      "quantisation method",
      {{{"median-cut", QuantiseMethod::MedianCut},
        {"octree", QuantiseMethod::Octree},
        {"kmeans", QuantiseMethod::KMeans}}}};
  return kMethods.parse(name);
}

Result<Quantisation> quantise(ConstImageView image, const QuantiseOptions& options) {
  const std::size_t n = options.colours;
  if (n < 1 || n > Palette::kMaxEntries)
    return Error{"cannot quantise to " + std::to_string(n) + " colours: expected 1 to 256"};
  // The fixed colours, each once.
  std::vector<Rgba8> fixed;
  std::unordered_set<std::uint32_t> fixed_codes;
  for (const Rgba8& c : options.fixed)
    if (fixed_codes.insert(pack(c)).second) fixed.push_back(c);
  if (fixed.size() > n)
    return Error{"cannot keep " + std::to_string(fixed.size()) + " fixed colours in a palette of " +
                 std::to_string(n) + " (expected at most as many fixed colours as colours)"};

  const RgbSpace& space = image.space();
  Result<detail::Rgb888> rgb = detail::to_rgb888(image, space);
  if (!rgb) return rgb.error();
  const detail::MatchCoordinates m(space, options.space);
  Histogram h = histogram(rgb->view, m, options.map_image, options.threads);
  const std::vector<WeightedColour>& all = h.colours;

  // The colours the method must represent: those not fixed.
  std::vector<WeightedColour> others_storage;
  std::span<const WeightedColour> others = all;
  if (!fixed_codes.empty()) {
    for (const WeightedColour& c : all)
      if (!fixed_codes.contains(c.packed)) others_storage.push_back(c);
    others = others_storage;
  }

  std::vector<Rgba8> generated;
  int iterations = 0;
  const std::size_t k = n - fixed.size();
  if (others.size() <= k) {
    for (const WeightedColour& c : others) generated.push_back(unpack(c.packed));
  } else {
    std::vector<detail::Centre> centres;
    switch (options.method) {
      case QuantiseMethod::MedianCut:
        centres = detail::median_cut(others, k);
        break;
      case QuantiseMethod::Octree:
        centres = detail::octree_quantise(others, k);
        break;
      case QuantiseMethod::KMeans: {
        std::vector<detail::Point3> fixed_points;
        for (const Rgba8& c : fixed) fixed_points.push_back(m.from8(c.r, c.g, c.b));
        // Many colours are merged into cells (quantise.hpp); the pixels of
        // fixed colours take part as they are: they pull nothing away from
        // a fixed centre, being at distance 0 from it.
        std::vector<WeightedColour> points = merge_into_cells(others);
        if (points.size() < kMinCells * k || 2 * points.size() > others.size())
          points.assign(others.begin(), others.end());
        const std::size_t movable = points.size();
        if (!fixed_codes.empty())
          for (const WeightedColour& c : all)
            if (fixed_codes.contains(c.packed)) points.push_back(c);
        detail::KMeansResult r = detail::kmeans(
            points, detail::median_cut(std::span(points).first(movable), k), fixed_points,
            std::max(1, options.max_iterations), options.min_improvement, options.threads);
        centres = std::move(r.centres);
        iterations = r.iterations;
        break;
      }
    }
    std::unordered_set<std::uint32_t> seen = fixed_codes;
    for (const detail::Centre& c : centres) {
      const Rgba8 e = m.to_rgb8(c);
      if (seen.insert(pack(e)).second) generated.push_back(e);
    }
  }
  sort_by_lightness(generated, m);
  std::vector<Rgba8> entries = fixed;
  entries.insert(entries.end(), generated.begin(), generated.end());
  if (entries.empty()) entries.push_back({0, 0, 0, 255});  // only for an empty histogram
  Result<Palette> palette = Palette::make(std::move(entries));
  if (!palette) return palette.error();
  Quantisation q{std::move(*palette), {}, std::nullopt};
  QuantiseQuality& quality = q.quality;
  quality.distinct_colours = all.size();
  quality.iterations = iterations;
  quality.mean_delta_E_2000 = quality.p95_delta_E_2000 = quality.max_delta_E_2000 = NAN;
  if (!options.report_quality && !options.map_image) return q;
  const std::vector<std::uint8_t> entry_of =
      nearest_entries(all, q.palette, space, options.space, options.threads);
  if (options.report_quality) {
    quality = measure(all, entry_of, q.palette, space, options.threads);
    quality.iterations = iterations;
  }
  if (options.map_image) {
    // Each pixel, in order of colour, takes its colour's entry; the image is
    // made with stride = width, so a pixel's number is its byte.
    Result<Image> mapped = Image::make(image.width(), image.height(), formats::INDEXED8);
    if (!mapped) return mapped.error();
    mapped->set_space(space);
    mapped->set_palette(q.palette);
    std::byte* bytes = mapped->view().row(0);
    std::size_t colour = 0;
    for (std::size_t i = 0; i < h.pixels.size(); ++i) {
      if (i > 0 && h.pixels[i] >> kPixelBits != h.pixels[i - 1] >> kPixelBits) ++colour;
      bytes[h.pixels[i] & ((std::uint64_t{1} << kPixelBits) - 1)] =
          static_cast<std::byte>(entry_of[colour]);
    }
    q.mapped = std::move(*mapped);
  }
  return q;
}

Result<Image> map_to_palette(ConstImageView image, const Palette& palette, MatchSpace match,
                             unsigned threads) {
  if (palette.empty()) return Error{"cannot map an image to an empty palette"};
  const RgbSpace& space = image.space();
  Result<detail::Rgb888> rgb = detail::to_rgb888(image, space);
  if (!rgb) return rgb.error();
  Result<Image> out = Image::make(image.width(), image.height(), formats::INDEXED8);
  if (!out) return out.error();
  out->set_space(space);
  out->set_palette(palette);
  const NearestColour nearest(palette, space, match);
  const ImageView dst = out->view();
  const ConstImageView src = rgb->view;
  const std::size_t rows = detail::strip_rows(src.width());
  detail::run_strips(
      (src.height() + rows - 1) / rows, threads, [&](std::size_t s0, std::size_t s1) {
        for (std::size_t y = s0 * rows; y < std::min(src.height(), s1 * rows); ++y) {
          const std::byte* p = src.row(y);
          std::byte* row = dst.row(y);
          for (std::size_t x = 0; x < src.width(); ++x, p += 3)
            row[x] = static_cast<std::byte>(nearest.nearest8(static_cast<std::uint8_t>(p[0]),
                                                             static_cast<std::uint8_t>(p[1]),
                                                             static_cast<std::uint8_t>(p[2])));
        }
      });
  return out;
}

}  // namespace colourconv::fb
