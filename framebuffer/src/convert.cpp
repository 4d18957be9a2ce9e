#include "colourconv/fb/convert.hpp"

#include <utility>

namespace colourconv::fb {

std::array<double, 3> luma_weights(const RgbSpace& space, LumaWeights weights) {
  switch (weights) {
    case LumaWeights::Rec601:
      return {0.299, 0.587, 0.114};  // ITU-T H.273 Table 4, MatrixCoefficients 5 and 6
    case LumaWeights::Rec709:
      return {0.2126, 0.7152, 0.0722};  // ITU-T H.273 Table 4, MatrixCoefficients 1
    case LumaWeights::Space:
      break;
  }
  const Matrix3 m = normalised_primary_matrix(space);
  return {m[1][0], m[1][1], m[1][2]};
}

Result<ConvertReport> convert(ConstImageView src, ImageView dst, const ConvertOptions& options) {
  if (src.width() == 0 || dst.width() == 0)
    return Error{"convert needs two images, and one of them is empty"};
  Result<Pipeline> plan = Pipeline::make(src, dst, options);
  if (!plan) return plan.error();
  return convert(*plan, src, dst, {options.threads, options.progress});
}

Result<ConvertReport> convert(const Pipeline& plan, ConstImageView src, ImageView dst,
                              const RunOptions& run) {
  Result<RunReport> done = plan.run(src, dst, run);
  if (!done) return done.error();
  return ConvertReport{std::move(done->path)};
}

}  // namespace colourconv::fb
