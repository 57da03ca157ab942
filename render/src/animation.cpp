// ffmpeg reads numbered frames, so the frames are symlinked as 000000.png ... into a
// temporary folder; posix_spawnp with an argv (no shell) keeps odd file names harmless.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

#include "lgt/maps/error.h"
#include "lgt/render/snapshots.h"

extern char** environ;

namespace lgt::render {
namespace {

namespace fs = std::filesystem;

bool on_path(const std::string& exe) {
  if (exe.find('/') != std::string::npos) return ::access(exe.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= p.size()) {
    const std::size_t end = p.find(':', start);
    const std::string dir =
        p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!dir.empty() && ::access((dir + "/" + exe).c_str(), X_OK) == 0) return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

// Removes a folder when leaving scope.
struct TempDir {
  fs::path path;
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

void encode_animation(const std::vector<fs::path>& frames, const fs::path& out,
                      const AnimationOptions& options) {
  if (frames.empty()) throw InputError(out.string() + ": no frames to animate");
  const std::string ext = out.extension().string();
  if (ext != ".gif" && ext != ".mp4") {
    throw InputError(out.string() + ": animation must end in .gif or .mp4");
  }
  if (!(options.frames_per_s > 0.0)) throw InputError("animation frame rate must be > 0");
  for (const auto& f : frames) {
    if (!fs::exists(f)) throw InputError(f.string() + ": animation frame not found");
  }
  if (!on_path(options.ffmpeg)) {
    throw Error("render: '" + options.ffmpeg +
                "' not found on PATH; animations need ffmpeg (Debian package ffmpeg)");
  }
  std::string tmpl = (fs::temp_directory_path() / "lgt-anim-XXXXXX").string();
  if (::mkdtemp(tmpl.data()) == nullptr) {
    throw Error("render: cannot create a temporary folder for frames");
  }
  TempDir tmp{tmpl};
  for (std::size_t i = 0; i < frames.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "%06zu.png", i);
    fs::create_symlink(fs::absolute(frames[i]), tmp.path / name);
  }
  const fs::path partial = out.string() + ".part" + ext;  // ffmpeg picks the muxer by extension
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", options.frames_per_s);
  std::vector<std::string> args = {
      options.ffmpeg, "-nostdin",   "-hide_banner", "-loglevel", "error",
      "-y",           "-framerate", rate,           "-i",        (tmp.path / "%06d.png").string()};
  if (ext == ".gif") {
    args.insert(args.end(),
                {"-vf", "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=none",
                 "-loop", "0"});
  } else {
    args.insert(args.end(),
                {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                 "-preset", "veryfast", "-crf", "20", "-movflags", "+faststart"});
  }
  args.push_back(partial.string());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc =
      ::posix_spawnp(&pid, options.ffmpeg.c_str(), nullptr, nullptr, argv.data(), environ);
  if (rc != 0) throw Error("render: cannot start " + options.ffmpeg + ": " + std::strerror(rc));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::error_code ec;
    fs::remove(partial, ec);
    throw Error("render: ffmpeg failed to encode " + out.string() + " (exit status " +
                std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  std::error_code ec;
  fs::rename(partial, out, ec);
  if (ec) throw InputError(out.string() + ": cannot move animation into place: " + ec.message());
}

}  // namespace lgt::render
