cmake_minimum_required(VERSION 3.22)
project(apibrm VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "API-BRM-epsilon: approximate policy iteration with epsilon-insensitive Bellman residual minimisation")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(APIBRM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(APIBRM_BUILD_BENCH "Build the benchmarks in bench/ (needs Google Benchmark and libsvm)" OFF)
option(APIBRM_BUILD_FUZZ "Build the libFuzzer targets in tests/fuzz/ (needs clang: the fuzz preset)" OFF)
option(APIBRM_BUILD_PYTHON "Build the Python module apibrm (python/) when Python 3, NumPy and pybind11 are found" ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenMP REQUIRED)  # core/parallel.cc (GCC's libgomp)
# Optional: `apibrm sweep` under mpirun (Boost.MPI over OpenMPI: libboost-mpi-dev, openmpi-bin).
find_package(Boost 1.74 QUIET COMPONENTS mpi serialization)
find_program(APIBRM_MPIRUN NAMES mpirun)
if(TARGET Boost::mpi AND APIBRM_MPIRUN)
  set(APIBRM_HAVE_MPI ON)
  message(STATUS "apibrm sweep: MPI with Boost.MPI (${APIBRM_MPIRUN})")
else()
  set(APIBRM_HAVE_MPI OFF)
  message(STATUS "apibrm sweep: no Boost.MPI found, local pool only")
endif()

# Optional: the Python module `import apibrm` (python/): Debian's python3-dev, python3-numpy and
# pybind11-dev. Debian's interpreter is preferred (a python3 earlier on PATH may lack NumPy).
if(APIBRM_BUILD_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 QUIET COMPONENTS Interpreter Development.Module NumPy)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
    set(APIBRM_HAVE_PYTHON ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static libraries are linked into the module
    message(STATUS "Python module apibrm: Python ${Python3_VERSION} (${Python3_EXECUTABLE}), NumPy ${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION}")
  else()
    set(APIBRM_HAVE_PYTHON OFF)
    message(STATUS "Python module apibrm: not built (needs python3-dev, python3-numpy and pybind11-dev)")
  endif()
endif()

# Warnings for our own targets only (never leaks into consumers of the installed package).
add_library(apibrm_warnings INTERFACE)
target_compile_options(apibrm_warnings INTERFACE
  $<BUILD_INTERFACE:$<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>>)

add_subdirectory(core)
add_subdirectory(config)
add_subdirectory(theory_checks)
add_subdirectory(experiments)
add_subdirectory(claims)
add_subdirectory(app)
if(APIBRM_HAVE_PYTHON)
  add_subdirectory(python)
endif()

if(APIBRM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(APIBRM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(APIBRM_BUILD_FUZZ AND NOT APIBRM_BUILD_TESTS)  # else tests/ adds it
  add_subdirectory(tests/fuzz)
endif()

# Installable, exported CMake package: find_package(apibrm) gives apibrm::core, apibrm::config and apibrm::theory.
include(CMakePackageConfigHelpers)
install(TARGETS apibrm_core apibrm_config apibrm_theory apibrm_warnings EXPORT apibrmTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/apibrm)
install(TARGETS apibrm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY core config theory_checks DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/apibrm
        FILES_MATCHING PATTERN "*.h")
install(EXPORT apibrmTargets NAMESPACE apibrm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/apibrm)
configure_package_config_file(cmake/apibrmConfig.cmake.in
  ${PROJECT_BINARY_DIR}/apibrmConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/apibrm)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/apibrmConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/apibrmConfig.cmake ${PROJECT_BINARY_DIR}/apibrmConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/apibrm)
