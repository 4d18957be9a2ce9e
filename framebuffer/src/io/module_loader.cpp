#include "io/module_loader.hpp"

#include <dlfcn.h>
#include <link.h>

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string_view>
#include <system_error>

namespace colourconv::fb::io_detail {

namespace {

namespace fs = std::filesystem;

// The folder of the object (executable or shared library) this code is in.
std::optional<fs::path> own_folder() {
  Dl_info info{};
  link_map* map = nullptr;
  static const int anchor = 0;
  if (dladdr1(&anchor, &info, reinterpret_cast<void**>(&map), RTLD_DL_LINKMAP) == 0 ||
      map == nullptr)
    return std::nullopt;
  // The executable's link map has an empty name (dladdr would give argv[0]).
  const fs::path object =
      map->l_name[0] == '\0' ? fs::path("/proc/self/exe") : fs::path(map->l_name);
  std::error_code ec;
  const fs::path resolved = fs::canonical(object, ec);
  if (ec) return std::nullopt;
  return resolved.parent_path();
}

std::string last_dl_error(std::string_view fallback) {
  const char* e = dlerror();
  return e != nullptr ? std::string(e) : std::string(fallback);
}

}  // namespace

std::vector<fs::path> module_folders() {
  std::vector<fs::path> folders;
  if (const char* list = std::getenv("COLOURCONV_MODULE_PATH"); list != nullptr && *list != 0) {
    std::string_view rest = list;
    while (true) {
      const std::size_t colon = rest.find(':');
      if (const std::string_view entry = rest.substr(0, colon); !entry.empty())
        folders.emplace_back(entry);
      if (colon == std::string_view::npos) break;
      rest.remove_prefix(colon + 1);
    }
    return folders;
  }
  if (const std::optional<fs::path> own = own_folder()) {
    for (const fs::path& relative :
         {fs::path(COLOURCONV_MODULE_RELATIVE_DIR), fs::path("../lib/colourconv")}) {
      const fs::path folder = (*own / relative).lexically_normal();
      if (std::find(folders.begin(), folders.end(), folder) == folders.end())
        folders.push_back(folder);
    }
  }
  return folders;
}

Result<void*> open_module(const std::string& file_name) {
  const std::vector<fs::path> folders = module_folders();
  if (folders.empty())
    return Error{
        "no folder to look in (COLOURCONV_MODULE_PATH is unset and the program's own "
        "folder is unknown)"};
  std::optional<std::string> first_error;
  for (const fs::path& folder : folders) {
    const fs::path candidate = folder / file_name;
    if (void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL)) return handle;
    std::string error = last_dl_error(candidate.string() + ": cannot be opened");
    // A module that is there but does not open (a library it needs is
    // missing, it is not for this machine) is the answer; another copy
    // further down the list is not tried.
    std::error_code ec;
    if (fs::exists(candidate, ec)) return Error{std::move(error)};
    if (!first_error) first_error = std::move(error);
  }
  return Error{*first_error};
}

Result<void*> module_symbol(void* handle, const char* symbol) {
  dlerror();
  void* address = dlsym(handle, symbol);
  if (address == nullptr) return Error{last_dl_error(std::string("no symbol ") + symbol)};
  return address;
}

}  // namespace colourconv::fb::io_detail
