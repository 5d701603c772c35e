#include "app/page/gnuplot.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/number_text.h"

namespace lander::page {
namespace {

namespace fs = std::filesystem;

// tableau-like, the batch report's colours since its first plots
constexpr const char* kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                    "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};

// a directory of our own under TMPDIR, removed with everything in it when this goes
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "lander_gnuplot_XXXXXX").string();
    if (!::mkdtemp(pattern.data())) {
      throw GnuplotError("making a directory for gnuplot in " + fs::temp_directory_path().string() +
                         ": " + std::strerror(errno));
    }
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void Write(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  if (!out) throw GnuplotError("writing " + path.string());
}

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// gnuplot SCRIPT in dir, its output in dir/gnuplot.log; the exit status (127: not found)
int RunGnuplot(const fs::path& dir, const std::string& script) {
  const std::string dir_text = dir.string(), log = (dir / "gnuplot.log").string();
  std::string program = "gnuplot", file = script;
  char* argv[] = {program.data(), file.data(), nullptr};
  const pid_t pid = ::fork();
  if (pid < 0) throw GnuplotError(std::string("starting gnuplot: fork: ") + std::strerror(errno));
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || ::chdir(dir_text.c_str()) != 0) ::_exit(126);
    const int null = ::open("/dev/null", O_RDONLY);
    ::dup2(null, STDIN_FILENO);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::execvp(argv[0], argv);
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

bool GnuplotAvailable() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (size_t begin = 0; begin <= dirs.size();) {
    size_t end = dirs.find(':', begin);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = end > begin ? dirs.substr(begin, end - begin) : ".";
    if (::access((fs::path(dir) / "gnuplot").c_str(), X_OK) == 0) return true;
    begin = end + 1;
  }
  return false;
}

std::string CommonStyle() {
  std::string style =
      "set encoding utf8\n"
      "set border 3 lw 1 lc rgb '#444444'\n"
      "set tics nomirror out scale 0.6 textcolor rgb '#333333'\n"
      "set grid xtics ytics lw 1 lc rgb '#e3e3e3' dt 1\n"
      "set key top right opaque box lc rgb '#cccccc' samplen 2 spacing 1.1\n"
      "set style fill solid 0.65 border lc rgb '#333333'\n"
      "set title font ',13'\n"
      "set datafile missing NaN\n";
  for (int i = 0; i < 8; ++i) {
    style += "set linetype " + std::to_string(i + 1) + " lc rgb '" + kPalette[i] +
             "' lw 2 pt 7 ps 0.8\n";
  }
  return style;
}

std::string Quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += '\'';
    if (c != '\n') out += c;
  }
  return out + "'";
}

std::string Datablock(const std::string& name, const std::vector<std::vector<double>>& columns) {
  std::string block = "$" + name + " << EOD\n";
  const size_t rows = columns.empty() ? 0 : columns.front().size();
  for (size_t i = 0; i < rows; ++i) {
    for (size_t k = 0; k < columns.size(); ++k) {
      if (k > 0) block += ' ';
      const double x = i < columns[k].size() ? columns[k][i] : NAN;
      if (std::isfinite(x)) {
        AppendNumber(block, x);
      } else {
        block += "NaN";
      }
    }
    block += '\n';
  }
  return block + "EOD\n";
}

std::string SeriesColour(int i) { return kPalette[((i % 8) + 8) % 8]; }

std::vector<std::string> RenderSvg(const std::vector<GnuplotFigure>& figures,
                                   const std::vector<GnuplotInput>& inputs) {
  if (figures.empty()) return {};
  ScratchDir dir;
  for (const GnuplotInput& input : inputs) Write(dir.path() / input.name, input.bytes);
  std::string script;
  for (size_t i = 0; i < figures.size(); ++i) {
    const GnuplotFigure& f = figures[i];
    // reset: no setting of one figure leaks into the next
    script +=
        "reset\nset terminal svg size " + std::to_string(f.width) + "," + std::to_string(f.height) +
        " noenhanced font 'sans,12' fontscale 1 background '#ffffff'\n" + CommonStyle() +
        "set output 'figure" + std::to_string(i) + ".svg'\n" + f.commands + "\nunset output\n";
  }
  Write(dir.path() / "figures.gp", script);
  const int status = RunGnuplot(dir.path(), "figures.gp");
  if (status == 127) {
    throw GnuplotError(
        "gnuplot was not found on PATH: install Debian's gnuplot-nox (tools/setup.sh does)");
  }
  if (status != 0) {
    throw GnuplotError("gnuplot exited " + std::to_string(status) + ": " +
                       Read(dir.path() / "gnuplot.log"));
  }
  std::vector<std::string> svgs;
  for (size_t i = 0; i < figures.size(); ++i) {
    std::string svg = Read(dir.path() / ("figure" + std::to_string(i) + ".svg"));
    if (svg.find("</svg>") == std::string::npos) {
      throw GnuplotError("gnuplot wrote no complete SVG for figure " + std::to_string(i) + ": " +
                         Read(dir.path() / "gnuplot.log"));
    }
    svgs.push_back(std::move(svg));
  }
  return svgs;
}

}  // namespace lander::page
