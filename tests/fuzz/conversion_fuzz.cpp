// Colour values between any two spaces (conversion/colour_space.hpp), as
// `convert FROM TO V…` runs them: the first bytes pick the spaces and the
// white (D65, D50, or any x, y), the rest are the values as doubles — NaN,
// ±Inf, subnormals and 1e308 included. A plan is made or refused in one
// line; applying it never traps (UBSan's float-cast-overflow included).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "colourconv/conversion/colour_space.hpp"
#include "fuzz_check.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace colourconv;
  static const std::vector<std::string> names = colour_space_names();
  fuzz::Input in(data, size);
  Result<ColourSpace> from = colour_space_by_name(names[in.pick(names.size())]);
  Result<ColourSpace> to = colour_space_by_name(names[in.pick(names.size())]);
  fuzz::check(from.ok() && to.ok(), "every listed name is a space");
  ConversionOptions options;
  switch (in.byte() % 3) {
    case 0:
      break;
    case 1:
      options.white = {0.3457, 0.3585};  // D50
      break;
    default:
      options.white = {in.any_double(), in.any_double()};
      break;
  }
  Result<Conversion> plan = Conversion::make(*from, *to, options);
  if (!plan) {
    fuzz::check_one_line(plan.error());
    return 0;
  }
  std::vector<double> values(from->channels());
  for (double& v : values) v = in.any_double();
  const ConvertedColour out = plan->apply(values);
  (void)out;
  (void)plan->to_hub(values);
  return 0;
}
