#include "detail/strips.hpp"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <optional>

#include "colourconv/fb/pipeline.hpp"

namespace colourconv::fb {

unsigned resolve_threads(unsigned threads) noexcept {
  if (threads != 0) return threads;
  const int cores = tbb::this_task_arena::max_concurrency();
  return cores > 0 ? static_cast<unsigned>(cores) : 1u;
}

namespace detail {

void in_arena(unsigned workers, const std::function<void()>& body) {
  // More workers than cores is allowed when asked for (oneTBB's default
  // limit is the core count, and it warns on stderr when an arena asks for more).
  std::optional<tbb::global_control> allow;
  if (static_cast<int>(workers) > tbb::this_task_arena::max_concurrency())
    allow.emplace(tbb::global_control::max_allowed_parallelism, workers);
  tbb::task_arena arena(static_cast<int>(workers));
  arena.execute(body);
}

void run_strips(std::size_t strips, unsigned threads,
                const std::function<void(std::size_t begin, std::size_t end)>& body) {
  const unsigned workers = resolve_threads(threads);
  if (workers <= 1 || strips <= 1) {
    body(0, strips);
    return;
  }
  in_arena(workers, [&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, strips, 1),
                      [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
  });
}

std::size_t strip_rows(std::size_t width) noexcept {
  return std::clamp<std::size_t>((std::size_t{1} << 16) / std::max<std::size_t>(width, 1), 1, 64);
}

}  // namespace detail
}  // namespace colourconv::fb
