#include "device/transport/pty_transport.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <thread>

#include "device/transport/open_transport.h"
#include "device/transport/serial_port_transport.h"
#include "tests/support/hex_support.h"

namespace ballcloth::device {
namespace {

using test::hex;
using namespace std::chrono_literals;

// A real openpty() pair: the test plays the device on the master side.
class PtyPair : public ::testing::Test {
 protected:
  void SetUp() override {
    char name[256] = {};
    ASSERT_EQ(::openpty(&master_, &slave_, name, nullptr, nullptr), 0);
    slavePath_ = name;
    ::close(slave_);  // the transport opens the slave by path
    slave_ = -1;
  }
  void TearDown() override {
    if (master_ >= 0) ::close(master_);
    std::error_code ec;
    if (!link_.empty()) std::filesystem::remove(link_, ec);
  }
  void closeMaster() {
    ::close(master_);
    master_ = -1;
  }
  std::string makeLink() {
    link_ =
        (std::filesystem::temp_directory_path() / ("ballcloth_pty_" + std::to_string(::getpid())))
            .string();
    std::filesystem::create_symlink(slavePath_, link_);
    return link_;
  }

  int master_ = -1;
  int slave_ = -1;
  std::string slavePath_;
  std::string link_;
};

TEST_F(PtyPair, BytesFlowBothWaysRaw) {
  PtyTransport t(slavePath_);
  ASSERT_TRUE(t.open(57600).ok()) << t.lastError().message;
  EXPECT_EQ(t.baud(), 57600);
  // Bytes a cooked tty would mangle: CR, LF, ^C, ^S, 0xFF, 0x00.
  const test::Bytes payload = hex("FF FF FD 00 0D 0A 03 13 11 00 7F");
  ASSERT_TRUE(t.write(payload).ok());
  std::array<std::uint8_t, 64> buf{};
  std::size_t got = 0;
  for (int i = 0; i < 50 && got < payload.size(); ++i) {
    const ssize_t n = ::read(master_, buf.data() + got, buf.size() - got);
    if (n > 0) got += static_cast<std::size_t>(n);
  }
  EXPECT_EQ(test::toHex(std::span(buf).first(got)), test::toHex(payload));

  ASSERT_EQ(::write(master_, payload.data(), payload.size()), static_cast<ssize_t>(payload.size()));
  test::Bytes back;
  while (back.size() < payload.size()) {
    const IoResult r = t.read(buf, 500ms);
    ASSERT_TRUE(r.ok());
    ASSERT_GT(r.bytes, 0u) << "timeout";
    back.insert(back.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(r.bytes));
  }
  EXPECT_EQ(back, payload);  // no echo, no CR/LF translation
}

TEST_F(PtyPair, ReadTimesOutWithNothingAndReturnsEarlyWhenDataArrives) {
  PtyTransport t(slavePath_);
  ASSERT_TRUE(t.open(115200).ok());
  std::array<std::uint8_t, 8> buf{};
  const IoResult silent = t.read(buf, 20ms);
  EXPECT_TRUE(silent.ok());
  EXPECT_EQ(silent.bytes, 0u);
  std::thread writer([&] {
    std::this_thread::sleep_for(5ms);
    const std::uint8_t b = 0x55;
    (void)::write(master_, &b, 1);
  });
  const IoResult r = t.read(buf, 5s);
  writer.join();
  ASSERT_EQ(r.bytes, 1u);
  EXPECT_EQ(buf[0], 0x55);
}

TEST_F(PtyPair, FlushInputDiscardsWhatArrivedBefore) {
  PtyTransport t(slavePath_);
  ASSERT_TRUE(t.open(57600).ok());
  const test::Bytes stale = hex("01 02 03");
  ASSERT_EQ(::write(master_, stale.data(), stale.size()), 3);
  std::this_thread::sleep_for(20ms);  // let the line discipline take the bytes in
  t.flushInput();
  std::array<std::uint8_t, 8> buf{};
  EXPECT_EQ(t.read(buf, 10ms).bytes, 0u);
}

TEST_F(PtyPair, ClosingTheMasterIsReportedAsDisconnected) {
  PtyTransport t(slavePath_);
  ASSERT_TRUE(t.open(57600).ok());
  closeMaster();
  std::array<std::uint8_t, 8> buf{};
  const IoResult r = t.read(buf, 1s);
  EXPECT_EQ(r.error, TransportError::kDisconnected);
  EXPECT_EQ(t.lastError().error, TransportError::kDisconnected);
  EXPECT_NE(t.lastError().message.find(slavePath_), std::string::npos);
}

TEST_F(PtyPair, SecondOpenIsBusyEvenForRoot) {
  PtyTransport first(slavePath_);
  ASSERT_TRUE(first.open(57600).ok());
  PtyTransport second(slavePath_);
  const TransportStatus s = second.open(57600);
  EXPECT_EQ(s.error, TransportError::kBusy);
  EXPECT_NE(s.message.find("busy"), std::string::npos);
  EXPECT_NE(s.message.find("fuser"), std::string::npos);
  first.close();
  EXPECT_TRUE(second.open(57600).ok()) << second.lastError().message;
}

TEST_F(PtyPair, SetBaudAndUnsupportedBaud) {
  PtyTransport t(slavePath_);
  EXPECT_EQ(t.open(12345).error, TransportError::kBadSettings);
  ASSERT_TRUE(t.open(9600).ok());
  ASSERT_TRUE(t.setBaud(115200).ok());
  termios tio{};
  ASSERT_EQ(::tcgetattr(t.nativeHandle(), &tio), 0);
  EXPECT_EQ(::cfgetospeed(&tio), static_cast<speed_t>(B115200));
  EXPECT_EQ(t.setBaud(777).error, TransportError::kBadSettings);
}

TEST_F(PtyPair, SymlinkToThePtyIsRecognisedAndGetsAPtyTransport) {
  const std::string link = makeLink();
  EXPECT_TRUE(isPseudoTerminal(slavePath_));
  EXPECT_TRUE(isPseudoTerminal(link));
  std::unique_ptr<Transport> t = makeTransport(link);
  ASSERT_NE(dynamic_cast<PtyTransport*>(t.get()), nullptr);
  ASSERT_TRUE(t->open(57600).ok()) << t->lastError().message;
  EXPECT_EQ(t->path(), link);
}

TEST_F(PtyPair, LibserialportTransportOnAPtyExplainsWhyNot) {
  SerialPortTransport t(slavePath_);
  const TransportStatus s = t.open(57600);
  EXPECT_EQ(s.error, TransportError::kNotSerialDevice);
  EXPECT_NE(s.message.find("pseudo-terminal"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("makeTransport"), std::string::npos) << s.message;
}

TEST(OpenTransport, RealPortPathsGetLibserialportAndMissingPathsSayWhatToDo) {
  EXPECT_FALSE(isPseudoTerminal("/dev/ttyUSB97"));
  EXPECT_FALSE(isPseudoTerminal("/dev/null"));
  std::unique_ptr<Transport> t = makeTransport("/dev/ttyUSB97");
  ASSERT_NE(dynamic_cast<SerialPortTransport*>(t.get()), nullptr);
  const TransportStatus s = t->open(57600);
  EXPECT_EQ(s.error, TransportError::kNotFound);
  EXPECT_NE(s.message.find("/dev/ttyUSB97 does not exist"), std::string::npos);
  EXPECT_NE(s.message.find("plugged in"), std::string::npos);
}

TEST(OpenTransport, NonSerialPathsAreNamedAsSuch) {
  for (const char* path : {"/dev/null", "/tmp"}) {
    std::vector<std::unique_ptr<Transport>> transports;
    transports.push_back(makeTransport(path));
    transports.push_back(std::make_unique<PtyTransport>(path));
    for (const auto& t : transports) {
      const TransportStatus s = t->open(57600);
      EXPECT_EQ(s.error, TransportError::kNotSerialDevice) << path << ": " << s.message;
      EXPECT_NE(s.message.find("is not a serial device"), std::string::npos) << s.message;
    }
  }
}

}  // namespace
}  // namespace ballcloth::device
