// Whole-file reads and atomic writes (see atomic_file.hpp).
#include "scenes/files/atomic_file.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdarg>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <system_error>

namespace tinydem {
namespace {

std::runtime_error file_error(const std::string& path, const char* what, int err) {
  return std::runtime_error(path + ": " + what + ": " + std::strerror(err));
}

// errno of the stream operation that just failed; EIO if the library set none.
int last_error() { return errno != 0 ? errno : EIO; }

// Flushes and closes f, whatever happens; returns 0, or the errno of the first
// failure, including a write that failed earlier and left the stream in error.
int flush_and_close(std::FILE* f) {
  errno = 0;
  int err = 0;
  if (std::fflush(f) != 0 || std::ferror(f)) err = last_error();
  errno = 0;
  if (std::fclose(f) != 0 && err == 0) err = last_error();
  return err;
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

void put(std::FILE* f, const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  errno = 0;
  const int written = std::vfprintf(f, format, args);
  va_end(args);
  if (written < 0) throw std::system_error(last_error(), std::generic_category());
}

void write_file_atomically(const std::string& path, const std::function<void(std::FILE*)>& fill) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw file_error(path, "cannot write", errno);
  try {
    fill(f);
  } catch (const std::system_error& e) {  // from put()
    std::fclose(f);
    std::remove(tmp.c_str());
    throw file_error(path, "cannot write", e.code().value());
  } catch (...) {
    std::fclose(f);
    std::remove(tmp.c_str());
    throw;
  }
  if (const int err = flush_and_close(f)) {
    std::remove(tmp.c_str());
    throw file_error(path, "cannot write", err);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw file_error(path, "cannot write", err);
  }
}

std::string read_file(const std::string& path) {
  const std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) throw file_error(path, "cannot open", errno);
  std::string text;
  char buffer[1 << 16];
  std::size_t n;
  int err;
  do {  // a short count means end of file or an error
    errno = 0;
    n = std::fread(buffer, 1, sizeof buffer, f.get());
    err = last_error();
    text.append(buffer, n);
  } while (n == sizeof buffer);
  if (std::ferror(f.get())) throw file_error(path, "cannot read", err);
  return text;
}

void remove_stale_temporaries(const std::string& dir) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const std::size_t at = name.rfind(".tmp");
    if (at == std::string::npos || at + 4 == name.size()) continue;
    const std::string digits = name.substr(at + 4);
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH) std::filesystem::remove(entry.path(), ec);
  }
}

}  // namespace tinydem
