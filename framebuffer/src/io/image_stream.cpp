#include "colourconv/fb/io/image_stream.hpp"

#include <tbb/parallel_pipeline.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <optional>
#include <utility>

#include "detail/format_table.hpp"
#include "detail/strips.hpp"
#include "io/atomic_file.hpp"

namespace colourconv::fb {

namespace {

// One strip on its way through: rows read, converted, written.
struct Strip {
  std::size_t first_row = 0;
  Image in, out;
};

Result<std::unique_ptr<Strip>> make_strip(const ImageDescription& in, const ImageDescription& out,
                                          std::size_t width, std::size_t rows) {
  auto strip = std::make_unique<Strip>();
  Result<Image> a = Image::make(width, rows, in.format), b = Image::make(width, rows, out.format);
  if (!a) return a.error();
  if (!b) return b.error();
  a->set_space(in.space), b->set_space(out.space);
  if (in.palette) a->set_palette(*in.palette);
  if (out.palette) b->set_palette(*out.palette);
  strip->in = std::move(*a), strip->out = std::move(*b);
  return strip;
}

// A strip's first `rows` rows (the last strip may be short).
template <typename View>
View first_rows(View v, std::size_t rows) {
  return rows == v.height() ? v : *v.crop(0, 0, v.width(), rows);
}

}  // namespace

Result<WriteReport> convert_stream(ImageReader& in, const Pipeline& plan, ImageWriter& out,
                                   const RunOptions& run) {
  const std::size_t w = in.width(), h = in.height();
  if (out.width() != w || out.height() != h)
    return Error{"convert_stream needs a writer of the reader's size: " + std::to_string(w) + "x" +
                 std::to_string(h) + " against " + std::to_string(out.width()) + "x" +
                 std::to_string(out.height())};
  const ImageDescription &from = plan.source(), &to = plan.destination();
  if (!detail::same_layout(in.description().format, from.format) ||
      !detail::same_layout(out.stored().format, to.format))
    return Error{"convert_stream needs the plan of the reader's format to the writer's"};
  // The images of the run carry the reader's and writer's own spaces and
  // palettes, so the plan checks them against its descriptions.
  ImageDescription in_end = from, out_end = to;
  in_end.space = in.description().space, in_end.palette = in.description().palette;
  out_end.space = out.stored().space, out_end.palette = out.stored().palette;

  // Strips of about 256 Ki pixels (at least 16 rows, for the row calls' cost).
  const std::size_t rows_per_strip =
      std::min(h, std::max<std::size_t>(16, (std::size_t{1} << 18) / w));
  const std::size_t strips = (h + rows_per_strip - 1) / rows_per_strip;
  const unsigned workers = resolve_threads(run.threads);
  // The failure of the earliest strip, whatever order the workers met them in.
  std::optional<std::pair<std::size_t, Error>> failure;
  std::mutex failure_mutex;
  std::atomic<bool> failed = false;
  const auto fail = [&](std::size_t strip, Error e) {
    const std::lock_guard lock(failure_mutex);
    if (!failure || strip < failure->first) failure.emplace(strip, std::move(e));
    failed = true;
  };
  std::size_t done = 0;
  const auto report_progress = [&](std::size_t rows) {
    done += rows;
    if (run.progress && done < h) run.progress(static_cast<double>(done) / static_cast<double>(h));
  };

  if (workers <= 1 || strips <= 1) {
    Result<std::unique_ptr<Strip>> strip = make_strip(in_end, out_end, w, rows_per_strip);
    if (!strip) return strip.error();
    for (std::size_t k = 0; k < strips; ++k) {
      const std::size_t rows = std::min(rows_per_strip, h - k * rows_per_strip);
      const ImageView a = first_rows((*strip)->in.view(), rows);
      const ImageView b = first_rows((*strip)->out.view(), rows);
      if (Result<bool> ok = in.read_rows(a); !ok) return ok.error();
      if (Result<RunReport> ok = plan.run(a, b, {1, nullptr, k * rows_per_strip}); !ok)
        return ok.error();
      if (Result<bool> ok = out.write_rows(b); !ok) return ok.error();
      report_progress(rows);
    }
  } else {
    // Read (in order) → convert (any order, on the workers) → write (in order),
    // with a few strips in flight.
    std::vector<std::unique_ptr<Strip>> free_strips;
    std::mutex free_mutex;
    std::size_t next = 0;
    detail::in_arena(workers, [&] {
      tbb::parallel_pipeline(
          2 * workers,
          tbb::make_filter<void, Strip*>(
              tbb::filter_mode::serial_in_order,
              [&](tbb::flow_control& fc) -> Strip* {
                if (next == strips || failed) {
                  fc.stop();
                  return nullptr;
                }
                std::unique_ptr<Strip> strip;
                {
                  const std::lock_guard lock(free_mutex);
                  if (!free_strips.empty()) {
                    strip = std::move(free_strips.back());
                    free_strips.pop_back();
                  }
                }
                if (!strip) {
                  Result<std::unique_ptr<Strip>> made =
                      make_strip(in_end, out_end, w, rows_per_strip);
                  if (!made) {
                    fail(next, made.error());
                    fc.stop();
                    return nullptr;
                  }
                  strip = std::move(*made);
                }
                strip->first_row = next * rows_per_strip;
                const std::size_t rows = std::min(rows_per_strip, h - strip->first_row);
                ++next;
                if (Result<bool> ok = in.read_rows(first_rows(strip->in.view(), rows)); !ok) {
                  fail(next - 1, ok.error());
                  fc.stop();
                  return nullptr;
                }
                return strip.release();
              }) &
              tbb::make_filter<Strip*, Strip*>(
                  tbb::filter_mode::parallel,
                  [&](Strip* strip) -> Strip* {
                    const std::size_t rows = std::min(rows_per_strip, h - strip->first_row);
                    Result<RunReport> ok = plan.run(
                        first_rows(std::as_const(strip->in).view(), rows),
                        first_rows(strip->out.view(), rows), {1, nullptr, strip->first_row});
                    if (!ok) fail(strip->first_row / rows_per_strip, ok.error());
                    return strip;
                  }) &
              tbb::make_filter<Strip*, void>(tbb::filter_mode::serial_in_order, [&](Strip* raw) {
                std::unique_ptr<Strip> strip(raw);
                const std::size_t rows = std::min(rows_per_strip, h - strip->first_row);
                if (!failed) {
                  Result<bool> ok =
                      out.write_rows(first_rows(std::as_const(strip->out).view(), rows));
                  if (!ok)
                    fail(strip->first_row / rows_per_strip, ok.error());
                  else
                    report_progress(rows);
                }
                const std::lock_guard lock(free_mutex);
                free_strips.push_back(std::move(strip));
              }));
    });
  }
  if (failure) return failure->second;
  Result<WriteReport> report = out.finish();
  if (!report) return report.error();
  if (run.progress) run.progress(1.0);
  report->converted =
      !detail::same_layout(from.format, to.format) || !same_encoding(in_end.space, out_end.space);
  return report;
}

}  // namespace colourconv::fb
