// A PNG's image data (the zlib stream its IDAT chunks carry, PNG 3rd
// edition §10) made on several threads: the rows are cut into segments of
// whole rows, and each segment is filtered and deflated as a task of its
// own, primed with the 32 KiB of filtered data before it as its dictionary
// and ended by a sync flush, so that the segments join into one deflate
// stream — Mark Adler's scheme in pigz. zlib (level 6, libpng's default,
// with libpng's strategy) does the compressing; a task filters the rows
// its dictionary comes from again rather than wait for the task before it.
//
// Why not libpng's own writer: it filters and deflates on the calling
// thread, three quarters of a PNG copy's time for a 2048² photograph.
//
// The segments are a fixed number of rows for the row length (about
// 256 KiB), whatever the number of threads, so the bytes are the same for
// every thread count. Against one stream they cost 5 bytes a segment (the
// empty stored block of the flush) and nothing in ratio, since each has the
// window the single stream would have had.
//
// Filters, as libpng 1.6 chooses them by default: none for palette images
// and bit depths below 8; otherwise, per row, the one of None, Sub, Up,
// Average and Paeth whose output has the least sum of |byte| read as signed
// (the heuristic the PNG specification suggests, §12.8), the first of equals.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

namespace colourconv::fb::io_detail {

class PngIdatEncoder {
 public:
  // `row_bytes` per row (PNG's packing), `pixel_bytes` the filters' byte
  // distance (1 for bit depths below 8), `height` rows in all; `swap16`
  // turns little-endian 16-bit samples into PNG's big-endian ones.
  PngIdatEncoder(std::size_t row_bytes, std::size_t pixel_bytes, std::size_t height,
                 bool adaptive_filters, bool swap16, unsigned threads);
  ~PngIdatEncoder();  // waits for the tasks in flight
  PngIdatEncoder(const PngIdatEncoder&) = delete;
  PngIdatEncoder& operator=(const PngIdatEncoder&) = delete;

  // The next row. A full segment starts its task; when every worker has
  // two, this waits for them.
  void add_row(const std::byte* row);
  // The compressed bytes finished since the last call, in stream order: one
  // span a segment (the first begins with the zlib header; the last, once
  // every row is in, ends with the Adler-32 trailer), valid until the next
  // call of add_row() or output(), which use their buffers again. After the last row this waits for
  // every task, so the stream is complete.
  std::vector<std::span<const std::uint8_t>> output();
  // Whether zlib failed (out of memory): then output() is not a stream.
  bool failed() const noexcept { return failed_; }

  struct Segment;
  struct Deflater;

 private:
  struct Tasks;
  void reuse_handed_out();
  std::unique_ptr<Segment> new_segment();
  void close_segment();
  void compress(Segment& s);
  void collect(bool wait);

  std::size_t row_bytes_, pixel_bytes_, height_;
  bool adaptive_, swap16_;
  unsigned workers_;
  std::size_t rows_per_segment_, dictionary_rows_;
  std::size_t rows_in_ = 0;
  std::unique_ptr<Segment> open_;                // being filled
  std::deque<std::unique_ptr<Segment>> flight_;  // started, in stream order
  std::vector<std::unique_ptr<Segment>> spare_;  // done with, for their buffers
  std::unique_ptr<Tasks> tasks_;
  std::mutex deflaters_mutex_;
  std::vector<std::unique_ptr<Deflater>> deflaters_;  // not in use
  std::vector<std::unique_ptr<Segment>> ready_;       // done, not yet handed out
  std::vector<std::unique_ptr<Segment>> handed_out_;  // by the last output()
  std::uint32_t adler_ = 1;                           // of every filtered byte collected so far
  bool failed_ = false;
};

}  // namespace colourconv::fb::io_detail
