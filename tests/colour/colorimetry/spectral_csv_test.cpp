// Tests for colour/src/spectral_csv.cpp: parsing spectral tables from CSV.
//
// The contract is spectral_csv.hpp: a header `wavelength_nm,<name>,...`, then
// one row of numbers per strictly increasing wavelength; blank lines and
// '#' comments are skipped; CRLF and spaces around cells are accepted; errors
// read "SOURCE:LINE:COLUMN: what was wrong; expected ...". LINE counts the
// physical lines of the text (comments and blank lines included) and COLUMN
// is the 1-based cell number.
#include "colourconv/colorimetry/spectral_csv.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "colourconv/colorimetry/observer.hpp"

namespace colourconv {
namespace {

// The error of parsing `text` as "src"; fails the test if it parsed.
std::string parse_error(std::string_view text) {
  const Result<SpectralTable> r = parse_spectral_csv(text, "src");
  EXPECT_FALSE(r.ok()) << "expected an error for:\n" << text;
  return r.ok() ? std::string() : r.error().message;
}

// An error message has the documented form: it starts with "src:LINE:COLUMN: "
// and says what was expected.
void expect_located(const std::string& message, int line, int column) {
  const std::string prefix = "src:" + std::to_string(line) + ":" + std::to_string(column) + ": ";
  EXPECT_EQ(message.rfind(prefix, 0), 0u)
      << "message: " << message << "\nexpected prefix: " << prefix;
  EXPECT_NE(message.find("expected"), std::string::npos)
      << "message does not say what was expected: " << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "message is not one line: " << message;
}

TEST(SpectralCsv, ParsesAWellFormedTable) {
  const Result<SpectralTable> t =
      parse_spectral_csv("wavelength_nm,R,G\n400,0.5,0.25\n410,0.75,1\n420,1.5,0\n", "good.csv");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->source, "good.csv");
  EXPECT_EQ(t->names, (std::vector<std::string>{"R", "G"}));
  EXPECT_EQ(t->wavelengths_nm, (std::vector<double>{400, 410, 420}));
  ASSERT_EQ(t->columns.size(), 2u);
  // Decimal text converts to the nearest double, so these compare exactly.
  EXPECT_EQ(t->columns[0], (std::vector<double>{0.5, 0.75, 1.5}));
  EXPECT_EQ(t->columns[1], (std::vector<double>{0.25, 1, 0}));
}

TEST(SpectralCsv, AcceptsCrlfCommentsBlankLinesAndSpaces) {
  const Result<SpectralTable> t = parse_spectral_csv(
      "# a comment before the header\r\n"
      "wavelength_nm , R \r\n"
      "\r\n"
      "400 , 0.5\r\n"
      "# a comment between rows\r\n"
      "  410,\t0.625  \r\n",
      "crlf.csv");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->names, (std::vector<std::string>{"R"}));
  EXPECT_EQ(t->wavelengths_nm, (std::vector<double>{400, 410}));
  EXPECT_EQ(t->columns[0], (std::vector<double>{0.5, 0.625}));
}

// Line ends of every kind, and the byte-order mark some Windows editors put
// first (before, the BOM made the header's first cell "\xEF\xBB\xBFwavelength_nm"
// and a comment after it a data row; lone CRs made the text one line).
TEST(SpectralCsv, AcceptsLoneCrLineEndsAndAByteOrderMark) {
  for (const std::string& text :
       {std::string("wavelength_nm,R\r400,0.5\r410,0.625\r"),
        std::string("\xEF\xBB\xBF# made on Windows\nwavelength_nm,R\n400,0.5\n410,0.625\n"),
        std::string("\xEF\xBB\xBFwavelength_nm,R\r\n400,0.5\r410,0.625")}) {
    const Result<SpectralTable> t = parse_spectral_csv(text, "mac.csv");
    ASSERT_TRUE(t.ok()) << t.error().message;
    EXPECT_EQ(t->names, (std::vector<std::string>{"R"}));
    EXPECT_EQ(t->wavelengths_nm, (std::vector<double>{400, 410}));
    EXPECT_EQ(t->columns[0], (std::vector<double>{0.5, 0.625}));
  }
  // Lines are counted at each CR.
  expect_located(parse_error("wavelength_nm,R\r400,0.5\r410,x\r"), 3, 2);
}

TEST(SpectralCsv, AcceptsUnevenlySpacedWavelengths) {
  const Result<SpectralTable> t = parse_spectral_csv("nm,S\n400,1\n401.5,2\n410,3\n", "src");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->wavelengths_nm, (std::vector<double>{400, 401.5, 410}));
}

TEST(SpectralCsv, NonNumericCellNamesLineAndColumn) {
  const std::string m = parse_error("wavelength_nm,R,G\n400,0.5,0.5\n410,0.5,abc\n");
  expect_located(m, 3, 3);
  EXPECT_NE(m.find("abc"), std::string::npos) << m;
}

TEST(SpectralCsv, EmptyCellIsAnError) {
  expect_located(parse_error("wavelength_nm,R\n400,\n"), 2, 2);
}

TEST(SpectralCsv, MissingHeaderIsAnError) {
  const std::string m = parse_error("400,0.5\n410,0.6\n");
  expect_located(m, 1, 1);
  EXPECT_NE(m.find("header"), std::string::npos) << m;
}

TEST(SpectralCsv, HeaderWithoutValueColumnIsAnError) {
  expect_located(parse_error("wavelength_nm\n400\n"), 1, 1);
}

TEST(SpectralCsv, EmptyColumnNameIsAnError) {
  expect_located(parse_error("wavelength_nm,,R\n400,1,2\n"), 1, 2);
}

TEST(SpectralCsv, DecreasingWavelengthIsAnError) {
  const std::string m = parse_error("wavelength_nm,R\n400,0.5\n410,0.5\n405,0.5\n");
  expect_located(m, 4, 1);
  EXPECT_NE(m.find("increasing"), std::string::npos) << m;
}

TEST(SpectralCsv, DuplicateWavelengthIsAnError) {
  const std::string m = parse_error("wavelength_nm,R\n400,0.5\n400,0.6\n");
  expect_located(m, 3, 1);
  EXPECT_NE(m.find("increasing"), std::string::npos) << m;
}

TEST(SpectralCsv, NonPositiveWavelengthIsAnError) {
  expect_located(parse_error("wavelength_nm,R\n-5,0.5\n"), 2, 1);
  expect_located(parse_error("wavelength_nm,R\n0,0.5\n"), 2, 1);
}

TEST(SpectralCsv, NaNIsAnError) {
  expect_located(parse_error("wavelength_nm,R\n400,0.5\n410,NaN\n"), 3, 2);
  expect_located(parse_error("wavelength_nm,R\nnan,0.5\n"), 2, 1);
}

TEST(SpectralCsv, InfinityIsAnError) {
  expect_located(parse_error("wavelength_nm,R\n400,inf\n"), 2, 2);
  expect_located(parse_error("wavelength_nm,R\n400,-Infinity\n"), 2, 2);
}

TEST(SpectralCsv, RaggedRowIsAnError) {
  const std::string m = parse_error("wavelength_nm,R,G\n400,0.5,0.5\n410,0.5\n");
  expect_located(m, 3, 1);
  EXPECT_NE(m.find('3'), std::string::npos) << "should say how many cells were expected: " << m;
  expect_located(parse_error("wavelength_nm,R\n400,0.5,0.7\n"), 2, 1);
}

TEST(SpectralCsv, LineNumbersCountCommentsAndBlankLines) {
  expect_located(parse_error("# comment\nwavelength_nm,R\n\n# another\n400,x\n"), 5, 2);
  expect_located(parse_error("wavelength_nm,R\r\n400,0.5\r\n400,0.5\r\n"), 3, 1);
}

// spectral_csv.hpp: every error has the form "SOURCE:LINE:COLUMN: what was
// wrong; expected ..."; an empty text is at line 1, column 1.
TEST(SpectralCsv, EmptyTextIsAnErrorAtLineOneColumnOne) {
  expect_located(parse_error(""), 1, 1);
}

TEST(SpectralCsv, OnlyBlankLinesAndCommentsIsLikeAnEmptyText) {
  const std::string m = parse_error("\n# nothing here\n   \n");
  EXPECT_EQ(m.rfind("src:", 0), 0u) << m;
  EXPECT_NE(m.find("expected"), std::string::npos) << m;
}

TEST(SpectralCsv, HeaderOnlyIsAnError) {
  expect_located(parse_error("wavelength_nm,R\n"), 1, 1);
}

TEST(SpectralCsv, LoadNamesTheFileInErrors) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "colourconv_spectral_csv_test_bad.csv";
  {
    std::ofstream out(path, std::ios::binary);
    out << "wavelength_nm,R\n400,0.5\n410,oops\n";
  }
  const Result<SpectralTable> t = load_spectral_csv(path.string());
  std::filesystem::remove(path);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().message.rfind(path.string() + ":3:2: ", 0), 0u) << t.error().message;
}

TEST(SpectralCsv, LoadOfAMissingFileIsAnError) {
  const std::string path = "/nonexistent/colourconv/no_such_file.csv";
  const Result<SpectralTable> t = load_spectral_csv(path);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find(path), std::string::npos) << t.error().message;
}

// The compiled-in observer is data/cie1931_2deg_xyz.csv read by this parser:
// loading the file from the source tree gives the same numbers bit for bit.
TEST(SpectralCsv, LoadedDataFileEqualsTheBuiltInObserver) {
  const std::filesystem::path file =
      std::filesystem::path(COLOURCONV_SOURCE_DIR) / "data" / "cie1931_2deg_xyz.csv";
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  const Result<SpectralTable> t = load_spectral_csv(file.string());
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->names, (std::vector<std::string>{"x_bar", "y_bar", "z_bar"}));
  ASSERT_EQ(t->wavelengths_nm.size(), 471u);  // data/README.md: 471 rows, 360–830 nm
  EXPECT_EQ(t->wavelengths_nm.front(), 360);
  EXPECT_EQ(t->wavelengths_nm.back(), 830);
  EXPECT_EQ(t->columns[0], cie1931_2deg().x_bar.values());
  EXPECT_EQ(t->columns[1], cie1931_2deg().y_bar.values());
  EXPECT_EQ(t->columns[2], cie1931_2deg().z_bar.values());
}

TEST(TextCsv, ParsesHeaderAndRows) {
  const Result<TextTable> t = parse_text_csv("name,observer,x,y\nD65,2,0.31272,0.32903\n", "src");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->header, (std::vector<std::string>{"name", "observer", "x", "y"}));
  ASSERT_EQ(t->rows.size(), 1u);
  EXPECT_EQ(t->rows[0], (std::vector<std::string>{"D65", "2", "0.31272", "0.32903"}));
}

TEST(TextCsv, RaggedRowNamesItsLine) {
  const Result<TextTable> t = parse_text_csv("a,b\n1,2\n3\n", "src");
  ASSERT_FALSE(t.ok());
  expect_located(t.error().message, 3, 1);
}

TEST(TextCsv, EmptyTextIsAnError) {
  const Result<TextTable> t = parse_text_csv("", "src");
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().message.rfind("src", 0), 0u) << t.error().message;
}

}  // namespace
}  // namespace colourconv
