# Configures (once) and builds the test-only plugin of AbortHelper/ in BINARY, with the
# compilers, generator and ParaView of the calling build; run by FractureGui-abort-helper.
# usage: cmake -DSOURCE= -DBINARY= -DGENERATOR= -DMAKE_PROGRAM= -DC_COMPILER= -DCXX_COMPILER=
#              -DParaView_DIR= -P build_abort_helper.cmake
if (NOT EXISTS "${BINARY}/cmake_install.cmake")
  execute_process(
    COMMAND "${CMAKE_COMMAND}" -S "${SOURCE}" -B "${BINARY}" -G "${GENERATOR}"
            "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}" "-DCMAKE_C_COMPILER=${C_COMPILER}"
            "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DParaView_DIR=${ParaView_DIR}"
            -DCMAKE_BUILD_TYPE=Release
    RESULT_VARIABLE _result)
  if (_result)
    message(FATAL_ERROR "Configuring ${SOURCE} failed (${_result}).")
  endif ()
endif ()
# One job: the machine is shared; the build is five small files (about 10 s, once).
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${BINARY}" --parallel 1
  RESULT_VARIABLE _result)
if (_result)
  message(FATAL_ERROR "Building ${BINARY} failed (${_result}).")
endif ()
