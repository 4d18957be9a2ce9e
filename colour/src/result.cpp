#include "colourconv/result.hpp"

#include <cerrno>
#include <system_error>

namespace colourconv {

Error system_error(std::string message, int error) {
  const bool names_nothing = error == ENOENT || error == ENOTDIR || error == EISDIR ||
                             error == ENAMETOOLONG || error == ELOOP;
  return Error{std::move(message) + ": " + std::generic_category().message(error),
               names_nothing ? ErrorKind::BadInput : ErrorKind::System};
}

}  // namespace colourconv
