#include "io/png_idat.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>
#include <utility>

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "colourconv/fb/pipeline.hpp"

namespace colourconv::fb::io_detail {
namespace {

constexpr std::size_t kSegmentBytes = std::size_t{256} << 10;
constexpr std::size_t kWindow = std::size_t{32} << 10;  // deflate's window, the dictionary
constexpr int kLevel = 6;                               // libpng's default (Z_DEFAULT_COMPRESSION)

enum Filter : std::uint8_t { None = 0, Sub = 1, Up = 2, Average = 3, Paeth = 4 };

// libpng's measure of a filtered row: each byte as a signed value, |v| summed.
std::uint64_t signed_sum(const std::uint8_t* __restrict v, std::size_t n) noexcept {
  std::uint64_t sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += v[i] < 128 ? v[i] : 256u - v[i];
  return sum;
}

// libpng's choice of filter for one row (the header says which), in
// place: `row` is the filter type's byte, then the row's n bytes, which the
// filtered ones replace; `b` is the row above, unfiltered.
void filter_row(const std::uint8_t* __restrict b, std::uint8_t* __restrict row, std::size_t n,
                std::size_t bpp, bool adaptive, std::vector<std::uint8_t> (&trial)[5]) {
  row[0] = None;
  if (!adaptive) return;
  const std::uint8_t* __restrict x = row + 1;
  std::uint8_t* __restrict sub = trial[Sub].data();
  std::uint8_t* __restrict up = trial[Up].data();
  std::uint8_t* __restrict avg = trial[Average].data();
  std::uint8_t* __restrict pae = trial[Paeth].data();
  const std::size_t edge = std::min(bpp, n);
  for (std::size_t i = 0; i < edge; ++i) {  // a = c = 0 at the left edge
    sub[i] = x[i];
    up[i] = static_cast<std::uint8_t>(x[i] - b[i]);
    avg[i] = static_cast<std::uint8_t>(x[i] - (b[i] >> 1));
    pae[i] = static_cast<std::uint8_t>(x[i] - b[i]);  // the predictor is b when a = c = 0
  }
  // The four predictions in 16-bit lanes with masks for Paeth's choices
  // (§9.4: the one of a, b, c nearest to a + b − c, in that order of
  // preference), no branches, so that the loop is vectorised: six times
  // the speed of the branching form on a photograph's rows.
  for (std::size_t i = edge; i < n; ++i) {
    const std::int16_t a = x[i - bpp], u = b[i], c = b[i - bpp];
    sub[i] = static_cast<std::uint8_t>(x[i] - a);
    up[i] = static_cast<std::uint8_t>(x[i] - u);
    avg[i] = static_cast<std::uint8_t>(x[i] - ((a + u) >> 1));
    const int p = a + u - c;
    const int pa = std::abs(p - a), pb = std::abs(p - u), pc = std::abs(p - c);
    const auto take_b = static_cast<std::int16_t>(-static_cast<std::int16_t>(pb <= pc));
    const auto b_or_c = static_cast<std::int16_t>((u & take_b) | (c & ~take_b));
    const auto take_a =
        static_cast<std::int16_t>(-static_cast<std::int16_t>((pa <= pb) & (pa <= pc)));
    pae[i] = static_cast<std::uint8_t>(x[i] - ((a & take_a) | (b_or_c & ~take_a)));
  }
  Filter best = None;
  std::uint64_t least = signed_sum(x, n);
  for (Filter f : {Sub, Up, Average, Paeth}) {
    const std::uint64_t sum = signed_sum(trial[f].data(), n);
    if (sum < least) least = sum, best = f;
  }
  row[0] = best;
  if (best != None) std::memcpy(row + 1, trial[best].data(), n);
}

}  // namespace

// A deflate state, made once and reset for every segment it compresses: a
// fresh one is 256 KiB, handed back to the system when it is freed, and
// faulting it in again for every segment cost a tenth of a PNG's encoding
// time. The encoder keeps one for each thread that compresses at once.
struct PngIdatEncoder::Deflater {
  Deflater() = default;
  Deflater(const Deflater&) = delete;
  Deflater& operator=(const Deflater&) = delete;
  ~Deflater() {
    if (ready) deflateEnd(&z);
  }
  // Ready for a new raw deflate stream.
  bool begin(bool adaptive) {
    if (ready) return deflateReset(&z) == Z_OK;
    ready = deflateInit2(&z, kLevel, Z_DEFLATED, -15, 8,
                         adaptive ? Z_FILTERED : Z_DEFAULT_STRATEGY) == Z_OK;
    return ready;
  }
  z_stream z{};
  bool ready = false;
};

struct PngIdatEncoder::Segment {
  // Rows at a stride of one byte more than a row, the byte before each row
  // kept for its filter type: the row before the dictionary's rows (zeros
  // before the image), the dictionary's rows, then the segment's own rows.
  // They are filtered in place. A segment is used again for a later one and
  // keeps its buffers, which only grow (so they are not cleared again).
  std::vector<std::uint8_t> rows_buffer;
  std::size_t dictionary = 0, rows = 0;
  bool first = false, last = false;
  // Made by the task:
  std::vector<std::uint8_t> trial[5], above[2];
  std::vector<std::uint8_t> compressed;  // the first `compressed_bytes` of it
  std::size_t filtered_bytes = 0, compressed_bytes = 0;
  std::uint32_t adler = 1;
  bool ok = false;
  std::atomic<bool> done{false};

  static void grow(std::vector<std::uint8_t>& v, std::size_t n) {
    if (v.size() < n) v.resize(n);
  }

  // The zlib header (first segment); filters the rows in place from the
  // first down, each row's unfiltered bytes kept in `above` for the next
  // (2.5 % faster than filtering from the last row up, which walks memory
  // backwards); takes the dictionary from the first `dictionary` of them and
  // deflates the rest.
  void run(std::size_t n, std::size_t bpp, bool adaptive, Deflater& deflater) {
    const std::size_t stride = n + 1, all = dictionary + rows;
    if (adaptive)
      for (std::vector<std::uint8_t>& t : trial) grow(t, n);
    grow(above[0], n), grow(above[1], n);
    std::uint8_t* const base = rows_buffer.data();
    std::memcpy(above[0].data(), base + 1, n);
    for (std::size_t r = 1; r <= all; ++r) {
      std::uint8_t* row = base + r * stride;
      std::memcpy(above[r & 1].data(), row + 1, n);
      filter_row(above[(r - 1) & 1].data(), row, n, bpp, adaptive, trial);
    }
    const std::uint8_t* input = base + (1 + dictionary) * stride;
    filtered_bytes = rows * stride;
    const std::size_t dictionary_bytes = std::min(dictionary * stride, kWindow);
    adler = static_cast<std::uint32_t>(adler32_z(1, input, filtered_bytes));
    z_stream& z = deflater.z;
    ok = deflater.begin(adaptive) &&
         (dictionary_bytes == 0 ||
          deflateSetDictionary(&z, input - dictionary_bytes, static_cast<uInt>(dictionary_bytes)) ==
              Z_OK);
    // Room for the stream's 2-byte header and 4-byte trailer around it.
    constexpr std::size_t kHeader = 2, kTrailer = 4;
    grow(compressed, deflateBound(&z, filtered_bytes) + 64);
    compressed_bytes = 0;
    if (first) {
      compressed[0] = 0x78, compressed[1] = 0x9C;  // deflate, 32 KiB window (RFC 1950 §2.2)
      compressed_bytes = kHeader;
    }
    // zlib counts in 32 bits: the input goes in by the gibibyte (a row of a
    // huge image can be longer), the flush with its last part.
    constexpr std::size_t kPart = std::size_t{1} << 30;
    std::size_t fed = 0;
    while (ok) {
      if (z.avail_in == 0 && fed < filtered_bytes) {
        const std::size_t part = std::min(kPart, filtered_bytes - fed);
        z.next_in = const_cast<std::uint8_t*>(input + fed);
        z.avail_in = static_cast<uInt>(part);
        fed += part;
      }
      const bool final_part = fed == filtered_bytes;
      const std::size_t room = std::min(kPart, compressed.size() - kTrailer - compressed_bytes);
      z.next_out = compressed.data() + compressed_bytes;
      z.avail_out = static_cast<uInt>(room);
      const int flush = !final_part ? Z_NO_FLUSH : last ? Z_FINISH : Z_SYNC_FLUSH;
      const int rc = deflate(&z, flush);
      compressed_bytes += room - z.avail_out;
      if (rc == Z_STREAM_END) break;
      if (rc != Z_OK && rc != Z_BUF_ERROR) {
        ok = false;
        break;
      }
      // A sync flush is complete when it leaves output room to spare.
      if (final_part && !last && z.avail_in == 0 && z.avail_out > 0) break;
      if (compressed_bytes + kTrailer == compressed.size())
        compressed.resize(compressed.size() * 2);
    }
  }

  // The trailer: the Adler-32 of the whole stream, big-endian.
  void append_adler(std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8)
      compressed[compressed_bytes++] = static_cast<std::uint8_t>(v >> shift);
  }
};

// The workers: a queue of segments to compress, oldest first, and one task
// spawned a segment that compresses whichever is oldest when it runs. The
// tasks run in the caller's arena when it is no wider than the workers asked
// for (inside a pixel pipeline's arena they share its threads rather than
// wait for threads of their own), else in an arena of that many workers.
//
// Why a queue rather than a task for each segment: a writer waiting for its
// oldest segment takes the oldest one not yet started, never a newer one, so
// it returns to making segments as soon as it can and the other workers are
// never left without one (a task group's wait may run any task, and a
// writer that ran the newest kept the others idle for a segment's time).
struct PngIdatEncoder::Tasks {
  explicit Tasks(int workers) {
    if (tbb::this_task_arena::max_concurrency() > workers) arena.emplace(workers);
  }
  template <class F>
  void execute(F&& f) {
    if (arena)
      arena->execute(std::forward<F>(f));
    else
      f();
  }
  Segment* oldest() {
    const std::lock_guard lock(mutex);
    if (queue.empty()) return nullptr;
    Segment* s = queue.front();
    queue.pop_front();
    return s;
  }
  std::optional<tbb::task_arena> arena;
  tbb::task_group group;  // every task, waited for when the encoder goes
  std::mutex mutex;
  std::deque<Segment*> queue;  // not yet started, in stream order
};

PngIdatEncoder::PngIdatEncoder(std::size_t row_bytes, std::size_t pixel_bytes, std::size_t height,
                               bool adaptive_filters, bool swap16, unsigned threads)
    : row_bytes_(row_bytes),
      pixel_bytes_(std::max<std::size_t>(pixel_bytes, 1)),
      height_(height),
      adaptive_(adaptive_filters),
      swap16_(swap16),
      workers_(resolve_threads(threads)),
      rows_per_segment_(std::max<std::size_t>(1, kSegmentBytes / (row_bytes + 1))),
      dictionary_rows_((kWindow + row_bytes) / (row_bytes + 1)) {
  // An arena no wider than the machine (oneTBB warns about wider ones); the
  // bytes do not depend on its width.
  const int width = std::min(static_cast<int>(workers_), tbb::this_task_arena::max_concurrency());
  if (width > 1) tasks_ = std::make_unique<Tasks>(width);
}

PngIdatEncoder::~PngIdatEncoder() {
  if (!tasks_) return;
  {
    const std::lock_guard lock(tasks_->mutex);
    tasks_->queue.clear();  // tasks yet to run find nothing to do
  }
  tasks_->execute([&] { tasks_->group.wait(); });
}

// The segments the last output() handed out have been written: their
// buffers serve later segments.
void PngIdatEncoder::reuse_handed_out() {
  for (std::unique_ptr<Segment>& s : handed_out_) spare_.push_back(std::move(s));
  handed_out_.clear();
}

std::unique_ptr<PngIdatEncoder::Segment> PngIdatEncoder::new_segment() {
  reuse_handed_out();
  if (spare_.empty()) {
    auto s = std::make_unique<Segment>();
    s->rows_buffer.reserve((1 + dictionary_rows_ + rows_per_segment_) * (row_bytes_ + 1));
    return s;
  }
  std::unique_ptr<Segment> s = std::move(spare_.back());
  spare_.pop_back();
  s->rows_buffer.clear();
  s->dictionary = s->rows = 0;
  s->first = s->last = s->ok = false;
  s->filtered_bytes = 0;
  s->adler = 1;
  s->done.store(false, std::memory_order_relaxed);
  return s;
}

void PngIdatEncoder::add_row(const std::byte* row) {
  if (!open_) {
    open_ = new_segment();
    open_->first = true;
    open_->rows_buffer.assign(row_bytes_ + 1, 0);  // the row before the first
  }
  std::vector<std::uint8_t>& buffer = open_->rows_buffer;
  Segment& s = *open_;
  buffer.push_back(None);
  const std::size_t at = buffer.size();
  const auto* x = reinterpret_cast<const std::uint8_t*>(row);
  buffer.insert(buffer.end(), x, x + row_bytes_);
  if (swap16_)
    for (std::size_t i = at; i + 1 < at + row_bytes_; i += 2) std::swap(buffer[i], buffer[i + 1]);
  ++s.rows, ++rows_in_;
  if (s.rows == rows_per_segment_ || rows_in_ == height_) close_segment();
}

void PngIdatEncoder::close_segment() {
  std::unique_ptr<Segment> closed = std::move(open_);
  closed->last = rows_in_ == height_;
  if (!closed->last) {
    // The next segment starts with this one's last rows: its dictionary's
    // rows and the row before them.
    open_ = new_segment();
    open_->dictionary = std::min(dictionary_rows_, rows_in_);
    const std::size_t bytes = (open_->dictionary + 1) * (row_bytes_ + 1);
    const std::vector<std::uint8_t>& from = closed->rows_buffer;
    open_->rows_buffer.assign(from.end() - static_cast<std::ptrdiff_t>(bytes), from.end());
  }
  Segment* s = closed.get();
  flight_.push_back(std::move(closed));
  if (!tasks_) {
    compress(*s);
  } else {
    {
      const std::lock_guard lock(tasks_->mutex);
      tasks_->queue.push_back(s);
    }
    Tasks* tasks = tasks_.get();
    tasks_->execute([&] {
      tasks->group.run([this, tasks] {
        if (Segment* oldest = tasks->oldest()) compress(*oldest);
      });
    });
  }
  collect(flight_.size() >= 2 * std::size_t{workers_});
}

void PngIdatEncoder::compress(Segment& s) {
  std::unique_ptr<Deflater> deflater;
  {
    const std::lock_guard lock(deflaters_mutex_);
    if (!deflaters_.empty()) {
      deflater = std::move(deflaters_.back());
      deflaters_.pop_back();
    }
  }
  if (!deflater) deflater = std::make_unique<Deflater>();
  s.run(row_bytes_, pixel_bytes_, adaptive_, *deflater);
  {
    const std::lock_guard lock(deflaters_mutex_);
    deflaters_.push_back(std::move(deflater));
  }
  s.done.store(true, std::memory_order_release);
  s.done.notify_all();
}

// Moves the finished segments at the front to ready_; with `wait`, waits for
// the oldest first (after the last row, for all of them).
void PngIdatEncoder::collect(bool wait) {
  const bool all = rows_in_ == height_;
  while (!flight_.empty()) {
    Segment& s = *flight_.front();
    while ((wait || all) && !s.done.load(std::memory_order_acquire)) {
      // Compress the oldest segment not yet started, or, when every one has
      // been, wait for this one.
      if (Segment* oldest = tasks_ ? tasks_->oldest() : nullptr)
        compress(*oldest);
      else
        s.done.wait(false, std::memory_order_acquire);
    }
    if (!s.done.load(std::memory_order_acquire)) break;
    if (!s.ok) failed_ = true;
    adler_ = static_cast<std::uint32_t>(
        adler32_combine(adler_, s.adler, static_cast<z_off_t>(s.filtered_bytes)));
    if (s.last) s.append_adler(adler_);
    ready_.push_back(std::move(flight_.front()));
    flight_.pop_front();
    wait = false;  // one segment waited for frees a worker
  }
}

std::vector<std::span<const std::uint8_t>> PngIdatEncoder::output() {
  reuse_handed_out();
  collect(rows_in_ == height_);
  std::vector<std::span<const std::uint8_t>> bytes;
  for (std::unique_ptr<Segment>& s : ready_) {
    bytes.emplace_back(s->compressed.data(), s->compressed_bytes);
    handed_out_.push_back(std::move(s));
  }
  ready_.clear();
  return bytes;
}

}  // namespace colourconv::fb::io_detail
