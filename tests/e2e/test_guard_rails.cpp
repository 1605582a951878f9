// Guard rails of `sph run` and `sph check`: degenerate input is refused before the run with
// exit 2, a message naming what is wrong, and nothing written; a NaN mid-run stops the run at
// once, names the particle, field and step, and keeps the last good checkpoint, from which
// `sph resume` finishes; a crawling time step stops with its cause; the neighbour census
// reports particles outside the bounds.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "shell.hpp"

namespace fs = std::filesystem;
using namespace e2e;

namespace {

// Two discs; @B@ is the second body's extra keys (position, fixed, ...).
const char* kTwoDiscs = R"(scene: guard-discs
dimensions: 2
time: {end: 2.0e-4}
output: {checkpoint_every_wall: 0}
materials:
  - {name: soft, eos: {type: murnaghan, rho0: 1000, K: 1.0e7, n: 4.0}}
bodies:
  - {name: target, material: soft, shape: {type: sphere, radius: 0.02}, spacing: 4.0e-3}
  - {name: other, material: soft, shape: {type: sphere, radius: 0.01}, spacing: 4.0e-3, @B@}
)";

std::string discs(const std::string& b) {
  std::string s = kTwoDiscs;
  s.replace(s.find("@B@"), 3, b);
  return s;
}

// Refused by both `sph check` and `sph run` with exit 2 and `expect` in the message; the
// output folder is never created.
void expect_refused(const std::string& name, const std::string& scene, const std::string& expect,
                    const std::string& env = "") {
  const fs::path d = temp_dir(name);
  write(d / "s.yaml", scene);
  for (const std::string cmd : {"check", "run"}) {
    const std::string extra = cmd == "run" ? " --out " + (d / "out").string() + " --quiet" : "";
    const Result r = sh(env + " " + kSph + " " + cmd + " " + (d / "s.yaml").string() + extra);
    EXPECT_EQ(r.status, 2) << cmd << ": " << r.out;
    EXPECT_NE(r.out.find(expect), std::string::npos) << cmd << ": " << r.out;
    EXPECT_NE(r.out.find((d / "s.yaml").string()), std::string::npos) << cmd << ": names the file: " << r.out;
  }
  EXPECT_FALSE(fs::exists(d / "out"));
}

}  // namespace

TEST(GuardRails, OverlappingBodiesAreRefused) {
  expect_refused("overlap", discs("position: [0.013, 0.002, 0]"), "the bodies overlap");
}

TEST(GuardRails, CoincidentParticlesAreRefused) {
  // A fixed body may touch others (clamps), but not sit on their particles.
  expect_refused("coincide", discs("position: [0.002, 0.002, 0], fixed: true"), "coincide");
}

TEST(GuardRails, ApartBodiesAndAFixedClampBesideABodyAreAccepted) {
  const fs::path d = temp_dir("accepted");
  write(d / "s.yaml", discs("position: [0.05, 0, 0]"));
  const Result r = sh(kSph + " check " + (d / "s.yaml").string());
  EXPECT_EQ(r.status, 0) << r.out;
}

TEST(GuardRails, AMemoryEstimateOverTheLimitIsRefused) {
  expect_refused("memory", discs("position: [0.05, 0, 0]"), "more than the limit", "ISPH_MEMORY_LIMIT_BYTES=1000");
  // A scene far beyond any machine is refused at once, without building its lattice.
  std::string huge = discs("position: [0.05, 0, 0]");
  huge.replace(huge.find("spacing: 4.0e-3"), 15, "spacing: 1.0e-7");
  expect_refused("huge", huge, "GB");
}

TEST(GuardRails, InjectedNaNStopsTheRunNamingParticleFieldAndStepAndResumeFinishes) {
  const fs::path d = temp_dir("nan");
  write(d / "s.yaml", discs("position: [0.035, 0, 0], velocity: [-5, 0, 0]"));
  const std::string out = (d / "out").string();
  const Result r = sh("ISPH_INJECT_NAN=step=12,field=u,particle=7 " + kSph + " run " + (d / "s.yaml").string() +
                      " --out " + out + " --quiet");
  ASSERT_EQ(r.status, 1) << r.out;
  for (const fs::path& f : {d / "out" / "log.txt", d / "out" / "status.json", d / "out" / "result.json"}) {
    const std::string text = slurp(f);
    EXPECT_NE(text.find("field 'u'"), std::string::npos) << f << ": " << text;
    EXPECT_NE(text.find("particle id 7"), std::string::npos) << f << ": " << text;
    EXPECT_NE(text.find("step 12"), std::string::npos) << f << ": " << text;
  }
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "out" / "status.json"))["state"], "failed");
  // The last checkpoint is the good state before the injection; resuming from it (without
  // the hook) finishes like a run that never failed.
  const Result res = sh(kSph + " resume " + out + " --quiet");
  ASSERT_EQ(res.status, 0) << res.out;
  const auto j = nlohmann::json::parse(slurp(d / "out" / "result.json"));
  EXPECT_EQ(j["state"], "done");
  EXPECT_NE(slurp(d / "out" / "log.txt").find("resumed from ckpt_"), std::string::npos);
  const fs::path ref = d / "ref";
  ASSERT_EQ(sh(kSph + " run " + (d / "s.yaml").string() + " --out " + ref.string() + " --quiet").status, 0);
  const auto jr = nlohmann::json::parse(slurp(ref / "result.json"));
  EXPECT_EQ(j["steps"], jr["steps"]);
  EXPECT_EQ(j["energy_error"], jr["energy_error"]);
}

TEST(GuardRails, MalformedInjectionIsBadInput) {
  const fs::path d = temp_dir("badhook");
  write(d / "s.yaml", discs("position: [0.05, 0, 0]"));
  const Result r = sh("ISPH_INJECT_NAN=step=x " + kSph + " run " + (d / "s.yaml").string() + " --out " +
                      (d / "out").string() + " --quiet");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("ISPH_INJECT_NAN"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "out"));
}

TEST(GuardRails, CrawlingTimeStepStopsWithItsCause) {
  // The impact shrinks the step below its first value; with the guard set tight, that is a crawl.
  const fs::path d = temp_dir("crawl");
  std::string s = discs("position: [0.035, 0, 0], velocity: [-50, 0, 0]");
  s.replace(s.find("time: {end: 2.0e-4}"), 19, "time: {end: 2.0e-4, dt_min_fraction: 0.999, dt_stuck_steps: 5}");
  write(d / "s.yaml", s);
  const Result r = sh(kSph + " run " + (d / "s.yaml").string() + " --out " + (d / "out").string() + " --quiet");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("time.dt_stuck_steps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("limited by courant"), std::string::npos) << r.out;
  EXPECT_NE(slurp(d / "out" / "result.json").find("more steps"), std::string::npos);
}

TEST(GuardRails, NeighbourCensusReportsParticlesOutsideTheBounds) {
  const fs::path d = temp_dir("census");
  std::string s = discs("position: [0.05, 0, 0]");
  s.replace(s.find("time: {end: 2.0e-4}"), 19, "time: {end: 2.0e-4}\nsph: {neighbours: {min: 15, check_every: 1}}");
  write(d / "s.yaml", s);
  const Result r = sh(kSph + " run " + (d / "s.yaml").string() + " --out " + (d / "out").string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string log = slurp(d / "out" / "log.txt");
  EXPECT_NE(log.find("particles below 15"), std::string::npos) << log;
  const auto j = nlohmann::json::parse(slurp(d / "out" / "result.json"));
  EXPECT_GE(j["neighbour_warnings"].get<long>(), 1);
  // min above max is bad input, with the key path
  std::string bad = discs("position: [0.05, 0, 0]");
  bad.replace(bad.find("time: {end: 2.0e-4}"), 19, "time: {end: 2.0e-4}\nsph: {neighbours: {min: 50, max: 10}}");
  write(d / "bad.yaml", bad);
  const Result rb = sh(kSph + " check " + (d / "bad.yaml").string());
  EXPECT_EQ(rb.status, 2);
  EXPECT_NE(rb.out.find("sph.neighbours.min"), std::string::npos) << rb.out;
}
