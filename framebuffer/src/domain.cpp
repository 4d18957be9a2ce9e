#include "colourconv/fb/domain.hpp"

#include <string>

#include "colourconv/name_table.hpp"

namespace colourconv::fb {

namespace {
constexpr NameTable<Domain, 2> kDomains{
    "domain", {{{"linear", Domain::Linear}, {"encoded", Domain::Encoded}}}};
}  // namespace

Result<Domain> domain_by_name(std::string_view name) {
  return kDomains.parse(name);
}

std::string_view domain_name(Domain domain) noexcept {
  return kDomains.name(domain);
}

}  // namespace colourconv::fb
