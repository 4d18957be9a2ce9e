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
set_target_properties(colourconv_framebuffer PROPERTIES OUTPUT_NAME colourconv-framebuffer)

# The I/O module (src/io/): image files through OpenImageIO, palette PNGs
# through libpng, ICC profiles through Little CMS 2. They are private to the
# library — no public header includes them. Debian's OpenImageIO CMake
# package names an OpenCV include folder that exists only with OpenCV
# installed, so all three come from pkg-config; imported targets put their
# include folders on the command line as system folders, which keeps their
# headers' warnings out of ours.
find_package(PkgConfig REQUIRED)
pkg_check_modules(COLOURCONV_IO REQUIRED IMPORTED_TARGET OpenImageIO libpng lcms2)
target_link_libraries(colourconv_framebuffer PRIVATE PkgConfig::COLOURCONV_IO)

# Animated GIFs (colour cycling) through giflib, which Debian ships without
# a pkg-config file: CMake's FindGIF finds it.
find_package(GIF REQUIRED)
target_link_libraries(colourconv_framebuffer PRIVATE GIF::GIF)
