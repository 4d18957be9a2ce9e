#include "colourconv/fb/io/raw.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <memory>
#include <string>

#include "io/atomic_file.hpp"
#include "io/raw_file.hpp"

namespace colourconv::fb {

namespace {

using io_detail::prefix;
using io_detail::system_error;

using io_detail::File;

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

namespace io_detail {

Result<File> open_raw_file(const std::filesystem::path& path, const ImageLayout& requested,
                           std::uint64_t offset) {
  Result<ImageLayout> layout = make_layout(requested.width, requested.height, requested.format,
                                           requested.stride, requested.order);
  if (!layout) return layout.error().prefixed(prefix(path));
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return Error{prefix(path) + "is a folder; expected a raw frame-buffer file"};
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) return system_error(prefix(path) + "cannot open it", errno);
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return system_error(prefix(path) + "cannot tell its size", ec.value());
  const std::uint64_t needed = offset + layout->size_bytes();
  if (offset > size || size - offset < layout->size_bytes())
    return Error{path.string() + " is " + std::to_string(size) + " bytes, " +
                 std::to_string(needed) + " expected for " + describe_layout(*layout) +
                 (offset != 0 ? " at offset " + std::to_string(offset) : std::string())};
  if (offset != 0 && ::fseeko(file.get(), static_cast<off_t>(offset), SEEK_SET) != 0)
    return system_error(prefix(path) + "cannot seek to offset " + std::to_string(offset), errno);
  return file;
}

Result<RawRows> RawRows::open(const std::filesystem::path& path, const ImageLayout& requested,
                              std::uint64_t offset) {
  Result<File> file = open_raw_file(path, requested, offset);
  if (!file) return file.error();
  RawRows r;
  r.path_ = path;
  r.file_ = std::move(*file);
  r.layout_ = *make_layout(requested.width, requested.height, requested.format, requested.stride,
                           requested.order);
  return r;
}

Result<bool> RawRows::read_row(std::byte* row) {
  const std::size_t bytes = layout_.row_bytes();
  if (std::fread(row, 1, bytes, file_.get()) != bytes)
    return system_error(prefix(path_) + "read error", errno);
  // The padding after every row but the last (which the file need not
  // hold), skipped: a stride can be as large as the file.
  const std::size_t padding = layout_.stride - bytes;
  if (++next_ < layout_.height && padding != 0 &&
      ::fseeko(file_.get(), static_cast<off_t>(padding), SEEK_CUR) != 0)
    return system_error(prefix(path_) + "read error", errno);
  return true;
}

Result<RawRowWriter> RawRowWriter::create(const std::filesystem::path& path,
                                          const ImageLayout& layout, RawWrite mode) {
  Result<TempFile> temp = TempFile::create(path);
  if (!temp) return temp.error();
  RawRowWriter w;
  w.path_ = path;
  w.temp_.emplace(std::move(*temp));
  w.file_.reset(std::fopen(w.temp_->path().c_str(), "wb"));
  if (!w.file_) return system_error(prefix(path) + "cannot open the temporary file", errno);
  w.layout_ = layout;
  w.tight_ = mode == RawWrite::Tight;
  if (!w.tight_) w.padding_.resize(layout.stride - layout.row_bytes());
  return w;
}

Result<bool> RawRowWriter::write_row(const std::byte* row) {
  const std::size_t bytes = layout_.row_bytes();
  bool ok = std::fwrite(row, 1, bytes, file_.get()) == bytes;
  if (ok && ++next_ < layout_.height && !padding_.empty())
    ok = std::fwrite(padding_.data(), 1, padding_.size(), file_.get()) == padding_.size();
  if (!ok) return system_error(prefix(path_) + "write error", errno);
  return true;
}

Result<bool> RawRowWriter::commit() {
  if (std::fclose(file_.release()) != 0) return system_error(prefix(path_) + "write error", errno);
  return temp_->commit();
}

}  // namespace io_detail

Result<Image> read_raw(const std::filesystem::path& path, const ImageLayout& requested,
                       std::uint64_t offset) {
  Result<File> file = io_detail::open_raw_file(path, requested, offset);
  if (!file) return file.error();
  // A one-row image's stride says nothing about its pixels: it is not
  // allocated (a stride of 4 GB on a one-row dump would be 4 GB of padding).
  // With more rows the file holds every stride but the last, so the image
  // is no larger than the file and one stride.
  ImageLayout layout = *make_layout(requested.width, requested.height, requested.format,
                                    requested.height == 1 ? 0 : requested.stride, requested.order);
  Result<Image> image = Image::make_for_overwrite(layout);
  if (!image) return image.error().prefixed(prefix(path));
  // The whole strides where the file has them (the last row's padding too).
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const std::size_t available = static_cast<std::size_t>(
      std::min<std::uintmax_t>(image->bytes().size(), ec ? 0 : size - offset));
  if (std::fread(image->bytes().data(), 1, available, file->get()) != available)
    return system_error(prefix(path) + "read error", errno);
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
    if (!file) return system_error(prefix(path) + "cannot open the temporary file", errno);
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
    if (!ok) return system_error(prefix(path) + "write error", errno);
    if (std::fclose(file.release()) != 0) return system_error(prefix(path) + "write error", errno);
  }
  Result<bool> committed = temp->commit();
  if (!committed) return committed.error();
  return written;
}

}  // namespace colourconv::fb
