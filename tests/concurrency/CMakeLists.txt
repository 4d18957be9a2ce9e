# Plans used from many threads at once. Part of the suite in every build;
# the tsan preset builds these alone (with the libraries) under
# ThreadSanitizer.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(concurrency_tests shared_plans_test.cpp)
target_link_libraries(concurrency_tests PRIVATE colourconv::framebuffer GTest::gtest_main
                      colourconv_options)
gtest_discover_tests(concurrency_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS concurrency)
