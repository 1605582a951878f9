// The verification campaign's cheap grids (campaigns/verification/, 1-D and the orbit)
// through `campaign run`: every job done, and verification.csv's convergence orders and
// finest-resolution errors where they were measured (README, "Verification and stability
// tables"; the issue-10 closing note), with a margin of about 15 % on the orders.
#include <gtest/gtest.h>

#include <map>

#include "campaign_helpers.hpp"

using namespace campaign_test;

namespace {

std::vector<std::map<std::string, std::string>> run_verification(const std::string& grid_name) {
  const fs::path dir = temp_dir("verify_" + grid_name);
  const std::string grid = std::string(ISPH_SOURCE_DIR) + "/campaigns/verification/" + grid_name + ".yaml";
  const Result r = run_campaign(
      {"run", grid, "--results", (dir / "r").string(), "--jobs", "2", "--threads-per-job", "1", "--progress", "none"});
  EXPECT_EQ(r.status, 0) << r.out;
  const auto rows = read_csv(dir / "r" / "verification.csv");
  for (const auto& row : rows) EXPECT_EQ(row.at("state"), "done") << row.at("job_id");
  return rows;
}

double num(const std::map<std::string, std::string>& r, const char* k) { return std::stod(r.at(k)); }

// The finest job (most particles, then most steps) of each series.
std::map<std::string, std::map<std::string, std::string>> finest(
    const std::vector<std::map<std::string, std::string>>& rows) {
  std::map<std::string, std::map<std::string, std::string>> f;
  for (const auto& r : rows) {
    auto it = f.find(r.at("series"));
    if (it == f.end() || num(r, "particles") > num(it->second, "particles") ||
        (num(r, "particles") == num(it->second, "particles") && num(r, "steps") > num(it->second, "steps")))
      f[r.at("series")] = r;
  }
  return f;
}

}  // namespace

TEST(VerificationCampaign, Sod1DOrdersForBothKernelsAndIntegrators) {
  const auto rows = run_verification("sod_1d");
  ASSERT_EQ(rows.size(), 12u);
  for (const auto& [series, r] : finest(rows)) {
    const bool wendland = series.find("wendland_c4") != std::string::npos;
    // measured: cubic spline 0.70 (L1 0.0044 at N = 900), Wendland C4 0.92 (0.0036)
    EXPECT_NEAR(num(r, "order"), wendland ? 0.92 : 0.70, 0.12) << series;
    EXPECT_LT(num(r, "error_l1"), wendland ? 0.0040 : 0.0049) << series;
    EXPECT_LT(num(r, "energy_error"), 1e-4) << series;
  }
}

TEST(VerificationCampaign, ToroTest1AndNohOrders) {
  const auto riemann = finest(run_verification("riemann_1d"));
  ASSERT_EQ(riemann.size(), 1u);
  EXPECT_NEAR(num(riemann.begin()->second, "order"), 0.73, 0.12);  // measured 0.726
  EXPECT_LT(num(riemann.begin()->second, "error_l1"), 0.0049);     // measured 0.00442
  // Noh converges slowly: the wall-heating density dip at the plane does not narrow with h.
  const auto noh = finest(run_verification("noh_1d"));
  ASSERT_EQ(noh.size(), 1u);
  EXPECT_NEAR(num(noh.begin()->second, "order"), 0.33, 0.08);  // measured 0.329
  EXPECT_LT(num(noh.begin()->second, "error_l1"), 0.107);       // measured 0.0974
}

TEST(VerificationCampaign, TwoBodyOrbitIsSecondOrderInTheStep) {
  const auto rows = run_verification("gravity");
  ASSERT_EQ(rows.size(), 3u);
  const auto f = finest(rows);
  EXPECT_NEAR(num(f.begin()->second, "order"), 2.10, 0.25);  // measured 2.103
  EXPECT_LT(num(f.begin()->second, "orbit_position_error"), 2.0e-4);  // measured 1.79e-4
}
