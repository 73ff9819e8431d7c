#include "tests/support/disk_writers.h"

#include <fcntl.h>
#include <unistd.h>

#include <string>
#include <system_error>

namespace ballcloth::testing {

DiskWriters::DiskWriters(std::filesystem::path dir, int threads, int rounds)
    : dir_(std::move(dir)), rounds_(rounds) {
  for (int k = 0; k < threads; ++k) threads_.emplace_back([this, k] { write(k); });
}

DiskWriters::~DiskWriters() {
  stop_ = true;
  for (auto& t : threads_) t.join();
}

void DiskWriters::write(int k) {
  const std::vector<char> chunk(1 << 20, 'x');
  const std::filesystem::path file = dir_ / ("dd" + std::to_string(k));
  for (int round = 0; round < rounds_ && !stop_; ++round) {
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fd < 0) return;
    for (std::size_t mb = 0; mb < kFileMb && !stop_; ++mb) {
      if (::write(fd, chunk.data(), chunk.size()) != static_cast<ssize_t>(chunk.size())) break;
      ++written_;
    }
    ::fsync(fd);
    ::close(fd);
    std::error_code ec;
    std::filesystem::remove(file, ec);
  }
}

}  // namespace ballcloth::testing
