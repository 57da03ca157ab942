// Atomic file output: content goes to a temporary file beside the target, which is
// fsync'ed and renamed over the target on commit(). An interrupted writer leaves the
// previous file (or nothing) in place, never a half-written one.
#pragma once

#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

namespace lgt {

class AtomicFile {
 public:
  // Throws lgt::InputError when the temporary file cannot be created.
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // Flushes, fsyncs and renames into place. Throws lgt::Error on I/O failure.
  void commit();

 private:
  std::string path_, tmp_path_;
  std::ofstream out_;
  bool committed_ = false;
};

// Convenience: the whole content at once.
void write_file_atomic(const std::string& path, const std::string& content);

// Removes the temporary files "<dir>/<name>.tmp.<pid>.<n>" that an AtomicFile for
// "<dir>/<name>" left behind when its process died before commit() (SIGKILL, power loss),
// for each of `names`. Files of a process that is still running are kept; nothing else is
// touched. Returns how many files were removed.
std::size_t remove_stale_temporaries(const std::string& dir, const std::vector<std::string>& names);

}  // namespace lgt
