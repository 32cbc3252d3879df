# rovercosim_library(NAME SOURCES file... [PUBLIC dep...] [PRIVATE dep...])
# One library of the project: target rovercosim_NAME, alias rovercosim::NAME, public headers in
# the calling folder's include/, the project's warnings on its own sources. tests/layout reads
# these calls to check that dependencies point down the layers (docs/architecture.md).
function(rovercosim_library name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;PUBLIC;PRIVATE")
  add_library(rovercosim_${name} ${ARG_SOURCES})
  add_library(rovercosim::${name} ALIAS rovercosim_${name})
  target_include_directories(rovercosim_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(rovercosim_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} rovercosim_warnings)
  target_compile_features(rovercosim_${name} PUBLIC cxx_std_20)
endfunction()
