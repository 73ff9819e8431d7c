#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/ports_listing.h"
#include "device/emulators/pseudo_terminal.h"
#include "device/transport/port_list.h"
#include "tests/app/cli/run_cli_support.h"

namespace ballcloth::cli {
namespace {

using device::PortInfo;
using device::PortKind;

PortInfo ftdi() {
  PortInfo p;
  p.path = "/dev/ttyUSB0";
  p.description = "FT232R USB UART - FT232R USB UART";
  p.kind = PortKind::kUsb;
  p.usbVid = 0x0403;
  p.usbPid = 0x6001;
  p.serialNumber = "A50285BI";
  p.manufacturer = "FTDI";
  p.product = "FT232R USB UART";
  return p;
}

PortInfo bluetooth() {
  PortInfo p;
  p.path = "/dev/rfcomm0";
  p.kind = PortKind::kBluetooth;
  return p;
}

std::string table(const std::vector<PortInfo>& ports) {
  std::ostringstream out;
  printPortsTable(out, ports);
  return out.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(PortsListing, TableHasOneAlignedLinePerPortWithItsIdentity) {
  const auto got = lines(table({ftdi(), bluetooth()}));
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].rfind("PATH", 0), 0u) << got[0];
  EXPECT_EQ(got[1], "/dev/ttyUSB0  usb        0403:6001  A50285BI  FT232R USB UART (FTDI)");
  EXPECT_EQ(got[2], "/dev/rfcomm0  bluetooth  -          -         -");
  // Columns line up: every field of a column starts where its header does.
  for (const char* column : {"KIND", "VID:PID", "SERIAL", "DESCRIPTION"}) {
    const std::size_t at = got[0].find(column);
    ASSERT_NE(at, std::string::npos) << column;
    EXPECT_EQ(got[1][at - 1], ' ');
    EXPECT_NE(got[1][at], ' ') << column;
  }
}

TEST(PortsListing, JsonNamesEveryFieldAndNullsTheUnknown) {
  const nlohmann::json j = portsJson({ftdi(), bluetooth()});
  EXPECT_EQ(j["ok"], true);
  ASSERT_EQ(j["ports"].size(), 2u);
  const nlohmann::json& usb = j["ports"][0];
  EXPECT_EQ(usb["path"], "/dev/ttyUSB0");
  EXPECT_EQ(usb["kind"], "usb");
  EXPECT_EQ(usb["vid_pid"], "0403:6001");
  EXPECT_EQ(usb["serial_number"], "A50285BI");
  EXPECT_EQ(usb["manufacturer"], "FTDI");
  EXPECT_EQ(usb["product"], "FT232R USB UART");
  EXPECT_EQ(usb["description"], "FT232R USB UART - FT232R USB UART");
  const nlohmann::json& bt = j["ports"][1];
  EXPECT_EQ(bt["kind"], "bluetooth");
  for (const char* field : {"vid_pid", "serial_number", "manufacturer", "product", "description"}) {
    EXPECT_TRUE(bt[field].is_null()) << field;
  }
  EXPECT_EQ(portsJson({}), nlohmann::json({{"ok", true}, {"ports", nlohmann::json::array()}}));
}

TEST(PortsListing, VidPidOnlyWhenBothAreKnown) {
  PortInfo p = ftdi();
  EXPECT_EQ(vidPid(p), "0403:6001");
  p.usbPid = -1;
  EXPECT_EQ(vidPid(p), "");
  EXPECT_EQ(vidPid(bluetooth()), "");
  p.usbVid = 0x2341;
  p.usbPid = 0x0043;
  EXPECT_EQ(vidPid(p), "2341:0043") << "lowercase, four digits each";
}

TEST(PortsListing, NoPortsIsSaidPlainly) {
  const std::string text = table({});
  EXPECT_EQ(text.rfind("no serial ports found\n", 0), 0u) << text;
  EXPECT_NE(text.find("pseudo-terminals"), std::string::npos) << text;
}

std::vector<std::string> listedPaths(const nlohmann::json& j) {
  std::vector<std::string> paths;
  for (const auto& p : j.at("ports")) paths.push_back(p.at("path").get<std::string>());
  return paths;
}

// The command lists what libserialport sees on this machine, whatever that is: compared with
// listPorts() called here.
TEST(PortsCommand, ListsTheSystemsPortsAndExitsZero) {
  std::vector<std::string> expected;
  for (const PortInfo& p : device::listPorts()) expected.push_back(p.path);

  const CliResult json = runCliCapture({"ports", "--json"});
  ASSERT_EQ(json.status, kExitOk) << json.err;
  EXPECT_EQ(json.err, "");
  EXPECT_EQ(listedPaths(nlohmann::json::parse(json.out)), expected);

  const CliResult text = runCliCapture({"ports"});
  ASSERT_EQ(text.status, kExitOk) << text.err;
  if (expected.empty()) {
    EXPECT_EQ(text.out.rfind("no serial ports found\n", 0), 0u) << text.out;
  } else {
    EXPECT_EQ(lines(text.out).size(), expected.size() + 1) << text.out;
    for (const std::string& path : expected) EXPECT_NE(text.out.find(path), std::string::npos);
  }
  EXPECT_EQ(runCliCapture({"ports", "--bogus"}).status, kExitUsage);
}

// ballcloth-sim's ports are pseudo-terminals: libserialport does not list them (they have no
// device in sysfs), so `ports` does not either, and says where they went when nothing is listed.
TEST(PortsCommand, PseudoTerminalsAreNotListed) {
  std::string error;
  const std::string link = "/tmp/ballcloth-ports-test-" + std::to_string(::getpid());
  auto pty = device::PseudoTerminal::create(link, &error);
  ASSERT_TRUE(pty) << error;
  const CliResult r = runCliCapture({"ports", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const std::vector<std::string> paths = listedPaths(nlohmann::json::parse(r.out));
  EXPECT_EQ(std::count(paths.begin(), paths.end(), link), 0);
  EXPECT_EQ(std::count(paths.begin(), paths.end(), pty->slavePath()), 0) << pty->slavePath();
}

}  // namespace
}  // namespace ballcloth::cli
