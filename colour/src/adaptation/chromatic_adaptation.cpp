#include "colourconv/adaptation/chromatic_adaptation.hpp"

#include <fmt/format.h>

#include "colourconv/name_table.hpp"

namespace colourconv {
namespace {

constexpr Matrix3 kBradford{{{{0.8951, 0.2664, -0.1614},  //
                              {-0.7502, 1.7135, 0.0367},
                              {0.0389, -0.0685, 1.0296}}}};
constexpr Matrix3 kCAT02{{{{0.7328, 0.4296, -0.1624},  //
                           {-0.7036, 1.6975, 0.0061},
                           {0.0030, 0.0136, 0.9834}}}};
constexpr Matrix3 kVonKries{{{{0.40024, 0.70760, -0.08081},  //
                              {-0.22630, 1.16532, 0.04570},
                              {0.0, 0.0, 0.91822}}}};
constexpr Matrix3 kIdentity = Matrix3::identity();

constexpr NameTable<AdaptationMethod, 5> kNames{"chromatic adaptation",
                                                {{{"bradford", AdaptationMethod::bradford},
                                                  {"cat02", AdaptationMethod::cat02},
                                                  {"von-kries", AdaptationMethod::von_kries},
                                                  {"xyz-scaling", AdaptationMethod::xyz_scaling},
                                                  {"xyz", AdaptationMethod::xyz_scaling, true}}}};

}  // namespace

const Matrix3& cone_response_matrix(AdaptationMethod method) noexcept {
  switch (method) {
    case AdaptationMethod::bradford:
      return kBradford;
    case AdaptationMethod::cat02:
      return kCAT02;
    case AdaptationMethod::von_kries:
      return kVonKries;
    case AdaptationMethod::xyz_scaling:
      return kIdentity;
  }
  return kIdentity;
}

Matrix3 chromatic_adaptation_matrix(const XYZ& source_white, const XYZ& destination_white,
                                    AdaptationMethod method) {
  const Matrix3& C = cone_response_matrix(method);
  const Vector3 s = C * to_vector(source_white);
  const Vector3 d = C * to_vector(destination_white);
  return inverse(C) * Matrix3::diagonal({{d[0] / s[0], d[1] / s[1], d[2] / s[2]}}) * C;
}

Matrix3 adaptation_between(const xy& source_white, const xy& destination_white,
                           AdaptationMethod method) {
  if (source_white == destination_white) return Matrix3::identity();
  return chromatic_adaptation_matrix(xy_to_XYZ(source_white), xy_to_XYZ(destination_white), method);
}

Result<AdaptationMethod> adaptation_method_by_name(std::string_view name) {
  return kNames.parse(name);
}

std::string_view name_of(AdaptationMethod method) noexcept {
  return kNames.name(method);
}

std::vector<std::string> adaptation_method_names() {
  return kNames.names();
}

}  // namespace colourconv
