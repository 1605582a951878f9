// The stability campaign (campaigns/stability/) at the resolutions it ships with, through
// `campaign run`: every case stays stable and finite, conserves momentum to round-off and
// energy within ten times what was measured (campaigns/stability/README.md), and shows the
// behaviour the case is there for (the rings without artificial stress stick, with it they
// bounce; the rod breaks; hypervelocity basalt disrupts).
#include <gtest/gtest.h>

#include <map>

#include "campaign_helpers.hpp"

using namespace campaign_test;

namespace {

struct Case {
  const char* grid;
  std::size_t jobs;
  double energy_bound;  // ten times the largest energy error measured
};

// Runs the grid; returns its summary rows (stability.csv checked here).
std::vector<std::map<std::string, std::string>> run_stability(const Case& c) {
  const fs::path dir = temp_dir(std::string("stab_") + c.grid);
  const std::string grid = std::string(ISPH_SOURCE_DIR) + "/campaigns/stability/" + c.grid + ".yaml";
  const Result r = run_campaign({"run", grid, "--results", (dir / "r").string(), "--jobs", "2",
                                 "--threads-per-job", "1", "--progress", "none"});
  EXPECT_EQ(r.status, 0) << r.out;
  const auto stab = read_csv(dir / "r" / "stability.csv");
  EXPECT_EQ(stab.size(), c.jobs);
  for (const auto& row : stab) {
    EXPECT_EQ(row.at("outcome"), "stable") << c.grid << " " << row.at("job_id");
    const double e = std::stod(row.at("energy_error")), p = std::stod(row.at("momentum_error"));
    EXPECT_TRUE(std::isfinite(e) && std::isfinite(p));
    EXPECT_LT(e, c.energy_bound) << c.grid << " " << row.at("job_id");
    EXPECT_LT(p, 1e-13) << c.grid << " " << row.at("job_id");
  }
  EXPECT_TRUE(fs::exists(dir / "r" / "stability_energy_vs_wall.png") ||
              r.out.find("matplotlib") != std::string::npos);
  return read_csv(dir / "r" / "summary.csv");
}

double num(const std::map<std::string, std::string>& row, const char* key) { return std::stod(row.at(key)); }

}  // namespace

TEST(StabilityCampaign, HypervelocityBasaltAndIronStayFiniteAndBasaltDisrupts) {
  for (const auto& row : run_stability({"hypervelocity", 4, 6e-4})) {
    if (row.at("bodies.target.material") == "basalt" && row.at("impact.velocity") == "10000") {
      EXPECT_EQ(row.at("outcome"), "disruption");
    }
    if (row.at("bodies.target.material") == "iron") {
      EXPECT_GT(num(row, "m_largest_frac"), 0.9);
    }
  }
}

TEST(StabilityCampaign, IronIntoIceWithContinuityAndSummationDensity) {
  run_stability({"density_contrast", 2, 5e-4});
}

TEST(StabilityCampaign, GrazingPath) { run_stability({"grazing", 1, 5e-5}); }

TEST(StabilityCampaign, RodTornFastBreaksWithBothGrowthForms) {
  for (const auto& row : run_stability({"fast_damage", 2, 1e-3})) {
    EXPECT_GT(num(row, "damaged_mass_frac"), 0.03) << row.at("physics.damage_growth");
    EXPECT_GE(num(row, "n_fragments"), 2.0);
  }
}

TEST(StabilityCampaign, SpinningPreStressedDisc) { run_stability({"spinning", 1, 3.5e-4}); }

TEST(StabilityCampaign, RingsStickWithoutArtificialStressAndBounceWithIt) {
  for (const auto& row : run_stability({"rings", 2, 4e-4})) {
    if (row.at("physics.artificial_stress") == "false") {
      EXPECT_EQ(row.at("n_fragments"), "1");
    } else {
      EXPECT_EQ(row.at("outcome"), "bounce");
    }
  }
}

TEST(StabilityCampaign, StiffAndSlowBasalt) { run_stability({"stiff_slow", 2, 1e-4}); }
