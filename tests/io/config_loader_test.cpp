#include "meander/io/config_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "meander/core/error.hpp"

namespace meander::io {
namespace {

struct DemoOptions {
  int count = 100;
  double gain = 0.006;
  bool flag = false;
  std::string mode = "fbc";
  template <class V>
  void Visit(V& v) {
    v("count", count, 1, 1000, "a count");
    v("gain", gain, 0.0, 1.0, "a gain");
    v("flag", flag, "a flag");
    v("mode", mode, {"forward", "backward", "fbc"}, "a mode");
  }
};

class ConfigLoaderTest : public ::testing::Test {
 protected:
  // The files live in a folder of this process, removed after each test.
  void TearDown() override { std::filesystem::remove_all(Dir()); }
  static std::filesystem::path Dir() {
    return std::filesystem::temp_directory_path() / ("meander_cfg_" + std::to_string(::getpid()));
  }
  std::string Write(const std::string& text) {
    const auto dir = Dir();
    std::filesystem::create_directories(dir);
    const auto path = dir / ("c" + std::to_string(n_++) + ".yaml");
    std::ofstream(path) << text;
    return path.string();
  }
  std::vector<OptionSection> Sections() { return {MakeOptionSection("demo", options_)}; }
  // The message of the InputError thrown by f, or "" when none.
  template <class F>
  std::string ErrorOf(F f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  DemoOptions options_;
  int n_ = 0;
};

TEST_F(ConfigLoaderTest, AppliesValues) {
  auto s = Sections();
  ApplyConfigFile(Write("demo:\n  count: 7\n  gain: 0.5\n  flag: true\n  mode: forward\n"), s);
  EXPECT_EQ(options_.count, 7);
  EXPECT_DOUBLE_EQ(options_.gain, 0.5);
  EXPECT_TRUE(options_.flag);
  EXPECT_EQ(options_.mode, "forward");
}

TEST_F(ConfigLoaderTest, UnknownKeyNamesFileKeyAndAllowedKeys) {
  auto s = Sections();
  const std::string path = Write("demo:\n  cuont: 7\n");
  const std::string msg = ErrorOf([&] { ApplyConfigFile(path, s); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("demo.cuont"), std::string::npos) << msg;
  EXPECT_NE(msg.find("count, gain, flag, mode"), std::string::npos) << msg;
}

TEST_F(ConfigLoaderTest, UnknownSectionIsAnError) {
  auto s = Sections();
  const std::string msg = ErrorOf([&] { ApplyConfigFile(Write("dmeo:\n  count: 7\n"), s); });
  EXPECT_NE(msg.find("unknown section"), std::string::npos) << msg;
}

TEST_F(ConfigLoaderTest, OutOfRangeAndWrongTypeNameTheRange) {
  auto s = Sections();
  std::string msg = ErrorOf([&] { ApplyConfigFile(Write("demo:\n  count: 0\n"), s); });
  EXPECT_NE(msg.find("an integer in [1, 1000]"), std::string::npos) << msg;
  msg = ErrorOf([&] { ApplyConfigFile(Write("demo:\n  gain: fast\n"), s); });
  EXPECT_NE(msg.find("a number in [0, 1]"), std::string::npos) << msg;
  msg = ErrorOf([&] { ApplyConfigFile(Write("demo:\n  count: 2.5\n"), s); });
  EXPECT_NE(msg.find("demo.count"), std::string::npos) << msg;
  msg = ErrorOf([&] { ApplyConfigFile(Write("demo:\n  flag: 1\n"), s); });
  EXPECT_NE(msg.find("true or false"), std::string::npos) << msg;
  msg = ErrorOf([&] { ApplyConfigFile(Write("demo:\n  mode: sideways\n"), s); });
  EXPECT_NE(msg.find("one of forward, backward, fbc"), std::string::npos) << msg;
  msg = ErrorOf([&] { ApplyConfigFile(Write("demo:\n  count: [1, 2]\n"), s); });
  EXPECT_NE(msg.find("single value"), std::string::npos) << msg;
  EXPECT_EQ(options_.count, 100) << "a rejected value must not be applied";
}

TEST_F(ConfigLoaderTest, MalformedAndMissingFiles) {
  auto s = Sections();
  std::string msg = ErrorOf([&] { ApplyConfigFile(Write("demo: [unclosed\n"), s); });
  EXPECT_NE(msg.find("malformed YAML"), std::string::npos) << msg;
  msg = ErrorOf([&] { ApplyConfigFile("/nonexistent/meander.yaml", s); });
  EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;
}

TEST_F(ConfigLoaderTest, SetOverrides) {
  auto s = Sections();
  ApplyConfigOverride("demo.gain=0.25", s);
  EXPECT_DOUBLE_EQ(options_.gain, 0.25);
  EXPECT_NE(ErrorOf([&] { ApplyConfigOverride("demo.gain", s); }), "");
  EXPECT_NE(ErrorOf([&] { ApplyConfigOverride("demo.nope=1", s); }).find("unknown key"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { ApplyConfigOverride("demo.gain=2", s); }).find("[0, 1]"), std::string::npos);
}

TEST_F(ConfigLoaderTest, DumpReadsBackToTheSameValues) {
  options_.gain = 0.006;
  options_.count = 42;
  const std::string dump = DumpConfig(Sections());
  EXPECT_NE(dump.find("gain: 0.006 "), std::string::npos) << dump;
  DemoOptions other;
  std::vector<OptionSection> s{MakeOptionSection("demo", other)};
  ApplyConfigFile(Write(dump), s);
  EXPECT_EQ(other.count, 42);
  EXPECT_DOUBLE_EQ(other.gain, 0.006);
}

}  // namespace
}  // namespace meander::io
