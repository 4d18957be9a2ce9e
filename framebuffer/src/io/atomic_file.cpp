#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <optional>
#include <system_error>

#include "colourconv/fb/io/image_file.hpp"

namespace colourconv::fb::io_detail {

namespace {
std::atomic<unsigned> counter{0};

// The temporaries of the writes in progress, for remove_unfinished_outputs
// in a signal handler: a slot is claimed with a compare-exchange, its path
// copied in, then published; a path too long for a slot, or a write beyond
// the slots, is simply not removed by a signal.
struct UnfinishedSlot {
  std::atomic<int> state{0};  // 0 free, 1 being filled or emptied, 2 a path to remove
  char path[PATH_MAX];
};
constexpr std::size_t kUnfinishedSlots = 64;
UnfinishedSlot unfinished[kUnfinishedSlots];

int register_unfinished(const std::filesystem::path& temp) noexcept {
  const std::string& p = temp.native();
  if (p.size() >= PATH_MAX) return -1;
  for (std::size_t i = 0; i < kUnfinishedSlots; ++i) {
    int expected = 0;
    if (!unfinished[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(unfinished[i].path, p.c_str(), p.size() + 1);
    unfinished[i].state.store(2);
    return static_cast<int>(i);
  }
  return -1;
}

// After the temporary is renamed or removed: a signal that comes before
// this finds no file at the path (the name was the process's own, made with
// O_EXCL), and unlink fails harmlessly.
void unregister_unfinished(int slot) noexcept {
  if (slot < 0) return;
  unfinished[static_cast<std::size_t>(slot)].state.store(0);
}

}  // namespace

std::string prefix(const std::filesystem::path& path) {
  return path.string() + ": ";
}

namespace {

// What stands at `target` now: nothing, a regular file (and its permission
// bits), or something rename() would wrongly replace with a regular file.
struct Existing {
  bool regular = false;
  mode_t mode = 0;
};

Result<std::optional<Existing>> existing(const std::filesystem::path& target) {
  struct stat st {};
  if (::lstat(target.c_str(), &st) != 0) {
    if (errno == ENOENT) return std::optional<Existing>();
    return system_error(prefix(target) + "cannot look at the existing file", errno);
  }
  if (S_ISLNK(st.st_mode))
    return Error{prefix(target) +
                 "is a symbolic link; expected a regular file or a new name (name the link's "
                 "target to write there)"};
  if (S_ISDIR(st.st_mode)) return Error{prefix(target) + "is a folder; expected a file name"};
  if (!S_ISREG(st.st_mode))
    return Error{prefix(target) +
                 "is not a regular file (a FIFO, device or socket); expected a regular file or "
                 "a new name"};
  // A file of several names would keep its old contents under the others:
  // the rename gives this name a new file. Refused like a link, so that no
  // name of it goes stale unsaid.
  if (st.st_nlink > 1)
    return Error{prefix(target) + "is one of " + std::to_string(st.st_nlink) +
                 " hard links to a file; replacing it would leave the other names the old "
                 "contents (write elsewhere, or remove the other links)"};
  return std::optional<Existing>(Existing{true, static_cast<mode_t>(st.st_mode & 07777)});
}

// ".NAME.PID-N.tmp", NAME cut (at a byte, never inside a UTF-8 sequence) so
// that the whole fits a file name's 255 bytes beside a name that itself does.
std::string temporary_name(const std::string& name, unsigned n) {
  std::string suffix = ".";
  suffix += std::to_string(static_cast<long>(::getpid()));
  suffix += '-';
  suffix += std::to_string(n);
  suffix += ".tmp";
  constexpr std::size_t kNameMax = 255;
  std::size_t keep = std::min(name.size(), kNameMax - 1 - suffix.size());
  while (keep > 0 && keep < name.size() && (static_cast<unsigned char>(name[keep]) & 0xC0) == 0x80)
    --keep;
  std::string out(1, '.');
  out.append(name, 0, keep);
  out += suffix;
  return out;
}

}  // namespace

Result<TempFile> TempFile::create(const std::filesystem::path& target) {
  if (target.filename().empty())
    return Error{prefix(target) + "not a file name; expected a path that ends in a file name"};
  const std::filesystem::path folder = target.parent_path();
  Result<std::optional<Existing>> there = existing(target);
  if (!there) return there.error();
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::filesystem::path name = temporary_name(target.filename().string(), counter++);
    const std::filesystem::path temp = folder.empty() ? name : folder / name;
    // Listed before it exists, so that no moment of the file goes unlisted
    // (the name has this process's id: no other file is at it).
    const int slot = register_unfinished(temp);
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) unregister_unfinished(slot);
    if (fd >= 0) {
      // A file replaced keeps its permissions (a private 0600 stays private).
      const bool kept = !*there || ::fchmod(fd, (*there)->mode) == 0;
      const int error = errno;
      ::close(fd);
      if (!kept) {
        std::error_code ignored;
        std::filesystem::remove(temp, ignored);
        unregister_unfinished(slot);
        return system_error(prefix(target) + "cannot give the new file the permissions of the old",
                            error);
      }
      TempFile made(target, temp);
      made.slot_ = slot;
      return made;
    }
    if (errno != EEXIST)
      return system_error(prefix(target) + "cannot create a temporary file in '" +
                              (folder.empty() ? std::string(".") : folder.string()) + "'",
                          errno);
  }
  return Error{prefix(target) + "cannot find an unused temporary file name beside it",
               ErrorKind::System};
}

TempFile::TempFile(TempFile&& other) noexcept
    : target_(std::move(other.target_)),
      temp_(std::move(other.temp_)),
      done_(other.done_),
      slot_(other.slot_) {
  other.done_ = true;
  other.slot_ = -1;
}

TempFile::~TempFile() {
  discard();
}

void TempFile::discard() noexcept {
  if (done_) return;
  done_ = true;
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
  unregister_unfinished(slot_);
  slot_ = -1;
}

Result<bool> TempFile::commit() {
  if (done_) return Error{prefix(target_) + "the temporary file was already committed or removed"};
  const int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int error = errno;
    if (fd >= 0) ::close(fd);
    discard();
    return system_error(prefix(target_) + "cannot flush the written file to disk", error);
  }
  ::close(fd);
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec) {
    discard();
    return system_error(prefix(target_) + "cannot move the written file into place", ec.value());
  }
  done_ = true;
  unregister_unfinished(slot_);
  slot_ = -1;
  return true;
}

}  // namespace colourconv::fb::io_detail

namespace colourconv::fb {

void remove_unfinished_outputs() noexcept {
  for (io_detail::UnfinishedSlot& slot : io_detail::unfinished)
    if (slot.state.load() == 2) ::unlink(slot.path);
}

}  // namespace colourconv::fb
