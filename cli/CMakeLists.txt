configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp @ONLY)
add_executable(colourconv
  arguments.cpp
  compare_command.cpp
  composite_command.cpp
  convert_command.cpp
  delta_e_command.cpp
  describe_command.cpp
  facts.cpp
  gamut_command.cpp
  image_command.cpp
  list_command.cpp
  main.cpp
  message.cpp
  report.cpp
  spectrum_command.cpp)
target_include_directories(colourconv PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(colourconv PRIVATE colourconv::framebuffer colourconv::colour fmt::fmt
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
# The OpenImageIO module goes where the executable looks for it
# (framebuffer/CMakeLists.txt).
install(TARGETS colourconv RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(COLOURCONV_OIIO_MODULE)
  install(TARGETS colourconv_oiio LIBRARY DESTINATION ${COLOURCONV_MODULE_INSTALL_DIR})
endif()
