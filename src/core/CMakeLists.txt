add_library(dlmsim_core STATIC error.cc schema.cc output.cc build_info.cc utf8.cc progress_line.cc nearest_name.cc)
# The build's paths, version and flags, on the one file that reports them (core/build_info.h).
string(TOUPPER "${CMAKE_BUILD_TYPE}" DLMSIM_BUILD_TYPE_UPPER)
set_source_files_properties(build_info.cc PROPERTIES COMPILE_DEFINITIONS
  "DLMSIM_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";DLMSIM_MODEL_DIR=\"${DLMSIM_MODEL_DIR}\";DLMSIM_URDF_PATH=\"${DLMSIM_URDF}\";DLMSIM_VERSION=\"${PROJECT_VERSION}\";DLMSIM_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";DLMSIM_CXX_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${DLMSIM_BUILD_TYPE_UPPER}}\"")
target_include_directories(dlmsim_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dlmsim_core PUBLIC yaml-cpp)
