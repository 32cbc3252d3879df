# Cross-component tests. Each sub-folder registers its own CTest tests.

# What the script tests of a folder pass their scripts (macro: it sets the calling folder's
# variables): _d the folder, _scen the shipped scenarios, _work a work folder in the build tree,
# _exe the rovercosim executable.
macro(rovercosim_script_test_paths)
  set(_d ${CMAKE_CURRENT_SOURCE_DIR})
  set(_scen ${PROJECT_SOURCE_DIR}/scenarios)
  set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
  set(_exe $<TARGET_FILE:rovercosim>)
endmacro()
file(GLOB _rovercosim_test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _rovercosim_test_dirs)
foreach(_dir IN LISTS _rovercosim_test_dirs)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${_dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()
