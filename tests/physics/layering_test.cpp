// The physics layer knows nothing of experiments, files, control, plants, the loop or pictures:
// the experiment holds its world spec (world_spec.hpp), the models layer reads the robot model
// file (robot_body.hpp is its physical half). This reads every physics source for the includes
// that would break that.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

TEST(Layering, PhysicsIncludesNothingFromTheLayersAboveIt) {
  const fs::path root(POLYFORM_SOURCE_DIR);
  const std::vector<std::string> forbidden{"polyform/experiment/", "polyform/models/", "polyform/sim/",
                                           "polyform/render/",     "polyform/sweep/",  "polyform/control/",
                                           "polyform/json/",       "nlohmann/"};
  int files = 0;
  for (const fs::path& dir : {root / "src/physics", root / "include/polyform/physics"}) {
    for (const auto& entry : fs::directory_iterator(dir)) {
      std::ifstream in(entry.path());
      ++files;
      for (std::string line; std::getline(in, line);) {
        if (!line.starts_with("#include")) continue;
        for (const auto& f : forbidden) EXPECT_EQ(line.find(f), std::string::npos) << entry.path() << ": " << line;
      }
    }
  }
  EXPECT_GT(files, 10);
}

}  // namespace
