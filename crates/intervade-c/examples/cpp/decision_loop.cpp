// intervade from C++: Table 1, then two cooperative robots crossing among a random
// intruder and a static obstacle, deciding in priority order each step (the cooperative
// protocol: the first shares its command, the second sees it), with the paving method
// for one robot and a user-defined cost for the other; then a bad input. Every result is
// asserted; each check prints "ok N - ..." and a failure exits 1 (scripts/test-c.sh).
//
// Build: cargo build -p intervade-c --release
//        g++ -Wall -Wextra -Werror -I crates/intervade-c/include decision_loop.cpp
//            target/release/libintervade_c.a -lpthread -ldl -lm
#include "intervade.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

int checks = 0;

void check(bool ok, const std::string &what) {
  if (!ok) {
    std::printf("not ok %d - %s\n", checks + 1, what.c_str());
    std::exit(1);
  }
  std::printf("ok %d - %s\n", ++checks, what.c_str());
}

// An intervade call that must succeed.
void must(intervade_status s, const intervade_error &e, const char *what) {
  if (s != INTERVADE_STATUS_OK) {
    std::printf("not ok - %s: %s %s: %s\n", what, intervade_status_name(s), e.field, e.reason);
    std::exit(1);
  }
}

constexpr double kPi = 3.14159265358979323846;

intervade_interval iv(double lo, double hi) { return intervade_interval{lo, hi}; }
intervade_interval pt(double x) { return iv(x, x); }
intervade_vec3 v3(double x, double y, double z) { return intervade_vec3{x, y, z}; }

double dist(intervade_vec3 a, intervade_vec3 b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }

intervade_sector sector(intervade_vec3 origin, double r0, double r1, double yaw0_deg, double yaw1_deg) {
  intervade_sector s{};
  s.origin = origin;
  s.range = iv(r0, r1);
  s.yaw = iv(yaw0_deg * kPi / 180.0, yaw1_deg * kPi / 180.0);
  s.pitch = pt(0.0);
  return s;
}

void table1() {
  intervade_error e{};
  const intervade_sector primary = sector(v3(0, 0, 0), 0.5, 1.0, 0, 90);
  const std::array<intervade_sector, 3> secondary = {sector(v3(2, 0, 0), 0.5, 1.0, 0, 90),
                                                     sector(v3(2, 0, 0), 0.5, 2.0, 0, 180),
                                                     sector(v3(0.75, 0, 0), 0.1, 0.2, 0, 90)};
  const std::array<const char *, 3> expected = {"1", "[0,1]", "0"};
  for (std::size_t i = 0; i < 3; i++) {
    intervade_inclusion r{};
    must(intervade_test_sector_sector(&primary, &secondary[i], &r, &e), e, "test_sector_sector");
    check(std::strcmp(intervade_inclusion_name(r), expected[i]) == 0,
          "Table 1 case " + std::to_string(i + 1) + " is " + expected[i]);
  }
}

const intervade_limits kLimits{0.0, 2.0, 4.0, 1.5, 0.0, 0.0};

intervade_secondary random_mover(intervade_vec3 p, double speed, double yaw, double dt, double radius) {
  intervade_secondary s{};
  s.kind = INTERVADE_SECONDARY_RANDOM;
  s.radius = radius;
  s.data.random.state.position = intervade_ibox3{pt(p.x), pt(p.y), pt(p.z)};
  s.data.random.state.speed = pt(speed);
  s.data.random.state.yaw = pt(yaw);
  s.data.random.state.pitch = pt(0.0);
  s.data.random.limits = kLimits;
  s.data.random.dt = dt;
  return s;
}

// Robot `other` as robot `self` sees it: cooperative, with its command if it has decided.
intervade_secondary peer(const intervade_agent &other, const intervade_command *shared, double dt) {
  intervade_secondary s{};
  s.kind = INTERVADE_SECONDARY_COOPERATIVE;
  s.radius = other.radius;
  s.data.cooperative.mover = random_mover(other.state.position, other.state.speed, other.state.yaw, dt, 0).data.random;
  s.data.cooperative.has_shared = shared != nullptr;
  s.data.cooperative.brakes_after = 0;  // random after its shared step (the default continuation)
  if (shared != nullptr) s.data.cooperative.shared = *shared;
  return s;
}

// A user-defined strategy: the squared distance to the goal after one step, plus a
// penalty on turning (user_data: the robot and its goal).
struct Progress {
  const intervade_agent *robot;
  intervade_vec3 goal;
  double dt;
};

extern "C" double progress_cost(const intervade_command *c, void *user_data) {
  const Progress &p = *static_cast<const Progress *>(user_data);
  const intervade_vec3 at = p.robot->state.position;
  const double x = at.x + c->speed * std::cos(c->yaw) * p.dt - p.goal.x;
  const double y = at.y + c->speed * std::sin(c->yaw) * p.dt - p.goal.y;
  const double turn = c->yaw - p.robot->state.yaw;
  return x * x + y * y + 0.01 * turn * turn;
}

// Workspaces: up to 4 secondaries; robot A paves with up to 64 boxes.
constexpr std::size_t kMax = 4;
constexpr std::size_t kBoxes = 64;
alignas(INTERVADE_WORKSPACE_ALIGN) std::array<unsigned char, INTERVADE_WORKSPACE_SIZE(kMax, kBoxes)> memory_a;
alignas(INTERVADE_WORKSPACE_ALIGN) std::array<unsigned char, INTERVADE_WORKSPACE_SIZE(kMax, 0)> memory_b;

void crossing() {
  intervade_error e{};
  intervade_workspace *ws_a = nullptr;
  intervade_workspace *ws_b = nullptr;
  must(intervade_workspace_init(memory_a.data(), memory_a.size(), kMax, kBoxes, &ws_a, &e), e, "init A");
  must(intervade_workspace_init(memory_b.data(), memory_b.size(), kMax, 0, &ws_b, &e), e, "init B");

  intervade_config config_a{};
  must(intervade_config_default(&config_a, &e), e, "config");
  check(config_a.continuation == INTERVADE_CONTINUATION_HOLD && config_a.refine == 1,
        "default config: continuation hold, refinement on");
  config_a.horizon = 0.5;
  config_a.method = INTERVADE_METHOD_PAVING;
  config_a.paving_max_boxes = kBoxes;
  config_a.paving_eps = 0.05;
  // A's choices come from the paving's free boxes alone (the boxes are checked below). With
  // refinement A takes other proved-free commands, and this scene then leaves B waiting in
  // the fallback where the random intruder drifts into it: nothing is provable that close
  // to a random mover, and the fallback carries no proof.
  config_a.refine = 0;
  intervade_config config_b = config_a;
  config_b.method = INTERVADE_METHOD_BISECT;
  const double dt = config_a.dt;

  // A goes east, B goes north: their paths cross at (3, 0).
  intervade_agent a{{v3(0, 0, 0), 1.0, 0.0, 0.0}, kLimits, 0.4};
  intervade_agent b{{v3(3, -3, 0), 1.0, kPi / 2, 0.0}, kLimits, 0.4};
  const intervade_vec3 goal_a = v3(7, 0, 0), goal_b = v3(3, 4, 0);
  intervade_vec3 intruder = v3(5, 3, 0);  // random, really drifting south-west
  const intervade_vec3 intruder_v = v3(-0.3, -0.3, 0);
  const double intruder_yaw = std::atan2(intruder_v.y, intruder_v.x), intruder_speed = std::hypot(intruder_v.x, intruder_v.y);

  intervade_secondary pillar{};
  pillar.kind = INTERVADE_SECONDARY_SPHERE;
  pillar.radius = 0.5;
  pillar.data.sphere.center = v3(1.5, 1.0, 0);

  double min_gap = 1e9, closest_a = 1e9, closest_b = 1e9;
  int proved = 0, flagged = 0, paved_free_boxes = 0;
  bool boxes_inside = true;
  Progress progress{&b, goal_b, dt};
  const int steps = 48;
  for (int step = 0; step < steps; step++) {
    // Priority order this step: A decides first (B not decided yet: random), shares.
    const intervade_secondary intruder_s = random_mover(intruder, intruder_speed, intruder_yaw, dt, 0.4);
    std::array<intervade_secondary, 3> around_a = {peer(b, nullptr, dt), intruder_s, pillar};
    intervade_command pref_a{}, pref_b{};
    must(intervade_command_toward(a.state.position, goal_a, kLimits.speed_max, dt, &pref_a, &e), e, "toward");
    intervade_decision da{};
    must(intervade_decide(&a, &pref_a, around_a.data(), around_a.size(), &config_a, ws_a, &da, &e), e, "decide A");
    paved_free_boxes = std::max(paved_free_boxes, static_cast<int>(da.free_boxes));
    for (std::size_t i = 0; i < da.free_boxes; i++) {  // proved-free boxes lie in U
      intervade_command_box f{};
      must(intervade_workspace_free_box(ws_a, i, &f, &e), e, "free box");
      const intervade_command_box &u = da.admissible;
      boxes_inside &= da.has_paving && u.speed.lo <= f.speed.lo && f.speed.hi <= u.speed.hi && u.yaw.lo <= f.yaw.lo &&
                      f.yaw.hi <= u.yaw.hi;
    }
    // B sees A's shared command.
    std::array<intervade_secondary, 3> around_b = {peer(a, &da.command, dt), intruder_s, pillar};
    must(intervade_command_toward(b.state.position, goal_b, kLimits.speed_max, dt, &pref_b, &e), e, "toward");
    intervade_decision db{};
    must(intervade_decide_with_cost(&b, &pref_b, around_b.data(), around_b.size(), &config_b, ws_b, progress_cost,
                                    &progress, &db, &e),
         e, "decide B");
    proved += da.proved_free + db.proved_free;
    flagged += (da.proved_free != da.fallback_used) + (db.proved_free != db.fallback_used);

    // Everybody moves.
    for (auto [agent, d] : {std::pair<intervade_agent *, const intervade_decision *>{&a, &da}, {&b, &db}}) {
      intervade_vec3 v{};
      must(intervade_command_velocity(&d->command, &v, &e), e, "velocity");
      agent->state.position = v3(agent->state.position.x + v.x * dt, agent->state.position.y + v.y * dt, 0);
      agent->state.speed = d->command.speed;
      agent->state.yaw = d->command.yaw;
    }
    closest_a = std::min(closest_a, dist(a.state.position, goal_a));
    closest_b = std::min(closest_b, dist(b.state.position, goal_b));
    intruder = v3(intruder.x + intruder_v.x * dt, intruder.y + intruder_v.y * dt, 0);
    min_gap = std::min({min_gap, dist(a.state.position, b.state.position) - 0.8,
                        dist(a.state.position, intruder) - 0.8, dist(b.state.position, intruder) - 0.8,
                        dist(a.state.position, pillar.data.sphere.center) - 0.9,
                        dist(b.state.position, pillar.data.sphere.center) - 0.9});
  }
  std::printf("# %d steps x 2 robots: %d proved free, min gap %.3f m, A at (%.2f, %.2f), B at (%.2f, %.2f)\n", steps,
              proved, min_gap, a.state.position.x, a.state.position.y, b.state.position.x, b.state.position.y);
  check(flagged == 2 * steps, "every command is either proved free or flagged as the fallback's");
  check(proved >= 3 * steps / 2, "at least three quarters of the decisions were proved free");
  check(min_gap > 0.0, "no collision between the robots, the intruder and the pillar");
  check(closest_a < 0.25 && closest_b < 0.25, "both robots reached their goals (within 0.25 m)");
  check(paved_free_boxes > 0 && boxes_inside, "the paving found proved-free boxes, all inside U");
}

void bad_input() {
  intervade_error e{};
  intervade_agent a{{v3(0, 0, 0), 1.0, 0.0, 0.0}, kLimits, -0.4};  // negative radius
  intervade_command_box u{};
  intervade_status s = intervade_admissible(&a, 0.125, &u, &e);
  check(s == INTERVADE_STATUS_INVALID_ARGUMENT && std::string(e.field) == "agent.radius",
        std::string("a negative radius is INVALID_ARGUMENT on ") + e.field);
  a.radius = 0.4;
  must(intervade_admissible(&a, 0.125, &u, &e), e, "admissible");
  check(std::fabs(u.speed.lo - 0.5) < 1e-12 && std::fabs(u.speed.hi - 1.5) < 1e-12 &&
            std::fabs(u.yaw.hi - 1.5 * 0.125) < 1e-12,
        "the admissible box is [s +- a dt] x [yaw +- w dt]");
  s = intervade_admissible(&a, 0.125, nullptr, &e);
  check(s == INTERVADE_STATUS_NULL_POINTER && std::string(e.field) == "out", "a NULL output is NULL_POINTER on out");
}

}  // namespace

int main() {
  std::printf("# intervade %s (C++)\n", intervade_version());
  table1();
  crossing();
  bad_input();
  std::printf("# %d checks passed\n", checks);
  return 0;
}
