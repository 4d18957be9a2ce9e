// JPEG written through libjpeg (libjpeg-turbo) directly. OpenImageIO 2.4's
// JPEG writer keeps libjpeg's default error manager, whose error_exit ends
// the process: a full disk or a file-size limit printed libjpeg's own line
// and exited, past colourconv's error path. Here every libjpeg error comes
// back as one Error, and the temporary file is removed as for any other
// failed write.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>

#include "colourconv/fb/image.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb::io_detail {

// `image` is GREY8 or RGB888; `quality` 1–100 (jpeg_set_quality, baseline
// tables); the ICC profile, when given, goes in APP2 markers
// (jpeg_write_icc_profile). `file` is written, `name` named in messages.
Result<bool> write_jpeg(const std::filesystem::path& file, const std::filesystem::path& name,
                        const ConstImageView& image, int quality,
                        std::span<const std::byte> icc_profile);

}  // namespace colourconv::fb::io_detail
