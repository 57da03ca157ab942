#include "lgt/maps/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>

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

}  // namespace lgt
