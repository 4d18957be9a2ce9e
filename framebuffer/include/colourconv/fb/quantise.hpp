// Quantisation: a palette of at most N colours for an image, and the image
// mapped onto it (INDEXED8, nearest colour, no dithering).
//
// The image may be of any pixel format; it is converted to RGB888 in its own
// RGB space (convert()) and its distinct colours counted. Distances are
// Euclidean in the matching space (OKLab by default, or CIELAB), the same
// coordinates as NearestColour. Methods:
// - MedianCut (Heckbert 1982, "Color image quantization for frame buffer
//   display"): start with one box holding every colour; repeatedly split the
//   box of largest pixel-weighted squared error, across the axis of its
//   largest weighted variance, at the weighted median; each box gives its
//   weighted mean.
// - Octree (Gervautz & Purgathofer 1988, "A simple method for color
//   quantization: octree quantization"): the colours are the leaves of an
//   8-level octree over the RGB bits; leaves are merged into their siblings,
//   the merge that adds the least weighted squared error in the matching
//   space first (the Ward criterion), one pair at a time so that exactly the
//   number asked for remains; a node whose children have all been merged
//   into one becomes a leaf of its parent.
// - KMeans (Lloyd's algorithm over the weighted colours): seeded by
//   MedianCut, each iteration assigns every colour to its nearest centre
//   (exact: Hamerly's bounds skip only the searches whose answer they prove,
//   and the rest go through a k-d tree) and moves each centre to the
//   weighted mean of its colours, until no assignment changes, an iteration
//   gains less than `min_improvement`, or `max_iterations`; a centre left with no colours is moved
//   to the colour farthest from its centre. An image of many colours (a photograph's sensor noise
//   makes most of its pixels distinct) is first merged into cells of 4×4×4 codes, each a colour at
//   the weighted mean of its colours' coordinates with their pixels' weight, when that leaves at
//   least eight cells a centre and at most half the colours: a cell is about 1.5 % of the RGB cube
//   a side, small beside a centre's region. On the 1024² test photograph of scripts/bench-cli.sh
//   (800 000 distinct colours, 75 000 cells) the mean CIEDE2000 of the 256-colour result is 3.510
//   with cells and 3.507 without.
// A mean is taken back to RGB by the inverse of the matching space's
// conversion, clamped to the RGB cube, rounded to 8-bit codes.
//
// Contract:
// - N from 1 to 256. `fixed` colours (at most N) are in the palette exactly,
//   first, in the order given (a repeated colour once); the method chooses
//   the other N − |fixed| (k-means keeps the fixed centres still and lets the
//   colours they attract count toward them).
// - If the image's distinct colours together with the fixed ones number at
//   most N, the palette is exactly those colours (fixed first, then the
//   image's in order of OKLab/CIELAB lightness, then by code), so mapping
//   reproduces the image exactly: quantising a 16-colour image to 16 colours
//   gives it back unchanged.
// - Generated entries are opaque and ordered by lightness (then by code).
// - Deterministic: no random numbers are drawn; equal inputs give equal
//   palettes on every run and machine and for every `threads` (all sums in
//   double, in a fixed order).
//
// The quality report is the quantised image (mapped by map_to_palette, no
// dithering) against the original, in CIEDE2000 as image_difference.hpp
// measures it (mean and nearest-rank 95th percentile).
//
// Example: an image of 1000 pixels of (255, 0, 0) and 10 of (250, 0, 0)
// quantised to 1 colour by MedianCut gives the weighted mean, near
// (255, 0, 0); to 2 colours, both exactly.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "colourconv/fb/image.hpp"
#include "colourconv/fb/nearest_colour.hpp"
#include "colourconv/fb/palette.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

enum class QuantiseMethod : std::uint8_t { MedianCut, Octree, KMeans };

// "median-cut", "octree", "kmeans" (also "k-means"), case-insensitive.
Result<QuantiseMethod> quantise_method_by_name(std::string_view name);

struct QuantiseOptions {
  std::size_t colours = 256;  // N, 1–256
  QuantiseMethod method = QuantiseMethod::KMeans;
  MatchSpace space = MatchSpace::OKLab;
  std::vector<Rgba8> fixed;  // must be in the palette
  int max_iterations = 24;   // KMeans
  // KMeans also stops when an iteration lowers the pixel-weighted squared
  // error in the matching space by less than this fraction of it (0: only
  // Lloyd's rule and max_iterations). The error falls by under 0.1 % an
  // iteration long before the CIEDE2000 of the result stops moving: on the
  // 1024² test photograph of scripts/bench-cli.sh, 0.001 leaves the mean
  // CIEDE2000 at 3.511 (256 colours) and 8.624 (16) against 3.510 and 8.629
  // for all 24 iterations.
  double min_improvement = 1e-3;
  // Workers for the k-means assignment and the quality report (0: every
  // core, 1: the calling thread); the result is the same for every count.
  unsigned threads = 0;
  // Whether to measure the quality report (a CIEDE2000 for every distinct
  // colour of the image); when false, its three figures are NaN.
  bool report_quality = true;
  // Whether to map the image onto the palette too (Quantisation::mapped):
  // the same pixels as map_to_palette, from the colours already counted
  // rather than a search of every pixel.
  bool map_image = false;
};

struct QuantiseQuality {
  double mean_delta_E_2000 = 0;
  double p95_delta_E_2000 = 0;
  double max_delta_E_2000 = 0;
  std::size_t distinct_colours = 0;  // in the image
  int iterations = 0;                // KMeans iterations run (0 for the others)
};

struct Quantisation {
  Palette palette;
  QuantiseQuality quality;
  // With QuantiseOptions::map_image: the image as map_to_palette maps it
  // (INDEXED8, the palette and the image's RGB space set).
  std::optional<Image> mapped;
};

Result<Quantisation> quantise(ConstImageView image, const QuantiseOptions& options = {});

// The image as INDEXED8 with `palette` (set on the result, as is the
// image's RGB space): each pixel the NearestColour entry in `match`.
// Strips of rows run on `threads` workers (0: every core, 1: the calling
// thread), sharing one NearestColour; the result does not depend on it.
Result<Image> map_to_palette(ConstImageView image, const Palette& palette,
                             MatchSpace match = MatchSpace::OKLab, unsigned threads = 0);

}  // namespace colourconv::fb
