#pragma once
// Guard rails while a run goes on (issue 11), checked by the runner between steps, outside
// every pair loop:
//   - the crawl guard: a step stuck below `time.dt_min_fraction` of the run's first step for
//     `time.dt_stuck_steps` steps in a row stops the run with the cause, instead of an
//     endless crawl at a vanishing step;
//   - the neighbour census: every `sph.neighbours.check_every` steps, particles with fewer
//     than `min` or more than `max` neighbours are counted and reported in the log;
//   - the fault-injection test hook ISPH_INJECT_NAN="step=K,field=F,particle=ID": after step
//     K the value of field F of the particle with id ID becomes NaN, so tests can check that
//     the run stops at once with a diagnosis and keeps its last good checkpoint.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "integrate/state.hpp"
#include "integrate/timestep.hpp"
#include "scene/scene.hpp"

namespace isph {

struct CrawlGuard {
  double dt_first = 0.0;  // the first step's dt (0: not yet taken)
  long stuck = 0;         // consecutive steps below the fraction

  // Throws RunError when the step has been stuck too long.
  void after_step(const TimeConfig& tc, const StepChoice& c, long step, double t) {
    if (dt_first == 0.0) dt_first = c.dt;
    // Steps cut to land on an output time or the end are no sign of a crawl.
    if (c.limit == StepLimit::output || c.limit == StepLimit::end) return;
    stuck = c.dt < tc.dt_min_fraction * dt_first ? stuck + 1 : 0;
    if (tc.dt_stuck_steps <= 0 || stuck < tc.dt_stuck_steps) return;
    std::ostringstream msg;
    msg << "the time step stayed below " << tc.dt_min_fraction << " of the first step (" << dt_first << " s) for "
        << stuck << " steps (time.dt_stuck_steps) up to step " << step << ", t = " << t << " s: now " << c.dt
        << " s, limited by " << to_string(c.limit) << (c.particle >= 0 ? " at particle index " : "")
        << (c.particle >= 0 ? std::to_string(c.particle) : "") << "; at this rate the remaining "
        << (tc.end - t) << " s take about " << (c.dt > 0.0 ? (tc.end - t) / c.dt : INFINITY) << " more steps";
    throw RunError(msg.str());
  }
};

struct NaNInjection {
  long step = -1;
  std::string field;
  long long id = -1;
};

// The hook's setting from the environment; a malformed one is bad input.
inline std::optional<NaNInjection> nan_injection_from_env() {
  const char* env = std::getenv("ISPH_INJECT_NAN");
  if (!env || !*env) return std::nullopt;
  NaNInjection inj;
  std::istringstream in(env);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq), value = eq == std::string::npos ? "" : item.substr(eq + 1);
    if (key == "step") inj.step = std::atol(value.c_str());
    else if (key == "field") inj.field = value;
    else if (key == "particle") inj.id = std::atoll(value.c_str());
    else throw InputError("ISPH_INJECT_NAN: unknown key '" + key + "' (expected step=K,field=F,particle=ID)");
  }
  if (inj.step < 1 || inj.field.empty() || inj.id < 0)
    throw InputError(std::string("ISPH_INJECT_NAN: expected step=K,field=F,particle=ID with K >= 1, got '") + env + "'");
  return inj;
}

// Sets the first component of the field of the particle to NaN; false when the particle or
// a field of that name (with numbers) does not exist.
template <int D>
bool inject_nan(State<D>& s, const NaNInjection& inj) {
  std::size_t at = s.ps.n;
  for (std::size_t i = 0; i < s.ps.n; ++i)
    if (s.ps.id[i] == inj.id) at = i;
  if (at == s.ps.n) return false;
  bool done = false;
  s.ps.visit_fields([&](const FieldDesc& d, auto& vec) {
    using T = typename std::decay_t<decltype(vec)>::value_type;
    if (std::strcmp(d.name, inj.field.c_str()) != 0 || vec.size() != s.ps.n) return;
    if constexpr (std::is_floating_point_v<T>) {
      vec[at] = NAN;
      done = true;
    } else if constexpr (!std::is_arithmetic_v<T>) {
      vec[at].data()[0] = NAN;
      done = true;
    }
  });
  return done;
}

// Particles outside the neighbour bounds, for the census.
struct NeighbourCensus {
  long below = 0, above = 0;
  int fewest = 0, most = 0;
};

template <int D>
NeighbourCensus neighbour_census(const State<D>& s, long lo, long hi) {
  NeighbourCensus c;
  c.fewest = s.ps.n ? s.ps.n_neighbours[0] : 0;
  c.most = c.fewest;
  for (std::size_t i = 0; i < s.ps.n; ++i) {
    const int k = s.ps.n_neighbours[i];
    c.below += k < lo;
    c.above += k > hi;
    c.fewest = std::min(c.fewest, k);
    c.most = std::max(c.most, k);
  }
  return c;
}

}  // namespace isph
