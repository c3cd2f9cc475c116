# Installs the build PACKAGE_BINARY_DIR into PREFIX and imports the module from the installed
# folder PREFIX/MODULE_DIR (not from the build), running a small approximation with it.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${PACKAGE_BINARY_DIR}" --prefix "${PREFIX}"
                RESULT_VARIABLE status OUTPUT_QUIET)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${status}")
endif()
if(IS_ABSOLUTE "${MODULE_DIR}")
  set(folder "${MODULE_DIR}")
else()
  set(folder "${PREFIX}/${MODULE_DIR}")
endif()
file(GLOB installed "${folder}/developable*.so")
if(NOT installed)
  message(FATAL_ERROR "no developable*.so installed in ${folder}")
endif()
set(script [=[
import os, sys
import numpy as np
import developable
assert os.path.realpath(developable.__file__).startswith(os.path.realpath(sys.argv[1])), developable.__file__
# An octahedron: its six vertices have an angle defect of 2 pi - 4 pi / 3 = 2 pi / 3 each.
V = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
F = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
defects, statistics = developable.angle_defects(V, F)
assert np.allclose(defects, 2 * np.pi / 3), defects
V2, result = developable.developable_approximation(V, F, number_of_iterations=3)
assert result.number_of_iterations == 3 and V2.shape == V.shape
print("installed module", developable.__file__, developable.__version__)
]=])
execute_process(COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${folder}" "${PYTHON}" -c "${script}" "${folder}"
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the installed module does not import or run: ${status}")
endif()
