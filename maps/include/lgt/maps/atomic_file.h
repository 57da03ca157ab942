// Atomic file output: content goes to a temporary file beside the target, which is
// fsync'ed and renamed over the target on commit(). An interrupted writer leaves the
// previous file (or nothing) in place, never a half-written one.
#pragma once

#include <fstream>
#include <string>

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

}  // namespace lgt
