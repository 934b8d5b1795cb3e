// Running the Python plotting helpers (python_plot.hpp). Shared by `crater material cscm` and
// `crater compare`.
#include "app/python_plot.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace crater::app {
namespace {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

}  // namespace

std::string find_script(const std::string& name) {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  std::error_code ec;
  const auto exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(exe.parent_path().parent_path() / "scripts" / name);
  const fs::path here(__FILE__);  // .../src/app/python_plot.cpp
  if (here.is_absolute()) candidates.push_back(here.parent_path().parent_path().parent_path() / "scripts" / name);
  for (const auto& p : candidates)
    if (fs::is_regular_file(p, ec)) return p.string();
  return "";
}

std::string run_python_plot(const std::string& script, const std::vector<std::string>& args, const std::string& output) {
  const char* env = std::getenv("CRATER_PYTHON");
  const std::string python = env && *env ? env : "/usr/bin/python3";
  if (access(python.c_str(), X_OK) != 0) return "no Python at " + python + (env && *env ? " (CRATER_PYTHON)" : "");
  const std::string path = find_script(script);
  if (path.empty()) return "scripts/" + script + " not found";
  std::error_code ec;
  std::filesystem::remove(output, ec);
  std::string cmd = quoted(python) + " " + quoted(path);
  for (const auto& a : args) cmd += " " + quoted(a);
  cmd += " 2>&1";
  std::fflush(stdout);
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return "cannot start " + python;
  std::string out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  const int status = pclose(pipe);
  if (status == 0 && std::filesystem::is_regular_file(output, ec)) return "";
  // The script's last line says why (e.g. matplotlib missing).
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  const auto nl = out.rfind('\n');
  std::string why = nl == std::string::npos ? out : out.substr(nl + 1);
  if (why.empty()) why = python + " " + path + " failed (status " + std::to_string(status) + ")";
  return why;
}

}  // namespace crater::app
