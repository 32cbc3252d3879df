# Protobuf schemas: scenario files (with the validation options) and telemetry. Generated into
# the build tree, one static library each.
find_package(Protobuf REQUIRED)
set(_rovercosim_proto_out ${CMAKE_CURRENT_BINARY_DIR}/proto)
file(MAKE_DIRECTORY ${_rovercosim_proto_out})
# telemetry.proto is telemetry.proto.in with the step topics' messages printed from the field
# lists of messages/ (rovercosim_schema).
set(_rovercosim_proto_gen ${CMAKE_CURRENT_BINARY_DIR}/schema)
file(MAKE_DIRECTORY ${_rovercosim_proto_gen})
add_custom_command(
  OUTPUT ${_rovercosim_proto_gen}/telemetry.proto
  COMMAND rovercosim_schema proto ${CMAKE_CURRENT_SOURCE_DIR}/telemetry.proto.in ${_rovercosim_proto_gen}/telemetry.proto
  DEPENDS rovercosim_schema ${CMAKE_CURRENT_SOURCE_DIR}/telemetry.proto.in
  COMMENT "telemetry.proto from the field lists"
  VERBATIM)

# rovercosim_proto_library(NAME [PRINTED] file.proto...): target rovercosim_NAME, alias
# rovercosim::NAME. PRINTED: the files are printed into the build tree at build time; protoc finds
# them through their own folder (APPEND_PATH), and their outputs land directly in the proto folder.
function(rovercosim_proto_library name)
  cmake_parse_arguments(ARG "PRINTED" "" "" ${ARGN})
  set(_append)
  if(ARG_PRINTED)
    set(_append APPEND_PATH)
  endif()
  add_library(rovercosim_${name} STATIC ${ARG_UNPARSED_ARGUMENTS})
  add_library(rovercosim::${name} ALIAS rovercosim_${name})
  protobuf_generate(TARGET rovercosim_${name} LANGUAGE cpp ${_append}
    IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} PROTOC_OUT_DIR ${_rovercosim_proto_out})
  target_include_directories(rovercosim_${name} PUBLIC ${_rovercosim_proto_out})
  target_link_libraries(rovercosim_${name} PUBLIC protobuf::libprotobuf)
  set_target_properties(rovercosim_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

rovercosim_proto_library(scenario_proto options.proto scenario.proto)
# Telemetry schemas of the MCAP recordings (logger/, `rovercosim telemetry`, replay).
rovercosim_proto_library(telemetry_proto PRINTED ${_rovercosim_proto_gen}/telemetry.proto)
# Foxglove's published schemas for the 3D scene of a recording or a live view (foxglove.SceneUpdate,
# foxglove.FrameTransforms and what they import): a copy, see idl/foxglove/README.md.
file(GLOB _rovercosim_foxglove_protos CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/*.proto)
rovercosim_proto_library(foxglove_proto ${_rovercosim_foxglove_protos})
