#include "colourconv/fb/quantise.hpp"

#include <algorithm>
#include <cctype>
#include <string>
#include <thread>
#include <unordered_set>

#include "colourconv/difference/delta_e.hpp"
#include "detail/match_coordinates.hpp"
#include "detail/quantisers.hpp"
#include "detail/rgb888.hpp"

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

// The image's distinct colours and their pixel counts, in code order.
std::vector<WeightedColour> histogram(ConstImageView rgb, const detail::MatchCoordinates& m) {
  std::vector<std::uint32_t> pixels;
  pixels.reserve(rgb.width() * rgb.height());
  for (std::size_t y = 0; y < rgb.height(); ++y) {
    const std::byte* row = rgb.row(y);
    for (std::size_t x = 0; x < rgb.width(); ++x) pixels.push_back(detail::pack_rgb(row + 3 * x));
  }
  std::sort(pixels.begin(), pixels.end());
  std::vector<WeightedColour> out;
  for (std::size_t i = 0; i < pixels.size();) {
    std::size_t j = i;
    while (j < pixels.size() && pixels[j] == pixels[i]) ++j;
    const Rgba8 c = unpack(pixels[i]);
    out.push_back({pixels[i], static_cast<double>(j - i), m.from8(c.r, c.g, c.b)});
    i = j;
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

QuantiseQuality measure(std::span<const WeightedColour> colours, const Palette& palette,
                        const RgbSpace& space, MatchSpace match) {
  const NearestColour nearest(palette, space, match);
  const detail::Lab8 lab(space);
  struct Sample {
    double delta_e, weight;
  };
  std::vector<Sample> samples;
  samples.reserve(colours.size());
  double total = 0, sum = 0;
  for (const WeightedColour& c : colours) {
    const Rgba8 rgb = unpack(c.packed);
    const Rgba8& e = palette[nearest.nearest8(rgb.r, rgb.g, rgb.b)];
    const double d = pack(e) == c.packed ? 0.0 : delta_E_2000(lab(c.packed), lab(pack(e)));
    samples.push_back({d, c.weight});
    total += c.weight;
    sum += c.weight * d;
  }
  std::sort(samples.begin(), samples.end(),
            [](const Sample& a, const Sample& b) { return a.delta_e < b.delta_e; });
  QuantiseQuality q;
  q.distinct_colours = colours.size();
  q.mean_delta_E_2000 = sum / total;
  q.max_delta_E_2000 = samples.back().delta_e;
  // Nearest rank: the ⌈0.95 n⌉-th smallest pixel value.
  const auto pixels = static_cast<std::uint64_t>(total);
  const std::uint64_t rank = (95 * pixels + 99) / 100;
  double running = 0;
  for (const Sample& s : samples) {
    running += s.weight;
    if (running >= static_cast<double>(rank)) {
      q.p95_delta_E_2000 = s.delta_e;
      break;
    }
  }
  return q;
}

}  // namespace

Result<QuantiseMethod> quantise_method_by_name(std::string_view name) {
  std::string n(name);
  for (char& c : n) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (n == "median-cut" || n == "mediancut") return QuantiseMethod::MedianCut;
  if (n == "octree") return QuantiseMethod::Octree;
  if (n == "kmeans" || n == "k-means") return QuantiseMethod::KMeans;
  return Error{"unknown quantisation method '" + std::string(name) +
               "': expected median-cut, octree or kmeans"};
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
  const std::vector<WeightedColour> all = histogram(rgb->view, m);

  // The colours the method must represent: those not fixed.
  std::vector<WeightedColour> others;
  for (const WeightedColour& c : all)
    if (!fixed_codes.contains(c.packed)) others.push_back(c);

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
        // Every pixel takes part: those of a fixed colour pull nothing away
        // from it, since it is at distance 0 from its own centre.
        detail::KMeansResult r = detail::kmeans(all, detail::median_cut(others, k), fixed_points,
                                                std::max(1, options.max_iterations));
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
  const QuantiseQuality quality = measure(all, *palette, space, options.space);
  Quantisation q{std::move(*palette), quality};
  q.quality.iterations = iterations;
  return q;
}

Result<Image> map_to_palette(ConstImageView image, const Palette& palette, MatchSpace match,
                             std::size_t threads) {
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
  const auto band = [&](std::size_t y0, std::size_t y1) {
    for (std::size_t y = y0; y < y1; ++y) {
      const std::byte* p = src.row(y);
      std::byte* row = dst.row(y);
      for (std::size_t x = 0; x < src.width(); ++x, p += 3)
        row[x] = static_cast<std::byte>(nearest.nearest8(static_cast<std::uint8_t>(p[0]),
                                                         static_cast<std::uint8_t>(p[1]),
                                                         static_cast<std::uint8_t>(p[2])));
    }
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min(threads, image.height());
  std::vector<std::thread> workers;
  for (std::size_t t = 1; t < threads; ++t)
    workers.emplace_back(band, image.height() * t / threads, image.height() * (t + 1) / threads);
  band(0, image.height() / threads);
  for (std::thread& w : workers) w.join();
  return out;
}

}  // namespace colourconv::fb
