# Protobuf schemas: scenario files (with the validation options) and telemetry. Generated into
# the build tree, one static library each.
find_package(Protobuf REQUIRED)
set(_rovercosim_proto_out ${CMAKE_CURRENT_BINARY_DIR}/proto)
file(MAKE_DIRECTORY ${_rovercosim_proto_out})

# rovercosim_proto_library(NAME file.proto...): target rovercosim_NAME, alias rovercosim::NAME.
function(rovercosim_proto_library name)
  add_library(rovercosim_${name} STATIC ${ARGN})
  add_library(rovercosim::${name} ALIAS rovercosim_${name})
  protobuf_generate(TARGET rovercosim_${name} LANGUAGE cpp
    IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} PROTOC_OUT_DIR ${_rovercosim_proto_out})
  target_include_directories(rovercosim_${name} PUBLIC ${_rovercosim_proto_out})
  target_link_libraries(rovercosim_${name} PUBLIC protobuf::libprotobuf)
  set_target_properties(rovercosim_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

rovercosim_proto_library(scenario_proto options.proto scenario.proto)
# Telemetry schemas of the MCAP recordings (logger/, `rovercosim telemetry`, replay).
rovercosim_proto_library(telemetry_proto telemetry.proto)
# Foxglove's published schemas for the 3D scene of a recording or a live view (foxglove.SceneUpdate,
# foxglove.FrameTransforms and what they import): a copy, see idl/foxglove/README.md.
file(GLOB _rovercosim_foxglove_protos CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/*.proto)
rovercosim_proto_library(foxglove_proto ${_rovercosim_foxglove_protos})
