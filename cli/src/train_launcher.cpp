#include "train_launcher.h"

#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <thread>
#include <vector>

#include "interrupt.h"
#include "lgt/maps/error.h"
#include "lgt/scenarios/process_pool.h"

extern char** environ;

namespace lgt::cli {
namespace {

// This process's argv, from /proc/self/cmdline.
std::vector<std::string> own_arguments() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> args;
  std::string cur;
  for (char ch : all) {
    if (ch == '\0') {
      args.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  return args;
}

// A loopback port nobody listens on now (bound once, then released).
int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw Error(std::string("socket: ") + std::strerror(errno));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof(addr);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    ::close(fd);
    throw Error(std::string("no free loopback port: ") + std::strerror(errno));
  }
  ::close(fd);
  return ntohs(addr.sin_port);
}

}  // namespace

int launch_local_ranks(int ranks, const std::string& checkpoint) {
  std::vector<std::string> base;
  const auto own = own_arguments();
  for (std::size_t i = 1; i < own.size(); ++i) {  // argv[0] is replaced by the executable
    if (own[i] == "--ranks") {
      ++i;
      continue;
    }
    if (own[i].rfind("--ranks=", 0) == 0) continue;
    base.push_back(own[i]);
  }
  const std::string exe = scenarios::self_executable();
  const std::string master = "127.0.0.1:" + std::to_string(free_port());
  const InterruptGuard interrupt("lgt train");
  std::vector<pid_t> pids;
  for (int r = 0; r < ranks; ++r) {
    std::vector<std::string> args = {exe};
    args.insert(args.end(), base.begin(), base.end());
    args.insert(args.end(), {"--world-size", std::to_string(ranks), "--rank", std::to_string(r),
                             "--master", master});
    std::vector<char*> argv;
    for (auto& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    const std::string log = checkpoint + ".rank" + std::to_string(r) + ".log";
    if (r > 0) {
      posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, 0644);
      posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
    }
    // Their own process group: a terminal's Ctrl-C reaches only us, and we pass it on once.
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, 0);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, exe.c_str(), &fa, &attr, argv.data(), environ);
    posix_spawnattr_destroy(&attr);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) {
      for (pid_t p : pids) ::kill(p, SIGTERM);
      for (pid_t p : pids) waitpid(p, nullptr, 0);
      throw Error("cannot start rank " + std::to_string(r) + ": " + std::strerror(rc));
    }
    pids.push_back(pid);
  }
  std::fprintf(stderr, "lgt train: %d ranks on %s (rank r > 0 logs to %s.rank<r>.log)\n", ranks,
               master.c_str(), checkpoint.c_str());
  int first_failure = 0, forwarded = 0;
  std::size_t left = pids.size();
  std::vector<bool> done(pids.size(), false);
  while (left > 0) {
    const int sig = interrupt.flag().load();
    if (sig != 0 && forwarded == 0) {
      forwarded = sig;
      for (std::size_t i = 0; i < pids.size(); ++i) {
        if (!done[i]) ::kill(pids[i], sig);
      }
    }
    for (std::size_t i = 0; i < pids.size(); ++i) {
      if (done[i]) continue;
      int status = 0;
      const pid_t got = waitpid(pids[i], &status, WNOHANG);
      if (got != pids[i]) continue;
      done[i] = true;
      --left;
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      // A rank that stopped on the signal we passed on did what it was asked: the others,
      // rank 0 among them writing the checkpoint, are left to finish too.
      const bool stopped_as_asked = forwarded != 0 && code == 128 + forwarded;
      if (code != 0 && first_failure == 0 && !stopped_as_asked) {
        first_failure = code;
        // The others would wait for it in their next all-reduce: stop them too (only rank
        // 0 writes, atomically, so a kill loses no file).
        for (std::size_t k = 0; k < pids.size(); ++k) {
          if (!done[k]) ::kill(pids[k], forwarded != 0 ? SIGKILL : SIGTERM);
        }
        forwarded = forwarded != 0 ? forwarded : SIGTERM;
        if (i > 0) {
          std::fprintf(stderr, "lgt train: rank %zu exited %d; its log: %s.rank%zu.log\n", i, code,
                       checkpoint.c_str(), i);
        }
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (first_failure != 0) return first_failure;
  return interrupt.signal() != 0 ? interrupt.exit_code() : 0;
}

}  // namespace lgt::cli
