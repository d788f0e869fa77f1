# Helpers shared by every layer's CMakeLists.

# Warnings are errors for swath's own code, never for a consumer of the installed package.
function(swath_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endfunction()

# A layer library: swath_<layer>, aliased swath::<layer>, sources from <layer>/src,
# public headers from <layer>/include/swath. The sources are globbed so that adding a file to
# a layer is adding a file, nothing else.
function(swath_add_layer layer)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/include/swath/*.h")
  add_library(swath_${layer} ${sources} ${headers})
  add_library(swath::${layer} ALIAS swath_${layer})
  set_target_properties(swath_${layer} PROPERTIES EXPORT_NAME ${layer} OUTPUT_NAME swath_${layer}
                        LINKER_LANGUAGE CXX)
  target_include_directories(swath_${layer} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_compile_features(swath_${layer} PUBLIC cxx_std_20)
  swath_set_warnings(swath_${layer})
endfunction()
