#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "mapping/humanoid_rigs.hpp"
#include "mapping/joint_mapper.hpp"
#include "mapping/mapping_json.hpp"

namespace emotionize {
namespace {

// A file written by the test into its own temporary folder.
class MappingFile : public ::testing::Test {
protected:
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const std::filesystem::path folder =
        std::filesystem::temp_directory_path() /
        ("emotionize-mapping-json-" +
         std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(folder);
    const std::filesystem::path path = folder / name;
    std::ofstream(path) << text;
    return path;
  }
};

Clip mixamoClip() {
  return test::humanoidClip(
      test::sidedNames({{"hips", "Hips"}, {"spine", "Spine"}, {"neck", "Neck"}, {"head", "Head"}},
                       {{"UpperArm", "Arm"},
                        {"LowerArm", "ForeArm"},
                        {"Hand", "Hand"},
                        {"UpperLeg", "UpLeg"},
                        {"LowerLeg", "Leg"},
                        {"Foot", "Foot"}},
                       {"Left", "", "Right", ""}));
}

TEST_F(MappingFile, WrittenMappingReadsBackAsUserRoles) {
  const Clip clip = mixamoClip();
  const Result<HumanoidMapping> automatic = mapHumanoid(clip, {});
  ASSERT_TRUE(automatic.ok()) << automatic.error().message();
  const nlohmann::ordered_json json = mappingFileJson(*automatic, clip.skeleton);
  EXPECT_EQ(json["leftUpperArm"], "LeftArm");
  EXPECT_EQ(json.begin().key(), "hips");

  const Result<MappingOverrides> read = readMappingFile(write("rig.map.json", json.dump(2)));
  ASSERT_TRUE(read.ok()) << read.error().message();
  const Result<HumanoidMapping> user = mapHumanoid(clip, *read);
  ASSERT_TRUE(user.ok()) << user.error().message();
  for (const RoleInfo& info : roleTable()) {
    EXPECT_EQ(user->joint(info.role), automatic->joint(info.role)) << info.name;
    if (user->has(info.role)) {
      EXPECT_EQ(user->roles[static_cast<int>(info.role)].source, MatchSource::user) << info.name;
    }
  }
}

TEST_F(MappingFile, UnknownRoleIsAnErrorNamingTheKey) {
  const std::filesystem::path path = write("bad.json", R"({"hips": "Hips", "leftHnd": "x"})");
  const Result<MappingOverrides> read = readMappingFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().where, path.string() + ": /leftHnd");
  EXPECT_EQ(read.error().what.rfind("unknown role; expected one of hips, spine, chest", 0), 0U)
      << read.error().what;
}

TEST_F(MappingFile, NonStringJointIsAnError) {
  const std::filesystem::path path = write("bad.json", R"({"hips": 3})");
  const Result<MappingOverrides> read = readMappingFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().message(),
            path.string() + ": /hips: expected a joint name (a non-empty string)");
}

TEST_F(MappingFile, UnknownJointIsAnErrorNamingTheKey) {
  const std::filesystem::path path = write("rig.json", R"({"leftHand": "LeftPaw"})");
  const Result<MappingOverrides> read = readMappingFile(path);
  ASSERT_TRUE(read.ok()) << read.error().message();
  const Result<HumanoidMapping> mapping = mapHumanoid(mixamoClip(), *read);
  ASSERT_FALSE(mapping.ok());
  EXPECT_EQ(mapping.error().message(),
            path.string() + ": /leftHand: no joint named 'LeftPaw' in clip 'rig'");
}

TEST_F(MappingFile, InvalidJsonNamesLineAndColumn) {
  const std::filesystem::path path = write("broken.json", "{\n  \"hips\": \"Hips\",,\n}");
  const Result<MappingOverrides> read = readMappingFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().where, path.string());
  EXPECT_NE(read.error().what.find("invalid JSON: parse error at line 2, column 18"),
            std::string::npos)
      << read.error().what;
}

TEST_F(MappingFile, MissingFileAndNonObject) {
  const Result<MappingOverrides> missing = readMappingFile("/nonexistent/rig.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message(),
            "/nonexistent/rig.json: cannot open the file: No such file or directory");
  const std::filesystem::path path = write("list.json", R"(["hips"])");
  const Result<MappingOverrides> list = readMappingFile(path);
  ASSERT_FALSE(list.ok());
  EXPECT_EQ(list.error().message(),
            path.string() + ": expected an object from role name to joint name");
}

TEST(MappingJson, ReportFormHasRolesSourcesFrameAndWarnings) {
  const Clip clip = mixamoClip();
  const Result<HumanoidMapping> mapping = mapHumanoid(clip, {});
  ASSERT_TRUE(mapping.ok());
  const nlohmann::ordered_json json = mappingToJson(*mapping, clip.skeleton);
  EXPECT_EQ(json["roles"]["leftLowerArm"]["joint"], "LeftForeArm");
  EXPECT_EQ(json["roles"]["leftLowerArm"]["found_by"], "name");
  EXPECT_EQ(json["roles"]["leftLowerArm"]["category"], "A");
  EXPECT_FALSE(json["roles"].contains("leftToes"));
  EXPECT_NEAR(json["frame"]["up"][1].get<double>(), 1.0, 1e-3);
  EXPECT_NEAR(json["frame"]["right"][0].get<double>(), -1.0, 1e-3);
  EXPECT_GT(json["frame"]["height_m"].get<double>(), 1.5);
  EXPECT_TRUE(json["warnings"].is_array());
}

} // namespace
} // namespace emotionize
