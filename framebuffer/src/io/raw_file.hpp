// Raw dumps row by row (raw.hpp's layout rules), for ImageReader and
// ImageWriter: rows in display order of a layout in linear scan order.
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "colourconv/fb/image.hpp"
#include "colourconv/fb/io/raw.hpp"
#include "colourconv/result.hpp"
#include "io/atomic_file.hpp"

namespace colourconv::fb::io_detail {

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// Opens `path` for reading `layout` from `offset`: checks that the file
// holds offset + layout.size_bytes() bytes (the error read_raw gives) and
// seeks to the first row.
Result<File> open_raw_file(const std::filesystem::path& path, const ImageLayout& layout,
                           std::uint64_t offset);

class RawRows {
 public:
  RawRows() = default;
  static Result<RawRows> open(const std::filesystem::path& path, const ImageLayout& layout,
                              std::uint64_t offset);
  // The next row's pixels into `row` (row_bytes of the layout), skipping its padding.
  Result<bool> read_row(std::byte* row);

 private:
  std::filesystem::path path_;
  File file_;
  ImageLayout layout_;
  std::size_t next_ = 0;
};

class RawRowWriter {
 public:
  RawRowWriter() = default;
  // Tight: rows of row bytes; AsLaid: each row followed by its padding
  // (zero bytes, as a new Image holds), except the last.
  static Result<RawRowWriter> create(const std::filesystem::path& path, const ImageLayout& layout,
                                     RawWrite mode);
  Result<bool> write_row(const std::byte* row);
  // Closes the file and renames it into place.
  Result<bool> commit();

 private:
  std::filesystem::path path_;
  std::optional<TempFile> temp_;
  File file_;
  ImageLayout layout_;
  bool tight_ = false;
  std::size_t next_ = 0;
  std::vector<std::byte> padding_;
};

}  // namespace colourconv::fb::io_detail
