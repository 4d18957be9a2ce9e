// A quality figure for a dithered (or otherwise reduced) image: how far it
// looks from the original once the eye has blurred away the dither pattern.
//
// Both images are taken to linear RGB of their own space (convert() to
// RGB32F — any format it reads, indexed with its palette — then the space's
// transfer function decoded), low-passed with the same Gaussian of standard
// deviation sigma_pixels (a simple model of the eye's blur at a viewing
// distance), taken to XYZ relative to the original's white (the result's
// white adapted with Bradford when it differs) and to CIELAB relative to
// that white (CIE 15), and compared pixel by pixel with delta_E_2000 (kL =
// kC = kH = 1). The figure is the mean ΔE00 over the pixels, on L*'s 0–100
// scale, reported with the sigma it was measured at. Blurring in linear
// light is what makes a 50 % black-and-white dither match a grey of half
// the light, as it does to the eye; blurring before the matrix to XYZ is
// the same as after (both are linear).
//
// The blur: a separable kernel exp(−k²/(2σ²)) for |k| ≤ ⌈3σ⌉, normalised to
// sum 1, applied along rows then columns; beyond the edges the image is
// reflected without repeating the edge pixel (…, 2, 1 | 0, 1, 2, … — so a
// pattern that is symmetric about its edge pixels, such as a checkerboard,
// is blurred as if it went on for ever). Alpha takes no part (convert()
// keeps the straight colour).
//
// A grey result of a colour original is judged against the original's grey
// (convert() to GREY32F with `grey`'s luma weights and domain, as the
// dithering took it to grey): its colour was given up by the target, not by
// the dithering, and the figure is of the dithering.
//
// Errors: images of different sizes; sigma not a finite number in (0, 1000]
// pixels; what convert() reports for an image it cannot read.
//
// Example: a flat white 4×4 image against a flat black one: the blur leaves
// a flat image unchanged, and ΔE00 between L* 100 and L* 0 is 100, so the
// mean is 100 at any sigma.
#pragma once

#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/image.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

struct DitherQuality {
  double mean_delta_E00;  // mean CIEDE2000 of the blurred images
  double sigma_pixels;    // the Gaussian's standard deviation it was measured with
};

Result<DitherQuality> dither_quality(ConstImageView original, ConstImageView result,
                                     double sigma_pixels = 1.0, const ConvertOptions& grey = {});

}  // namespace colourconv::fb
