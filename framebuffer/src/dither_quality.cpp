#include "colourconv/fb/dither_quality.hpp"

#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "colourconv/difference/delta_e.hpp"
#include "colourconv/fb/convert.hpp"
#include "colourconv/models/lab.hpp"
#include "colourconv/models/rgb_space.hpp"

namespace colourconv::fb {
namespace {

constexpr double kMaxSigma = 1000;  // pixels: beyond it the kernel alone is 6001 taps

// An image as linear RGB of its own space, three floats a pixel, row by row.
Result<std::vector<float>> linear_rgb(ConstImageView image) {
  Result<Image> rgb = Image::make(image.width(), image.height(), formats::RGB32F);
  if (!rgb) return rgb.error();
  rgb->set_space(image.space());
  Result<ConvertReport> converted = convert(image, rgb->view());
  if (!converted) return converted.error();
  const std::size_t row_floats = 3 * image.width();
  std::vector<float> out(row_floats * image.height());
  const ConstImageView view = std::as_const(*rgb).view();
  for (std::size_t y = 0; y < image.height(); ++y)
    std::memcpy(out.data() + y * row_floats, view.row(y), row_floats * sizeof(float));
  const TransferFunction& transfer = image.space().transfer;
  if (!transfer.is_linear())
    for (float& v : out) v = static_cast<float>(transfer.decode(v));
  return out;
}

// Index i reflected into 0…n−1 without repeating the edge: period 2(n − 1).
std::size_t reflect(std::ptrdiff_t i, std::size_t n) noexcept {
  if (n == 1) return 0;
  const auto period = static_cast<std::ptrdiff_t>(2 * (n - 1));
  i %= period;
  if (i < 0) i += period;
  return static_cast<std::size_t>(i < static_cast<std::ptrdiff_t>(n) ? i : period - i);
}

std::vector<double> gaussian_kernel(double sigma) {
  const int radius = static_cast<int>(std::ceil(3 * sigma));
  std::vector<double> w(2 * radius + 1);
  double sum = 0;
  for (int k = -radius; k <= radius; ++k)
    sum += w[k + radius] = std::exp(-k * k / (2 * sigma * sigma));
  for (double& v : w) v /= sum;
  return w;
}

// The separable blur of three interleaved channels, in place.
void blur(std::vector<float>& rgb, std::size_t width, std::size_t height,
          const std::vector<double>& kernel) {
  const auto radius = static_cast<std::ptrdiff_t>(kernel.size() / 2);
  std::vector<float> pass(rgb.size());
  for (std::size_t y = 0; y < height; ++y) {
    const float* in = rgb.data() + 3 * width * y;
    float* out = pass.data() + 3 * width * y;
    for (std::size_t x = 0; x < width; ++x) {
      double acc[3] = {0, 0, 0};
      for (std::ptrdiff_t k = -radius; k <= radius; ++k) {
        const float* p = in + 3 * reflect(static_cast<std::ptrdiff_t>(x) + k, width);
        const double w = kernel[k + radius];
        for (int c = 0; c < 3; ++c) acc[c] += w * p[c];
      }
      for (int c = 0; c < 3; ++c) out[3 * x + c] = static_cast<float>(acc[c]);
    }
  }
  const std::size_t row_floats = 3 * width;
  std::vector<double> acc(row_floats);
  for (std::size_t y = 0; y < height; ++y) {
    std::fill(acc.begin(), acc.end(), 0.0);
    for (std::ptrdiff_t k = -radius; k <= radius; ++k) {
      const float* in =
          pass.data() + row_floats * reflect(static_cast<std::ptrdiff_t>(y) + k, height);
      const double w = kernel[k + radius];
      for (std::size_t i = 0; i < row_floats; ++i) acc[i] += w * in[i];
    }
    float* out = rgb.data() + row_floats * y;
    for (std::size_t i = 0; i < row_floats; ++i) out[i] = static_cast<float>(acc[i]);
  }
}

std::string size_of(ConstImageView v) {
  return std::to_string(v.width()) + "x" + std::to_string(v.height());
}

}  // namespace

Result<DitherQuality> dither_quality(ConstImageView original, ConstImageView result,
                                     double sigma_pixels, const ConvertOptions& grey) {
  if (original.width() != result.width() || original.height() != result.height())
    return Error{"dither quality: cannot compare a " + size_of(original) + " image with a " +
                 size_of(result) + " one (expected the same size)"};
  if (!std::isfinite(sigma_pixels) || !(sigma_pixels > 0) || sigma_pixels > kMaxSigma)
    return Error{"dither quality: sigma " + std::to_string(sigma_pixels) +
                 " is not a blur the eye model takes (expected 0 < sigma <= 1000 pixels)"};
  Image original_grey;
  if (result.format().is_grey() && !original.format().is_grey()) {
    Result<Image> made = Image::make(original.width(), original.height(), formats::GREY32F);
    if (!made) return made.error();
    original_grey = std::move(*made);
    original_grey.set_space(original.space());
    if (Result<ConvertReport> r = convert(original, original_grey.view(), grey); !r)
      return r.error();
    original = std::as_const(original_grey).view();
  }
  Result<std::vector<float>> a = linear_rgb(original);
  if (!a) return a.error();
  Result<std::vector<float>> b = linear_rgb(result);
  if (!b) return b.error();

  const std::size_t width = original.width(), height = original.height();
  const std::vector<double> kernel = gaussian_kernel(sigma_pixels);
  blur(*a, width, height, kernel);
  blur(*b, width, height, kernel);

  const xy& white = original.space().white;
  const XYZ white_XYZ = xy_to_XYZ(white);
  const Matrix3 to_xyz_a = RGB_to_XYZ_matrix(original.space(), white);
  const Matrix3 to_xyz_b = RGB_to_XYZ_matrix(result.space(), white);
  const auto lab = [&white_XYZ](const Matrix3& m, const float* p) {
    return XYZ_to_Lab(to_XYZ(m * Vector3{{p[0], p[1], p[2]}}), white_XYZ);
  };
  double sum = 0;
  for (std::size_t i = 0; i < width * height; ++i)
    sum += delta_E_2000(lab(to_xyz_a, a->data() + 3 * i), lab(to_xyz_b, b->data() + 3 * i));
  return DitherQuality{sum / static_cast<double>(width * height), sigma_pixels};
}

}  // namespace colourconv::fb
