// Shared by the libFuzzer targets in tests/fuzz: each target writes the input
// bytes to a file in a private temporary directory and hands its path to one
// reader. The readers' contract is to throw tinydem::InputError (or another
// std::runtime_error, e.g. from the filesystem) for bad input; the targets
// catch exactly that. Anything else is a finding: a crash, a hang, a
// sanitizer report, another exception type, or a result that breaks what the
// reader promises (checked with require(), which aborts).
#pragma once
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace tinydem::fuzz {

// "<tmp>/tinydem_fuzz_<pid>_XXXXXX/<name>", created once per process.
inline std::string input_path(const char* name) {
  static std::string dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string templ = std::string(base && *base ? base : "/tmp") + "/tinydem_fuzz_XXXXXX";
    if (!mkdtemp(templ.data())) {
      std::perror("mkdtemp");
      std::abort();
    }
    static std::string made;
    made = templ;
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(made, ignored);
    });
    return templ;
  }();
  return dir + "/" + name;
}

inline void write_input(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    std::perror(path.c_str());
    std::abort();
  }
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  if (std::fclose(f) != 0) std::abort();
}

// A broken promise of a reader that returned normally.
inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "tinydem fuzz finding: %s\n", what);
    std::abort();
  }
}

}  // namespace tinydem::fuzz
