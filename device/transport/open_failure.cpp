#include "device/transport/open_failure.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

namespace ballcloth::device {

const char* toString(TransportError error) {
  switch (error) {
    case TransportError::kNone:
      return "ok";
    case TransportError::kNotFound:
      return "not found";
    case TransportError::kPermissionDenied:
      return "permission denied";
    case TransportError::kBusy:
      return "busy";
    case TransportError::kNotSerialDevice:
      return "not a serial device";
    case TransportError::kBadSettings:
      return "unsupported settings";
    case TransportError::kNotOpen:
      return "not open";
    case TransportError::kDisconnected:
      return "disconnected";
    case TransportError::kIo:
      return "I/O error";
  }
  return "unknown";
}

TransportStatus openFailure(const std::string& path, int errnoValue) {
  switch (errnoValue) {
    case ENOENT:
    case ENODEV:
    case ENXIO:
      return {TransportError::kNotFound,
              path +
                  " does not exist: check that the device is plugged in and powered, and the "
                  "port name (ls /dev/ttyUSB* /dev/ttyACM* /dev/rfcomm*); after a replug the "
                  "port may have a new name"};
    case EACCES:
    case EPERM:
      return {TransportError::kPermissionDenied,
              "permission denied on " + path +
                  ": add your user to the dialout group (sudo usermod -aG dialout $USER, then log "
                  "out and in again) or give the device a udev rule"};
    case EBUSY:
    case EWOULDBLOCK:
      return {TransportError::kBusy,
              path +
                  " is busy: another program holds it open with an exclusive lock (another "
                  "ballcloth, a serial monitor, ModemManager); close it, `fuser " +
                  path + "` shows which process"};
    case ENOTTY:
    case EINVAL:
      return {TransportError::kNotSerialDevice,
              path +
                  " is not a serial device: choose a serial port (/dev/ttyUSB*, /dev/ttyACM*, "
                  "/dev/rfcomm*) or a pseudo-terminal"};
    default:
      return {TransportError::kIo, "cannot open " + path + ": " + std::strerror(errnoValue)};
  }
}

TransportStatus checkPortPath(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return openFailure(path, errno);
  if (!S_ISCHR(st.st_mode)) return openFailure(path, ENOTTY);
  return {};
}

std::string disconnectedMessage(const std::string& path) {
  return path + " went away (unplugged, powered off or the simulator stopped); reconnect it";
}

}  // namespace ballcloth::device
