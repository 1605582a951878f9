#pragma once
// Helpers of the campaign tests: temporary folders, files, tiny 1-D scenes, and the
// `campaign` program spawned as a child process (ISPH_BIN_DIR).
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace campaign_test {
namespace fs = std::filesystem;

inline const std::string kCampaign = std::string(ISPH_BIN_DIR) + "/campaign";

// A Sod tube in 1-D: @DX@ the left spacing (the right one is 8 times larger), @END@ the end.
inline const char* kTube = R"(scene: tube
dimensions: 1
sph: {kernel: cubic_spline, density: summation}
time: {end: @END@}
output: {snapshot_every: 0.05, checkpoint_every_wall: 0.1}
materials:
  - {name: gas, eos: {type: ideal_gas, gamma: 1.4}}
bodies:
  - {name: left, material: gas, shape: {type: box, min: [0, 0, 0], max: [1, 0, 0]},
     spacing: @DX@, state: {density: 1.0, pressure: 1.0}}
  - {name: right, material: gas, shape: {type: box, min: [1, 0, 0], max: [2, 0, 0]},
     spacing: @DX8@, state: {density: 0.125, pressure: 0.1}}
domain: {min: [0, 0, 0], max: [2, 0, 0], periodic: [true, false, false]}
reference: {type: sod, interface: 1.0}
)";

inline std::string tube(double dx, double end) {
  std::string t = kTube;
  auto fill = [&](const std::string& k, const std::string& v) {
    for (auto p = t.find(k); p != std::string::npos; p = t.find(k)) t.replace(p, k.size(), v);
  };
  std::ostringstream a, b, c;
  a << dx;
  b << 8 * dx;
  c << end;
  fill("@DX8@", b.str());
  fill("@DX@", a.str());
  fill("@END@", c.str());
  return t;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

inline fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("isph_campaign_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

inline int decode(int st) { return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st); }

// Starts `campaign args...` in its own process group, output to log.
inline pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> all{kCampaign};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
    }
    setenv("OMP_WAIT_POLICY", "PASSIVE", 0);
    execv(argv[0], argv.data());
    _exit(127);
  }
  setpgid(pid, pid);
  return pid;
}

inline int wait_for(pid_t pid) {
  int st = 0;
  waitpid(pid, &st, 0);
  return decode(st);
}

struct Result {
  int status;
  std::string out;
};

inline Result run_campaign(const std::vector<std::string>& args) {
  const fs::path log = fs::temp_directory_path() / ("isph_campaign_out_" + std::to_string(getpid()));
  fs::remove(log);
  const int st = wait_for(spawn(args, log));
  Result r{st, slurp(log)};
  fs::remove(log);
  return r;
}

inline std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// Rows of a CSV file with a header, as name -> value (double quotes around a cell allowed).
inline std::vector<std::map<std::string, std::string>> read_csv(const fs::path& p) {
  std::vector<std::map<std::string, std::string>> rows;
  std::vector<std::string> header;
  for (const std::string& line : lines(slurp(p))) {
    std::vector<std::string> cells;
    std::string cur;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) cells.push_back(cur), cur.clear();
      else cur += c;
    }
    cells.push_back(cur);
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < header.size() && k < cells.size(); ++k) row[header[k]] = cells[k];
    rows.push_back(row);
  }
  return rows;
}

}  // namespace campaign_test
