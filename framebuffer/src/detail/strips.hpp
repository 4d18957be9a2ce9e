// Strips of rows run on oneTBB's workers: the one place the frame-buffer
// library starts threads. The body is called with ranges [begin, end) of
// strip numbers that together cover 0…strips − 1 once each, from up to
// `threads` workers (resolve_threads: 0 is every core), or on the calling
// thread alone when threads is 1 or there is one strip.
#pragma once

#include <cstddef>
#include <functional>

namespace colourconv::fb::detail {

// Runs `body` in a oneTBB arena of `workers` threads (more than the cores
// when asked for), for work that makes its own parallel constructs.
void in_arena(unsigned workers, const std::function<void()>& body);

void run_strips(std::size_t strips, unsigned threads,
                const std::function<void(std::size_t begin, std::size_t end)>& body);

// Rows per strip for rows of `width` pixels: about 64 Ki pixels, at most
// 64 rows (the progress callback's promise), at least one.
std::size_t strip_rows(std::size_t width) noexcept;

}  // namespace colourconv::fb::detail
