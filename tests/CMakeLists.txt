if(NOT COLOURCONV_OIIO_MODULE)
  message(FATAL_ERROR "The tests read TIFF, JPEG and OpenEXR files: they need the OpenImageIO "
                      "module (COLOURCONV_OIIO_MODULE=ON), or COLOURCONV_BUILD_TESTS=OFF")
endif()
find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per library, its suites mirroring the sources
# (colour/src/colorimetry/spectrum.cpp ↔ tests/colour/colorimetry/spectrum_test.cpp).
file(GLOB_RECURSE COLOUR_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/colour/*_test.cpp)
add_executable(colour_tests ${COLOUR_TESTS})
target_include_directories(colour_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(colour_tests PRIVATE colourconv::colour GTest::gtest_main)
target_compile_definitions(colour_tests PRIVATE COLOURCONV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(colour_tests DISCOVERY_TIMEOUT 60)

file(GLOB_RECURSE FRAMEBUFFER_TESTS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/framebuffer/*_test.cpp)
add_executable(framebuffer_tests ${FRAMEBUFFER_TESTS})
# framebuffer/src: the tests of internal kernels against their scalar definitions.
target_include_directories(framebuffer_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                     ${PROJECT_SOURCE_DIR}/framebuffer/src)
find_package(GIF REQUIRED)  # the GIF test reads its files back with giflib
find_package(ZLIB REQUIRED)  # the read-limit tests deflate their own PNGs
# The image-file tests make and check some of their files with OpenImageIO
# itself, which the library only opens at run time (its module).
find_package(PkgConfig REQUIRED)
pkg_check_modules(TEST_OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
target_link_libraries(framebuffer_tests PRIVATE colourconv::framebuffer GTest::gtest_main GIF::GIF
                      ZLIB::ZLIB PkgConfig::TEST_OIIO)
target_compile_definitions(framebuffer_tests PRIVATE COLOURCONV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(framebuffer_tests DISCOVERY_TIMEOUT 60)

# Exhaustive checks over every 8-bit colour (label `slow`; `ctest -L slow`
# runs them alone, `-LE slow` leaves them out, CI runs them).
file(GLOB EXHAUSTIVE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exhaustive/*_test.cpp)
add_executable(exhaustive_tests ${EXHAUSTIVE_TESTS})
target_include_directories(exhaustive_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                    ${PROJECT_SOURCE_DIR}/framebuffer/src)
target_link_libraries(exhaustive_tests PRIVATE colourconv::framebuffer GTest::gtest_main)
gtest_discover_tests(exhaustive_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow TIMEOUT 1800)

# The command line, run as a user runs it: each case executes the built
# colourconv and checks its stdout, stderr and exit status.
file(GLOB CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
if(CLI_TESTS)
  add_executable(cli_tests ${CLI_TESTS})
  target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # zlib: the hostile-file tests put PNG chunks together themselves.
  find_package(ZLIB REQUIRED)
  target_link_libraries(cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json fmt::fmt
                        ZLIB::ZLIB)
  target_compile_definitions(cli_tests PRIVATE
    COLOURCONV_EXE="$<TARGET_FILE:colourconv>"
    COLOURCONV_OIIO_MODULE="$<TARGET_FILE:colourconv_oiio>"
    COLOURCONV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(cli_tests colourconv)
  gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)
endif()

# Cross-checks against two independent implementations, Little CMS 2 and
# OpenColorIO. They are linked into this test only, never into the library or
# the command line. Debian installs OpenColorIO's CMake package where
# find_package does not look, so both come from pkg-config.
pkg_check_modules(CROSSCHECK REQUIRED IMPORTED_TARGET lcms2 OpenColorIO)
file(GLOB CROSSCHECK_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/crosscheck/*_test.cpp)
add_executable(crosscheck_tests ${CROSSCHECK_TESTS})
target_include_directories(crosscheck_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crosscheck_tests PRIVATE colourconv::colour GTest::gtest_main
                      PkgConfig::CROSSCHECK)
gtest_discover_tests(crosscheck_tests DISCOVERY_TIMEOUT 60)

# Palette quality against ImageMagick and pngquant, run as programs (label
# `quality`; `ctest -L quality` runs it alone). Without the tools the test
# fails and names the Debian packages (imagemagick, pngquant).
file(GLOB QUALITY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/quality/*_test.cpp)
add_executable(quality_tests ${QUALITY_TESTS})
target_include_directories(quality_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quality_tests PRIVATE colourconv::framebuffer GTest::gtest_main)
gtest_discover_tests(quality_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS quality)

if(COLOURCONV_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
