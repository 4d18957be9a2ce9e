// ICC profile bytes through the Little CMS adapter (io/icc_profile.hpp), as
// an embedded profile of any image file reaches it: a space or one line.
#include <cstddef>
#include <cstdint>
#include <span>

#include "colourconv/fb/io/icc_profile.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace colourconv;
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  Result<fb::IccReading> reading = fb::space_from_icc(bytes);
  if (!reading) fuzz::check_one_line(reading.error());
  return 0;
}
