#include "detail/rgb888.hpp"

#include <utility>

#include "colourconv/fb/convert.hpp"

namespace colourconv::fb::detail {

Result<Rgb888> to_rgb888(ConstImageView src, const RgbSpace& space) {
  Rgb888 out;
  if (src.format() == formats::RGB888 && same_encoding(src.space(), space)) {
    out.view = src;
    return out;
  }
  Result<Image> image = Image::make(src.width(), src.height(), formats::RGB888);
  if (!image) return image.error();
  image->set_space(space);
  out.storage = std::move(*image);
  Result<ConvertReport> r = convert(src, out.storage->view());
  if (!r) return r.error();
  out.view = std::as_const(*out.storage).view();
  return out;
}

Lab8::Lab8(const RgbSpace& space)
    : to_xyz_(normalised_primary_matrix(space)), white_(xy_to_XYZ(space.white)) {
  for (int c = 0; c < 256; ++c) linear_[c] = space.transfer.decode(c / 255.0);
}

Lab Lab8::operator()(std::uint32_t packed) const noexcept {
  const Vector3 rgb{
      {linear_[(packed >> 16) & 0xFF], linear_[(packed >> 8) & 0xFF], linear_[packed & 0xFF]}};
  return XYZ_to_Lab(to_XYZ(to_xyz_ * rgb), white_);
}

}  // namespace colourconv::fb::detail
