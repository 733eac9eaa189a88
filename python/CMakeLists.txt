# The Python package, installed editable into build/venv (its own pip and setuptools, Debian's numpy,
# matplotlib, zmq, protobuf and DEAP through --system-site-packages): build/venv/bin/bipedevo runs the
# study commands of this checkout, build/venv/bin/python imports bipedevo. Re-installed when the
# package's metadata or the wire contract changes (installing generates bipedevo/v2/bipedevo_pb2.py).
set(BIPEDEVO_VENV ${PROJECT_BINARY_DIR}/venv)
set(BIPEDEVO_VENV ${BIPEDEVO_VENV} PARENT_SCOPE)
set(BIPEDEVO_VENV_PYTHON ${BIPEDEVO_VENV}/bin/python PARENT_SCOPE)
add_custom_command(
  OUTPUT ${BIPEDEVO_VENV}/installed.stamp
  COMMAND /usr/bin/python3 -m venv --system-site-packages ${BIPEDEVO_VENV}
  COMMAND ${BIPEDEVO_VENV}/bin/pip install --quiet --no-build-isolation --no-deps --editable ${CMAKE_CURRENT_SOURCE_DIR}
  COMMAND ${CMAKE_COMMAND} -E touch ${BIPEDEVO_VENV}/installed.stamp
  DEPENDS pyproject.toml setup.py ${PROJECT_SOURCE_DIR}/proto/bipedevo/v2/bipedevo.proto
  COMMENT "Installing the Python package into build/venv")
add_custom_target(bipedevo_python ALL DEPENDS ${BIPEDEVO_VENV}/installed.stamp)
