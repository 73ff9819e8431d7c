#include "app/cli/child_process_pool.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

extern char** environ;

namespace ballcloth::cli {
namespace {

struct Running {
  std::size_t job = 0;
  pid_t pid = -1;
  int outFd = -1;
  int errFd = -1;
  ChildResult result;
};

void closeFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

Running spawn(std::size_t index, const ChildJob& job) {
  Running r;
  r.job = index;
  int outPipe[2] = {-1, -1};
  int errPipe[2] = {-1, -1};
  if (job.argv.empty() || ::pipe2(outPipe, O_CLOEXEC) != 0 || ::pipe2(errPipe, O_CLOEXEC) != 0) {
    r.result.err = job.argv.empty() ? "no program to run" : std::string("pipe: ") + std::strerror(errno);
    for (int fd : {outPipe[0], outPipe[1], errPipe[0], errPipe[1]}) {
      if (fd >= 0) ::close(fd);
    }
    return r;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, outPipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, errPipe[1], STDERR_FILENO);
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int rc = ::posix_spawn(&r.pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(outPipe[1]);
  ::close(errPipe[1]);
  if (rc != 0) {
    ::close(outPipe[0]);
    ::close(errPipe[0]);
    r.pid = -1;
    r.result.err = "cannot start " + job.argv[0] + ": " + std::strerror(rc);
    return r;
  }
  r.result.spawned = true;
  r.outFd = outPipe[0];
  r.errFd = errPipe[0];
  return r;
}

// Reads what is waiting on fd into text; closes fd at the end of the stream.
void drain(int& fd, std::string& text) {
  std::array<char, 4096> buf{};
  const ssize_t n = ::read(fd, buf.data(), buf.size());
  if (n > 0) {
    text.append(buf.data(), static_cast<std::size_t>(n));
  } else if (n == 0 || (errno != EINTR && errno != EAGAIN)) {
    closeFd(fd);
  }
}

void reap(Running& r) {
  closeFd(r.outFd);
  closeFd(r.errFd);
  int status = 0;
  while (::waitpid(r.pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.result.exitStatus = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

void runChildProcesses(const std::vector<ChildJob>& jobs, int parallel, const ChildDone& done,
                       const ChildCancel& cancelled) {
  if (parallel < 1) parallel = 1;
  std::vector<Running> running;
  std::size_t next = 0;
  bool stop = false;
  while (!stop && (next < jobs.size() || !running.empty())) {
    while (!stop && next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      Running r = spawn(next, jobs[next]);
      ++next;
      if (!r.result.spawned) {
        stop = !done(r.job, r.result);
      } else {
        running.push_back(std::move(r));
      }
    }
    if (stop || running.empty()) break;
    std::vector<pollfd> fds;
    for (const Running& r : running) {
      for (int fd : {r.outFd, r.errFd}) {
        if (fd >= 0) fds.push_back({fd, POLLIN, 0});
      }
    }
    if (!fds.empty()) ::poll(fds.data(), fds.size(), 100);
    for (Running& r : running) {
      for (const pollfd& p : fds) {
        if (p.revents == 0) continue;
        if (p.fd == r.outFd) drain(r.outFd, r.result.out);
        if (p.fd == r.errFd) drain(r.errFd, r.result.err);
      }
    }
    // A child that closed both pipes has ended (or is about to): reap it and report.
    for (auto it = running.begin(); it != running.end() && !stop;) {
      if (it->outFd >= 0 || it->errFd >= 0) {
        ++it;
        continue;
      }
      reap(*it);
      stop = !done(it->job, it->result);
      it = running.erase(it);
    }
    if (!stop && cancelled && cancelled()) stop = true;
  }
  for (Running& r : running) {
    ::kill(r.pid, SIGTERM);
    reap(r);
  }
}

}  // namespace ballcloth::cli
