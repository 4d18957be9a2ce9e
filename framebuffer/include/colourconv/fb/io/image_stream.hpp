// Image files by strips of rows, so that converting a file holds a few strips
// in memory rather than the image: ImageReader gives a file's rows in order,
// ImageWriter takes them, and convert_stream() runs a Pipeline between the
// two — reading, converting on the workers, and writing overlapped, strips
// in order (oneTBB's parallel_pipeline).
//
// PNG (libpng's row API) and raw dumps in linear scan order are read and
// written row by row. Other files go through their whole-image readers and
// writers (image_file.hpp): the reader holds the decoded image and serves it
// by strips, the writer gathers the rows and writes them at finish(). Either
// way the rules of image_file.hpp apply — the colour space read from the
// file, the pixel format and colour tags a type stores, and the temporary
// file renamed into place only by finish(), so that an error, or a writer
// destroyed unfinished, leaves no output.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "colourconv/fb/dither.hpp"
#include "colourconv/fb/io/image_file.hpp"
#include "colourconv/fb/io/raw.hpp"
#include "colourconv/fb/pipeline.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

class ImageReader {
 public:
  // An image file (read_image's types, colour-space rules and limits).
  static Result<ImageReader> open(const std::filesystem::path& path, const ReadLimits& limits = {});
  // A raw dump of `layout` from `offset` bytes in (read_raw's rules); sRGB
  // and without a palette until told.
  static Result<ImageReader> open_raw(const std::filesystem::path& path, const ImageLayout& layout,
                                      std::uint64_t offset = 0);

  ImageReader(ImageReader&&) noexcept;
  ImageReader& operator=(ImageReader&&) noexcept;
  ~ImageReader();

  std::size_t width() const noexcept;
  std::size_t height() const noexcept;
  // The pixels' format, colour space and palette.
  const ImageDescription& description() const noexcept;
  void set_space(const RgbSpace& space);
  void set_palette(const Palette& palette);

  // As ImageFile has them: the reader's name, where the space came from,
  // what was approximated or ignored.
  const std::string& format_name() const noexcept;
  SpaceSource space_source() const noexcept;
  const std::string& space_detail() const noexcept;
  const std::vector<std::string>& notes() const noexcept;

  // The next rows.height() rows into `rows`, whose format must be
  // description().format and width width().
  Result<bool> read_rows(const ImageView& rows);
  // The rows not yet read, as one image of description() (for work that
  // needs the whole image).
  Result<Image> read_rest();

 private:
  struct State;
  explicit ImageReader(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

class ImageWriter {
 public:
  // The file for an image of width × height pixels of `image`'s format,
  // space and palette; stored() is what the file type will hold
  // (file_pixel_format, and the space the file can record), and the rows
  // given to write_rows() must be in it.
  static Result<ImageWriter> create(const std::filesystem::path& path, std::size_t width,
                                    std::size_t height, const ImageDescription& image,
                                    const WriteOptions& options = {});
  // A raw dump of `layout` (write_raw's rules), rows given in display
  // order, of colours in `space` (and `palette`, for indexed formats).
  static Result<ImageWriter> create_raw(const std::filesystem::path& path,
                                        const ImageLayout& layout,
                                        const RgbSpace& space = sRGB_space(),
                                        std::shared_ptr<const Palette> palette = nullptr,
                                        RawWrite mode = RawWrite::AsLaid);

  ImageWriter(ImageWriter&&) noexcept;
  ImageWriter& operator=(ImageWriter&&) noexcept;
  ~ImageWriter();  // unfinished: the temporary file is removed

  const ImageDescription& stored() const noexcept;
  std::size_t width() const noexcept;
  std::size_t height() const noexcept;

  // The next rows, in order, in stored().
  Result<bool> write_rows(const ConstImageView& rows);
  // After the last row: completes the file and renames it into place.
  // converted is false here; write_image() and convert_stream() set it.
  Result<WriteReport> finish();
  // finish() in two steps, for files that stand or fall together
  // (ImageFileGroup): complete() writes the whole file beside its target,
  // commit() renames it into place. A raw dump is committed by complete().
  Result<WriteReport> complete();
  Result<bool> commit();

 private:
  struct State;
  explicit ImageWriter(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// Image files that stand or fall together (the numbered frames of colour
// cycling): add() writes each completely beside its target, as write_image
// does, and none is renamed into place until commit(); destroyed before
// that — a later add() failed — the group leaves none of them. (A failure
// within commit(), a rename refused, can still leave the ones before it.)
class ImageFileGroup {
 public:
  Result<WriteReport> add(const std::filesystem::path& path, ConstImageView image,
                          const WriteOptions& options = {});
  Result<bool> commit();

 private:
  std::vector<ImageWriter> pending_;
};

// Every row of `in` through `plan` into `out`, which must match the plan's
// source and destination descriptions and have in's size; `run.threads`
// workers (0: every core), the same bytes for every count; progress by rows
// written. Finishes `out`.
Result<WriteReport> convert_stream(ImageReader& in, const Pipeline& plan, ImageWriter& out,
                                   const RunOptions& run = {});

// Every row of `in` dithered (dither.hpp: the same bytes as dither() of the
// whole image, for error diffusion and ordered methods alike) into `out`,
// whose stored() must be what the dithered pixels convert to: create it
// from dither_output_format() of in's format, in's space, and the target's
// palette. Rows are read, dithered and written in order on the calling
// thread, a strip of each held at a time. Finishes `out`.
Result<WriteReport> dither_stream(ImageReader& in, const DitherTarget& target,
                                  const DitherOptions& options, ImageWriter& out,
                                  const ProgressCallback& progress = {});

}  // namespace colourconv::fb
