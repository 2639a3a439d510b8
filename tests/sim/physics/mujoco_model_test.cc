#include "sim/physics/mujoco_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace dve {
namespace {

using ::testing::HasSubstr;

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string MessageOf(const std::function<void()>& load) {
  try {
    load();
  } catch (const MujocoError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no MujocoError thrown";
  return "";
}

TEST(MujocoModelTest, LoadsAFileAndOwnsItsData) {
  MujocoModel model = MujocoModel::FromFile("models/hexarotor.xml");
  EXPECT_EQ(model.source(), "models/hexarotor.xml");
  EXPECT_GE(model.RequireId(mjOBJ_BODY, "vehicle"), 1);
  ASSERT_NE(model.data(), nullptr);
  MujocoModel moved = std::move(model);
  EXPECT_NE(moved.model(), nullptr);
}

TEST(MujocoModelTest, MissingFileNamesTheFile) {
  const std::string message =
      MessageOf([] { MujocoModel::FromFile("models/no_such_model.xml"); });
  EXPECT_THAT(message, HasSubstr("models/no_such_model.xml"));
  EXPECT_THAT(message, HasSubstr("not found"));
}

TEST(MujocoModelTest, MalformedFileNamesTheFileAndCarriesMujocosMessage) {
  const std::string path = WriteFile("malformed.xml", "<mujoco><worldbody><geom type='box'/>");
  const std::string message = MessageOf([&] { MujocoModel::FromFile(path); });
  EXPECT_THAT(message, HasSubstr(path));
  EXPECT_THAT(message, HasSubstr("XML_ERROR"));  // tinyxml's parse error, as MuJoCo reports it
}

TEST(MujocoModelTest, InvalidModelCarriesMujocosMessage) {
  const std::string path = WriteFile(
      "bad_inertia.xml",
      "<mujoco><worldbody><body><freejoint/><inertial pos='0 0 0' mass='1' "
      "diaginertia='0.01 0.01 0.1'/></body></worldbody></mujoco>");
  const std::string message = MessageOf([&] { MujocoModel::FromFile(path); });
  EXPECT_THAT(message, HasSubstr(path));
  EXPECT_THAT(message, HasSubstr("A + B >= C"));
}

TEST(MujocoModelTest, ComposeNamesTheFileAtFault) {
  const std::string bad = WriteFile("bad_vehicle.xml", "<mujoco><worldbody><body name='x'>");
  const std::string message =
      MessageOf([&] { MujocoModel::Compose({"models/hexarotor.xml", bad}); });
  EXPECT_THAT(message, HasSubstr(bad));
  EXPECT_THAT(message, HasSubstr("XML_ERROR"));
  EXPECT_THAT(MessageOf([] { MujocoModel::Compose({"models/hexarotor.xml", "nowhere.xml"}); }),
              HasSubstr("'nowhere.xml' not found"));
}

TEST(MujocoModelTest, ComposesAWorldAndAVehicle) {
  const std::string world = WriteFile(
      "floor_world.xml",
      "<mujoco><worldbody><light name='sun' pos='0 0 3'/>"
      "<geom name='floor' type='plane' size='5 5 0.1'/></worldbody></mujoco>");
  MujocoModel model = MujocoModel::Compose({world, "models/hexarotor.xml"});
  EXPECT_GE(model.RequireId(mjOBJ_GEOM, "floor"), 0);
  EXPECT_GE(model.RequireId(mjOBJ_BODY, "vehicle"), 0);
  EXPECT_GE(model.RequireId(mjOBJ_LIGHT, "sun"), 0);
}

TEST(MujocoModelTest, InlineTextAndMissingElements) {
  MujocoModel model = MujocoModel::FromXmlText(
      "<mujoco><worldbody><geom name='g' type='sphere' size='1'/></worldbody></mujoco>", "tiny");
  EXPECT_EQ(model.RequireId(mjOBJ_GEOM, "g"), 0);
  EXPECT_THAT(MessageOf([&] { model.RequireId(mjOBJ_CAMERA, "d435"); }),
              HasSubstr("tiny has no camera named 'd435'"));
  EXPECT_THAT(MessageOf([] { MujocoModel::FromXmlText("<mujoco><bad/></mujoco>", "tiny2"); }),
              HasSubstr("tiny2"));
}

TEST(MujocoModelTest, WarningsGoToTheLog) {
  MujocoModel model = MujocoModel::FromXmlText(
      "<mujoco><worldbody><body><freejoint/><geom type='sphere' size='0.1'/></body>"
      "</worldbody></mujoco>",
      "falling_ball");
  const int before = MujocoWarningCount();
  model.data()->qpos[0] = NAN;  // MuJoCo warns about a bad position and resets the state
  mj_step(model.model(), model.data());
  EXPECT_GT(MujocoWarningCount(), before);
}

}  // namespace
}  // namespace dve
