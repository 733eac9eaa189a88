# The wire contract, compiled into the build tree (generated code never goes into git).
add_library(bipedevo_proto STATIC bipedevo/v2/bipedevo.proto)
add_library(bipedevo::proto ALIAS bipedevo_proto)
protobuf_generate(TARGET bipedevo_proto LANGUAGE cpp IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(bipedevo_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(bipedevo_proto PUBLIC protobuf::libprotobuf)

# The same contract for Python (python/bipedevo_client.py imports it from here):
# build/python/bipedevo/v2/bipedevo_pb2.py.
set(BIPEDEVO_PYTHON_OUT ${CMAKE_BINARY_DIR}/python)
add_custom_command(
  OUTPUT ${BIPEDEVO_PYTHON_OUT}/bipedevo/v2/bipedevo_pb2.py
  COMMAND ${CMAKE_COMMAND} -E make_directory ${BIPEDEVO_PYTHON_OUT}
  COMMAND protobuf::protoc --python_out=${BIPEDEVO_PYTHON_OUT} -I ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/bipedevo/v2/bipedevo.proto
  DEPENDS bipedevo/v2/bipedevo.proto
  COMMENT "Generating the Python wire module")
add_custom_target(bipedevo_proto_python ALL DEPENDS ${BIPEDEVO_PYTHON_OUT}/bipedevo/v2/bipedevo_pb2.py)
