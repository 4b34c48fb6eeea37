// Tests of librl/settings_table.h: number and text parsing with one-line errors, the roles
// driving printed settings, metadata, resume checks and the resume command.
#include "librl/settings_table.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace stormer::rl {
namespace {

struct Demo {
  int count = 3;
  double rate = 0.25;
  uint64_t seed = 1;
  std::string name = "a b";
  std::string mode = "x";
  std::string path;
  bool on = false;
};

SettingsTable<Demo> Table() {
  return {
      NumberSetting<Demo, int>("count", "--count", "a count", kSettingAll, &Demo::count, 1, 10),
      NumberSetting<Demo, double>("rate", "--rate,--r", "a rate", kSettingShown | kSettingResume,
                                  &Demo::rate, 0.0, 1.0),
      NumberSetting<Demo, uint64_t>("seed", "--seed", "a seed", kSettingAll, &Demo::seed, 0, 1000),
      TextSetting<Demo>("name", "--name", "a name", kSettingAll, &Demo::name),
      TextSetting<Demo>("mode", "--mode", "a mode", kSettingAll, &Demo::mode, {"x", "y"}),
      TextSetting<Demo>("path", "--path", "a path", kSettingCommand, &Demo::path),
      SwitchSetting<Demo>("on", "--on", "a switch", kSettingShown | kSettingCommand, &Demo::on),
  };
}

std::string SetError(const std::string& key, const std::string& text) {
  Demo d;
  try {
    FindSetting(Table(), key).set(&d, text);
  } catch (const SettingError& e) {
    return e.what();
  }
  return "";
}

TEST(SettingsTableTest, NumbersRejectGarbageNanRangeAndOverflow) {
  EXPECT_EQ(SetError("count", "5"), "");
  EXPECT_NE(SetError("count", "abc").find("not an integer"), std::string::npos);
  EXPECT_NE(SetError("count", "5x").find("not an integer"), std::string::npos);
  EXPECT_NE(SetError("count", "").find("not an integer"), std::string::npos);
  EXPECT_NE(SetError("count", "11").find("out of range"), std::string::npos);
  EXPECT_NE(SetError("count", "99999999999999999999").find("out of range"), std::string::npos);
  EXPECT_NE(SetError("rate", "nan").find("finite"), std::string::npos);
  EXPECT_NE(SetError("rate", "inf").find("finite"), std::string::npos);
  EXPECT_NE(SetError("rate", "1e400").find("out of range"), std::string::npos);
  EXPECT_NE(SetError("seed", "-1").find("not an integer"), std::string::npos);
  EXPECT_NE(SetError("mode", "z").find("not one of x, y"), std::string::npos);
  // A huge bad value is clipped in the message.
  EXPECT_LT(SetError("count", std::string(100000, '7') + "x").size(), 120u);
  Demo d;
  FindSetting(Table(), "rate").set(&d, "0.1");
  EXPECT_EQ(d.rate, 0.1);
}

TEST(SettingsTableTest, RolesDriveDescriptionMetadataChecksAndCommand) {
  Demo d;
  d.path = "out dir/f.net";
  d.on = true;
  const SettingsTable<Demo> t = Table();
  const std::string text = DescribeSettings(t, d);
  EXPECT_NE(text.find("rate"), std::string::npos);
  EXPECT_EQ(text.find("path"), std::string::npos);  // not shown
  const Metadata resume = SettingsMetadata(t, d, kSettingResume);
  ASSERT_EQ(resume.size(), 5u);
  EXPECT_EQ(MetadataValue(resume, "rate"), "0.25");
  EXPECT_NO_THROW(CheckSettingsMatch(t, d, resume, "f.ckpt"));
  Demo other = d;
  other.rate = 0.5;
  try {
    CheckSettingsMatch(t, other, resume, "f.ckpt");
    ADD_FAILURE() << "mismatch accepted";
  } catch (const SettingError& e) {
    EXPECT_NE(std::string(e.what()).find("f.ckpt: written with rate = 0.25"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(SettingsCommandLine("tool", t, d, "--resume"),
            "tool --count 3 --seed 1 --name 'a b' --mode x --path 'out dir/f.net' --on --resume");
  d.path.clear();
  d.on = false;
  EXPECT_EQ(SettingsCommandLine("tool", t, d), "tool --count 3 --seed 1 --name 'a b' --mode x");
}

}  // namespace
}  // namespace stormer::rl
