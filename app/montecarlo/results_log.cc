#include "app/montecarlo/results_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace lander::montecarlo {
namespace {

std::runtime_error SystemError(const std::string& what, const std::filesystem::path& path) {
  return std::runtime_error(what + " " + path.string() + ": " + std::strerror(errno));
}

void WriteAll(int fd, const std::string& text, const std::filesystem::path& path) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw SystemError("writing", path);
    done += static_cast<size_t>(n);
  }
}

}  // namespace

LoadedResults LoadResults(const std::filesystem::path& path) {
  LoadedResults loaded;
  std::ifstream in(path, std::ios::binary);
  if (!in) return loaded;
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  size_t begin = 0;
  int line_number = 0;
  while (begin < text.size()) {
    const size_t end = text.find('\n', begin);
    const bool complete = end != std::string::npos;
    const std::string line = text.substr(begin, complete ? end - begin : std::string::npos);
    ++line_number;
    begin = complete ? end + 1 : text.size();
    if (line.empty()) continue;
    nlohmann::json record = nlohmann::json::parse(line, nullptr, false);
    const bool valid = !record.is_discarded() && record.is_object() && record.contains("seed") &&
                       record.contains("variant");
    if (valid && complete) {
      loaded.records.push_back(std::move(record));
    } else if (!complete) {
      // every append ends in a newline: a line without one was cut off by a kill
      loaded.truncated_tail = true;
    } else {
      loaded.error = path.string() + ":" + std::to_string(line_number) +
                     ": not an episode record (a JSON object with seed and variant)";
      return loaded;
    }
  }
  return loaded;
}

ResultsAppender::ResultsAppender(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw SystemError("opening", path);
}

ResultsAppender::~ResultsAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsAppender::Append(const nlohmann::json& record) {
  // one write of the whole line: O_APPEND puts it at the end in one piece
  WriteAll(fd_, record.dump() + "\n", path_);
  if (::fsync(fd_) != 0) throw SystemError("syncing", path_);
}

void WriteFileAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path partial = path.string() + ".partial";
  const int fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw SystemError("creating", partial);
  try {
    WriteAll(fd, text, partial);
    if (::fsync(fd) != 0) throw SystemError("syncing", partial);
  } catch (...) {
    ::close(fd);
    std::filesystem::remove(partial);
    throw;
  }
  ::close(fd);
  std::filesystem::rename(partial, path);
  // the rename itself reaches the disk with the directory
  const std::filesystem::path parent = path.has_parent_path() ? path.parent_path() : ".";
  const int dir = ::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

std::string ResultsText(const std::vector<nlohmann::json>& records) {
  std::string text;
  for (const nlohmann::json& record : records) text += record.dump() + "\n";
  return text;
}

}  // namespace lander::montecarlo
