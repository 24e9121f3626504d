#include "batch/process_pool.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <system_error>
#include <thread>

#include "iceplan/batch.hpp"

extern char** environ;

namespace iceplan {
namespace {

using Clock = std::chrono::steady_clock;

// How often a pending stop request is looked at while children run.
constexpr int kStopCheckMs = 100;
// Without pidfds (kernels before 5.3) the pool polls waitpid at this period.
constexpr std::chrono::milliseconds kFallbackPoll{5};

int open_pidfd(pid_t pid) {
#ifdef SYS_pidfd_open
  return static_cast<int>(syscall(SYS_pidfd_open, pid, 0));
#else
  (void)pid;
  errno = ENOSYS;
  return -1;
#endif
}

struct Running {
  std::size_t index;
  pid_t pid;
  int pidfd;  // -1 when unavailable
  Clock::time_point start;
};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::vector<std::string> child_environment(const ProcessSpec& spec) {
  std::vector<std::string> env;
  for (char** entry = environ; entry != nullptr && *entry != nullptr; ++entry) {
    env.emplace_back(*entry);
  }
  for (const auto& [name, value] : spec.default_env) {
    if (std::getenv(name.c_str()) == nullptr) env.push_back(name + "=" + value);
  }
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  out.reserve(strings.size() + 1);
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// Starts one child; on failure returns the reason (and no process exists).
std::string spawn(const ProcessSpec& spec, pid_t& pid) {
  posix_spawn_file_actions_t actions;
  if (posix_spawn_file_actions_init(&actions) != 0) return "cannot set up posix_spawn";
  const auto redirect = [&](int fd, const std::string& path, int flags) {
    return posix_spawn_file_actions_addopen(&actions, fd, path.empty() ? "/dev/null" : path.c_str(),
                                            flags, 0644);
  };
  int rc = posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  if (rc == 0) rc = redirect(STDOUT_FILENO, spec.stdout_path, O_WRONLY | O_CREAT | O_TRUNC);
  if (rc == 0) rc = redirect(STDERR_FILENO, spec.stderr_path, O_WRONLY | O_CREAT | O_TRUNC);
  if (rc != 0) {
    posix_spawn_file_actions_destroy(&actions);
    return std::string("cannot set up the child's files: ") + std::strerror(rc);
  }
  std::vector<std::string> argv_strings{spec.program};
  argv_strings.insert(argv_strings.end(), spec.args.begin(), spec.args.end());
  std::vector<std::string> env_strings = child_environment(spec);
  std::vector<char*> argv = pointers(argv_strings);
  std::vector<char*> envp = pointers(env_strings);
  rc = posix_spawn(&pid, spec.program.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return "cannot start '" + spec.program + "': " + std::strerror(rc);
  return "";
}

// Reaps the child if it has exited; fills `result` then.
bool try_reap(const Running& child, ProcessResult& result) {
  int status = 0;
  pid_t got = 0;
  do {
    got = waitpid(child.pid, &status, WNOHANG);
  } while (got < 0 && errno == EINTR);
  if (got == 0) return false;
  result.started = true;
  result.wall_s = seconds_since(child.start);
  if (got < 0) {  // not our child any more (someone else reaped it): nothing to report
    result.start_error = std::string("lost the child process: ") + std::strerror(errno);
    return true;
  }
  if (WIFEXITED(status)) {
    result.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.signal = WTERMSIG(status);
  }
  return true;
}

}  // namespace

std::vector<ProcessResult> run_processes(const std::vector<ProcessSpec>& specs, int jobs,
                                         const PoolCallbacks& callbacks) {
  const std::size_t limit = static_cast<std::size_t>(std::max(jobs, 1));
  std::vector<ProcessResult> results(specs.size());
  std::vector<Running> running;
  std::size_t next = 0;
  const auto tick_period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(std::max(callbacks.tick_s, 0.01)));
  Clock::time_point next_tick = Clock::now() + tick_period;

  const auto finish = [&](std::size_t index) {
    if (callbacks.on_finish) callbacks.on_finish(index, results[index]);
  };

  bool stopping = false;
  while (next < specs.size() || !running.empty()) {
    if (!stopping && callbacks.stop_requested && callbacks.stop_requested()) {
      stopping = true;
      for (const Running& child : running) kill(child.pid, SIGTERM);
      while (next < specs.size()) {
        const std::size_t index = next++;
        results[index].start_error = kInterruptedStartError;
        if (callbacks.on_start) callbacks.on_start(index);  // every on_finish has its on_start
        finish(index);
      }
      if (running.empty()) break;
    }
    while (running.size() < limit && next < specs.size()) {
      const std::size_t index = next++;
      if (callbacks.on_start) callbacks.on_start(index);
      pid_t pid = 0;
      const Clock::time_point start = Clock::now();
      const std::string error = spawn(specs[index], pid);
      if (!error.empty()) {
        results[index].start_error = error;
        finish(index);
        continue;
      }
      running.push_back({index, pid, open_pidfd(pid), start});
    }
    if (running.empty()) continue;

    // Wait until a child exits or the next tick is due.
    int timeout_ms = -1;
    if (callbacks.on_tick) {
      const auto until_tick = next_tick - Clock::now();
      timeout_ms = static_cast<int>(std::max<long long>(
          0, std::chrono::duration_cast<std::chrono::milliseconds>(until_tick).count() + 1));
    }
    // A stop request that lands just before poll() must not wait for a child to exit.
    if (callbacks.stop_requested && !stopping) {
      timeout_ms = timeout_ms < 0 ? kStopCheckMs : std::min(timeout_ms, kStopCheckMs);
    }
    const bool have_pidfds = std::all_of(running.begin(), running.end(),
                                         [](const Running& child) { return child.pidfd >= 0; });
    if (have_pidfds) {
      std::vector<pollfd> fds;
      for (const Running& child : running) fds.push_back({child.pidfd, POLLIN, 0});
      const int ready = poll(fds.data(), static_cast<nfds_t>(fds.size()), timeout_ms);
      if (ready < 0 && errno != EINTR) {
        std::this_thread::sleep_for(kFallbackPoll);  // poll itself failed: degrade to polling
      }
    } else {
      std::this_thread::sleep_for(kFallbackPoll);
    }

    for (auto it = running.begin(); it != running.end();) {
      ProcessResult& result = results[it->index];
      if (try_reap(*it, result)) {
        if (it->pidfd >= 0) close(it->pidfd);
        const std::size_t index = it->index;
        it = running.erase(it);
        finish(index);
      } else {
        ++it;
      }
    }
    if (callbacks.on_tick && Clock::now() >= next_tick) {
      callbacks.on_tick();
      next_tick = Clock::now() + tick_period;
    }
  }
  return results;
}

std::string current_executable() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : self.string();
}

int available_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) {
    const int count = CPU_COUNT(&set);
    if (count > 0) return count;
  }
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

std::string signal_name(int signal) {
  if (const char* abbreviation = sigabbrev_np(signal)) return std::string("SIG") + abbreviation;
  return "signal " + std::to_string(signal);
}

std::string read_file_tail(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff keep =
      std::min<std::streamoff>(size, static_cast<std::streamoff>(max_bytes));
  in.seekg(size - keep);
  std::string tail(static_cast<std::size_t>(keep), '\0');
  in.read(tail.data(), keep);
  tail.resize(static_cast<std::size_t>(in.gcount()));
  if (keep < size) {
    // Start at a line boundary if there is one in the first part of the tail.
    const std::size_t newline = tail.find('\n');
    if (newline != std::string::npos && newline < tail.size() / 2) tail.erase(0, newline + 1);
  }
  return tail;
}

}  // namespace iceplan
