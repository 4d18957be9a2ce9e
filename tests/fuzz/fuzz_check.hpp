// What every target asserts besides "no crash, no sanitizer report": an
// error is one line (the rule every message keeps), and a property that
// fails aborts, so that libFuzzer keeps the input.
#pragma once

#include <cstdio>
#include <cstdlib>

#include "colourconv/result.hpp"

namespace colourconv::fuzz {

[[noreturn]] inline void property_failed(const char* what) {
  std::fprintf(stderr, "property failed: %s\n", what);
  std::abort();
}

inline void check(bool holds, const char* what) {
  if (!holds) property_failed(what);
}

inline void check_one_line(const Error& e) {
  check(!e.message.empty(), "an error has a message");
  if (e.message.find('\n') != std::string::npos) {
    std::fprintf(stderr, "the error: %s\n", e.message.c_str());
    property_failed("an error is one line");
  }
}

}  // namespace colourconv::fuzz
