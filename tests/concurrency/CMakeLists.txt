# Plans used from many threads at once. Part of the suite in every build;
# the tsan preset builds these alone (with the libraries) under
# ThreadSanitizer.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(concurrency_tests shared_plans_test.cpp)
target_link_libraries(concurrency_tests PRIVATE colourconv::framebuffer GTest::gtest_main
                      colourconv_options)
# Under AddressSanitizer freed memory waits in a quarantine (256 MB by
# default) instead of being reused, which the memory test would read as
# growth: there the quarantine is off, the rest of the asan preset's options
# kept.
set(concurrency_environment)
if(COLOURCONV_SANITIZE)
  set(concurrency_environment ENVIRONMENT
      "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:quarantine_size_mb=0")
endif()
gtest_discover_tests(concurrency_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS concurrency ${concurrency_environment})
