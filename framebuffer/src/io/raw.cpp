#include "colourconv/fb/io/raw.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <memory>
#include <string>

#include "io/atomic_file.hpp"

namespace colourconv::fb {

namespace {

using io_detail::prefix;
using io_detail::system_error_text;

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

}  // namespace

std::string describe_layout(const ImageLayout& layout) {
  std::string s = std::to_string(layout.width) + "x" + std::to_string(layout.height) + " " +
                  std::string(layout.format.name) + " with stride " + std::to_string(layout.stride);
  switch (layout.order.kind) {
    case ScanOrderKind::Linear:
      break;
    case ScanOrderKind::Interleaved:
      s += ", interleave:" + std::to_string(layout.order.ways);
      break;
    case ScanOrderKind::ZXSpectrum:
      s += ", zx-spectrum";
      break;
  }
  return s;
}

Result<Image> read_raw(const std::filesystem::path& path, const ImageLayout& requested,
                       std::uint64_t offset) {
  Result<ImageLayout> layout = make_layout(requested.width, requested.height, requested.format,
                                           requested.stride, requested.order);
  if (!layout) return Error{prefix(path) + layout.error().message};
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return Error{prefix(path) + "is a folder; expected a raw frame-buffer file"};
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) return Error{prefix(path) + "cannot open it: " + system_error_text(errno)};
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return Error{prefix(path) + "cannot tell its size: " + ec.message()};
  const std::uint64_t needed = offset + layout->size_bytes();
  if (offset > size || size - offset < layout->size_bytes())
    return Error{path.string() + " is " + std::to_string(size) + " bytes, " +
                 std::to_string(needed) + " expected for " + describe_layout(*layout) +
                 (offset != 0 ? " at offset " + std::to_string(offset) : std::string())};
  Result<Image> image = Image::make(*layout);
  if (!image) return Error{prefix(path) + image.error().message};
  if (offset != 0 && std::fseek(file.get(), static_cast<long>(offset), SEEK_SET) != 0)
    return Error{prefix(path) + "cannot seek to offset " + std::to_string(offset) + ": " +
                 system_error_text(errno)};
  // The whole strides where the file has them (the last row's padding too).
  const std::size_t available =
      static_cast<std::size_t>(std::min<std::uintmax_t>(image->bytes().size(), size - offset));
  if (std::fread(image->bytes().data(), 1, available, file.get()) != available)
    return Error{prefix(path) + "read error: " + system_error_text(errno)};
  return image;
}

Result<std::size_t> write_raw(const std::filesystem::path& path, ConstImageView image,
                              RawWrite mode) {
  if (image.data() == nullptr || image.width() == 0)
    return Error{prefix(path) + "the image to write is empty"};
  Result<io_detail::TempFile> temp = io_detail::TempFile::create(path);
  if (!temp) return temp.error();
  std::size_t written = 0;
  {
    File file(std::fopen(temp->path().c_str(), "wb"));
    if (!file)
      return Error{prefix(path) + "cannot open the temporary file: " + system_error_text(errno)};
    auto put = [&](const std::byte* p, std::size_t n) {
      written += n;
      return std::fwrite(p, 1, n, file.get()) == n;
    };
    bool ok = true;
    if (mode == RawWrite::AsLaid) {
      ok = put(image.data(), image.layout().size_bytes());
    } else {
      const std::size_t row = image.layout().row_bytes();
      for (std::size_t y = 0; ok && y < image.height(); ++y) ok = put(image.row(y), row);
    }
    if (!ok) return Error{prefix(path) + "write error: " + system_error_text(errno)};
    if (std::fclose(file.release()) != 0)
      return Error{prefix(path) + "write error: " + system_error_text(errno)};
  }
  Result<bool> committed = temp->commit();
  if (!committed) return committed.error();
  return written;
}

}  // namespace colourconv::fb
