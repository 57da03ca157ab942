// Shared by the libFuzzer targets: an input becomes a file (every lgt reader takes a
// path), and a reader may reject it only the way lgt promises: an lgt::InputError (one
// line, exit 2 in the CLI). Anything else escaping (a std:: exception, an lgt::Error or
// maps::MapError, which mean a broken contract and exit 1) aborts, so libFuzzer records
// the input as a crash.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include "lgt/maps/error.h"

namespace lgt::fuzz {

// A scratch file in /dev/shm (or $TMPDIR) that lives for one input.
class ScratchFile {
 public:
  ScratchFile(const std::string& suffix, const std::uint8_t* data, std::size_t size) {
    const char* dir = std::getenv("LGT_FUZZ_TMP");
    path_ = std::string(dir != nullptr ? dir : "/dev/shm") + "/lgt-fuzz-" +
            std::to_string(::getpid()) + "-" + std::to_string(counter_++) + suffix;
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  ~ScratchFile() { std::remove(path_.c_str()); }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  static inline unsigned long counter_ = 0;
  std::string path_;
};

// Runs `read`; a clean rejection is fine, any other exception aborts with its message.
template <class F>
void expect_clean(F&& read) {
  try {
    read();
  } catch (const lgt::InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lgt fuzz: the reader threw something other than an input error: %s\n",
                 e.what());
    std::abort();
  }
}

}  // namespace lgt::fuzz
