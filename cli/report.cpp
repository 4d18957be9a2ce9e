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
        slot = *s;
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
