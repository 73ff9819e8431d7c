#include "tests/support/fake_transport.h"

#include <gtest/gtest.h>

#include <array>
#include <thread>

#include "tests/support/hex_support.h"

namespace ballcloth::device {
namespace {

using test::hex;
using namespace std::chrono_literals;

TEST(FakeTransport, ReadsReturnScriptedChunksInOrderAndSplitBigOnes) {
  FakeTransport t;
  ASSERT_TRUE(t.open(9600).ok());
  t.pushInput(hex("01 02 03"));
  t.pushInput(hex("04"));
  std::array<std::uint8_t, 2> buf{};
  auto r = t.read(buf, 0ms);
  ASSERT_EQ(r.bytes, 2u);
  EXPECT_EQ(buf[1], 0x02);
  r = t.read(buf, 0ms);
  ASSERT_EQ(r.bytes, 1u);  // rest of the first chunk, never merged with the next
  EXPECT_EQ(buf[0], 0x03);
  r = t.read(buf, 0ms);
  ASSERT_EQ(r.bytes, 1u);
  EXPECT_EQ(buf[0], 0x04);
  r = t.read(buf, 1ms);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.bytes, 0u);  // timeout
}

TEST(FakeTransport, CapturesEachWriteAndCallsTheResponder) {
  FakeTransport t;
  ASSERT_TRUE(t.open(57600).ok());
  t.setResponder([](FakeTransport& self, std::span<const std::uint8_t> w) {
    self.pushInput(std::vector<std::uint8_t>(w.rbegin(), w.rend()));
  });
  ASSERT_TRUE(t.write(hex("0A 0B")).ok());
  ASSERT_TRUE(t.write(hex("0C")).ok());
  EXPECT_EQ(t.writes().size(), 2u);
  EXPECT_EQ(test::toHex(t.written()), "0A 0B 0C");
  std::array<std::uint8_t, 8> buf{};
  ASSERT_EQ(t.read(buf, 0ms).bytes, 2u);
  EXPECT_EQ(buf[0], 0x0B);
}

TEST(FakeTransport, FlushDropsPendingInput) {
  FakeTransport t;
  ASSERT_TRUE(t.open(9600).ok());
  t.pushInputBytewise(hex("01 02 03"));
  EXPECT_EQ(t.pendingInput(), 3u);
  t.flushInput();
  EXPECT_EQ(t.pendingInput(), 0u);
  EXPECT_EQ(t.flushCount(), 1);
}

TEST(FakeTransport, InjectedErrorsAreStickyUntilReopen) {
  FakeTransport t("/dev/ttyX");
  t.failNextOpen(TransportError::kBusy);
  const TransportStatus s = t.open(9600);
  EXPECT_EQ(s.error, TransportError::kBusy);
  EXPECT_FALSE(t.isOpen());
  ASSERT_TRUE(t.open(9600).ok());
  t.failNextWrite(TransportError::kIo);
  EXPECT_EQ(t.write(hex("00")).error, TransportError::kIo);
  EXPECT_EQ(t.lastError().error, TransportError::kIo);
  EXPECT_TRUE(t.write(hex("00")).ok());  // one-shot
  ASSERT_TRUE(t.open(9600).ok());
  EXPECT_TRUE(t.lastError().ok());
}

TEST(FakeTransport, StalledReadsWaitOutTheirTimeoutAndKeepTheInput) {
  FakeTransport t;
  ASSERT_TRUE(t.open(9600).ok());
  t.pushInput(hex("42"));
  t.stallReads(1);
  std::array<std::uint8_t, 4> buf{};
  EXPECT_EQ(t.read(buf, 2ms).bytes, 0u);
  EXPECT_EQ(t.read(buf, 2ms).bytes, 1u);
}

TEST(FakeTransport, UnplugFailsReadsAndWritesAndWakesAWaitingReader) {
  FakeTransport t;
  ASSERT_TRUE(t.open(9600).ok());
  std::thread unplugger([&] {
    std::this_thread::sleep_for(5ms);
    t.unplug();
  });
  std::array<std::uint8_t, 4> buf{};
  const IoResult r = t.read(buf, 10s);  // returns at the unplug, not after 10 s
  unplugger.join();
  EXPECT_EQ(r.error, TransportError::kDisconnected);
  EXPECT_EQ(t.write(hex("00")).error, TransportError::kDisconnected);
  EXPECT_EQ(t.lastError().error, TransportError::kDisconnected);
}

TEST(FakeTransport, InputPushedFromAnotherThreadWakesTheReader) {
  FakeTransport t;
  ASSERT_TRUE(t.open(9600).ok());
  std::thread producer([&] {
    std::this_thread::sleep_for(5ms);
    t.pushInput(hex("99"));
  });
  std::array<std::uint8_t, 4> buf{};
  const IoResult r = t.read(buf, 10s);
  producer.join();
  ASSERT_EQ(r.bytes, 1u);
  EXPECT_EQ(buf[0], 0x99);
}

TEST(FakeTransport, ClosedTransportRefusesIo) {
  FakeTransport t;
  std::array<std::uint8_t, 1> buf{};
  EXPECT_EQ(t.read(buf, 0ms).error, TransportError::kNotOpen);
  EXPECT_EQ(t.write(buf).error, TransportError::kNotOpen);
  EXPECT_EQ(t.setBaud(9600).error, TransportError::kNotOpen);
}

}  // namespace
}  // namespace ballcloth::device
