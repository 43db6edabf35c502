// Build-time tool: dlmsim_urdf2mjcf IN.urdf OUT.xml — writes the robot MJCF atomically.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/error.h"
#include "plant/urdf_to_mjcf.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: dlmsim_urdf2mjcf IN.urdf OUT.xml\n";
    return dlmsim::kExitInput;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << argv[1] << ": cannot open\n";
    return dlmsim::kExitInput;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    const std::string xml = dlmsim::plant::UrdfToMjcf(ss.str(), argv[1], {});
    const std::string tmp = std::string(argv[2]) + ".tmp";
    {
      std::ofstream out(tmp);
      out << xml;
      if (!out) {
        std::cerr << argv[2] << ": cannot write\n";
        return dlmsim::kExitInput;
      }
    }
    if (std::rename(tmp.c_str(), argv[2]) != 0) {
      std::cerr << argv[2] << ": cannot rename into place\n";
      return dlmsim::kExitInput;
    }
  } catch (const dlmsim::InputError& e) {
    std::cerr << e.what() << "\n";
    return dlmsim::kExitInput;
  }
  return 0;
}
