#include "device/emulators/pseudo_terminal.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace ballcloth::device {
namespace {

namespace fs = std::filesystem;

class PseudoTerminalTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ballcloth_pty_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    link_ = (dir_ / "servo").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  static int openClient(const std::string& path) {
    return open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  }
  // Reads up to n bytes from a client descriptor, waiting at most timeoutMs in total.
  static std::string readClient(int fd, std::size_t n, int timeoutMs) {
    std::string got;
    while (got.size() < n) {
      pollfd p{fd, POLLIN, 0};
      if (poll(&p, 1, timeoutMs) <= 0) break;
      char buf[256];
      const ssize_t r = ::read(fd, buf, sizeof buf);
      if (r <= 0) break;
      got.append(buf, static_cast<std::size_t>(r));
    }
    return got;
  }

  fs::path dir_;
  std::string link_;
};

std::span<const std::uint8_t> bytesOf(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

TEST_F(PseudoTerminalTest, LinkPointsAtARawSlaveAndIsRemovedWithThePair) {
  std::string error;
  {
    auto pty = PseudoTerminal::create(link_, &error);
    ASSERT_NE(pty, nullptr) << error;
    ASSERT_TRUE(fs::is_symlink(link_));
    EXPECT_EQ(fs::read_symlink(link_).string(), pty->slavePath());
    const int fd = openClient(link_);
    ASSERT_GE(fd, 0);
    termios t{};
    ASSERT_EQ(tcgetattr(fd, &t), 0);
    EXPECT_EQ(t.c_lflag & (ICANON | ECHO | ISIG), 0u);
    EXPECT_EQ(t.c_oflag & OPOST, 0u);
    close(fd);
  }
  EXPECT_FALSE(fs::exists(fs::symlink_status(link_)));
}

TEST_F(PseudoTerminalTest, BinaryBytesPassBothWaysUnchanged) {
  auto pty = PseudoTerminal::create(link_, nullptr);
  ASSERT_NE(pty, nullptr);
  const int fd = openClient(link_);
  ASSERT_GE(fd, 0);
  // Bytes a cooked terminal would mangle: CR, LF, ^C, ^D, XON/XOFF, 0xFF.
  const std::string frame("\xFF\xFF\xFD\x00\x0D\x0A\x03\x04\x11\x13\x55", 11);
  ASSERT_EQ(::write(fd, frame.data(), frame.size()), static_cast<ssize_t>(frame.size()));
  std::array<std::uint8_t, 64> buf{};
  std::string got;
  for (int i = 0; i < 10 && got.size() < frame.size(); ++i) {
    const std::size_t n = pty->read(buf, 100);
    got.append(reinterpret_cast<const char*>(buf.data()), n);
  }
  EXPECT_EQ(got, frame);
  ASSERT_TRUE(pty->write(bytesOf(frame)));
  EXPECT_EQ(readClient(fd, frame.size(), 500), frame);
  close(fd);
}

TEST_F(PseudoTerminalTest, SurvivesTheClientClosingAndReopening) {
  auto pty = PseudoTerminal::create(link_, nullptr);
  ASSERT_NE(pty, nullptr);
  EXPECT_FALSE(pty->clientConnected());
  int fd = openClient(link_);
  ASSERT_GE(fd, 0);
  EXPECT_TRUE(pty->clientConnected());
  close(fd);
  EXPECT_FALSE(pty->clientConnected());
  // Output with nobody listening is dropped, not queued for the next client.
  EXPECT_FALSE(pty->write(bytesOf("stale")));
  std::array<std::uint8_t, 16> buf{};
  EXPECT_EQ(pty->read(buf, 20), 0u);

  fd = openClient(link_);
  ASSERT_GE(fd, 0);
  EXPECT_TRUE(pty->write(bytesOf("fresh")));
  EXPECT_EQ(readClient(fd, 5, 500), "fresh");
  ASSERT_EQ(::write(fd, "back", 4), 4);
  std::string got;
  for (int i = 0; i < 10 && got.size() < 4; ++i) {
    got.append(reinterpret_cast<const char*>(buf.data()), pty->read(buf, 100));
  }
  EXPECT_EQ(got, "back");
  close(fd);
}

TEST_F(PseudoTerminalTest, ReplacesAStaleLinkButNotAFile) {
  fs::create_symlink("/dev/pts/does-not-exist", link_);
  std::string error;
  auto pty = PseudoTerminal::create(link_, &error);
  ASSERT_NE(pty, nullptr) << error;
  EXPECT_EQ(fs::read_symlink(link_).string(), pty->slavePath());

  const std::string file = (dir_ / "file").string();
  std::ofstream(file) << "data";
  EXPECT_EQ(PseudoTerminal::create(file, &error), nullptr);
  EXPECT_NE(error.find("not a symlink"), std::string::npos) << error;
  EXPECT_TRUE(fs::is_regular_file(file));

  EXPECT_EQ(PseudoTerminal::create((dir_ / "missing" / "x").string(), &error), nullptr);
  EXPECT_NE(error.find("cannot create the link"), std::string::npos) << error;
}

TEST_F(PseudoTerminalTest, LeavesALinkTakenOverByAnotherPairAlone) {
  auto first = PseudoTerminal::create(link_, nullptr);
  ASSERT_NE(first, nullptr);
  auto second = PseudoTerminal::create(link_, nullptr);
  ASSERT_NE(second, nullptr);
  first.reset();
  ASSERT_TRUE(fs::is_symlink(link_));
  EXPECT_EQ(fs::read_symlink(link_).string(), second->slavePath());
}

}  // namespace
}  // namespace ballcloth::device
