// `meander render` from the outside: the same command writes the same bytes, the image has the
// requested size, and bad poses exit with status 2 and write nothing.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "meander/io/image_io.hpp"

namespace meander::world {
namespace {

namespace fs = std::filesystem;

const std::string kMeander = MEANDER_BINARY_DIR "/meander";
const std::string kPlan = MEANDER_SOURCE_DIR "/floorplans/apartment_a.yaml";

class RenderCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kMeander)) GTEST_SKIP() << kMeander << " not built";
    if (!fs::exists(kPlan)) GTEST_SKIP() << kPlan << " missing";
    dir_ = fs::temp_directory_path() /
           ("meander_render_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  int Run(const std::string& args) {
    const std::string cmd = kMeander + " render " + args + " >" + (dir_ / "stdout.txt").string() + " 2>" +
                            (dir_ / "stderr.txt").string();
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string Read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path dir_;
};

TEST_F(RenderCommand, SameCommandTwiceWritesIdenticalBytes) {
  const std::string a = (dir_ / "a.png").string(), b = (dir_ / "b.png").string();
  ASSERT_EQ(Run(kPlan + " --pose 3.0,1.6,0.4 --out " + a), 0) << Read(dir_ / "stderr.txt");
  ASSERT_EQ(Run(kPlan + " --pose 3.0,1.6,0.4 --out " + b), 0) << Read(dir_ / "stderr.txt");
  EXPECT_EQ(Read(a), Read(b));
  const io::GrayImage img = io::ReadGrayImage(a);
  EXPECT_EQ(img.width, 360);
  EXPECT_EQ(img.height, 30);
}

TEST_F(RenderCommand, SizeFlagsConfigAndScale) {
  const std::string out = (dir_ / "v.png").string();
  ASSERT_EQ(Run(kPlan + " --width 180 --height 48 --scale 2 --out " + out), 0) << Read(dir_ / "stderr.txt");  // dock pose
  io::GrayImage img = io::ReadGrayImage(out);
  EXPECT_EQ(img.width, 360);
  EXPECT_EQ(img.height, 96);
  ASSERT_EQ(Run(kPlan + " --set renderer.height=60 --out " + out), 0) << Read(dir_ / "stderr.txt");
  img = io::ReadGrayImage(out);
  EXPECT_EQ(img.height, 60);
}

TEST_F(RenderCommand, BadPosesExitTwoAndWriteNothing) {
  const fs::path out = dir_ / "sub" / "v.png";
  for (const std::string pose : {"--pose 1,2", "--pose a,b,c", "--pose 50,1,0", "--pose -0.2,1.0,0", "--pose 1,2,3,4"}) {
    SCOPED_TRACE(pose);
    EXPECT_EQ(Run(kPlan + " " + pose + " --out " + out.string()), 2);
    EXPECT_FALSE(fs::exists(out));
    EXPECT_NE(Read(dir_ / "stderr.txt").find("--pose"), std::string::npos) << Read(dir_ / "stderr.txt");
  }
  EXPECT_EQ(Run(kPlan + " --set renderer.samples_azimuth=0 --out " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace meander::world
