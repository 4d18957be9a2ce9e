// Plans used from many threads at once, as an imaging pipeline uses them:
// one Pipeline shared by 8 threads, and plans of many pairs built on 8
// threads at once (their lazily built tables — the float transfer cubics,
// the 8-bit code thresholds, the nearest-colour tables — filled by whichever
// thread comes first), each giving the bytes one thread gives. The tsan
// preset runs these under ThreadSanitizer. Runs inside a plan use one
// thread (RunOptions::threads = 1): the threads here are the caller's own.
// A plan's own workers are oneTBB's, which TSan cannot follow here — Debian's
// libtbb is not instrumented, and its partitioner, inlined from the headers,
// reports races on its own flags — so they are checked by the bytes alone
// (PipelineThreads.EveryFormatPairWritesTheSameBytesOnEveryThreadCount and
// the dither and quantiser tests of every thread count).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "colourconv/conversion/colour_space.hpp"
#include "colourconv/fb/builtin_palettes.hpp"
#include "colourconv/fb/pipeline.hpp"
#include "colourconv/models/rgb_space.hpp"

namespace colourconv::fb {
namespace {

constexpr int kThreads = 8;

// A deterministic image of every byte value: w × h of `format`.
Image noise(const PixelFormat& format, std::size_t w, std::size_t h, unsigned seed) {
  Image image = Image::make(w, h, format).value();
  for (std::byte& b : image.bytes()) {
    seed = seed * 1103515245u + 12345u;
    b = static_cast<std::byte>(seed >> 24);
  }
  return image;
}

ImageDescription described(const PixelFormat& format, const char* space) {
  ImageDescription d;
  d.format = format;
  d.space = rgb_space_by_name(space).value();
  return d;
}

// `src`'s bytes through `plan` on the calling thread, as the plan's ends
// describe them (space, palette).
std::vector<std::byte> run_once(const Pipeline& plan, const Image& src, const PixelFormat& to) {
  Image dst = Image::make(src.width(), src.height(), to).value();
  const ImageDescription &from = plan.source(), &into = plan.destination();
  const ConstImageView in =
      ConstImageView::make(src.bytes(), src.layout(), from.space, from.palette.get()).value();
  const ImageView out =
      ImageView::make(dst.bytes(), dst.layout(), into.space, into.palette.get()).value();
  RunOptions one;
  one.threads = 1;
  const Result<RunReport> r = plan.run(in, out, one);
  EXPECT_TRUE(r) << r.error().message;
  return {dst.bytes().begin(), dst.bytes().end()};
}

struct Pair {
  PixelFormat from, to;
  const char* from_space;
  const char* to_space;
};

std::vector<Pair> pairs() {
  using namespace formats;
  return {
      {RGB888, RGBA16F, "srgb", "display-p3"},
      {RGB161616, RGB888, "rec2020", "srgb"},
      {RGBA32F, RGB565, "srgb-linear", "srgb"},
      {RGB888, GREY8, "srgb", "srgb"},
      {RGBA8888_PRE, RGB161616, "adobe-rgb", "prophoto"},
      {RGB32F, RGB888, "rec2020-linear", "srgb"},
      {BGR888, RGB32F, "srgb", "srgb-linear"},
  };
}

TEST(SharedPlans, OnePlanSharedByEightThreadsGivesOneThreadsBytes) {
  for (const Pair& p : pairs()) {
    SCOPED_TRACE(std::string(p.from.name) + " -> " + std::string(p.to.name));
    const Pipeline plan =
        Pipeline::make(described(p.from, p.from_space), described(p.to, p.to_space)).value();
    std::vector<Image> inputs;
    for (int t = 0; t < kThreads; ++t) inputs.push_back(noise(p.from, 97, 31, 1 + t));
    std::vector<std::vector<std::byte>> alone;
    for (const Image& in : inputs) alone.push_back(run_once(plan, in, p.to));
    std::vector<std::vector<std::byte>> shared(kThreads);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
      threads.emplace_back([&, t] {
        for (int repeat = 0; repeat < 4; ++repeat)
          shared[t] = run_once(plan, inputs[static_cast<std::size_t>(t)], p.to);
      });
    for (std::thread& t : threads) t.join();
    for (int t = 0; t < kThreads; ++t) EXPECT_EQ(shared[t], alone[t]) << "thread " << t;
  }
}

// Every thread builds its own plans of every pair at once, first use
// included: the tables behind them are built once, by one thread, and read
// by all.
TEST(SharedPlans, PlansBuiltOnEightThreadsAtOnceGiveOneThreadsBytes) {
  const std::vector<Pair> ps = pairs();
  std::vector<Image> inputs;
  for (const Pair& p : ps) inputs.push_back(noise(p.from, 61, 17, 99));
  std::vector<std::vector<std::vector<std::byte>>> got(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t i = 0; i < ps.size(); ++i) {
        // Each thread starts at another pair, so that first uses collide.
        const std::size_t k = (i + static_cast<std::size_t>(t)) % ps.size();
        const Pair& p = ps[k];
        const Pipeline plan =
            Pipeline::make(described(p.from, p.from_space), described(p.to, p.to_space)).value();
        got[t].resize(ps.size());
        got[t][k] = run_once(plan, inputs[k], p.to);
      }
    });
  for (std::thread& t : threads) t.join();
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const Pair& p = ps[k];
    const Pipeline plan =
        Pipeline::make(described(p.from, p.from_space), described(p.to, p.to_space)).value();
    const std::vector<std::byte> alone = run_once(plan, inputs[k], p.to);
    for (int t = 0; t < kThreads; ++t) EXPECT_EQ(got[t][k], alone) << p.from.name << ", " << t;
  }
}

// A palette destination: the nearest-colour search and its tables.
TEST(SharedPlans, PaletteMappingSharedByEightThreadsGivesOneThreadsIndices) {
  ImageDescription to;
  to.format = formats::INDEXED8;
  to.palette = std::make_shared<Palette>(builtin_palette("vga16").value());
  const Pipeline plan = Pipeline::make(described(formats::RGB888, "srgb"), to).value();
  const Image in = noise(formats::RGB888, 128, 64, 5);
  const std::vector<std::byte> alone = run_once(plan, in, formats::INDEXED8);
  std::vector<std::vector<std::byte>> shared(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] { shared[t] = run_once(plan, in, formats::INDEXED8); });
  for (std::thread& t : threads) t.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(shared[t], alone) << t;
}

// The colour library's plans, built and applied on 8 threads.
TEST(SharedPlans, ConversionsAppliedOnEightThreadsGiveOneThreadsValues) {
  const std::vector<std::string> names = colour_space_names();
  std::vector<std::vector<double>> got(kThreads);
  const auto convert_all = [&](std::vector<double>& out) {
    for (const std::string& a : names)
      for (const std::string& b : {std::string("lab"), std::string("display-p3")}) {
        const Conversion c =
            Conversion::make(colour_space_by_name(a).value(), colour_space_by_name(b).value())
                .value();
        const ConvertedColour v = c.apply(std::vector<double>{0.3, 0.5, 0.2, 0.1});
        out.insert(out.end(), v.values.begin(), v.values.end());
      }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) threads.emplace_back([&, t] { convert_all(got[t]); });
  for (std::thread& t : threads) t.join();
  std::vector<double> alone;
  convert_all(alone);
  for (int t = 0; t < kThreads; ++t) {
    ASSERT_EQ(got[t].size(), alone.size());
    EXPECT_EQ(std::memcmp(got[t].data(), alone.data(), alone.size() * sizeof(double)), 0) << t;
  }
}

// Resident memory (KiB) from /proc/self/status, or 0 where there is none.
long resident_kib() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return 0;
}

// Thousands of plans built, run and dropped: no memory kept per plan. The
// first round fills the process-wide tables (built once per curve); after
// it, 2000 more plans may not grow the resident set by more than 8 MiB (a
// plan of these pairs holds tens of KiB: a leak of each would be tens of MB).
TEST(SharedPlans, ThousandsOfPlansKeepNoMemory) {
  const std::vector<Pair> ps = pairs();
  std::vector<Image> inputs;
  for (const Pair& p : ps) inputs.push_back(noise(p.from, 16, 4, 3));
  const auto round = [&](int plans) {
    for (int i = 0; i < plans; ++i) {
      const Pair& p = ps[static_cast<std::size_t>(i) % ps.size()];
      const Pipeline plan =
          Pipeline::make(described(p.from, p.from_space), described(p.to, p.to_space)).value();
      (void)run_once(plan, inputs[static_cast<std::size_t>(i) % ps.size()], p.to);
    }
  };
  round(200);
  const long before = resident_kib();
  round(2000);
  const long after = resident_kib();
  if (before == 0) GTEST_SKIP() << "no /proc/self/status here";
  EXPECT_LT(after - before, 8 * 1024) << "KiB grown over 2000 plans";
}

}  // namespace
}  // namespace colourconv::fb
