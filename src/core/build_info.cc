#include "core/build_info.h"

namespace dlmsim {

const BuildInfo& ThisBuild() {
  static const BuildInfo kInfo{DLMSIM_SOURCE_DIR, DLMSIM_MODEL_DIR,  DLMSIM_URDF_PATH,
                               DLMSIM_VERSION,    DLMSIM_BUILD_TYPE, DLMSIM_CXX_FLAGS};
  return kInfo;
}

}  // namespace dlmsim
