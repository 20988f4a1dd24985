#include "gui/robot_chooser.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QLineEdit>

namespace nxtmap::gui {
namespace {

TEST(RobotChooserTest, EveryKindOfRobotBecomesItsEndpointUri) {
  RobotChooser chooser;
  for (const std::string uri : {"sim:default", "sim:two-boxes", "sim:/tmp/my world.yaml", "tcp://127.0.0.1:4711",
                                "serial:///dev/ttyUSB0?baud=115200", "rfcomm://00:16:53:01:02:03/1"}) {
    chooser.SetUri(uri);
    EXPECT_EQ(chooser.Uri(), uri);
  }
}

TEST(RobotChooserTest, TypedAddressesGetTheirScheme) {
  RobotChooser chooser;
  auto* kind = chooser.findChild<QComboBox*>("robot_kind");
  auto* text = chooser.findChild<QLineEdit*>("robot_text");
  kind->setCurrentIndex(2);
  text->setText("192.168.1.20:4711");
  EXPECT_EQ(chooser.Uri(), "tcp://192.168.1.20:4711");
  kind->setCurrentIndex(3);
  text->setText("/dev/ttyACM0");
  EXPECT_EQ(chooser.Uri(), "serial:///dev/ttyACM0");
  kind->setCurrentIndex(4);
  text->setText("00:16:53:AA:BB:CC/1");
  EXPECT_EQ(chooser.Uri(), "rfcomm://00:16:53:AA:BB:CC/1");
  kind->setCurrentIndex(0);
  chooser.findChild<QComboBox*>("robot_arena")->setCurrentText("cluttered");
  EXPECT_EQ(chooser.Uri(), "sim:cluttered");
}

}  // namespace
}  // namespace nxtmap::gui
