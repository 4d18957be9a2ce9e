// Reading a fuzzer's bytes as the choices and values a target needs: each
// call takes from the front, and an input that runs out gives zeros, so
// every input is a valid case.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>

namespace colourconv::fuzz {

class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t byte() { return size_ > 0 ? (--size_, *data_++) : 0; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(byte() | byte() << 8); }
  // One of n choices (n > 0).
  std::size_t pick(std::size_t n) { return u16() % n; }
  // Any double, NaN, ±Inf and subnormals included: its 8 bytes as they come.
  double any_double() {
    std::uint8_t b[8] = {};
    for (std::uint8_t& x : b) x = byte();
    double d;
    std::memcpy(&d, b, sizeof d);
    return d;
  }
  // What is left.
  std::span<const std::uint8_t> rest() const { return {data_, size_}; }
  std::string_view rest_text() const { return {reinterpret_cast<const char*>(data_), size_}; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
};

}  // namespace colourconv::fuzz
