// Grid expansion and job ids, in process: the Cartesian product in file order, zip groups,
// exclusions, list items addressed by name in dotted paths (bodies, library materials),
// validation of every job with the file, line and key path of the error, and ids that do
// not depend on key order or number spelling but change with the scene.
#include <gtest/gtest.h>
#include <stdlib.h>

#include "campaign/grid.hpp"
#include "campaign/job_id.hpp"
#include "campaign_helpers.hpp"
#include "core/error.hpp"

using namespace isph;
using namespace isph::campaign;
using namespace campaign_test;

namespace {

struct GridFiles {
  fs::path dir;
  explicit GridFiles(const std::string& name) : dir(temp_dir("grid_" + name)) {
    write(dir / "scenes" / "tube.yaml", tube(0.01, 0.05));
  }
  ~GridFiles() { fs::remove_all(dir); }
  std::string grid(const std::string& text) const {
    write(dir / "grid.yaml", text);
    return (dir / "grid.yaml").string();
  }
};

Expansion expand_text(const GridFiles& f, const std::string& text) { return expand_grid(parse_grid_file(f.grid(text))); }

// The InputError message of expanding `text`, "" when it expands.
std::string error_of(const GridFiles& f, const std::string& text) {
  try {
    expand_text(f, text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

YAML::Node scene_of(const Job& j) { return YAML::Load(j.scene_yaml); }

}  // namespace

TEST(CampaignGrid, ProductInFileOrderLastAxisFastest) {
  GridFiles f("product");
  const Expansion ex = expand_text(f, R"(campaign: p
base: scenes/tube.yaml
matrix:
  sph.kernel: [cubic_spline, wendland_c2]
  sph.smoothing.eta: [1.2, 1.3, 1.4]
)");
  ASSERT_EQ(ex.jobs.size(), 6u);
  EXPECT_EQ(ex.combinations, 6u);
  const char* kernels[] = {"cubic_spline", "cubic_spline", "cubic_spline", "wendland_c2", "wendland_c2", "wendland_c2"};
  const char* etas[] = {"1.2", "1.3", "1.4", "1.2", "1.3", "1.4"};
  for (std::size_t i = 0; i < 6; ++i) {
    const Job& j = ex.jobs[i];
    ASSERT_EQ(j.params.size(), 2u);
    EXPECT_EQ(j.param("sph.kernel"), kernels[i]);
    EXPECT_EQ(j.param("sph.smoothing.eta"), etas[i]);
    const YAML::Node s = scene_of(j);
    EXPECT_EQ(s["sph"]["kernel"].as<std::string>(), kernels[i]);
    EXPECT_DOUBLE_EQ(s["sph"]["smoothing"]["eta"].as<double>(), std::stod(etas[i]));
    EXPECT_EQ(j.particles, 100 + 12);  // 1 m at 0.01 and 1 m at 0.08
    for (std::size_t k = 0; k < i; ++k) EXPECT_NE(j.id, ex.jobs[k].id);
  }
}

TEST(CampaignGrid, ZipGroupsVaryTogetherAndExcludeSkips) {
  GridFiles f("zip");
  const Expansion ex = expand_text(f, R"(campaign: z
base: scenes/tube.yaml
matrix:
  time.courant: [0.2, 0.3]
zip:
  - {sph.kernel: [cubic_spline, wendland_c4], sph.smoothing.eta: [1.2, 1.6]}
exclude:
  - {time.courant: 0.3, sph.kernel: wendland_c4}
)");
  EXPECT_EQ(ex.combinations, 4u);
  EXPECT_EQ(ex.excluded, 1u);
  ASSERT_EQ(ex.jobs.size(), 3u);
  for (const Job& j : ex.jobs) {
    // Zipped: cubic_spline always with 1.2, wendland_c4 with 1.6.
    EXPECT_EQ(j.param("sph.smoothing.eta"), j.param("sph.kernel") == "cubic_spline" ? "1.2" : "1.6");
    EXPECT_FALSE(j.param("time.courant") == "0.3" && j.param("sph.kernel") == "wendland_c4");
  }
  // An exclusion value written another way still matches (3e-1 is 0.3); a list is any-of.
  const Expansion ex2 = expand_text(f, R"(campaign: z
base: scenes/tube.yaml
matrix:
  time.courant: [0.2, 0.3]
  sph.kernel: [cubic_spline, wendland_c2, wendland_c4]
exclude:
  - {time.courant: 3e-1, sph.kernel: [wendland_c2, wendland_c4]}
)");
  EXPECT_EQ(ex2.excluded, 2u);
  EXPECT_EQ(ex2.jobs.size(), 4u);
}

TEST(CampaignGrid, ListItemsByNameInDottedPaths) {
  GridFiles f("names");
  const Expansion ex = expand_text(f, R"(campaign: n
base: scenes/tube.yaml
matrix:
  bodies.right.spacing: [0.04, 0.08]
  materials.gas.eos.gamma: [1.4, 1.6667]
)");
  ASSERT_EQ(ex.jobs.size(), 4u);
  const YAML::Node s = scene_of(ex.jobs[1]);  // right spacing 0.04, gamma 1.6667
  EXPECT_DOUBLE_EQ(s["bodies"][1]["spacing"].as<double>(), 0.04);
  EXPECT_DOUBLE_EQ(s["bodies"][0]["spacing"].as<double>(), 0.01);  // the other body untouched
  EXPECT_DOUBLE_EQ(s["materials"][0]["eos"]["gamma"].as<double>(), 1.6667);
  EXPECT_EQ(ex.jobs[1].particles, 100 + 25);

  // A library material is addressed by its library name; the override lands in the
  // resolved scene with the library's other values.
  setenv("ISPH_MATERIALS", (std::string(ISPH_SOURCE_DIR) + "/campaigns/materials").c_str(), 1);
  write(f.dir / "scenes" / "soft.yaml", R"(scene: soft
dimensions: 1
time: {end: 1.0e-4}
materials:
  - library: seed_target
bodies:
  - {name: rod, material: seed_target, shape: {type: box, min: [0, 0, 0], max: [0.1, 0, 0]}, spacing: 0.01}
)");
  const Expansion lib = expand_text(f, R"(campaign: l
base: scenes/soft.yaml
matrix:
  materials.seed_target.eos.K: [1.0e6, 2.0e6]
)");
  unsetenv("ISPH_MATERIALS");
  ASSERT_EQ(lib.jobs.size(), 2u);
  const YAML::Node m = scene_of(lib.jobs[1])["materials"][0];
  EXPECT_DOUBLE_EQ(m["eos"]["K"].as<double>(), 2.0e6);
  EXPECT_EQ(m["eos"]["type"].as<std::string>(), "murnaghan");  // from the library
  EXPECT_TRUE(m["eos"]["rho0"].IsDefined());
}

TEST(CampaignGrid, AnalysisAppliesToEveryJob) {
  GridFiles f("analysis");
  const Expansion ex = expand_text(f, R"(campaign: a
base: scenes/tube.yaml
matrix:
  time.courant: [0.2, 0.3]
analysis:
  fragments: {linking: 2.0}
)");
  for (const Job& j : ex.jobs) EXPECT_DOUBLE_EQ(scene_of(j)["analysis"]["fragments"]["linking"].as<double>(), 2.0);
}

TEST(CampaignGrid, InlineScene) {
  GridFiles f("inline");
  std::string scene = tube(0.01, 0.05);
  std::string indented;
  for (const auto& l : lines(scene)) indented += "  " + l + "\n";
  const Expansion ex = expand_text(f, "campaign: i\nmatrix:\n  time.courant: [0.2, 0.3]\nscene:\n" + indented);
  EXPECT_EQ(ex.jobs.size(), 2u);
  // Same scene inline or by file: same ids.
  const Expansion by_file = expand_text(f, "campaign: i\nbase: scenes/tube.yaml\nmatrix:\n  time.courant: [0.2, 0.3]\n");
  EXPECT_EQ(ex.jobs[0].id, by_file.jobs[0].id);
  EXPECT_EQ(ex.jobs[1].id, by_file.jobs[1].id);
  // An error in the inline scene names the grid file's line.
  const std::string bad = indented.replace(indented.find("kernel: cubic_spline"), 20, "kernel: gaussian");
  const std::string e = error_of(f, "campaign: i\nscene:\n" + bad);
  EXPECT_NE(e.find("grid.yaml:5: sph.kernel: expected cubic_spline"), std::string::npos) << e;  // line 5 of the grid
}

TEST(CampaignGrid, ErrorsNameFileLineAndKeyPath) {
  GridFiles f("errors");
  const std::string g = (f.dir / "grid.yaml").string();
  struct Case {
    const char* text;
    const char* expect;
  };
  const Case cases[] = {
      // A value the scene reader rejects: the axis's line and the scene's key path.
      {"campaign: e\nbase: scenes/tube.yaml\nmatrix:\n  time.courant: [0.3]\n  bodies.left.spacing: [0.01, -1]\n",
       "grid.yaml:5: job time.courant=0.3 bodies.left.spacing=-1: bodies[0].spacing: expected a number > 0, got -1"},
      // A key the scene does not have.
      {"campaign: e\nbase: scenes/tube.yaml\nmatrix:\n  sph.kernal: [cubic_spline]\n",
       "grid.yaml:4: job sph.kernal=cubic_spline: sph.kernal: unknown key 'kernal'"},
      // A list item that does not exist.
      {"campaign: e\nbase: scenes/tube.yaml\nmatrix:\n  bodies.middle.spacing: [0.01]\n",
       "grid.yaml:4: bodies.middle.spacing: bodies: no item named 'middle' (items: left, right)"},
      {"campaign: e\nbase: scenes/tube.yaml\nzip:\n  - {sph.kernel: [cubic_spline, wendland_c2], time.courant: [0.3]}\n",
       "grid.yaml:4: zip[0].time.courant: expected 2 values (as sph.kernel), got 1"},
      {"campaign: e\nbase: scenes/tube.yaml\nmatrix:\n  time.courant: [0.3]\nexclude:\n  - {time.end: 1}\n",
       "grid.yaml:6: exclude[0].time.end: not an axis of matrix or zip (axes: time.courant)"},
      {"campaign: e\nbase: scenes/tube.yaml\nmatrix:\n  time.courant: [0.3, 0.4]\nexclude:\n  - {time.courant: 0.5}\n",
       "grid.yaml:6: exclude[0].time.courant: 0.5 is not a value of this axis (0.3, 0.4)"},
      {"campaign: e\nbase: scenes/tube.yaml\nmatrix:\n  time.courant: 0.3\n",
       "grid.yaml:4: matrix.time.courant: expected a list of values, got '0.3'"},
      {"campaign: e\nbase: scenes/tube.yaml\nmatrix:\n  time.courant: [0.3, 3e-1]\n",
       "grid.yaml:4: matrix.time.courant: value 0.3 is given twice"},
      {"campaign: e\nbase: scenes/none.yaml\n", "grid.yaml:2: base: no such scene file"},
      {"campaign: e\nbase: scenes/tube.yaml\nrun: {jobs: 2, retires: 1}\n", "grid.yaml:3: run.retires: unknown key 'retires'"},
      {"campaign: e\nbase: scenes/tube.yaml\nmatrx:\n  time.courant: [0.3]\n", "grid.yaml:3: matrx: unknown key 'matrx'"},
      {"campaign: bad name\nbase: scenes/tube.yaml\n", "grid.yaml:1: campaign: expected a name of letters"},
      {"campaign: e\nmatrix: {time.courant: [0.3]}\n", "grid.yaml:1: required key 'base'"},
  };
  for (const Case& c : cases) {
    const std::string e = error_of(f, c.text);
    EXPECT_NE(e.find(c.expect), std::string::npos) << "grid:\n" << c.text << "message: " << e;
    EXPECT_EQ(e.rfind(g, 0), 0u) << e;  // starts with the grid file
  }
  // An error of the base scene itself names the base file and its line.
  write(f.dir / "scenes" / "broken.yaml", "scene: b\ndimensions: 1\ntime: {end: -1}\n");
  const std::string e = error_of(f, "campaign: e\nbase: scenes/broken.yaml\nmatrix:\n  time.courant: [0.3]\n");
  EXPECT_NE(e.find("broken.yaml:3: time.end: expected a number > 0"), std::string::npos) << e;
}

TEST(CampaignJobId, CanonicalNumbers) {
  EXPECT_EQ(canonical_number("0.1"), "0.1");
  EXPECT_EQ(canonical_number("1e-1"), "0.1");
  EXPECT_EQ(canonical_number("0.10"), "0.1");
  EXPECT_EQ(canonical_number("1"), "1");
  EXPECT_EQ(canonical_number("1.0"), "1");
  EXPECT_EQ(canonical_number("1e3"), "1000");
  EXPECT_EQ(canonical_number("-0.0"), "0");
  EXPECT_EQ(canonical_number("+007"), "7");
  EXPECT_EQ(canonical_number("18446744073709551615"), "18446744073709551615");  // exact, beyond 2^53
  EXPECT_EQ(canonical_number("2.5e-3"), "0.0025");
  EXPECT_EQ(canonical_number("cubic_spline"), "");
  EXPECT_EQ(canonical_number("inf"), "");
}

TEST(CampaignJobId, StableUnderKeyOrderAndSpelling) {
  const std::string a = "scene: s\ntime: {end: 0.1, courant: 0.3}\nsph: {kernel: cubic_spline}\nflag: true\n";
  const std::string b = "sph:\n  kernel: cubic_spline\nflag: True\ntime:\n  courant: 3.0e-1\n  end: 1e-1\nscene: s\n";
  EXPECT_EQ(job_id(a), job_id(b));
  EXPECT_EQ(job_id(a).size(), 12u);
  EXPECT_EQ(canonical_form(YAML::Load(a)), canonical_form(YAML::Load(b)));
  // Any change of value gives another id; so does a quoted number (a string to the reader).
  EXPECT_NE(job_id(a), job_id("scene: s\ntime: {end: 0.1, courant: 0.31}\nsph: {kernel: cubic_spline}\nflag: true\n"));
  EXPECT_NE(job_id(a), job_id("scene: s\ntime: {end: '0.1', courant: 0.3}\nsph: {kernel: cubic_spline}\nflag: true\n"));
  // Lists keep their order.
  EXPECT_NE(job_id("x: [1, 2]\n"), job_id("x: [2, 1]\n"));
}

TEST(CampaignJobId, GridSpellingsGiveTheSameJobs) {
  GridFiles f("ids");
  const Expansion a = expand_text(f, "campaign: a\nbase: scenes/tube.yaml\nmatrix:\n  time.courant: [0.25, 0.3]\n");
  const Expansion b = expand_text(f, "campaign: b\nbase: scenes/tube.yaml\nmatrix:\n  time.courant: [3e-1, 2.5e-1]\n");
  ASSERT_EQ(a.jobs.size(), 2u);
  EXPECT_EQ(a.jobs[0].id, b.jobs[1].id);
  EXPECT_EQ(a.jobs[1].id, b.jobs[0].id);
  // A grid that gains a value keeps the ids of the others.
  const Expansion c = expand_text(f, "campaign: a\nbase: scenes/tube.yaml\nmatrix:\n  time.courant: [0.25, 0.3, 0.35]\n");
  EXPECT_EQ(c.jobs[0].id, a.jobs[0].id);
  EXPECT_EQ(c.jobs[1].id, a.jobs[1].id);
  // The base scene's key order does not matter either.
  write(f.dir / "scenes" / "tube.yaml", "time: {end: 0.05}\n" + [] {
    std::string t = tube(0.01, 0.05);
    return t.replace(t.find("time: {end: 0.05}\n"), 18, "");
  }());
  const Expansion d = expand_text(f, "campaign: a\nbase: scenes/tube.yaml\nmatrix:\n  time.courant: [0.25, 0.3]\n");
  EXPECT_EQ(d.jobs[0].id, a.jobs[0].id);
}
