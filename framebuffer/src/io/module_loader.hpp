// Modules: parts of the library built as shared objects of their own and
// opened with dlopen when first needed, so that their dependencies are loaded
// only by programs that use them (the OpenImageIO module, oiio_file.cpp).
//
// Where a module is looked for, in order (the first that exists is opened,
// and if it cannot be, its error is the answer):
//   1. the folders of COLOURCONV_MODULE_PATH (colon-separated), when it is
//      set and not empty, and nowhere else;
//   2. otherwise beside the program or shared library that holds this code
//      (the executable, found through /proc/self/exe, when the library is
//      linked statically; symbolic links resolved), in
//        DIR/COLOURCONV_MODULE_RELATIVE_DIR  the installed layout, set by the
//                                            build from the install folders
//                                            (bin/../lib/colourconv), and
//        DIR/../lib/colourconv               the build tree's layout, where
//                                            every program is one folder down
//                                            (cli/, tests/).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "colourconv/result.hpp"

namespace colourconv::fb::io_detail {

// The folders searched, in order.
std::vector<std::filesystem::path> module_folders();

// The module's handle (never closed), or why it could not be opened: the
// dynamic loader's message (dlerror) for the first candidate that exists,
// else for the first folder's.
Result<void*> open_module(const std::string& file_name);

// The address of `symbol` in a module, or dlerror's message.
Result<void*> module_symbol(void* handle, const char* symbol);

}  // namespace colourconv::fb::io_detail
