// Running the tinydem executable as a child process, and temporary
// directories, for the end-to-end tests.
#pragma once
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace tinydem_test {

namespace fs = std::filesystem;

struct TempDir {
  fs::path dir;
  TempDir() {
    static unsigned counter = 0;
    dir = fs::temp_directory_path() /
          ("tinydem_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string path(const std::string& name) const { return (dir / name).string(); }
  // Writes a file (and its folders) in the directory; returns its path.
  std::string write(const std::string& name, const std::string& content) const {
    const fs::path p = dir / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << content;
    return p.string();
  }
};

inline std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

inline void write_text(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

struct Run {
  bool exited = false;
  int code = -1;
  std::string out, err;
};

// Starts `tinydem args...` (fork/exec, no shell) with stdout and stderr going
// to files in capture_dir; env entries "NAME=value" replace or add variables.
// TINYDEM_SCENES is dropped, so built-in scenes come from the source tree.
inline pid_t start_tinydem(const std::vector<std::string>& args, const fs::path& capture_dir,
                           const std::vector<std::string>& env = {}) {
  const std::string out_path = (capture_dir / "stdout.txt").string(), err_path = (capture_dir / "stderr.txt").string();
  std::vector<std::string> argv_s{TINYDEM_BINARY};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_s(env);
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    const std::string name = entry.substr(0, entry.find('='));
    bool replaced = name == "TINYDEM_SCENES";
    for (const std::string& v : env) replaced = replaced || v.substr(0, v.find('=')) == name;
    if (!replaced) env_s.push_back(entry);
  }
  std::vector<char*> envp;
  for (std::string& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {  // only async-signal-safe calls until exec
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0) ::_exit(127);
    ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(err, 2);
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  return pid;
}

// Waits for a child started by start_tinydem and collects what it printed.
inline Run finish_tinydem(pid_t pid, const fs::path& capture_dir) {
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  Run r;
  r.exited = WIFEXITED(status);
  r.code = r.exited ? WEXITSTATUS(status) : -1;
  r.out = slurp(capture_dir / "stdout.txt");
  r.err = slurp(capture_dir / "stderr.txt");
  std::error_code ec;
  fs::remove(capture_dir / "stdout.txt", ec);
  fs::remove(capture_dir / "stderr.txt", ec);
  return r;
}

inline Run run_tinydem(const std::vector<std::string>& args, const fs::path& capture_dir,
                       const std::vector<std::string>& env = {}) {
  return finish_tinydem(start_tinydem(args, capture_dir, env), capture_dir);
}

// Exit code `code` and exactly one line on stderr that contains every part.
inline void check_one_line_error(const Run& r, int code, const std::vector<std::string>& parts) {
  INFO("stderr: " << r.err);
  INFO("stdout: " << r.out);
  REQUIRE(r.exited);
  CHECK(r.code == code);
  REQUIRE(!r.err.empty());
  CHECK(r.err.back() == '\n');
  CHECK(r.err.find('\n') == r.err.size() - 1);
  for (const std::string& p : parts) CHECK_THAT(r.err, Catch::Contains(p));
}

}  // namespace tinydem_test
