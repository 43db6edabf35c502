add_library(dlmsim_core STATIC error.cc schema.cc output.cc)
target_include_directories(dlmsim_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dlmsim_core PUBLIC yaml-cpp)
