// NameTable: one parser, one listing and one refusal for every enum the
// library names.
#include "colourconv/name_table.hpp"

#include <gtest/gtest.h>

#include "colourconv/adaptation/chromatic_adaptation.hpp"
#include "colourconv/colorimetry/illuminant.hpp"
#include "colourconv/colorimetry/observer.hpp"
#include "colourconv/colorimetry/white_point.hpp"
#include "colourconv/conversion/colour_space.hpp"
#include "colourconv/difference/delta_e.hpp"
#include "colourconv/gamut/gamut_mapping.hpp"
#include "colourconv/models/cmyk.hpp"
#include "colourconv/models/rgb_space.hpp"

namespace colourconv {
namespace {

enum class Fruit { Apple, Blood_Orange, Kiwi, Lime, Mango, Nectarine };

constexpr NameTable<Fruit, 4> kFew{"fruit",
                                   {{{"apple", Fruit::Apple},
                                     {"blood-orange", Fruit::Blood_Orange},
                                     {"kiwi", Fruit::Kiwi},
                                     {"malus", Fruit::Apple, true}}}};
constexpr NameTable<Fruit, 6> kMany{"fruit",
                                    {{{"apple", Fruit::Apple},
                                      {"blood-orange", Fruit::Blood_Orange},
                                      {"kiwi", Fruit::Kiwi},
                                      {"lime", Fruit::Lime},
                                      {"mango", Fruit::Mango},
                                      {"nectarine", Fruit::Nectarine}}}};

TEST(NameTable, CaseAndSeparatorsAsideANameIsOneName) {
  for (const char* spelling : {"blood-orange", "Blood_Orange", "BloodOrange", "BLOOD-ORANGE"})
    EXPECT_EQ(*kFew.parse(spelling), Fruit::Blood_Orange) << spelling;
  EXPECT_FALSE(kFew.parse("blood orange"));  // a space is not a separator
  EXPECT_FALSE(kFew.parse("apple "));
  EXPECT_FALSE(kFew.parse(""));
  EXPECT_FALSE(kFew.parse("-"));
  static_assert(same_name("Src_Over", "src-over") && !same_name("src", "src-over"));
}

TEST(NameTable, AliasesAreAcceptedNotListed) {
  EXPECT_EQ(*kFew.parse("Malus"), Fruit::Apple);
  EXPECT_EQ(kFew.name(Fruit::Apple), "apple");
  EXPECT_EQ(kFew.names(), (std::vector<std::string>{"apple", "blood-orange", "kiwi"}));
  EXPECT_EQ(kFew.name(Fruit::Lime), "");
  // A value known only by an alias is named by it (gamut mapping "none").
  EXPECT_EQ(name_of(GamutMapping::none), "none");
  EXPECT_EQ(*gamut_mapping_by_name("none"), GamutMapping::none);
  EXPECT_EQ(gamut_mapping_names(), (std::vector<std::string>{"clip", "white", "chroma"}));
}

TEST(NameTable, TheRefusalNamesTheInputAndWhatIsExpected) {
  EXPECT_EQ(kFew.parse("pear").error().message,
            "unknown fruit 'pear': expected apple, blood-orange or kiwi");
  EXPECT_EQ(kMany.parse("pear").error().message,
            "unknown fruit 'pear': expected one of apple, blood-orange, kiwi, lime, mango, "
            "nectarine");
  EXPECT_EQ(black_generation_by_name("heavy").error().message,
            "unknown CMYK black generation 'heavy': expected normalised, textbook or none");
  EXPECT_EQ(adaptation_method_by_name("cat16").error().message,
            "unknown chromatic adaptation 'cat16': expected bradford, cat02, von-kries or "
            "xyz-scaling");
}

// Spellings the parsers accepted one by one before the table, still accepted.
TEST(NameTable, EarlierSpellingsStillParse) {
  EXPECT_EQ(*adaptation_method_by_name("vonkries"), AdaptationMethod::von_kries);
  EXPECT_EQ(*adaptation_method_by_name("von_kries"), AdaptationMethod::von_kries);
  EXPECT_EQ(*adaptation_method_by_name("xyz"), AdaptationMethod::xyz_scaling);
  EXPECT_EQ(*adaptation_method_by_name("XYZ_Scaling"), AdaptationMethod::xyz_scaling);
  EXPECT_EQ(*black_generation_by_name("normalized"), BlackGeneration::normalised);
  EXPECT_EQ(*delta_e_method_by_name("DE2000"), DeltaEMethod::ciede2000);
  EXPECT_EQ(*delta_e_method_by_name("cie1976"), DeltaEMethod::cie1976);
}

// The parsers of names with parameters (RGB spaces, colour spaces,
// illuminants, whites, observers) match the name part by the same rule as
// NameTable: case and separators aside.
TEST(NameTable, ParameterisedParsersMatchNamesByTheSameRule) {
  EXPECT_EQ(rgb_space_by_name("Display_P3")->name, "display-p3");
  EXPECT_EQ(rgb_space_by_name("DISPLAYP3")->name, "display-p3");
  EXPECT_EQ(rgb_space_by_name("AdobeRGB")->name, "adobe-rgb");
  EXPECT_EQ(rgb_space_by_name("Rec2020_Linear")->name, "rec2020-linear");
  EXPECT_TRUE(rgb_space_by_name("Rec2020_Linear")->transfer.is_linear());
  EXPECT_EQ(colour_space_by_name("OkLab", sRGB_space())->kind, SpaceKind::OKLab);
  EXPECT_EQ(colour_space_by_name("LCh_uv", sRGB_space())->kind, SpaceKind::LCh_uv);
  EXPECT_EQ(illuminant_by_name("d-65")->name, illuminant_by_name("D65")->name);
  const xy d50 = *white_point_by_name("D_50", 2), want = *white_point_by_name("d50", 2);
  EXPECT_EQ(d50.x, want.x);
  EXPECT_EQ(d50.y, want.y);
  EXPECT_EQ(*builtin_observer_degrees("CIE1931_2"), 2);
  EXPECT_EQ(*builtin_observer_degrees("cie-1964"), 10);
  EXPECT_FALSE(rgb_space_by_name("display p3"));  // spaces are not separators
}

// No two names one parser lists are the same name by that rule.
TEST(NameTable, NoTwoListedNamesAreOneName) {
  for (const std::vector<std::string>& names :
       {rgb_space_names(), colour_space_names(), illuminant_names()})
    for (std::size_t i = 0; i < names.size(); ++i)
      for (std::size_t j = i + 1; j < names.size(); ++j)
        EXPECT_FALSE(same_name(names[i], names[j])) << names[i] << " and " << names[j];
}

}  // namespace
}  // namespace colourconv
