#include "device/transport/port_list.h"

#include <gtest/gtest.h>

namespace ballcloth::device {
namespace {

PortInfo usb(std::string path, std::string serial, int vid = 0x0403, int pid = 0x6014) {
  PortInfo p;
  p.path = std::move(path);
  p.kind = PortKind::kUsb;
  p.usbVid = vid;
  p.usbPid = pid;
  p.serialNumber = std::move(serial);
  p.product = "USB <-> Serial Converter";
  return p;
}

TEST(PortList, SavedAdapterIsFoundBySerialAfterAReplugUnderAnotherName) {
  const SavedPort saved = toSavedPort(usb("/dev/ttyUSB0", "FT6Z3ABC"));
  // After the replug the adapter is ttyUSB1 and another adapter took ttyUSB0.
  const std::vector<PortInfo> now{usb("/dev/ttyUSB0", "OTHER123"), usb("/dev/ttyUSB1", "FT6Z3ABC")};
  const auto found = findSavedPort(saved, now);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->path, "/dev/ttyUSB1");
}

TEST(PortList, SerialMatchWithDifferentVidPidIsNotTheSameDevice) {
  const SavedPort saved = toSavedPort(usb("/dev/ttyUSB0", "0001", 0x0403, 0x6014));
  EXPECT_FALSE(findSavedPort(saved, {usb("/dev/ttyACM0", "0001", 0x2341, 0x0043)}));
}

TEST(PortList, WithoutSerialNumberThePathDecides) {
  SavedPort saved;
  saved.path = "/dev/rfcomm0";
  PortInfo bt;
  bt.path = "/dev/rfcomm0";
  bt.kind = PortKind::kBluetooth;
  EXPECT_TRUE(findSavedPort(saved, {bt}));
  saved.path = "/dev/rfcomm1";
  EXPECT_FALSE(findSavedPort(saved, {bt}));
}

TEST(PortList, MissingDeviceIsNotFound) {
  const SavedPort saved = toSavedPort(usb("/dev/ttyUSB0", "GONE"));
  EXPECT_FALSE(findSavedPort(saved, {usb("/dev/ttyUSB0", "OTHER")}));
}

TEST(PortList, DescriptionCarriesIdentity) {
  EXPECT_EQ(describe(usb("/dev/ttyUSB0", "FT6Z3ABC")),
            "USB 0403:6014 USB <-> Serial Converter (serial FT6Z3ABC) at /dev/ttyUSB0");
}

TEST(PortList, ListingRunsOnAMachineWithoutPorts) {
  // This machine may have no serial ports at all; the listing must still work and only contain
  // entries with a path.
  for (const PortInfo& p : listPorts()) EXPECT_FALSE(p.path.empty());
}

}  // namespace
}  // namespace ballcloth::device
