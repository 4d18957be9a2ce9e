#include "message.hpp"

#include "colourconv/printable.hpp"

namespace colourconv::cli {

std::string printable(std::string_view message) {
  return colourconv::printable(message, kMessageBytes);
}

}  // namespace colourconv::cli
