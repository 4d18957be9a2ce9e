#include "colourconv/fb/domain.hpp"

#include <string>

#include "detail/dither_names.hpp"

namespace colourconv::fb {

Result<Domain> domain_by_name(std::string_view name) {
  if (detail::equal_ignoring_case(name, "linear")) return Domain::Linear;
  if (detail::equal_ignoring_case(name, "encoded")) return Domain::Encoded;
  return Error{"unknown domain '" + std::string(name) + "': expected linear or encoded"};
}

std::string_view domain_name(Domain domain) noexcept {
  return domain == Domain::Linear ? "linear" : "encoded";
}

}  // namespace colourconv::fb
