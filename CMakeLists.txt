# rsrkit's compiled modules, built by scikit-build-core (pyproject.toml) on Pinocchio's own
# CMake config: the compile definitions that fix the layout of Pinocchio's types come from
# its targets, not from a hand-kept list.
#
# Each module is one rsrkit_module() block below, built next to its Python package. Every
# module has a one-line BUILD_STATUS that rsrkit reads when the module does not load
# (src/rsrkit/_native.py): written here as "not built: ..." before anything can fail, and
# replaced by "built against ..." once the module is linked. When the build fails anyway
# (no compiler, a compile error), scikit-build-core retries without CMake and installs
# pure Python with these lines (pyproject.toml, [[tool.scikit-build.overrides]]).
# RSRKIT_BUILD_NATIVE=0 in the environment skips the build (no compiler needed).
#
# By hand, outside pip (the venv's python, with pybind11, cmeel-eigen and pin installed):
#   cmake -S . -B build/dev -G Ninja -DPython_EXECUTABLE="$(which python)"
#   cmake --build build/dev -j 2
cmake_minimum_required(VERSION 3.18)

# Where the status lines go: in an in-place build (the editable install, pyproject.toml's
# editable.mode) next to the module in the source tree; otherwise under build/, where the
# pure-Python retry finds them (it runs no CMake: pyproject.toml force-includes them), so
# two wheel builds at once from one source tree would share them.
if(CMAKE_BINARY_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(RSRKIT_IN_PLACE ON)
else()
  set(RSRKIT_IN_PLACE OFF)
endif()

# rsrkit_module(NAME DIR folder SOURCES file... [INCLUDES folder...] [LIBS target...]
#               [OPTIONS flag...] [AGAINST package...])
# declares the pybind11 module NAME of the Python package in DIR (under the source tree),
# built from SOURCES (in DIR) with the include folders INCLUDES (under the source tree,
# besides DIR), linked to LIBS, compiled with OPTIONS; its status line names the AGAINST
# packages' versions. Declared here, before anything can fail, with the status of a build
# that did not finish (and no module of an earlier in-place build left to load in its
# place); built by rsrkit_add_modules() once the dependencies are found.
function(rsrkit_module name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "DIR" "SOURCES;INCLUDES;LIBS;OPTIONS;AGAINST")
  set_property(GLOBAL APPEND PROPERTY RSRKIT_MODULES ${name})
  foreach(key IN ITEMS DIR SOURCES INCLUDES LIBS OPTIONS AGAINST)
    set_property(GLOBAL PROPERTY RSRKIT_${name}_${key} "${ARG_${key}}")
  endforeach()
  if(RSRKIT_IN_PLACE)
    set(status "${CMAKE_SOURCE_DIR}/${ARG_DIR}/BUILD_STATUS")
    file(GLOB old "${CMAKE_SOURCE_DIR}/${ARG_DIR}/${name}*.so")
    if(old)
      file(REMOVE ${old})
    endif()
  else()
    set(status "${CMAKE_SOURCE_DIR}/build/native-status/${name}")
    string(REGEX REPLACE "^src/" "" destination "${ARG_DIR}")
    install(FILES "${status}" DESTINATION "${destination}" RENAME BUILD_STATUS)
  endif()
  set_property(GLOBAL PROPERTY RSRKIT_${name}_STATUS "${status}")
  if("$ENV{RSRKIT_BUILD_NATIVE}" STREQUAL "0")
    file(WRITE "${status}" "not built: RSRKIT_BUILD_NATIVE=0 at install time\n")
  else()
    file(WRITE "${status}" "not built: the C++ build failed at install time (no C++ \
compiler, or a missing dependency or compile error: `pip install -v` shows it)\n")
  endif()
endfunction()

# -- the modules --------------------------------------------------------------------------
# The forward-kinematics engine: Pinocchio (its default library and compile definitions),
# Boost.Python.
rsrkit_module(_fk_engine
  DIR src/rsrkit/core/solve/native
  SOURCES fk_module.cpp
  LIBS pinocchio::pinocchio_default rsrkit_boost_python
  # -O3: its short band-solve loops vectorised, a batch row 5 % fewer instructions and
  # 4-5 % less time than -O2 (callgrind, and side by side); no errno: sin and cos share a
  # sincos (IEEE semantics unchanged: no -ffast-math)
  OPTIONS -O3 -fno-math-errno
  AGAINST pinocchio)

# The simulation loop: Pinocchio's constraint dynamics and the forward-kinematics engine's
# loop residuals and Jacobian (fk_engine.hpp), Boost.Python.
rsrkit_module(_sim_engine
  DIR src/rsrkit/core/dynamics/native
  SOURCES sim_module.cpp
  INCLUDES src/rsrkit/core/solve/native
  LIBS pinocchio::pinocchio_default rsrkit_boost_python
  OPTIONS -O3 -fno-math-errno
  AGAINST pinocchio)

# The 3-RSR family's batch kernels: Eigen and pybind11 only.
rsrkit_module(_kernels
  DIR src/rsrkit/rsr/native
  SOURCES kernels_module.cpp
  # predictor.hpp: the plain-C interface its compiled prediction hands the engine
  INCLUDES src/rsrkit/core/solve/native
  LIBS Eigen3::Eigen -pthread  # its thread pool
  OPTIONS -O3 -fno-math-errno -pthread  # no errno: sin and cos of one angle share a sincos
  AGAINST Eigen3 pybind11)

project(rsrkit LANGUAGES NONE)
if("$ENV{RSRKIT_BUILD_NATIVE}" STREQUAL "0")
  message(STATUS "rsrkit: RSRKIT_BUILD_NATIVE=0: no compiled modules, rsrkit runs Python")
  return()
endif()
enable_language(CXX)

# -- dependencies -------------------------------------------------------------------------
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)

# The pip wheels' CMake configs: pybind11's under its package, Pinocchio's, Eigen's and
# Boost's under the cmeel prefix of the environment that builds (pip's isolated build
# environment, or the venv with --no-build-isolation), which `python -m cmeel cmake` lists.
execute_process(
  COMMAND "${Python_EXECUTABLE}" -m pybind11 --cmakedir
  OUTPUT_VARIABLE pybind11_cmakedir OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
execute_process(
  COMMAND "${Python_EXECUTABLE}" -m cmeel cmake
  OUTPUT_VARIABLE cmeel_prefixes ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE
  COMMAND_ERROR_IS_FATAL ANY)
cmake_path(CONVERT "${cmeel_prefixes}" TO_CMAKE_PATH_LIST cmeel_prefixes NORMALIZE)
list(PREPEND CMAKE_PREFIX_PATH ${cmeel_prefixes})
set(pybind11_DIR "${pybind11_cmakedir}")

set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)
set(Boost_NO_WARN_NEW_VERSIONS ON)  # CMake's FindBoost predates the wheels' Boost
find_package(pinocchio CONFIG REQUIRED)
# Boost.Python: the pin.Model and pin.SE3 objects cross through Pinocchio's converters.
set(boost_python python${Python_VERSION_MAJOR}${Python_VERSION_MINOR})
find_package(Boost REQUIRED COMPONENTS ${boost_python})
add_library(rsrkit_boost_python INTERFACE)  # Boost.Python of the Python that builds
target_link_libraries(rsrkit_boost_python INTERFACE Boost::${boost_python})

# Every flag is the module's own (rsrkit_module's OPTIONS): the build type only adds NDEBUG.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-DNDEBUG")
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Where the module finds libpinocchio_default and libboost_python at run time: in an
# installed wheel the module sits at site-packages/rsrkit/<4 folders>/ and the cmeel
# libraries at site-packages/cmeel.prefix/lib, so a path relative to the module ($ORIGIN on
# Linux, @loader_path on macOS) holds wherever the environment is. An editable install runs
# the module from the source tree, so it also gets the absolute folder of the environment
# it is installed into. (Python imports pinocchio first, which loads the library already;
# the path matters for a module imported on its own.)
if(APPLE)
  set(rsrkit_origin "@loader_path")
else()
  set(rsrkit_origin "$ORIGIN")
endif()
set(RSRKIT_RPATH "${rsrkit_origin}/../../../../cmeel.prefix/lib")
if(SKBUILD_STATE STREQUAL "editable" OR NOT SKBUILD)
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -c
            "import sysconfig; print(sysconfig.get_paths()['platlib'])"
    OUTPUT_VARIABLE target_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND RSRKIT_RPATH "${target_platlib}/cmeel.prefix/lib")
endif()

# -- building the modules declared above ----------------------------------------------
get_property(modules GLOBAL PROPERTY RSRKIT_MODULES)
foreach(name IN LISTS modules)
  foreach(key IN ITEMS DIR SOURCES INCLUDES LIBS OPTIONS AGAINST STATUS)
    get_property(${key} GLOBAL PROPERTY RSRKIT_${name}_${key})
  endforeach()
  list(TRANSFORM SOURCES PREPEND "${CMAKE_SOURCE_DIR}/${DIR}/")
  list(TRANSFORM INCLUDES PREPEND "${CMAKE_SOURCE_DIR}/")
  pybind11_add_module(${name} MODULE NO_EXTRAS ${SOURCES})  # no LTO: OPTIONS are all
  target_include_directories(${name} PRIVATE "${CMAKE_SOURCE_DIR}/${DIR}" ${INCLUDES})
  target_link_libraries(${name} PRIVATE ${LIBS})
  target_compile_options(${name} PRIVATE ${OPTIONS})
  set_target_properties(${name} PROPERTIES
    INSTALL_RPATH "${RSRKIT_RPATH}"
    BUILD_WITH_INSTALL_RPATH ON  # an in-place module is never installed: the same path
    INSTALL_RPATH_USE_LINK_PATH OFF)
  if(RSRKIT_IN_PLACE)
    # The editable install imports the module from its source folder.
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                                             "${CMAKE_SOURCE_DIR}/${DIR}$<0:>")
  else()
    string(REGEX REPLACE "^src/" "" destination "${DIR}")
    install(TARGETS ${name} LIBRARY DESTINATION "${destination}")
  endif()
  # The status line, once the module is linked.
  set(against "")
  foreach(package IN LISTS AGAINST)
    list(APPEND against "${package} ${${package}_VERSION}")
  endforeach()
  list(JOIN against " and " against)
  set(built "${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/${name}.dir/BUILD_STATUS")
  file(WRITE "${built}"
    "built against ${against} by CMake with ${CMAKE_CXX_COMPILER_ID} "
    "${CMAKE_CXX_COMPILER_VERSION}\n")
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND "${CMAKE_COMMAND}" -E copy "${built}" "${STATUS}" VERBATIM)
endforeach()

# -- the benchmark's C++ limit (benchmarks/fk_speed.py; not part of the install) ----------
# The engine in a standalone program, compiled like _fk_engine (plus Boost.Serialization,
# through Pinocchio's targets, to load the model).
option(RSRKIT_FK_LIMIT "build benchmarks/native/fk_limit.cpp" OFF)
if(RSRKIT_FK_LIMIT)
  add_executable(fk_limit EXCLUDE_FROM_ALL benchmarks/native/fk_limit.cpp)
  target_include_directories(fk_limit PRIVATE
    "${CMAKE_SOURCE_DIR}/src/rsrkit/core/solve/native"
    # a benchmark, not the core: it plugs the 3-RSR prediction (stack_kernels.hpp) in
    "${CMAKE_SOURCE_DIR}/src/rsrkit/rsr/native")
  target_link_libraries(fk_limit PRIVATE pinocchio::pinocchio_default)
  # _fk_engine's own options (one place for them): it was -O2 without -fno-math-errno,
  # about 5 % slower than the extension it stands for
  get_property(limit_options GLOBAL PROPERTY RSRKIT__fk_engine_OPTIONS)
  target_compile_options(fk_limit PRIVATE ${limit_options})
endif()
