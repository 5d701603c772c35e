#include "app/montecarlo/episode_pool.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace lander::montecarlo {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string FormatSeconds(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}

}  // namespace

const char* ToString(EpisodeStatus status) {
  switch (status) {
    case EpisodeStatus::kCompleted:
      return "completed";
    case EpisodeStatus::kBadInput:
      return "bad input";
    case EpisodeStatus::kError:
      return "error";
  }
  return "unknown";
}

std::string LastLine(const std::filesystem::path& path, size_t max_chars) {
  std::ifstream in(path, std::ios::binary);
  std::string line, last;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    // progress lines redrawn with \r: the last redraw is what was on screen
    const size_t cr = line.rfind('\r');
    if (cr != std::string::npos) line = line.substr(cr + 1);
    if (!line.empty()) last = line;
  }
  if (last.size() > max_chars) last = last.substr(0, max_chars) + "...";
  return last;
}

EpisodePool::~EpisodePool() { KillAll(); }

void EpisodePool::Start(const EpisodeLaunch& launch) {
  std::filesystem::remove_all(launch.dir);
  std::filesystem::create_directories(launch.dir);
  const std::string log = (launch.dir / "log.txt").string();

  // everything the child needs is built before fork: after it only async-signal-safe calls
  std::vector<std::string> args = {
      launch.command,     "run", launch.scenario, "--seed", std::to_string(launch.seed), "--out",
      launch.dir.string()};
  for (const std::string& set : launch.sets) {
    args.push_back("--set");
    args.push_back(set);
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();
  const rlim_t memory = static_cast<rlim_t>(launch.memory_limit_mb * 1024.0 * 1024.0);

  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the batch died before prctl took effect
    const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = ::open("/dev/null", O_RDONLY);
    if (out < 0 || in < 0) ::_exit(126);
    ::dup2(in, STDIN_FILENO);
    ::dup2(out, STDOUT_FILENO);
    ::dup2(out, STDERR_FILENO);
    if (memory > 0) {
      const struct rlimit limit = {memory, memory};
      ::setrlimit(RLIMIT_AS, &limit);
    }
    ::execv(argv[0], argv.data());
    const char message[] = "lander mc: could not execute the episode command\n";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, message, sizeof(message) - 1);
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also here, so the group exists whichever of the two runs first
  running_.push_back({launch, pid, std::chrono::steady_clock::now(), false});
}

std::vector<EpisodeOutcome> EpisodePool::Wait(double max_wait_s) {
  std::vector<EpisodeOutcome> finished;
  const auto start = std::chrono::steady_clock::now();
  while (true) {
    for (size_t i = 0; i < running_.size();) {
      Running& episode = running_[i];
      // look without reaping: while the leader is a zombie its process group id stays taken,
      // so killing the group below cannot hit an unrelated process
      siginfo_t info{};
      const int r = ::waitid(P_PID, episode.pid, &info, WEXITED | WNOHANG | WNOWAIT);
      const bool exited = r == 0 && info.si_pid == episode.pid;
      if (!exited && !episode.timed_out && SecondsSince(episode.start) > episode.launch.timeout_s) {
        episode.timed_out = true;
        ::kill(-episode.pid, SIGKILL);
      }
      if (!exited) {
        ++i;
        continue;
      }
      ::kill(-episode.pid, SIGKILL);  // whatever the episode left running in its group
      int status = 0;
      ::waitpid(episode.pid, &status, 0);
      finished.push_back(Finish(episode, status));
      running_.erase(running_.begin() + static_cast<long>(i));
    }
    if (!finished.empty() || running_.empty() || SecondsSince(start) >= max_wait_s) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return finished;
}

EpisodeOutcome EpisodePool::Finish(const Running& episode, int wait_status) const {
  EpisodeOutcome outcome;
  outcome.id = episode.launch.id;
  outcome.wall_s = SecondsSince(episode.start);
  const std::filesystem::path log = episode.launch.dir / "log.txt";
  outcome.last_output = LastLine(log);
  if (episode.timed_out) {
    outcome.message = "timeout: no result within " + FormatSeconds(episode.launch.timeout_s) +
                      " s of wall clock, process group killed";
    return outcome;
  }
  if (WIFSIGNALED(wait_status)) {
    const int sig = WTERMSIG(wait_status);
    outcome.signal = sig;
    // SIGKILL that is not ours is most often the kernel's out-of-memory killer
    outcome.message = std::string(sig == SIGKILL ? "killed" : "crash") + ": signal " +
                      std::to_string(sig) + " (" + ::strsignal(sig) + ")" +
                      (sig == SIGKILL ? ", out of memory?" : "");
    return outcome;
  }
  const int code = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
  if (code == 2) {
    outcome.status = EpisodeStatus::kBadInput;
    outcome.message = "the episode rejected its input (exit status 2)";
    return outcome;
  }
  if (code != 0) {
    outcome.message =
        code == 1 ? "internal error: exit status 1" : "exit status " + std::to_string(code);
    return outcome;
  }
  const std::filesystem::path result = episode.launch.dir / "result.json";
  std::ifstream in(result);
  outcome.result = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
  if (!in || outcome.result.is_discarded() || !outcome.result.is_object()) {
    outcome.message = "exit status 0 but no readable result.json";
    outcome.result = nlohmann::json();
    return outcome;
  }
  outcome.status = EpisodeStatus::kCompleted;
  return outcome;
}

void EpisodePool::KillAll() {
  for (const Running& episode : running_) ::kill(-episode.pid, SIGKILL);
  for (const Running& episode : running_) {
    int status = 0;
    ::waitpid(episode.pid, &status, 0);
  }
  running_.clear();
}

}  // namespace lander::montecarlo
