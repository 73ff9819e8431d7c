// DiskWriters: the disk traffic of a bench PC copying files, for the tests and benchmarks that run
// a bench on pseudo-terminals beside it. Each thread writes like `dd bs=1M count=200 conv=fsync` in
// a loop into dir: a 200 MB file, fsync'd, removed, again, at most `rounds` times, so at most
// threads x 200 MB are on the disk at a time. The kernel's writeback of those files is what holds
// up pty bytes in its tty work queue (docs/hardware.md, "Link watch").
#pragma once

#include <atomic>
#include <filesystem>
#include <thread>
#include <vector>

namespace ballcloth::testing {

class DiskWriters {
 public:
  static constexpr std::size_t kFileMb = 200;

  DiskWriters(std::filesystem::path dir, int threads = 2, int rounds = 4);
  ~DiskWriters();  // stops the writers, joins them and removes their files
  DiskWriters(const DiskWriters&) = delete;
  DiskWriters& operator=(const DiskWriters&) = delete;

  long megabytesWritten() const { return written_; }

 private:
  void write(int k);

  std::filesystem::path dir_;
  int rounds_;
  std::atomic<bool> stop_{false};
  std::atomic<long> written_{0};
  std::vector<std::thread> threads_;
};

}  // namespace ballcloth::testing
