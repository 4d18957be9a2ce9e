#include "colourconv/result.hpp"

#include <gtest/gtest.h>

#include <cerrno>

namespace colourconv {
namespace {

// A path that names nothing usable is the caller's to fix; every other errno
// is the system failing the operation (the command line exits 2 and 1).
TEST(Error, AnErrnoSaysWhoseTheFailureIs) {
  for (const int e : {ENOENT, ENOTDIR, EISDIR, ENAMETOOLONG, ELOOP})
    EXPECT_EQ(system_error("x", e).kind, ErrorKind::BadInput) << e;
  for (const int e : {ENOSPC, EDQUOT, EFBIG, EROFS, EACCES, EPERM, EIO, ENOMEM, EMFILE})
    EXPECT_EQ(system_error("x", e).kind, ErrorKind::System) << e;
  EXPECT_EQ(system_error("out.png: write error", ENOSPC).message,
            "out.png: write error: No space left on device");
}

TEST(Error, AContextKeepsTheKind) {
  const Error e = Error{"write error", ErrorKind::System}.prefixed("out.png: ");
  EXPECT_EQ(e.message, "out.png: write error");
  EXPECT_EQ(e.kind, ErrorKind::System);
  EXPECT_EQ(Error{"bad"}.kind, ErrorKind::BadInput);
}

}  // namespace
}  // namespace colourconv
