# The fuzz targets: one program per input colourconv reads. Built with clang
# and COLOURCONV_FUZZ (the `fuzz` preset: scripts/fuzz.sh), each is a
# libFuzzer program over the AddressSanitizer + UBSan build; built any other
# way, each takes run_inputs.cpp as its main and replays files. Either way
# the suite replays each target's seed corpus (corpus/NAME) and the inputs
# that once failed (regressions/NAME), so a fixed crash stays fixed.
set(COLOURCONV_FUZZ_TARGETS spectral_csv palette_file icc_profile conversion raw_pixels image_file)
foreach(target IN LISTS COLOURCONV_FUZZ_TARGETS)
  add_executable(fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(fuzz_${target} PRIVATE colourconv::framebuffer colourconv_options)
  # One folder below the build's top, as cli/ and tests/ are, where the
  # library looks for the OpenImageIO module (../lib/colourconv).
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                  ${PROJECT_BINARY_DIR}/fuzz)
  if(COLOURCONV_FUZZ)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set(replay -runs=0)
  else()
    target_sources(fuzz_${target} PRIVATE run_inputs.cpp)
    set(replay)
  endif()
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  endif()
  add_test(NAME fuzz_${target}.replay COMMAND fuzz_${target} ${replay} ${inputs})
  set_tests_properties(fuzz_${target}.replay PROPERTIES LABELS fuzz)
endforeach()
