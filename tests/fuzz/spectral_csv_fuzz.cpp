// Spectral CSV text (colorimetry/spectral_csv.hpp), as the spectrum command
// reads a user's file: parsed to a table or refused in one line; each column
// of a table made a Spectrum and integrated, giving finite XYZ or an error.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "colourconv/colorimetry/observer.hpp"
#include "colourconv/colorimetry/spectral_csv.hpp"
#include "colourconv/colorimetry/spectrum.hpp"
#include "colourconv/colorimetry/tristimulus.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace colourconv;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (Result<TextTable> rows = parse_text_csv(text, "fuzz.csv"); !rows)
    fuzz::check_one_line(rows.error());
  Result<SpectralTable> table = parse_spectral_csv(text, "fuzz.csv");
  if (!table) {
    fuzz::check_one_line(table.error());
    return 0;
  }
  for (std::size_t c = 0; c < table->columns.size() && c < 4; ++c) {
    Result<Spectrum> s =
        Spectrum::from_samples(table->names[c], table->wavelengths_nm, table->columns[c]);
    if (!s) {
      fuzz::check_one_line(s.error());
      continue;
    }
    Result<Tristimulus> xyz = emission_to_XYZ(*s, cie1931_2deg());
    if (!xyz) {
      fuzz::check_one_line(xyz.error());
      continue;
    }
    fuzz::check(
        std::isfinite(xyz->value.X) && std::isfinite(xyz->value.Y) && std::isfinite(xyz->value.Z),
        "integrated XYZ is finite");
  }
  return 0;
}
