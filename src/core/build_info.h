// What and where this build is: the source tree (scenarios, results, tools), the generated
// MJCF models and the robot's URDF, and the version and compiler settings that summaries
// and baselines record. CMake sets them on build_info.cc alone, so no other file needs
// the build's macros (or a fallback for them).
#ifndef DLMSIM_CORE_BUILD_INFO_H_
#define DLMSIM_CORE_BUILD_INFO_H_

#include <string>

namespace dlmsim {

struct BuildInfo {
  std::string source_dir;  // the checkout this binary was built from
  std::string model_dir;   // generated MJCF scenes (build tree)
  std::string urdf_path;   // the robot description the models are generated from
  std::string version;     // project version
  std::string build_type;  // CMAKE_BUILD_TYPE
  std::string cxx_flags;   // compiler flags of that build type
};

const BuildInfo& ThisBuild();

}  // namespace dlmsim

#endif  // DLMSIM_CORE_BUILD_INFO_H_
