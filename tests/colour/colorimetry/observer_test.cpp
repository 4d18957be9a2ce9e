// Tests for colour/src/observer.cpp: the built-in CIE standard observers and
// observers from users' tables. Reference figures are from data/README.md.
#include "colourconv/colorimetry/observer.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "tolerances.hpp"

namespace colourconv {
namespace {

double sum(const Spectrum& s) {
  return std::accumulate(s.values().begin(), s.values().end(), 0.0);
}

void expect_1nm_360_to_830(const Spectrum& s) {
  EXPECT_EQ(s.start_nm(), 360) << s.name();
  EXPECT_EQ(s.step_nm(), 1) << s.name();
  EXPECT_EQ(s.size(), 471u) << s.name();
}

TEST(Observer, BuiltInTablesAre360To830At1nm) {
  for (const Observer* o : {&cie1931_2deg(), &cie1964_10deg()}) {
    expect_1nm_360_to_830(o->x_bar);
    expect_1nm_360_to_830(o->y_bar);
    expect_1nm_360_to_830(o->z_bar);
  }
  EXPECT_EQ(cie1931_2deg().field_degrees, 2);
  EXPECT_EQ(cie1964_10deg().field_degrees, 10);
}

// data/README.md self-check (a): Σ ȳ(λ)·1 nm over 360–830 nm = 106.8569171.
TEST(Observer, Cie1931YBarSumIsTheReadmeValue) {
  EXPECT_NEAR(sum(cie1931_2deg().y_bar), 106.8569171, test::kQuoted7Decimals);
}

// data/README.md, cie1931_2deg_xyz.csv: the CIE metadata validation sums
// 106.865469489595, 106.8569171011719 and 106.892251278636.
TEST(Observer, Cie1931ColumnSumsMatchTheCieMetadata) {
  EXPECT_NEAR(sum(cie1931_2deg().x_bar), 106.865469489595, test::kCIEMetadataSum);
  EXPECT_NEAR(sum(cie1931_2deg().y_bar), 106.8569171011719, test::kCIEMetadataSum);
  EXPECT_NEAR(sum(cie1931_2deg().z_bar), 106.892251278636, test::kCIEMetadataSum);
}

// data/README.md, cie1964_10deg_xyz.csv: the CIE metadata validation sums
// 116.648519508908, 116.661877102312 and 116.673980514647.
TEST(Observer, Cie1964ColumnSumsMatchTheCieMetadata) {
  EXPECT_NEAR(sum(cie1964_10deg().x_bar), 116.648519508908, test::kCIEMetadataSum);
  EXPECT_NEAR(sum(cie1964_10deg().y_bar), 116.661877102312, test::kCIEMetadataSum);
  EXPECT_NEAR(sum(cie1964_10deg().z_bar), 116.673980514647, test::kCIEMetadataSum);
}

// data/README.md: the CIE metadata sample row 479 nm = 0.1042979, 0.1334528,
// 0.8566193 (1931). The decimal text converts to the same double, so the
// comparison is exact.
TEST(Observer, Cie1931SampleRowMatchesTheCieMetadata) {
  const Observer& o = cie1931_2deg();
  EXPECT_EQ(o.x_bar.at(479), 0.1042979);
  EXPECT_EQ(o.y_bar.at(479), 0.1334528);
  EXPECT_EQ(o.z_bar.at(479), 0.8566193);
}

// data/README.md: the CIE metadata sample rows 479 nm = 0.089388, 0.245997,
// 0.81828 and 579 nm = 1.00191, 0.877986 (1964).
TEST(Observer, Cie1964SampleRowsMatchTheCieMetadata) {
  const Observer& o = cie1964_10deg();
  EXPECT_EQ(o.x_bar.at(479), 0.089388);
  EXPECT_EQ(o.y_bar.at(479), 0.245997);
  EXPECT_EQ(o.z_bar.at(479), 0.81828);
  EXPECT_EQ(o.x_bar.at(579), 1.00191);
  EXPECT_EQ(o.y_bar.at(579), 0.877986);
}

// data/README.md: the CIE's NaN for z̄10 at 560–830 nm is written as 0 (the
// metadata's "zero" extrapolation).
TEST(Observer, Cie1964ZBarIsZeroFrom560nm) {
  const Observer& o = cie1964_10deg();
  for (int wl = 560; wl <= 830; ++wl) EXPECT_EQ(o.z_bar.at(wl), 0) << wl;
  EXPECT_GT(o.z_bar.at(559), 0);
}

// Evaluated at whole nanometres, the observer is its table: no interpolation
// touches the tabulated values.
TEST(Observer, EvaluationAtTabulatedWavelengthsIsTheTable) {
  const Observer& o = cie1931_2deg();
  const std::vector<double> sampled = o.y_bar.sample(cie15_summation_grid());
  EXPECT_EQ(sampled, o.y_bar.values());
}

TEST(ObserverByName, AcceptsTheDocumentedNames) {
  for (const char* name : {"1931", "2", "cie1931", "cie1931-2", "CIE1931", "CIE1931-2"}) {
    const Result<const Observer*> o = observer_by_name(name);
    ASSERT_TRUE(o.ok()) << name;
    EXPECT_EQ(*o, &cie1931_2deg()) << name;
  }
  for (const char* name : {"1964", "10", "cie1964", "cie1964-10", "CIE1964", "Cie1964-10"}) {
    const Result<const Observer*> o = observer_by_name(name);
    ASSERT_TRUE(o.ok()) << name;
    EXPECT_EQ(*o, &cie1964_10deg()) << name;
  }
}

TEST(ObserverByName, UnknownNameIsAnErrorNamingIt) {
  for (const char* name : {"", "1930", "3", "cie2006"}) {
    const Result<const Observer*> o = observer_by_name(name);
    ASSERT_FALSE(o.ok()) << "'" << name << "'";
    EXPECT_NE(o.error().message.find(std::string("'") + name + "'"), std::string::npos)
        << o.error().message;
    EXPECT_NE(o.error().message.find("expected"), std::string::npos) << o.error().message;
  }
}

TEST(BuiltinObserverDegrees, NamesTheFieldSizeOfEveryDocumentedName) {
  for (const char* name : {"1931", "2", "cie1931", "CIE1931-2"}) {
    const Result<int> d = builtin_observer_degrees(name);
    ASSERT_TRUE(d.ok()) << name;
    EXPECT_EQ(*d, 2) << name;
  }
  for (const char* name : {"1964", "10", "cie1964", "Cie1964-10"}) {
    const Result<int> d = builtin_observer_degrees(name);
    ASSERT_TRUE(d.ok()) << name;
    EXPECT_EQ(*d, 10) << name;
  }
}

TEST(BuiltinObserverDegrees, UnknownNameIsObserverByNamesError) {
  for (const char* name : {"", "1930", "3", "cie2006"}) {
    const Result<int> d = builtin_observer_degrees(name);
    ASSERT_FALSE(d.ok()) << "'" << name << "'";
    EXPECT_EQ(d.error().message, observer_by_name(name).error().message);
  }
}

TEST(ObserverFromTable, BuildsAnObserverFromThreeColumns) {
  SpectralTable t;
  t.source = "user.csv";
  t.names = {"x", "y", "z"};
  t.wavelengths_nm = {400, 410, 420, 430, 440, 450};
  t.columns = {{1, 2, 3, 4, 5, 6}, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, {6, 5, 4, 3, 2, 1}};
  const Result<Observer> o = observer_from_table(t);
  ASSERT_TRUE(o.ok()) << o.error().message;
  EXPECT_EQ(o->field_degrees, 0);
  EXPECT_EQ(o->x_bar.values(), t.columns[0]);
  EXPECT_EQ(o->y_bar.values(), t.columns[1]);
  EXPECT_EQ(o->z_bar.values(), t.columns[2]);
  EXPECT_EQ(o->y_bar.start_nm(), 400);
  EXPECT_EQ(o->y_bar.step_nm(), 10);
}

TEST(ObserverFromTable, RequiresExactlyThreeColumns) {
  SpectralTable t;
  t.source = "two.csv";
  t.names = {"x", "y"};
  t.wavelengths_nm = {400, 410};
  t.columns = {{1, 2}, {3, 4}};
  const Result<Observer> o = observer_from_table(t);
  ASSERT_FALSE(o.ok());
  EXPECT_NE(o.error().message.find("two.csv"), std::string::npos) << o.error().message;
}

}  // namespace
}  // namespace colourconv
