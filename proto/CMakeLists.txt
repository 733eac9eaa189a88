# The wire contract, compiled into the build tree (generated code never goes into git). Python's
# copy is generated when the package python/ is installed (python/setup.py).
add_library(bipedevo_proto STATIC bipedevo/v2/bipedevo.proto)
add_library(bipedevo::proto ALIAS bipedevo_proto)
protobuf_generate(TARGET bipedevo_proto LANGUAGE cpp IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(bipedevo_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(bipedevo_proto PUBLIC protobuf::libprotobuf)
