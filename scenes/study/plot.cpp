#include "scenes/study/plot.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "scenes/files/atomic_file.hpp"

namespace tinydem::study {

namespace {

// Runs gnuplot with args in dir, its output into log (or nowhere); true on exit code 0.
bool run_gnuplot(const std::string& dir, const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> argv_s{"gnuplot"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) return false;
  if (pid == 0) {  // async-signal-safe calls only until exec
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = log.empty() ? ::open("/dev/null", O_WRONLY)
                                : ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || ::chdir(dir.c_str()) != 0) ::_exit(127);
    ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(out, 2);
    ::execvp(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return false;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

bool gnuplot_available() {
  return run_gnuplot(".", {"-e", "set terminal pngcairo; set output '/dev/null'; plot 1"}, "");
}

std::string gp_quote(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string default_marker(double x, const std::string& text, double label_y) {
  char line[512];
  std::snprintf(line, sizeof line,
                "set arrow from %.10g, graph 0 to %.10g, graph 1 nohead dashtype 2 linewidth 2 linecolor rgb 'gray40' front\n"
                "set label %s at %.10g, graph %.3g left offset 0.5, 0 textcolor rgb 'gray30' front\n",
                x, x, gp_quote(text).c_str(), x, label_y);
  return line;
}

void plot(Output& out, const std::string& name, const std::string& body) {
  const std::string script = name + ".gp", png = name + ".png", tmp = name + ".png.part";
  write_file_atomically(out.dir + "/" + script, [&](std::FILE* f) {
    put(f, "# Made by tinydem study; run `gnuplot %s` in this directory to draw %s again.\n", script.c_str(),
        png.c_str());
    // tinydem study sets `out` to a temporary name and renames the finished picture.
    put(f, "set terminal pngcairo size 1000,680 enhanced font 'Sans,11'\nif (!exists(\"out\")) out = %s\nset output out\n",
        gp_quote(png).c_str());
    put(f, "set datafile separator ','\nset grid\nset key below box\n%s", body.c_str());
  });
  out.files.push_back(out.dir + "/" + script);
  const std::string log = out.dir + "/" + name + ".log";
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!run_gnuplot(out.dir, {"-e", "out = " + gp_quote(tmp), script}, log)) {
    std::ifstream in(log);
    std::string first;
    std::getline(in, first);
    while (first.empty() && std::getline(in, first)) {
    }
    out.say("plot " + png + ": gnuplot failed (" + first + "); see " + log);
    fs::remove(out.dir + "/" + tmp, ec);
    return;
  }
  fs::remove(log, ec);
  fs::rename(out.dir + "/" + tmp, out.dir + "/" + png, ec);
  if (ec) throw std::runtime_error(out.dir + "/" + png + ": cannot write: " + ec.message());
  out.files.push_back(out.dir + "/" + png);
}

}  // namespace tinydem::study
