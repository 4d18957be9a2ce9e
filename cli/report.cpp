#include "report.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace colourconv::cli {
namespace {

double rounded(double v, int precision) {
  if (!std::isfinite(v)) return v;
  const double scale = std::pow(10.0, precision);
  const double r = std::round(v * scale) / scale;
  return r == 0 ? 0.0 : r;  // no negative zero
}

nlohmann::ordered_json json_number(double v, int precision) {
  if (!std::isfinite(v)) return nullptr;  // JSON has no NaN or Inf
  return rounded(v, precision);
}

// JSON strings are UTF-8, and file names need not be: each byte that is not
// part of a well-formed UTF-8 sequence (RFC 3629: no overlong forms, no
// surrogates, nothing past U+10FFFF) is written as the four characters
// \xNN, so that a report never fails after the work it reports is done.
std::string as_utf8(const std::string& s) {
  std::string out;
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char b = byte(i);
    std::size_t n = b < 0x80                 ? 1
                    : b >= 0xC2 && b <= 0xDF ? 2
                    : b >= 0xE0 && b <= 0xEF ? 3
                    : b >= 0xF0 && b <= 0xF4 ? 4
                                             : 0;
    if (n > 1) {
      // The second byte's range excludes overlong forms, surrogates and
      // code points past U+10FFFF (RFC 3629, section 4).
      const unsigned char lo = b == 0xE0 ? 0xA0 : b == 0xF0 ? 0x90 : 0x80;
      const unsigned char hi = b == 0xED ? 0x9F : b == 0xF4 ? 0x8F : 0xBF;
      bool ok = i + n <= s.size() && byte(i + 1) >= lo && byte(i + 1) <= hi;
      for (std::size_t k = 2; ok && k < n; ++k) ok = (byte(i + k) & 0xC0) == 0x80;
      if (!ok) n = 0;
    }
    if (n == 0) {
      out += fmt::format("\\x{:02x}", b);
      ++i;
    } else {
      out.append(s, i, n);
      i += n;
    }
  }
  return out;
}

}  // namespace

std::string format_number(double value, int precision) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::string s = fmt::format("{:.{}f}", value, precision);
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

Report& Report::numbers(std::string key, std::vector<double> values) {
  entries_.emplace_back(std::move(key), Numbers{std::move(values), false});
  return *this;
}

Report& Report::number(std::string key, double value) {
  entries_.emplace_back(std::move(key), Numbers{{value}, true});
  return *this;
}

Report& Report::counts(std::string key, std::vector<std::uint64_t> values) {
  std::vector<double> v(values.begin(), values.end());
  entries_.emplace_back(std::move(key), Numbers{std::move(v), false, true});
  return *this;
}

Report& Report::count(std::string key, std::uint64_t value) {
  entries_.emplace_back(std::move(key), Numbers{{static_cast<double>(value)}, true, true});
  return *this;
}

Report& Report::undefined(std::string key) {
  entries_.emplace_back(std::move(key), std::monostate{});
  return *this;
}

Report& Report::text(std::string key, std::string value) {
  entries_.emplace_back(std::move(key), std::move(value));
  return *this;
}

Report& Report::flag(std::string key, bool value) {
  entries_.emplace_back(std::move(key), value);
  return *this;
}

Report& Report::pairs(std::string key, std::vector<std::pair<double, double>> values) {
  entries_.emplace_back(std::move(key), Pairs{std::move(values)});
  return *this;
}

void Report::write(std::FILE* out, const OutputOptions& options) const {
  const int p = options.precision;
  if (options.json) {
    nlohmann::ordered_json object = nlohmann::ordered_json::object();
    for (const auto& [key, value] : entries_) {
      nlohmann::ordered_json& slot = object[key];
      if (const auto* n = std::get_if<Numbers>(&value)) {
        const auto one = [&](double v) -> nlohmann::ordered_json {
          if (n->integral) return static_cast<std::uint64_t>(v);
          return json_number(v, p);
        };
        if (n->scalar) {
          slot = one(n->values.front());
        } else {
          slot = nlohmann::ordered_json::array();
          for (double v : n->values) slot.push_back(one(v));
        }
      } else if (const auto* s = std::get_if<std::string>(&value)) {
        slot = as_utf8(*s);
      } else if (const auto* b = std::get_if<bool>(&value)) {
        slot = *b;
      } else if (const auto* pr = std::get_if<Pairs>(&value)) {
        slot = nlohmann::ordered_json::array();
        for (const auto& [a, c] : pr->values)
          slot.push_back(nlohmann::ordered_json::array({json_number(a, p), json_number(c, p)}));
      } else {
        slot = nullptr;
      }
    }
    fmt::print(out, "{}\n", object.dump());
    return;
  }
  for (const auto& [key, value] : entries_) {
    std::string line = key;
    if (const auto* n = std::get_if<Numbers>(&value)) {
      for (double v : n->values)
        line += ' ' + (n->integral ? fmt::format("{}", static_cast<std::uint64_t>(v))
                                   : format_number(v, p));
    } else if (const auto* s = std::get_if<std::string>(&value)) {
      line += ' ' + *s;
    } else if (const auto* b = std::get_if<bool>(&value)) {
      line += *b ? " true" : " false";
    } else if (const auto* pr = std::get_if<Pairs>(&value)) {
      for (const auto& [a, c] : pr->values)
        line += ' ' + format_number(a, p) + ' ' + format_number(c, p);
    }
    fmt::print(out, "{}\n", line);
  }
}

}  // namespace colourconv::cli
