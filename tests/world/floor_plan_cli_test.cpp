// `meander show` and `meander convert` from the outside: bad input exits non-zero and writes
// nothing; good input writes the same bytes every time.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "floor_plan_test_util.hpp"

namespace meander::world {
namespace {

namespace fs = std::filesystem;
using testing::ReadBytes;
using testing::ScratchDir;
using testing::WriteText;

const std::string kMeander = MEANDER_BINARY_DIR "/meander";

int RunMeander(const std::string& args, const fs::path& log) {
  const std::string cmd = kMeander + " " + args + " >" + (log / "stdout.txt").string() + " 2>" +
                          (log / "stderr.txt").string();
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool EmptyOrAbsent(const fs::path& p) { return !fs::exists(p) || (fs::is_directory(p) && fs::is_empty(p)); }

class PlanCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kMeander)) GTEST_SKIP() << kMeander << " not built";
    dir_ = ScratchDir();
    fs::create_directories(dir_ / "log");
  }
  fs::path dir_;
};

TEST_F(PlanCli, BadInputExitsNonZeroAndWritesNothing) {
  const std::string bad_yaml = WriteText(dir_ / "bad.yaml", "image: room.pgm\nresolution: -1\norigin: [0, 0]\n");
  const std::string no_image = WriteText(dir_ / "noimg.yaml",
                                         "image: gone.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                         "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const std::string docked = WriteText(dir_ / "dock.yaml", "rooms:\n  - {name: r, rect: [0, 0, 2, 2]}\ndock: [-1, 1, 0]\n");
  const std::string image = WriteText(dir_ / "plain.png", testing::Png(2, 2, 0, {255, 255, 255, 255}));
  int k = 0;
  for (const std::string& plan : {bad_yaml, no_image, docked, (dir_ / "missing.yaml").string(), image}) {
    SCOPED_TRACE(plan);
    const fs::path out_dir = dir_ / ("out" + std::to_string(k++));
    EXPECT_EQ(RunMeander("show " + plan + " --out " + (out_dir / "plan.png").string(), dir_ / "log"), 2);
    EXPECT_TRUE(EmptyOrAbsent(out_dir));
    const std::string err = ReadBytes(dir_ / "log" / "stderr.txt");
    EXPECT_NE(err.find(plan), std::string::npos) << err;
    EXPECT_EQ(RunMeander("convert " + plan + " --out " + out_dir.string(), dir_ / "log"), 2);
    EXPECT_TRUE(EmptyOrAbsent(out_dir));
  }
}

TEST_F(PlanCli, ShowAndConvertWriteTheSameBytesTwice) {
  const std::string plan = MEANDER_SOURCE_DIR "/floorplans/studio.yaml";
  ASSERT_EQ(RunMeander("show " + plan + " --out " + (dir_ / "a.png").string(), dir_ / "log"), 0);
  ASSERT_EQ(RunMeander("show " + plan + " --out " + (dir_ / "b.png").string(), dir_ / "log"), 0);
  EXPECT_EQ(ReadBytes(dir_ / "a.png"), ReadBytes(dir_ / "b.png"));
  EXPECT_GT(ReadBytes(dir_ / "a.png").size(), 1000u);
  ASSERT_EQ(RunMeander("convert " + plan + " --out " + (dir_ / "c1").string(), dir_ / "log"), 0);
  ASSERT_EQ(RunMeander("convert " + plan + " --out " + (dir_ / "c2").string(), dir_ / "log"), 0);
  EXPECT_EQ(ReadBytes(dir_ / "c1" / "studio.yaml"), ReadBytes(dir_ / "c2" / "studio.yaml"));
  EXPECT_EQ(ReadBytes(dir_ / "c1" / "studio.png"), ReadBytes(dir_ / "c2" / "studio.png"));
  // The converted plan is itself a plan.
  ASSERT_EQ(RunMeander("show " + (dir_ / "c1" / "studio.yaml").string() + " --out " + (dir_ / "c.png").string(), dir_ / "log"), 0);
  // A plain image needs --resolution; with it, it converts.
  const std::string image = WriteText(dir_ / "plain.png", testing::Png(3, 3, 0, std::vector<uint8_t>(9, 255)));
  EXPECT_EQ(RunMeander("convert " + image + " --resolution 0.05 --out " + (dir_ / "img" / "plain.yaml").string(), dir_ / "log"), 0);
  EXPECT_TRUE(fs::exists(dir_ / "img" / "plain.png"));
}

}  // namespace
}  // namespace meander::world
