// The line a message prints on stderr: one line whatever it quotes, so that
// a file's bytes (NUL, ESC, a line break) or a 50 MB value cannot break the
// terminal or the one-line rule of the tool's errors.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace colourconv::cli {

// Control bytes (below 0x20, and 0x7F) as \xNN; the whole cut to
// kMessageBytes, ending in "…", where longer. UTF-8 above 0x7F is kept.
inline constexpr std::size_t kMessageBytes = 1000;
std::string printable(std::string_view message);

}  // namespace colourconv::cli
