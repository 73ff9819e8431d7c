#include "device/transport/open_failure.h"

#include <gtest/gtest.h>

#include <cerrno>

namespace ballcloth::device {
namespace {

TEST(OpenFailure, EachKindSaysWhatHappenedAndWhatToDo) {
  const TransportStatus perm = openFailure("/dev/ttyUSB0", EACCES);
  EXPECT_EQ(perm.error, TransportError::kPermissionDenied);
  EXPECT_NE(perm.message.find("dialout"), std::string::npos);
  EXPECT_NE(perm.message.find("/dev/ttyUSB0"), std::string::npos);
  const TransportStatus busy = openFailure("/dev/ttyUSB0", EBUSY);
  EXPECT_EQ(busy.error, TransportError::kBusy);
  EXPECT_NE(busy.message.find("another program"), std::string::npos);
  EXPECT_EQ(openFailure("/dev/x", ENOENT).error, TransportError::kNotFound);
  EXPECT_EQ(openFailure("/dev/x", ENOTTY).error, TransportError::kNotSerialDevice);
  const TransportStatus other = openFailure("/dev/x", EMFILE);
  EXPECT_EQ(other.error, TransportError::kIo);
  EXPECT_NE(other.message.find("cannot open /dev/x"), std::string::npos);
}

TEST(OpenFailure, ErrorNamesAreStable) {
  EXPECT_STREQ(toString(TransportError::kBusy), "busy");
  EXPECT_STREQ(toString(TransportError::kDisconnected), "disconnected");
  EXPECT_STREQ(toString(TransportError::kNone), "ok");
}

}  // namespace
}  // namespace ballcloth::device
