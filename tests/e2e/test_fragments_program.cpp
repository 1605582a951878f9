// End-to-end tests of the fragment table: what `sph run` writes at its end (fragments.csv,
// the collision figures in result.json), `sph fragments` on the last snapshot reproducing
// them, a resumed complete run writing them, and the exit status on bad snapshots.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "io/hdf5.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSph = std::string(ISPH_BIN_DIR) + "/sph";

// Runs cmd with stdout to `out` and stderr to `err` (files); returns the exit status.
int run(const std::string& cmd, const fs::path& out, const fs::path& err) {
  const int st = std::system((cmd + " > " + out.string() + " 2> " + err.string()).c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("isph_e2e_frag_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Two soft discs in 2-D; the projectile passes beside the target (impact parameter) and the
// run ends before they touch: two fragments, the projectile going on along -x.
const char* kTwoDiscs = R"(scene: two-discs
dimensions: 2
sph: {kernel: cubic_spline, density: continuity}
time: {end: 1.0e-4}
output: {snapshot_every: 5.0e-5}
materials:
  - {name: rock, eos: {type: murnaghan, rho0: 1000, K: 1.0e7, n: 4.0}}
  - {name: ice, eos: {type: murnaghan, rho0: 900, K: 1.0e7, n: 4.0}}
bodies:
  - {name: target, material: rock, shape: {type: sphere, radius: 0.02}, spacing: 0.002,
     state: {density: 1000}}
  - {name: projectile, material: ice, shape: {type: sphere, radius: 0.01}, spacing: 0.002,
     state: {density: 900}}
impact: {target: target, projectile: projectile, velocity: 0.1, impact_parameter: 0.02, gap: 0.01}
analysis:
  fragments: {linking: 1.5, min_particles: 1, damage_below: 1.0, gravity_bound: auto}
)";

struct Ran {
  fs::path dir, out;
  nlohmann::json result;
};

Ran run_two_discs(const std::string& name) {
  Ran r;
  r.dir = temp_dir(name);
  r.out = r.dir / "out";
  std::ofstream(r.dir / "scene.yaml") << kTwoDiscs;
  const int rc = run(kSph + " run " + (r.dir / "scene.yaml").string() + " --out " + r.out.string() + " --quiet",
                     r.dir / "stdout", r.dir / "stderr");
  EXPECT_EQ(rc, 0) << slurp(r.dir / "stderr");
  std::ifstream in(r.out / "result.json");
  r.result = nlohmann::json::parse(in);
  return r;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST(FragmentsProgram, RunWritesTheTableAndTheFiguresAndSphFragmentsReproducesThem) {
  const Ran r = run_two_discs("run");
  const nlohmann::json& j = r.result;
  ASSERT_EQ(j["state"], "done");
  for (const char* k : {"n_fragments", "m_largest", "m_second", "m_largest_frac", "m_second_frac", "merged", "outcome",
                        "accretion_efficiency", "damaged_mass_frac", "projectile_mass_in_largest", "retained"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["n_fragments"], 2);
  EXPECT_EQ(j["outcome"], "hit_and_run");
  EXPECT_EQ(j["merged"], 0);
  EXPECT_EQ(j["damaged_mass_frac"], 0.0);
  EXPECT_EQ(j["projectile_mass_in_largest"], 0.0);
  const double mt = j["collision"]["target_mass"], mp = j["collision"]["projectile_mass"];
  EXPECT_DOUBLE_EQ(j["m_largest"].get<double>(), mt);
  EXPECT_DOUBLE_EQ(j["m_second"].get<double>(), mp);
  EXPECT_NEAR(j["m_largest_frac"].get<double>() + j["m_second_frac"].get<double>(), 1.0, 1e-14);
  EXPECT_NEAR(j["accretion_efficiency"].get<double>(), 0.0, 1e-14);
  EXPECT_DOUBLE_EQ(j["retained"]["rock"]["largest"].get<double>(), mt);
  EXPECT_DOUBLE_EQ(j["retained"]["ice"]["second"].get<double>(), mp);

  const std::string csv = slurp(r.out / "fragments.csv");
  const auto rows = lines(csv);
  ASSERT_EQ(rows.size(), 3u) << csv;
  EXPECT_EQ(rows[0],
            "fragment,particles,mass,x,y,z,vx,vy,vz,mean_damage,bound,mass_target,mass_projectile,mass_rock,mass_ice");
  EXPECT_EQ(rows[1].substr(0, 2), "0,");
  EXPECT_EQ(rows[2].substr(0, 2), "1,");

  // The same table from the last snapshot, byte for byte, and the same figures.
  const fs::path snap = r.out / "snapshots" / j["last_snapshot"].get<std::string>();
  ASSERT_EQ(run(kSph + " fragments " + snap.string(), r.dir / "table.csv", r.dir / "err"), 0) << slurp(r.dir / "err");
  EXPECT_EQ(slurp(r.dir / "table.csv"), csv);
  ASSERT_EQ(run(kSph + " fragments --outcome " + snap.string(), r.dir / "outcome.json", r.dir / "err"), 0);
  const auto o = nlohmann::json::parse(slurp(r.dir / "outcome.json"));
  for (const char* k : {"n_fragments", "m_largest", "m_second", "m_largest_frac", "m_second_frac", "merged", "outcome",
                        "accretion_efficiency", "damaged_mass_frac", "projectile_mass_in_largest", "retained"})
    EXPECT_EQ(o[k], j[k]) << k;

  // Overrides: a linking length below the spacing leaves every particle alone.
  ASSERT_EQ(run(kSph + " fragments " + snap.string() + " --linking 0.1", r.dir / "alone.csv", r.dir / "err"), 0);
  EXPECT_EQ(lines(slurp(r.dir / "alone.csv")).size(), j["particles"].get<std::size_t>() + 1);
  ASSERT_EQ(run(kSph + " fragments " + snap.string() + " --min-particles 100000", r.dir / "none.csv", r.dir / "err"),
            0);
  EXPECT_EQ(lines(slurp(r.dir / "none.csv")).size(), 1u);
  EXPECT_EQ(run(kSph + " fragments " + snap.string() + " --gravity-bound maybe", r.dir / "x", r.dir / "err"), 2);
  EXPECT_EQ(run(kSph + " fragments " + snap.string() + " --linking -1", r.dir / "x", r.dir / "err"), 2);
  fs::remove_all(r.dir);
}

TEST(FragmentsProgram, TwoDropsThatMeetMerge) {
  // The same discs head-on at 1 m/s from half a millimetre: fluid drops (no strength) that
  // touch stay together, one fragment holding both bodies.
  std::string scene = kTwoDiscs;
  scene.replace(scene.find("end: 1.0e-4"), 11, "end: 2.0e-3");
  scene.replace(scene.find("velocity: 0.1, impact_parameter: 0.02, gap: 0.01"), 48,
                "velocity: 1.0, impact_parameter: 0.0, gap: 0.0005");
  const fs::path d = temp_dir("merge");
  std::ofstream(d / "scene.yaml") << scene;
  ASSERT_EQ(run(kSph + " run " + (d / "scene.yaml").string() + " --out " + (d / "out").string() + " --quiet",
                d / "o", d / "e"),
            0)
      << slurp(d / "e");
  const auto j = nlohmann::json::parse(slurp(d / "out" / "result.json"));
  EXPECT_EQ(j["n_fragments"], 1);
  EXPECT_EQ(j["merged"], 1);
  EXPECT_EQ(j["outcome"], "merge");
  EXPECT_NEAR(j["accretion_efficiency"].get<double>(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(j["projectile_mass_in_largest"].get<double>(), j["collision"]["projectile_mass"].get<double>());
  fs::remove_all(d);
}

TEST(FragmentsProgram, ResumingACompleteRunWritesTheTableAgain) {
  const Ran r = run_two_discs("resume");
  const std::string csv = slurp(r.out / "fragments.csv");
  ASSERT_FALSE(csv.empty());
  fs::remove(r.out / "fragments.csv");
  ASSERT_EQ(run(kSph + " resume " + r.out.string() + " --quiet", r.dir / "o", r.dir / "e"), 0) << slurp(r.dir / "e");
  EXPECT_EQ(slurp(r.out / "fragments.csv"), csv);
  fs::remove(r.out / "result.json");
  ASSERT_EQ(run(kSph + " resume " + r.out.string() + " --quiet", r.dir / "o", r.dir / "e"), 0) << slurp(r.dir / "e");
  EXPECT_EQ(slurp(r.out / "fragments.csv"), csv);
  const auto j = nlohmann::json::parse(slurp(r.out / "result.json"));
  EXPECT_EQ(j["outcome"], r.result["outcome"]);
  EXPECT_EQ(j["m_largest"], r.result["m_largest"]);
  // A result.json without the figures (an older build's) is written again too.
  auto old = j;
  old.erase("outcome");
  std::ofstream(r.out / "result.json") << old.dump(2);
  ASSERT_EQ(run(kSph + " resume " + r.out.string() + " --quiet", r.dir / "o", r.dir / "e"), 0) << slurp(r.dir / "e");
  EXPECT_EQ(nlohmann::json::parse(slurp(r.out / "result.json"))["outcome"], r.result["outcome"]);
  fs::remove_all(r.dir);
}

TEST(FragmentsProgram, AnyHdf5FileWithXVMH) {
  const fs::path d = temp_dir("other");
  {
    // Written by "another tool": x, v, m, h only, no attributes; 1-D positions as N.
    auto f = isph::h5::File::create(d / "other.h5");
    const std::vector<double> x{0.0, 1.0, 2.0, 10.0}, v{1.0, 1.0, 1.0, -1.0}, m{1.0, 1.0, 1.0, 5.0},
        h{1.0, 1.0, 1.0, 1.0};
    f.write_dataset("x", x, {4}, "m", "");
    f.write_dataset("v", v, {4}, "m/s", "");
    f.write_dataset("m", m, {4}, "kg", "");
    f.write_dataset("h", h, {4}, "m", "");
    f.close();
  }
  ASSERT_EQ(run(kSph + " fragments " + (d / "other.h5").string(), d / "t.csv", d / "err"), 0) << slurp(d / "err");
  const auto rows = lines(slurp(d / "t.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], "fragment,particles,mass,x,y,z,vx,vy,vz,mean_damage,bound");
  EXPECT_EQ(rows[1], "0,1,5,10,0,0,-1,0,0,0,0");
  EXPECT_EQ(rows[2], "1,3,3,1,0,0,1,0,0,0,0");
  {
    // A stored scene this build cannot read: a warning, and the default settings.
    auto f = isph::h5::File::create(d / "odd_scene.h5");
    const std::vector<double> x{0.0, 1.0, 2.0, 10.0}, h{1.0, 1.0, 1.0, 1.0};
    f.write_dataset("x", x, {4}, "m", "");
    f.write_dataset("v", x, {4}, "m/s", "");
    f.write_dataset("m", h, {4}, "kg", "");
    f.write_dataset("h", h, {4}, "m", "");
    f.set_attribute("scene", "scene: [unclosed\n");
    f.close();
  }
  ASSERT_EQ(run(kSph + " fragments " + (d / "odd_scene.h5").string(), d / "t.csv", d / "err"), 0) << slurp(d / "err");
  EXPECT_NE(slurp(d / "err").find("warning: cannot use the stored scene"), std::string::npos) << slurp(d / "err");
  EXPECT_EQ(lines(slurp(d / "t.csv")).size(), 3u);
  fs::remove_all(d);
}

TEST(FragmentsProgram, BadSnapshotsExitTwoNamingTheFile) {
  const fs::path d = temp_dir("bad");
  EXPECT_EQ(run(kSph + " fragments " + (d / "nope.h5").string(), d / "o", d / "e"), 2);
  EXPECT_NE(slurp(d / "e").find("nope.h5"), std::string::npos) << slurp(d / "e");
  std::ofstream(d / "text.h5") << "not hdf5\n";
  EXPECT_EQ(run(kSph + " fragments " + (d / "text.h5").string(), d / "o", d / "e"), 2);
  EXPECT_NE(slurp(d / "e").find("text.h5"), std::string::npos) << slurp(d / "e");
  {
    auto f = isph::h5::File::create(d / "no_h.h5");
    const std::vector<double> a{0.0, 1.0};
    f.write_dataset("x", a, {2}, "m", "");
    f.write_dataset("v", a, {2}, "m/s", "");
    f.write_dataset("m", a, {2}, "kg", "");
    f.close();
  }
  EXPECT_EQ(run(kSph + " fragments " + (d / "no_h.h5").string(), d / "o", d / "e"), 2);
  const std::string e = slurp(d / "e");
  EXPECT_NE(e.find("no_h.h5"), std::string::npos) << e;
  EXPECT_NE(e.find("'/h'"), std::string::npos) << e;
  EXPECT_TRUE(slurp(d / "o").empty());
  fs::remove_all(d);
}
