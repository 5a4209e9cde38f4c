# The Python module's pytest suite (docs/python.md), run with the module's interpreter
# (Python_EXECUTABLE: Debian's /usr/bin/python3 and its pytest, numpy) from the build tree's
# package. Each file is one CTest test, label `python`; the tests run the program with an
# argument list to compare its JSON and CSV with the module's results.
set(_py_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "SKATEPROOF_EXE=$<TARGET_FILE:skateproof>"
            "MPLBACKEND=Agg")
foreach(t results errors long_calls)
  add_test(NAME python:${t}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python:${t} PROPERTIES LABELS python TIMEOUT 900 ENVIRONMENT "${_py_env}")
endforeach()

# The examples of examples/python, each run as a test; figures go to BUILD/out/python.
foreach(ex fig2 transversality_map sweep)
  add_test(NAME python:example-${ex}
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/${ex}.py
                   --out ${PROJECT_BINARY_DIR}/out/python
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python:example-${ex} PROPERTIES LABELS "python;examples" TIMEOUT 900
                       ENVIRONMENT "${_py_env}")
endforeach()
