cmake_minimum_required(VERSION 3.22)
project(cdecom VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Exact collision detection for multi-section constant-curvature continuum arms")

# Release by default: the benchmarks are the product's measurements.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(CDECOM_WERROR "Treat warnings in the project's own code as errors (CI turns this on)" OFF)
option(CDECOM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CDECOM_CORE_ONLY "Build only the Eigen-only core library (for linking into planners)" OFF)

include(GNUInstallDirs)
include(cmake/cdecom_warnings.cmake)

# ---- dependencies, all from Debian 12 packages (scripts/setup installs them) -------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(CDECOM_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()

if(NOT CDECOM_CORE_ONLY)
  find_package(assimp 5.2 REQUIRED)
  find_package(nlohmann_json 3.10 REQUIRED)
  find_package(TBB REQUIRED)
  find_package(fcl 0.7 REQUIRED)
  find_package(CGAL 5.5 REQUIRED)
  find_package(PkgConfig REQUIRED)
  # Bullet's CMake config is broken on Debian; its double-precision build is only reachable by pkg-config.
  pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64>=3.24)
  pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode>=0.16)
  find_package(benchmark REQUIRED)
  message(STATUS "cdecom dependencies: Eigen ${Eigen3_VERSION}, assimp ${assimp_VERSION}, "
                 "nlohmann_json ${nlohmann_json_VERSION}, TBB ${TBB_VERSION}, FCL ${fcl_VERSION}, "
                 "CGAL ${CGAL_VERSION}, Bullet ${BULLET_VERSION} (float64), ODE ${ODE_VERSION}, "
                 "benchmark ${benchmark_VERSION}")
endif()

# ---- robustness builds (issue 16): sanitizers for the test suite, libFuzzer targets -------------
# Each in its own build directory: build-asan (.ci/run), build-fuzz (scripts/fuzz).
option(CDECOM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CDECOM_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; implies the sanitizers)" OFF)
if(CDECOM_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CDECOM_FUZZ=ON needs clang (libFuzzer): configure with CXX=clang++ (Debian package clang)")
endif()
if(CDECOM_SANITIZE OR CDECOM_FUZZ)
  # Every UB report stops the program, so a test or fuzz run cannot pass over one.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CDECOM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link
                      -fsanitize-coverage-ignorelist=${PROJECT_SOURCE_DIR}/tests/fuzz/coverage-ignorelist.txt)
endif()

# Where scripts/fetch-datasets caches the paper's meshes (ignored by git).
set(CDECOM_DATASET_CACHE "${PROJECT_SOURCE_DIR}/datasets/cache" CACHE PATH "Fetched dataset folder")

add_subdirectory(core)
if(NOT CDECOM_CORE_ONLY)
  add_subdirectory(io)
  add_subdirectory(baselines)
  add_subdirectory(planning)
  add_subdirectory(groundtruth)
  add_subdirectory(apps)
  add_subdirectory(benchmarks)
endif()

# ---- Python bindings (python/): pybind11 and NumPy from Debian, for /usr/bin/python3 ----------
# Forced: the python3 first on PATH may be a pyenv build that sees none of Debian's python3-*.
option(CDECOM_PYTHON "Build the Python module into build/python/cdecom (python/README.md)" ON)
if(NOT CDECOM_CORE_ONLY AND CDECOM_PYTHON)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python for the cdecom module" FORCE)
  find_package(pybind11 CONFIG REQUIRED)
  add_subdirectory(python)
endif()
if(CDECOM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CDECOM_FUZZ AND NOT CDECOM_CORE_ONLY)
  add_subdirectory(tests/fuzz)
endif()

# ---- install and export cdecom::core for find_package(cdecom) ----------------------------------
include(CMakePackageConfigHelpers)
install(TARGETS cdecom_core EXPORT cdecomTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY core/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT cdecomTargets NAMESPACE cdecom:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cdecom)
configure_package_config_file(cmake/cdecomConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cdecomConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cdecom)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cdecomConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cdecomConfig.cmake ${PROJECT_BINARY_DIR}/cdecomConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cdecom)

# ---- provenance for every generated table (scripts read build/provenance.json) ----------------
string(TOUPPER "${CMAKE_BUILD_TYPE}" _cdecom_bt)
set(CDECOM_PROVENANCE_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_cdecom_bt}}")
configure_file(cmake/provenance.json.in ${PROJECT_BINARY_DIR}/provenance.json @ONLY)
