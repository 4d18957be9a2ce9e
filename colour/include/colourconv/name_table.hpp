// NameTable: the names by which the library and the command line know the
// values of an enum — a method, an operator, a mode — in one place. It
// parses a name, gives a value's name, lists the names for `--help` and
// `list`, and words the refusal.
//
// A name matches whatever its case and its separators: "-" and "_" are
// ignored, so "src-over", "SrcOver" and "src_over" are one name, as are
// "floyd-steinberg" and ImageMagick's "FloydSteinberg". Spaces are not
// ignored: "2000 " is not a name.
//
// Entries are in the order of the listing. A value's name is its first
// entry that is not an alias. Aliases are accepted but left out of names()
// and of the refusal.
//
// The refusal is one line of a fixed form:
//   unknown <what> '<name>': expected a, b or c
// It becomes "expected one of a, b, c, …" past five names.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "colourconv/result.hpp"

namespace colourconv {

template <class E>
struct NameEntry {
  std::string_view name;
  E value;
  bool alias = false;
};

// Whether two names are the same name: case and separators aside.
constexpr bool same_name(std::string_view a, std::string_view b) noexcept {
  const auto skip = [](char c) { return c == '-' || c == '_'; };
  const auto lower = [](char c) {
    return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
  };
  std::size_t i = 0, j = 0;
  for (;;) {
    while (i < a.size() && skip(a[i])) ++i;
    while (j < b.size() && skip(b[j])) ++j;
    if (i == a.size() || j == b.size()) return i == a.size() && j == b.size();
    if (lower(a[i]) != lower(b[j])) return false;
    ++i, ++j;
  }
}

// "a", "a or b", "a, b or c": names as a sentence lists alternatives.
template <class S>
std::string alternatives(const std::vector<S>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

template <class E, std::size_t N>
class NameTable {
 public:
  constexpr NameTable(std::string_view what, std::array<NameEntry<E>, N> entries)
      : what_(what), entries_(entries) {}

  Result<E> parse(std::string_view name) const {
    for (const NameEntry<E>& e : entries_)
      if (same_name(name, e.name)) return e.value;
    return Error{"unknown " + std::string(what_) + " '" + std::string(name) + "': expected " +
                 expected()};
  }

  // The value's name (an alias only for a value that has no other); ""
  // for a value without one.
  constexpr std::string_view name(E value) const noexcept {
    for (const NameEntry<E>& e : entries_)
      if (!e.alias && e.value == value) return e.name;
    for (const NameEntry<E>& e : entries_)
      if (e.value == value) return e.name;
    return {};
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const NameEntry<E>& e : entries_)
      if (!e.alias) out.emplace_back(e.name);
    return out;
  }

  // "a, b or c", or "one of a, b, c, …" for more than five names.
  std::string expected() const {
    const std::vector<std::string> n = names();
    if (n.size() <= 5) return alternatives(n);
    std::string out = "one of ";
    for (std::size_t i = 0; i < n.size(); ++i) out += (i > 0 ? ", " : "") + n[i];
    return out;
  }

  const std::array<NameEntry<E>, N>& entries() const noexcept { return entries_; }

 private:
  std::string_view what_;
  std::array<NameEntry<E>, N> entries_;
};

}  // namespace colourconv
