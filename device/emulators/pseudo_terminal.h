// A pseudo-terminal pair for the bench simulator: the simulator holds the master side, a client
// (the serial hand, a terminal program) opens the slave through a symlink at a path of the caller's
// choice. The slave is put in raw mode (8N1, no echo, no line discipline) before anyone opens it, and
// the pair outlives the client: the client may close and reopen the slave as often as it likes, as
// it would unplug and replug a USB adapter.
//
// Linux semantics this relies on (checked on 6.x kernels): with no slave open, poll() on the master
// reports POLLHUP and read() fails with EIO, while write() still succeeds and the kernel buffers the
// bytes for the next client. write() therefore drops output while no client is connected, so a
// client that connects never reads seconds of stale frames.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace ballcloth::device {

class PseudoTerminal {
 public:
  // Opens a pair, sets the slave raw and points linkPath at it. A stale symlink at linkPath (left by
  // a killed run) is replaced; any other file there is an error. Returns nullptr and sets *error
  // to a message that says what failed and why.
  static std::unique_ptr<PseudoTerminal> create(const std::string& linkPath, std::string* error);

  ~PseudoTerminal();  // removes the symlink if it still points at this pair, closes the master
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  const std::string& linkPath() const { return linkPath_; }
  const std::string& slavePath() const { return slavePath_; }
  int masterFd() const { return master_; }

  // The bit rate the client last set on its side (0 when it is not one the transports know). A pty
  // carries bytes at no rate at all, but Linux keeps one termios for the pair and tcgetattr() on
  // the master returns what the client set with tcsetattr() on the slave: the emulator reads the
  // host's baud from it, to let a servo hear only the host that talks at its own rate.
  int clientBaud() const;

  // True while some process holds the slave open.
  bool clientConnected() const;
  // The baud rate the client set on its end (a pty's master reads the slave's termios), 0 when it
  // cannot be read. Lets a serving loop model a device whose UART rate differs from the host's.
  int lineBaud() const;

  // Waits up to timeoutMs for input and reads what is there, at most out.size() bytes. Returns the
  // number of bytes read; 0 on timeout or while no client is connected (it then still waits, so a
  // serving loop does not spin).
  std::size_t read(std::span<std::uint8_t> out, int timeoutMs);

  // Writes all of bytes to the client. Returns false, dropping the bytes, when no client is
  // connected or the client has not read for so long that the kernel buffer stays full (a serial
  // line with nobody listening loses bytes too).
  bool write(std::span<const std::uint8_t> bytes);

 private:
  PseudoTerminal(int master, std::string slavePath, std::string linkPath);

  int master_;
  std::string slavePath_;
  std::string linkPath_;
};

}  // namespace ballcloth::device
