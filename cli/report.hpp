// Report: the quantities a command prints for one input, in order, written
// either as plain `KEY v1 v2 …` lines or as one JSON object on one line.
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace colourconv::cli {

struct OutputOptions {
  int precision = 6;  // decimals
  bool json = false;
};

class Report {
 public:
  // A tuple of numbers (JSON array; a single number is still an array of one
  // unless `scalar` is set).
  Report& numbers(std::string key, std::vector<double> values);
  Report& number(std::string key, double value);
  // Whole numbers (sizes, counts): printed without decimals, JSON integers.
  Report& counts(std::string key, std::vector<std::uint64_t> values);
  Report& count(std::string key, std::uint64_t value);
  // A value that is undefined for this input: plain output prints the key
  // alone, JSON prints null.
  Report& undefined(std::string key);
  Report& text(std::string key, std::string value);
  Report& flag(std::string key, bool value);
  // Pairs of numbers, e.g. wavelength spans: plain prints them flat, JSON as
  // an array of pairs.
  Report& pairs(std::string key, std::vector<std::pair<double, double>> values);

  void write(std::FILE* out, const OutputOptions& options) const;

 private:
  struct Numbers {
    std::vector<double> values;
    bool scalar;
    bool integral = false;
  };
  struct Pairs {
    std::vector<std::pair<double, double>> values;
  };
  using Value = std::variant<std::monostate, Numbers, std::string, bool, Pairs>;
  std::vector<std::pair<std::string, Value>> entries_;
};

// `value` with `precision` decimals; never prints "-0".
std::string format_number(double value, int precision);

}  // namespace colourconv::cli
