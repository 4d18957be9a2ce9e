// colourconv compare REFERENCE TEST: how far one image is from another, in
// CIEDE2000 pixel by pixel (image_difference.hpp) — the figure `image
// --palette N --json` reports for its own result, for any two files, e.g. a
// quantiser's output against its original.
#include <fmt/format.h>

#include "arguments.hpp"
#include "colourconv/fb/image_difference.hpp"
#include "colourconv/fb/io/image_file.hpp"
#include "command.hpp"
#include "message.hpp"

namespace colourconv::cli {
namespace {

using namespace colourconv::fb;

struct Options {
  std::string reference, test;
  std::uint64_t max_pixels = ReadLimits::kDefaultMaxPixels;
  OutputOptions output;
};

int run(const Options& o) {
  const std::string& ref_name = o.reference;
  const std::string& test_name = o.test;
  // read_image names the file in its messages.
  const ImageFile ref = take(read_image(ref_name, ReadLimits{o.max_pixels}));
  const ImageFile test = take(read_image(test_name, ReadLimits{o.max_pixels}));
  for (const ImageFile* f : {&ref, &test})
    for (const std::string& note : f->notes)
      fmt::print(stderr, "colourconv: {}\n", printable(note));
  if (ref.image.width() != test.image.width() || ref.image.height() != test.image.height())
    throw InputError(fmt::format("{} is {}x{} but {} is {}x{}: compare needs images of one size",
                                 test_name, test.image.width(), test.image.height(), ref_name,
                                 ref.image.width(), ref.image.height()));
  const DeltaEStatistics s = take(delta_E_2000_statistics(ref.image.view(), test.image.view()));
  Report r;
  r.number("mean_delta_e_2000", s.mean)
      .number("p95_delta_e_2000", s.p95)
      .number("max_delta_e_2000", s.max)
      .count("pixels", s.pixels)
      .text("space", ref.image.space().name);
  r.write(stdout, o.output);
  return 0;
}

}  // namespace

Command compare_command() {
  return {"compare",
          "Colour difference of two images: CIEDE2000 pixel by pixel, its mean, 95th percentile "
          "and maximum",
          [](CLI::App& app) -> Action {
            auto o = std::make_shared<Options>();
            app.add_option("REFERENCE", o->reference, "The image file to compare against")
                ->type_name("FILE")
                ->required();
            app.add_option("TEST", o->test,
                           "The image file compared, of REFERENCE's size, in any format")
                ->type_name("FILE")
                ->required();
            add_max_pixels_option(app, o->max_pixels);
            add_output_options(app, o->output);
            app.footer(
                "Both images are taken to RGB888 in REFERENCE's RGB space (a palette image by "
                "its palette; alpha takes no part), to CIELAB relative to that space's white, "
                "and compared with CIEDE2000 (kL = kC = kH = 1). The 95th percentile is the "
                "nearest-rank one. The figure `image --palette N --json` reports for its own "
                "result is this one.");
            return [o] { return run(*o); };
          }};
}

}  // namespace colourconv::cli
