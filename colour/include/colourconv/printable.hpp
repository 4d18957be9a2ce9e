// Text quoted from an input into a message: a file's bytes (NUL, ESC, a line
// break) must not break the one line every Error's message is, nor a
// terminal it is printed on.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace colourconv {

// Control bytes (below 0x20, and 0x7F) as \xNN; the whole cut to `limit`
// bytes, ending in "…", where longer (never inside a UTF-8 sequence). UTF-8
// above 0x7F is kept.
std::string printable(std::string_view text, std::size_t limit);

}  // namespace colourconv
