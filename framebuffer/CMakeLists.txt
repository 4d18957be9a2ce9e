file(GLOB_RECURSE colourconv_framebuffer_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(colourconv_framebuffer ${colourconv_framebuffer_sources})
add_library(colourconv::framebuffer ALIAS colourconv_framebuffer)
target_include_directories(colourconv_framebuffer
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(colourconv_framebuffer PUBLIC colourconv::colour colourconv_options)

# Pixel plans run strips of rows on oneTBB's workers (pipeline.hpp), which
# share one pool with a host application that uses oneTBB itself.
find_package(TBB REQUIRED)
target_link_libraries(colourconv_framebuffer PRIVATE TBB::tbb)

# SIMD kernels are written once with Google Highway (src/detail/simd_targets.hpp)
# and compiled for every target it can attain here, the portable fallback
# (EMU128) included, which the tests compare with the others.
find_package(PkgConfig REQUIRED)
pkg_check_modules(COLOURCONV_HWY REQUIRED IMPORTED_TARGET libhwy)
target_link_libraries(colourconv_framebuffer PRIVATE PkgConfig::COLOURCONV_HWY)
target_compile_definitions(colourconv_framebuffer PRIVATE HWY_COMPILE_ALL_ATTAINABLE)
set_target_properties(colourconv_framebuffer PROPERTIES OUTPUT_NAME colourconv-framebuffer)

# The file I/O (src/io/): PNGs through libpng (their image data deflated by
# zlib directly, on several threads: src/io/png_idat.hpp), JPEG writing
# through libjpeg (src/io/jpeg_file.hpp says why), ICC profiles through
# Little CMS 2, and every other image file through OpenImageIO, which
# is not linked here (below). They are private to the library — no public header
# includes them. Both come from pkg-config; imported targets put their include
# folders on the command line as system folders, which keeps their headers'
# warnings out of ours.
pkg_check_modules(COLOURCONV_IO REQUIRED IMPORTED_TARGET libpng zlib lcms2 libjpeg)
target_link_libraries(colourconv_framebuffer PRIVATE PkgConfig::COLOURCONV_IO ${CMAKE_DL_LIBS})

# Animated GIFs (colour cycling) through giflib, which Debian ships without
# a pkg-config file: CMake's FindGIF finds it.
find_package(GIF REQUIRED)
target_link_libraries(colourconv_framebuffer PRIVATE GIF::GIF)

# OpenImageIO and the libraries it needs (some 250 on Debian 12, loading in
# several hundred milliseconds) are opened only when a file needs them: its
# code is the module libcolourconv-oiio.so (modules/oiio_module.cpp), which
# src/io/oiio_file.cpp opens with dlopen on first use through the C interface
# of src/io/oiio_module_abi.hpp. In the build tree the module is in
# lib/colourconv/, one folder up from every program (cli/, tests/); installed
# it is in LIBDIR/colourconv/, found from the executable's folder by the
# relative path compiled in here (src/io/module_loader.hpp). Debian's
# OpenImageIO CMake package names an OpenCV include folder that exists only
# with OpenCV installed, so it comes from pkg-config too. The module takes
# colourconv_options, so a sanitizer build instruments it as well.
include(GNUInstallDirs)
set(COLOURCONV_MODULE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/colourconv
    CACHE STRING "Where the modules (libcolourconv-oiio.so) are installed, under the prefix")
cmake_path(ABSOLUTE_PATH CMAKE_INSTALL_BINDIR BASE_DIRECTORY ${CMAKE_INSTALL_PREFIX}
           OUTPUT_VARIABLE colourconv_bindir)
cmake_path(ABSOLUTE_PATH COLOURCONV_MODULE_INSTALL_DIR BASE_DIRECTORY ${CMAKE_INSTALL_PREFIX}
           OUTPUT_VARIABLE colourconv_moduledir)
file(RELATIVE_PATH colourconv_module_relative_dir ${colourconv_bindir} ${colourconv_moduledir})
set_property(SOURCE src/io/module_loader.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             COLOURCONV_MODULE_RELATIVE_DIR="${colourconv_module_relative_dir}")

if(COLOURCONV_OIIO_MODULE)
  pkg_check_modules(COLOURCONV_OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
  add_library(colourconv_oiio MODULE modules/oiio_module.cpp)
  target_include_directories(colourconv_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_features(colourconv_oiio PRIVATE cxx_std_20)
  target_link_libraries(colourconv_oiio PRIVATE PkgConfig::COLOURCONV_OIIO colourconv_options)
  set_target_properties(colourconv_oiio PROPERTIES
    OUTPUT_NAME colourconv-oiio
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/colourconv
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  # Whatever links the library runs with the module beside it.
  add_dependencies(colourconv_framebuffer colourconv_oiio)
endif()
