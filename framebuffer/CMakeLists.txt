file(GLOB_RECURSE colourconv_framebuffer_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(colourconv_framebuffer ${colourconv_framebuffer_sources})
add_library(colourconv::framebuffer ALIAS colourconv_framebuffer)
target_include_directories(colourconv_framebuffer
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(colourconv_framebuffer PUBLIC colourconv::colour colourconv_options)
set_target_properties(colourconv_framebuffer PROPERTIES OUTPUT_NAME colourconv-framebuffer)
