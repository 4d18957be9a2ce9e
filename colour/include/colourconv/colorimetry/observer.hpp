// Observer: the colour-matching functions x̄(λ), ȳ(λ), z̄(λ) of a CIE standard
// colorimetric observer.
//
// Source: CIE 018:2019 / ISO/CIE 11664-1:2019, 360–830 nm at 1 nm, as the
// CIE datasets DOI 10.25039/CIE.DS.xvudnb9b (1931 2°) and
// 10.25039/CIE.DS.sqksu2n5 (1964 10°) publish them (data/README.md).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "colourconv/colorimetry/spectral_csv.hpp"
#include "colourconv/colorimetry/spectrum.hpp"
#include "colourconv/result.hpp"

namespace colourconv {

struct Observer {
  std::string name;       // "CIE 1931 2°", ...
  int field_degrees = 2;  // 2 or 10; 0 for a user's table
  Spectrum x_bar, y_bar, z_bar;
};

const Observer& cie1931_2deg();
const Observer& cie1964_10deg();

// "1931", "2", "cie1931" and "cie1931-2" name the 2° observer; "1964",
// "10", "cie1964" and "cie1964-10" the 10° one (case-insensitive).
Result<const Observer*> observer_by_name(std::string_view name);

// The field size of the built-in observer `name` names (2 or 10), or
// observer_by_name's error, without loading its tables (which
// observer_by_name parses on first use): builtin_observer_degrees("cie1964")
// is 10.
Result<int> builtin_observer_degrees(std::string_view name);

// An observer from a user's table with three value columns x̄, ȳ, z̄.
Result<Observer> observer_from_table(const SpectralTable& table);

}  // namespace colourconv
