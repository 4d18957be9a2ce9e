#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>

namespace colourconv::fb::io_detail {

namespace {
std::atomic<unsigned> counter{0};
}  // namespace

std::string prefix(const std::filesystem::path& path) {
  return path.string() + ": ";
}

std::string system_error_text(int error) {
  return std::generic_category().message(error);
}

Result<TempFile> TempFile::create(const std::filesystem::path& target) {
  if (target.filename().empty())
    return Error{prefix(target) + "not a file name; expected a path that ends in a file name"};
  const std::filesystem::path folder = target.parent_path();
  std::error_code ec;
  if (std::filesystem::is_directory(target, ec))
    return Error{prefix(target) + "is a folder; expected a file name"};
  for (int attempt = 0; attempt < 100; ++attempt) {
    // Appended piece by piece: g++ 12 warns falsely (-Wrestrict) on "." + string.
    std::string name(1, '.');
    name += target.filename().string();
    name += '.';
    name += std::to_string(static_cast<long>(::getpid()));
    name += '-';
    name += std::to_string(counter.fetch_add(1));
    name += ".tmp";
    const std::filesystem::path temp = folder.empty() ? std::filesystem::path(name) : folder / name;
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return TempFile(target, temp);
    }
    if (errno != EEXIST)
      return Error{prefix(target) + "cannot create a temporary file in '" +
                   (folder.empty() ? std::string(".") : folder.string()) +
                   "': " + system_error_text(errno)};
  }
  return Error{prefix(target) + "cannot find an unused temporary file name beside it"};
}

TempFile::TempFile(TempFile&& other) noexcept
    : target_(std::move(other.target_)), temp_(std::move(other.temp_)), done_(other.done_) {
  other.done_ = true;
}

TempFile::~TempFile() {
  discard();
}

void TempFile::discard() noexcept {
  if (done_) return;
  done_ = true;
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
}

Result<bool> TempFile::commit() {
  if (done_) return Error{prefix(target_) + "the temporary file was already committed or removed"};
  const int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int error = errno;
    if (fd >= 0) ::close(fd);
    discard();
    return Error{prefix(target_) +
                 "cannot flush the written file to disk: " + system_error_text(error)};
  }
  ::close(fd);
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec) {
    discard();
    return Error{prefix(target_) + "cannot move the written file into place: " + ec.message()};
  }
  done_ = true;
  return true;
}

}  // namespace colourconv::fb::io_detail
