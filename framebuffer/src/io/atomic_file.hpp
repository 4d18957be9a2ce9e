// Writing a file so that no partial output is ever left behind: the bytes go
// to a new temporary file beside the target (same folder, so the rename
// cannot cross file systems), which is flushed to disk and renamed over the
// target only when everything succeeded; on any failure, or when the object
// is destroyed uncommitted, the temporary is removed.
#pragma once

#include <filesystem>
#include <string>

#include "colourconv/result.hpp"

namespace colourconv::fb::io_detail {

class TempFile {
 public:
  // Creates ".NAME.PID-N.tmp" beside `target`, exclusively (O_EXCL), NAME
  // cut where the whole would pass 255 bytes, with the permissions of the
  // file it will replace, or for a new one those a new file gets (0666 less
  // the umask). A symbolic link, FIFO, device, socket or folder at `target`
  // is refused: renaming onto it would put a regular file in its place.
  static Result<TempFile> create(const std::filesystem::path& target);

  TempFile(TempFile&& other) noexcept;
  TempFile& operator=(TempFile&&) = delete;
  TempFile(const TempFile&) = delete;
  ~TempFile();

  const std::filesystem::path& path() const noexcept { return temp_; }
  // fsync, then rename onto the target. After a failure the temporary is gone.
  Result<bool> commit();

 private:
  TempFile(std::filesystem::path target, std::filesystem::path temp)
      : target_(std::move(target)), temp_(std::move(temp)) {}
  void discard() noexcept;

  std::filesystem::path target_, temp_;
  bool done_ = false;
  int slot_ = -1;  // in the table remove_unfinished_outputs() reads, or −1
};

// "PATH: " for messages.
std::string prefix(const std::filesystem::path& path);
using colourconv::system_error;  // result.hpp

}  // namespace colourconv::fb::io_detail
