#include "lgt/maps/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "lgt/maps/error.h"

namespace lgt {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  // Unique per process and object, so concurrent writers of one name never share a file.
  static std::atomic<unsigned> counter{0};
  // A folder of that name: the rename at commit() would fail after all the work is done.
  if (std::filesystem::is_directory(path_)) {
    throw InputError(path_ + ": is a folder, cannot write a file of that name");
  }
  tmp_path_ = path_ + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  out_.open(tmp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError(path_ + ": cannot write (temporary file " + tmp_path_ + ")");
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(tmp_path_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw Error(path_ + ": write failed (disk full?)");
  out_.close();
  // fsync the data before the rename makes it visible under the final name.
  const int fd = ::open(tmp_path_.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  std::error_code ec;
  std::filesystem::rename(tmp_path_, path_, ec);
  if (ec) throw Error(path_ + ": cannot rename temporary file into place: " + ec.message());
  committed_ = true;
  // Make the rename itself durable.
  const std::filesystem::path parent = std::filesystem::path(path_).parent_path();
  const std::string dir = parent.empty() ? "." : parent.string();
  if (const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY); dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

void write_file_atomic(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.stream() << content;
  f.commit();
}

namespace {

// The writer's pid of "<name>.tmp.<pid>.<n>", or 0 when `file` is not such a name.
pid_t temporary_owner(const std::string& file, const std::string& name) {
  const std::string prefix = name + ".tmp.";
  if (file.size() <= prefix.size() || file.compare(0, prefix.size(), prefix) != 0) return 0;
  const std::size_t dot = file.find('.', prefix.size());
  if (dot == std::string::npos || dot == prefix.size() || dot + 1 == file.size()) return 0;
  const auto digits = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) {
      if (file[i] < '0' || file[i] > '9') return false;
    }
    return true;
  };
  if (!digits(prefix.size(), dot) || !digits(dot + 1, file.size()) || dot - prefix.size() > 9) {
    return 0;
  }
  return static_cast<pid_t>(std::stol(file.substr(prefix.size(), dot - prefix.size())));
}

bool process_alive(pid_t pid) { return ::kill(pid, 0) == 0 || errno == EPERM; }

}  // namespace

std::size_t remove_stale_temporaries(const std::string& dir,
                                     const std::vector<std::string>& names) {
  std::size_t removed = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string file = entry.path().filename().string();
    for (const auto& name : names) {
      const pid_t owner = temporary_owner(file, name);
      if (owner <= 0 || process_alive(owner)) continue;
      std::error_code rm;
      if (std::filesystem::remove(entry.path(), rm)) ++removed;
      break;
    }
  }
  return removed;
}

}  // namespace lgt
