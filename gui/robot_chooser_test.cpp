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

// Each kind keeps its own text: after Serial, the TCP field still holds its host:port.
TEST(RobotChooserTest, EveryKindKeepsItsOwnText) {
  RobotChooser chooser;
  auto* kind = chooser.findChild<QComboBox*>("robot_kind");
  auto* text = chooser.findChild<QLineEdit*>("robot_text");
  kind->setCurrentIndex(2);
  text->setText("127.0.0.1:4711");
  kind->setCurrentIndex(3);
  EXPECT_EQ(text->text(), "");
  text->setText("/dev/ttyUSB0");
  kind->setCurrentIndex(4);
  EXPECT_EQ(text->text(), "");
  kind->setCurrentIndex(2);
  EXPECT_EQ(text->text(), "127.0.0.1:4711");
  EXPECT_EQ(chooser.Uri(), "tcp://127.0.0.1:4711");
  kind->setCurrentIndex(3);
  EXPECT_EQ(chooser.Uri(), "serial:///dev/ttyUSB0");
}

// A bad address is named in the user's terms (no command-line flag), before any connect.
TEST(RobotChooserTest, ABadAddressIsNamedWithWhatItShouldLookLike) {
  RobotChooser chooser;
  chooser.SetUri("rfcomm://00:16:53:01:02");
  const QString problem = chooser.Problem();
  EXPECT_TRUE(problem.contains("Bluetooth address '00:16:53:01:02'")) << problem.toStdString();
  EXPECT_TRUE(problem.contains("00:16:53:01:02:03/1")) << problem.toStdString();
  EXPECT_FALSE(problem.contains("--")) << problem.toStdString();
  chooser.SetUri("rfcomm://00:16:53:01:02:03/1");
  EXPECT_TRUE(chooser.Problem().isEmpty());
  chooser.SetUri("tcp://localhost");
  EXPECT_TRUE(chooser.Problem().contains("host:port"));
  chooser.SetUri("sim:default");
  EXPECT_TRUE(chooser.Problem().isEmpty());
}

}  // namespace
}  // namespace nxtmap::gui
