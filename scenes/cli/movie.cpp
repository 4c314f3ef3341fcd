// `tinydem movie DIR [--fps F] [--out FILE.mp4]`: DIR/frame%06d.png into an
// MP4 (H.264) with ffmpeg, when ffmpeg is installed; says how to install it
// when it is not. Written under a temporary name and renamed.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "scenes/cli/commands.hpp"
#include "scenes/cli/options.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/output/pictures.hpp"

namespace tinydem {

namespace {

namespace fs = std::filesystem;

// The path of an executable on PATH, or empty.
std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, end - start);
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate;
    start = end + 1;
  }
  return {};
}

struct MovieArgs {
  std::string dir, out;
  int fps = 30;
};

int movie(const MovieArgs& a) {
  const std::string& dir = a.dir;
  const int fps = a.fps;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir + ": no such directory");
  const auto frames = numbered_files(dir, "frame", "png");
  if (frames.empty()) throw InputError(dir + ": no frames frame%06d.png (make them with tinydem run or tinydem render)");
  for (std::size_t i = 1; i < frames.size(); ++i)
    if (frames[i].first != frames[i - 1].first + 1)
      throw InputError(dir + ": " + numbered_name("frame", frames[i - 1].first + 1, "png") +
                       " is missing (ffmpeg needs frames numbered without gaps)");
  const std::string out = a.out.empty() ? dir + "/movie.mp4" : a.out;

  const std::string ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty()) {
    std::fprintf(stderr,
                 "tinydem: movie: ffmpeg is not installed; install it (Debian/Ubuntu: sudo apt-get install ffmpeg) "
                 "and run this again; the %zu frames are in %s/frame%%06d.png\n",
                 frames.size(), dir.c_str());
    return 1;
  }
  const std::string tmp = out + ".tmp" + std::to_string(::getpid());
  std::vector<std::string> argv_s = {ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-framerate",
                                     std::to_string(fps), "-start_number", std::to_string(frames.front().first), "-i",
                                     dir + "/frame%06d.png", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-vf",
                                     "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-movflags", "+faststart", "-f", "mp4", tmp};
  std::vector<char*> argv;
  for (std::string& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("movie: cannot start ffmpeg");
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("movie: ffmpeg failed (status " + std::to_string(status) + ") making " + out);
  }
  if (std::rename(tmp.c_str(), out.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(out + ": cannot write");
  }
  std::printf("tinydem: %zu frames at %d fps into %s\n", frames.size(), fps, out.c_str());
  return 0;
}

}  // namespace

Command add_movie(CLI::App& app) {
  auto a = std::make_shared<MovieArgs>();
  CLI::App* cmd = app.add_subcommand("movie", "DIR/frame%06d.png into an MP4 (H.264), with ffmpeg");
  cmd->add_option("DIR", a->dir, "a directory of frames frame%06d.png (tinydem run or tinydem render)");
  add_integer(*cmd, "--fps", a->fps, 1, 240, "frames per second, 1 to 240 (default 30)")->option_text("F");
  cmd->add_option("--out", a->out, "the movie (default DIR/movie.mp4)")->option_text("FILE.mp4");
  cmd->callback([a] {
    if (a->dir.empty()) throw InputError("expected a directory of frames frame%06d.png");
  });
  return [a] { return movie(*a); };
}

}  // namespace tinydem
