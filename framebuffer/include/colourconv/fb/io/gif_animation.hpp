// An animated GIF of one indexed frame buffer under a sequence of palettes —
// how colour cycling is shown outside the machine that did it.
//
// Each frame is the same indices with its own local colour table (GIF89a
// allows one per image), so no frame is re-quantised: every pixel of frame k
// is exactly its palette entry. The animation loops forever (the NETSCAPE2.0
// application extension). GIF holds one fully transparent colour a frame and
// no partial alpha: an entry with alpha 0 becomes the frame's transparent
// index; any other alpha below 255 is an error.
#pragma once

#include <filesystem>
#include <span>

#include "colourconv/fb/image.hpp"
#include "colourconv/fb/palette.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

// `indices` is an INDEXED1/2/4/8 image; `palettes` one per frame, each at
// least as long as the largest index used; `delay_centiseconds` per frame.
// Written atomically (a temporary beside the target, renamed when complete).
Result<bool> write_gif_animation(const std::filesystem::path& path, ConstImageView indices,
                                 std::span<const Palette> palettes, int delay_centiseconds = 10);

}  // namespace colourconv::fb
