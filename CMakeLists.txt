cmake_minimum_required(VERSION 3.25)
project(dlmsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra -Werror)

option(DLMSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(DLMSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # UBSan checks our code, not the third-party templates it inlines (cmake/ubsan_ignore.txt).
    add_compile_options(-fsanitize-ignorelist=${CMAKE_SOURCE_DIR}/cmake/ubsan_ignore.txt)
  endif()
endif()
option(DLMSIM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang++; see tools/fuzz)" OFF)

# Debian's mujocoConfig.cmake lists /usr/include/libqhull_r as an include directory of the
# target without depending on libqhull-dev; define the target from the header and library.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(mujoco::mujoco UNKNOWN IMPORTED)
set_target_properties(mujoco::mujoco PROPERTIES IMPORTED_LOCATION ${MUJOCO_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${MUJOCO_INCLUDE_DIR})
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

set(DLMSIM_MODEL_DIR ${CMAKE_BINARY_DIR}/models)
set(DLMSIM_URDF ${CMAKE_SOURCE_DIR}/models/satyrr.urdf)

# --- libraries, one per room (src/<room>/CMakeLists.txt) ----------------------------------
add_subdirectory(src)

# --- models: the robot MJCF is generated from the URDF at build time ------------------------

set(SCENE_FILES scene_box.xml scene_carry.xml hmi.xml)
set(MODEL_OUTPUTS ${DLMSIM_MODEL_DIR}/satyrr.xml)
foreach(f ${SCENE_FILES})
  add_custom_command(OUTPUT ${DLMSIM_MODEL_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${DLMSIM_MODEL_DIR}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_SOURCE_DIR}/models/${f} ${DLMSIM_MODEL_DIR}/${f}
    DEPENDS ${CMAKE_SOURCE_DIR}/models/${f}
    COMMENT "Copying models/${f}")
  list(APPEND MODEL_OUTPUTS ${DLMSIM_MODEL_DIR}/${f})
endforeach()
add_custom_command(OUTPUT ${DLMSIM_MODEL_DIR}/satyrr.xml
  COMMAND ${CMAKE_COMMAND} -E make_directory ${DLMSIM_MODEL_DIR}
  COMMAND dlmsim_urdf2mjcf ${DLMSIM_URDF} ${DLMSIM_MODEL_DIR}/satyrr.xml
  DEPENDS dlmsim_urdf2mjcf ${DLMSIM_URDF}
  COMMENT "Generating the MuJoCo robot from models/satyrr.urdf")
add_custom_target(dlmsim_models ALL DEPENDS ${MODEL_OUTPUTS})
add_dependencies(dlmsim dlmsim_models)

# --- tests ---------------------------------------------------------------------------------
option(DLMSIM_TESTS "Build the test suite" ON)
if(DLMSIM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
