#include "io/jpeg_file.hpp"

#include <cerrno>
#include <csetjmp>
#include <cstdio>
// jpeglib.h needs size_t and FILE declared first.
#include <jpeglib.h>

#include <string>
#include <vector>

#include "io/atomic_file.hpp"

// libjpeg reports errors by longjmp from error_exit. compress() below calls
// setjmp and holds only trivially destructible locals, and every C++ object
// lives in its caller's frame, so a longjmp never skips a destructor (C++
// [csetjmp.syn]).

namespace colourconv::fb::io_detail {

namespace {

struct Failure {
  jpeg_error_mgr manager;  // first: libjpeg's `err` points here
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void on_error(j_common_ptr c) {
  auto* f = reinterpret_cast<Failure*>(c->err);
  (*c->err->format_message)(c, f->message);
  std::longjmp(f->jump, 1);
}

void on_message(j_common_ptr) {}  // compression warns of nothing a user can act on

struct Picture {
  const unsigned char* const* rows;
  JDIMENSION width, height;
  int components;
  int quality;
  const JOCTET* icc;
  unsigned icc_size;
};

bool compress(jpeg_compress_struct* c, Failure* f, std::FILE* out, const Picture* p) {
  c->err = jpeg_std_error(&f->manager);
  f->manager.error_exit = on_error;
  f->manager.output_message = on_message;
  if (setjmp(f->jump)) {
    jpeg_destroy_compress(c);
    return false;
  }
  jpeg_create_compress(c);
  jpeg_stdio_dest(c, out);
  c->image_width = p->width;
  c->image_height = p->height;
  c->input_components = p->components;
  c->in_color_space = p->components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_set_defaults(c);
  jpeg_set_quality(c, p->quality, TRUE);
  jpeg_start_compress(c, TRUE);
  if (p->icc_size != 0) jpeg_write_icc_profile(c, p->icc, p->icc_size);
  while (c->next_scanline < c->image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(p->rows[c->next_scanline]);
    jpeg_write_scanlines(c, &row, 1);
  }
  jpeg_finish_compress(c);
  jpeg_destroy_compress(c);
  return true;
}

}  // namespace

Result<bool> write_jpeg(const std::filesystem::path& file, const std::filesystem::path& name,
                        const ConstImageView& image, int quality,
                        std::span<const std::byte> icc_profile) {
  const PixelFormat& f = image.format();
  const bool grey = f == formats::GREY8;
  if (!grey && f != formats::RGB888)
    return Error{prefix(name) + std::string(f.name) +
                 " cannot be written as JPEG (GREY8 or RGB888)"};
  std::vector<const unsigned char*> rows(image.height());
  for (std::size_t y = 0; y < rows.size(); ++y)
    rows[y] = reinterpret_cast<const unsigned char*>(image.row(y));
  const Picture picture{rows.data(),
                        static_cast<JDIMENSION>(image.width()),
                        static_cast<JDIMENSION>(image.height()),
                        grey ? 1 : 3,
                        quality,
                        reinterpret_cast<const JOCTET*>(icc_profile.data()),
                        static_cast<unsigned>(icc_profile.size())};
  std::FILE* out = std::fopen(file.c_str(), "wb");
  if (out == nullptr) return system_error(prefix(name) + "cannot open it for writing", errno);
  jpeg_compress_struct c{};
  Failure failure{};
  // libjpeg flushes and checks the stream itself when it finishes
  // (term_destination); fclose's own failure is the last to look for.
  if (!compress(&c, &failure, out, &picture)) {
    std::fclose(out);
    return Error{prefix(name) + "cannot write it (libjpeg: " + failure.message + ")",
                 ErrorKind::System};
  }
  if (std::fclose(out) != 0) return system_error(prefix(name) + "write error", errno);
  return true;
}

}  // namespace colourconv::fb::io_detail
