/*
 * intervade from C: the seed report's Table 1, then a decision loop for one robot among
 * neighbours of every type, then bad inputs. Every result is asserted; each check prints
 * "ok N - ..." and a failure exits 1 (scripts/test-c.sh runs it).
 *
 * Build: cargo build -p intervade-c --release
 *        gcc -Wall -Wextra -Werror -I crates/intervade-c/include decision_loop.c \
 *            target/release/libintervade_c.a -lpthread -ldl -lm
 */
#include "intervade.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int checks = 0;

#define CHECK(cond, what)                                                                    \
  do {                                                                                       \
    if (!(cond)) {                                                                           \
      printf("not ok %d - %s (%s:%d: %s)\n", checks + 1, what, __FILE__, __LINE__, #cond); \
      exit(1);                                                                               \
    }                                                                                        \
    printf("ok %d - %s\n", ++checks, what);                                                  \
  } while (0)

/* An intervade call that must succeed; prints the error otherwise. */
#define MUST(call)                                                                       \
  do {                                                                                   \
    intervade_status s_ = (call);                                                        \
    if (s_ != INTERVADE_STATUS_OK) {                                                     \
      printf("not ok - %s returned %s\n", #call, intervade_status_name(s_));             \
      exit(1);                                                                           \
    }                                                                                    \
  } while (0)

static const double PI = 3.14159265358979323846;

static intervade_interval iv(double lo, double hi) {
  intervade_interval i = {lo, hi};
  return i;
}

static intervade_interval pt(double x) { return iv(x, x); }

static intervade_vec3 v3(double x, double y, double z) {
  intervade_vec3 v = {x, y, z};
  return v;
}

/* A sector [range] x [yaw in degrees], pitch 0 (Table 1's convention). */
static intervade_sector sector(intervade_vec3 origin, double r0, double r1, double yaw0_deg, double yaw1_deg) {
  intervade_sector s;
  s.origin = origin;
  s.range = iv(r0, r1);
  s.yaw = iv(yaw0_deg * PI / 180.0, yaw1_deg * PI / 180.0);
  s.pitch = pt(0.0);
  return s;
}

/* Table 1 of the seed report (crates/intervade/tests/data/table1.json). */
static void table1(void) {
  const intervade_sector primary = sector(v3(0, 0, 0), 0.5, 1.0, 0, 90);
  const intervade_sector secondaries[3] = {
      sector(v3(2.0, 0, 0), 0.5, 1.0, 0, 90),
      sector(v3(2.0, 0, 0), 0.5, 2.0, 0, 180),
      sector(v3(0.75, 0, 0), 0.1, 0.2, 0, 90),
  };
  const intervade_inclusion expected[3] = {INTERVADE_INCLUSION_FREE, INTERVADE_INCLUSION_UNDECIDED,
                                           INTERVADE_INCLUSION_COLLIDING};
  const char *names[3] = {"Table 1 case 1: disjoint -> 1", "Table 1 case 2: partial -> [0,1]",
                          "Table 1 case 3: inside -> 0"};
  for (int i = 0; i < 3; i++) {
    intervade_inclusion r;
    MUST(intervade_test_sector_sector(&primary, &secondaries[i], &r, NULL));
    printf("# case %d: %s\n", i + 1, intervade_inclusion_name(r));
    CHECK(r == expected[i], names[i]);
  }
}

static intervade_limits ground_limits(void) {
  /* 0..2 m/s, 4 m/s^2, 1.5 rad/s yaw rate, planar. */
  intervade_limits l = {0.0, 2.0, 4.0, 1.5, 0.0, 0.0};
  return l;
}

static intervade_sensed_state exact(intervade_vec3 p, double speed, double yaw) {
  intervade_sensed_state s;
  s.position.x = pt(p.x);
  s.position.y = pt(p.y);
  s.position.z = pt(p.z);
  s.speed = pt(speed);
  s.yaw = pt(yaw);
  s.pitch = pt(0.0);
  return s;
}

static double dist(intervade_vec3 a, intervade_vec3 b) {
  return sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

/* Distance from p to the box [lo, hi]. */
static double dist_box(intervade_vec3 p, intervade_vec3 lo, intervade_vec3 hi) {
  return dist(p, v3(fmin(fmax(p.x, lo.x), hi.x), fmin(fmax(p.y, lo.y), hi.y), fmin(fmax(p.z, lo.z), hi.z)));
}

/* Where the patrol really is at time t (straight segments between its waypoints). */
static intervade_vec3 on_path(const intervade_waypoint *w, int n, double t) {
  if (t <= w[0].t) return w[0].position;
  for (int k = 1; k < n; k++) {
    if (t <= w[k].t) {
      double a = (t - w[k - 1].t) / (w[k].t - w[k - 1].t);
      intervade_vec3 p = w[k - 1].position, q = w[k].position;
      return v3(p.x + a * (q.x - p.x), p.y + a * (q.y - p.y), p.z + a * (q.z - p.z));
    }
  }
  return w[n - 1].position;
}

static intervade_vec3 add_scaled(intervade_vec3 p, intervade_vec3 v, double k) {
  return v3(p.x + v.x * k, p.y + v.y * k, p.z + v.z * k);
}

/* Up to 8 secondaries, no paving boxes: a static buffer, size known at compile time. */
#define MAX_NEIGHBOURS 8
static _Alignas(INTERVADE_WORKSPACE_ALIGN) unsigned char workspace_memory[INTERVADE_WORKSPACE_SIZE(MAX_NEIGHBOURS, 0)];

enum { AHEAD, PILLAR, CROSSER, PATROL, PEER, WALL, N_NEIGHBOURS };

static void decision_loop(void) {
  CHECK(intervade_workspace_size(MAX_NEIGHBOURS, 0) == sizeof workspace_memory,
        "intervade_workspace_size agrees with INTERVADE_WORKSPACE_SIZE");
  intervade_workspace *ws = NULL;
  MUST(intervade_workspace_init(workspace_memory, sizeof workspace_memory, MAX_NEIGHBOURS, 0, &ws, NULL));

  intervade_config config;
  MUST(intervade_config_default(&config, NULL));
  config.horizon = 0.5; /* four steps of look-ahead */
  CHECK(config.method == INTERVADE_METHOD_BISECT && config.dt == 0.125, "default config: bisect, dt 0.125 s");
  CHECK(config.continuation == INTERVADE_CONTINUATION_HOLD && config.refine == 1,
        "default config: continuation hold, refinement on");

  const intervade_limits limits = ground_limits();
  intervade_agent robot;
  robot.state.position = v3(0, 0, 0);
  robot.state.speed = 1.0;
  robot.state.yaw = 0.0;
  robot.state.pitch = 0.0;
  robot.limits = limits;
  robot.radius = 0.5;
  const intervade_vec3 goal = v3(10, 0, 0);

  /* Neighbours, one of each type, and how they really move (for the simulation). */
  /* A random mover straight ahead coming our way; it really turns off to +y at its
   * greatest yaw rate (within the limits the robot assumes for it). */
  intervade_vec3 ahead = v3(2.2, 0, 0);
  double ahead_yaw = PI;
  intervade_vec3 crosser = v3(5, -3, 0); /* constant velocity, +y, sensed within +-5 cm/s */
  intervade_vec3 peer = v3(0, -4, 0);    /* cooperative, has shared its command */
  const intervade_command peer_command = {0.8, PI / 2, 0.0};
  const intervade_waypoint patrol_path[3] = {{0.0, {-3, 3, 0}}, {3.0, {-3, -3, 0}}, {6.0, {-6, -3, 0}}};

  intervade_secondary around[N_NEIGHBOURS];
  memset(around, 0, sizeof around);
  intervade_waypoint patrol[3];

  double min_gap = 1e9;
  int fallbacks = 0, proved = 0, reported = 1;
  const int steps = 40;
  for (int step = 0; step < steps; step++) {
    const double now = step * config.dt;
    around[AHEAD].kind = INTERVADE_SECONDARY_RANDOM;
    around[AHEAD].radius = 0.5;
    around[AHEAD].data.random.state = exact(ahead, 1.0, ahead_yaw);
    around[AHEAD].data.random.limits = limits;
    around[AHEAD].data.random.dt = config.dt;

    around[PILLAR].kind = INTERVADE_SECONDARY_SPHERE;
    around[PILLAR].radius = 0.3;
    around[PILLAR].data.sphere.center = v3(0.6, 1.2, 0);

    around[CROSSER].kind = INTERVADE_SECONDARY_CONSTANT_VELOCITY;
    around[CROSSER].radius = 0.4;
    around[CROSSER].data.constant_velocity.position.x = iv(crosser.x - 0.1, crosser.x + 0.1);
    around[CROSSER].data.constant_velocity.position.y = iv(crosser.y - 0.1, crosser.y + 0.1);
    around[CROSSER].data.constant_velocity.position.z = pt(0.0);
    around[CROSSER].data.constant_velocity.velocity.x = iv(-0.05, 0.05);
    around[CROSSER].data.constant_velocity.velocity.y = iv(0.95, 1.05);
    around[CROSSER].data.constant_velocity.velocity.z = pt(0.0);

    for (int k = 0; k < 3; k++) { /* waypoint times are from now */
      patrol[k] = patrol_path[k];
      patrol[k].t -= now;
    }
    around[PATROL].kind = INTERVADE_SECONDARY_WAYPOINTS;
    around[PATROL].radius = 0.4;
    around[PATROL].data.waypoints.points = patrol;
    around[PATROL].data.waypoints.len = 3;
    around[PATROL].data.waypoints.tolerance = 0.05;

    around[PEER].kind = INTERVADE_SECONDARY_COOPERATIVE;
    around[PEER].radius = 0.5;
    around[PEER].data.cooperative.mover.state = exact(peer, peer_command.speed, peer_command.yaw);
    around[PEER].data.cooperative.mover.limits = limits;
    around[PEER].data.cooperative.mover.dt = config.dt;
    around[PEER].data.cooperative.has_shared = 1;
    around[PEER].data.cooperative.shared = peer_command;

    around[WALL].kind = INTERVADE_SECONDARY_AABB;
    around[WALL].radius = 0.0;
    around[WALL].data.aabb.min = v3(3, 2, -1);
    around[WALL].data.aabb.max = v3(4, 3, 1);

    intervade_command preferred;
    MUST(intervade_command_toward(robot.state.position, goal, limits.speed_max, config.dt, &preferred, NULL));
    intervade_decision d;
    intervade_error err;
    intervade_status s = intervade_decide(&robot, &preferred, around, N_NEIGHBOURS, &config, ws, &d, &err);
    if (s != INTERVADE_STATUS_OK) {
      printf("not ok - step %d: %s %s: %s\n", step, intervade_status_name(s), err.field, err.reason);
      exit(1);
    }

    if (step == 0) {
      /* The neighbour straight ahead blocks full speed ahead: the preferred command is not
       * provably free, the chosen one differs and is proved free. */
      intervade_command_box point = {pt(preferred.speed), pt(preferred.yaw), pt(preferred.pitch)};
      intervade_inclusion t;
      MUST(intervade_test_box_secondary(&robot, &point, &around[AHEAD], &config, &t, NULL));
      CHECK(t != INTERVADE_INCLUSION_FREE, "step 0: the preferred command is not proved free of the neighbour ahead");
      CHECK(!d.preferred_free, "step 0: the decision did not take the fast path");
      CHECK(d.proved_free && !d.fallback_used, "step 0: the chosen command is proved free, no fallback");
      CHECK(d.command.speed != preferred.speed || d.command.yaw != preferred.yaw,
            "step 0: the chosen command differs from the preferred one");
      intervade_command_box chosen = {pt(d.command.speed), pt(d.command.yaw), pt(d.command.pitch)};
      int all_free = 1;
      for (int j = 0; j < N_NEIGHBOURS; j++) {
        MUST(intervade_test_box_secondary(&robot, &chosen, &around[j], &config, &t, NULL));
        all_free &= t == INTERVADE_INCLUSION_FREE;
      }
      CHECK(all_free, "step 0: the chosen command passes the interval test against every neighbour");
      intervade_secondary_result r;
      MUST(intervade_workspace_result(ws, AHEAD, &r, NULL));
      CHECK(r.has_collision_box && r.test != INTERVADE_INCLUSION_FREE,
            "step 0: the neighbour ahead has a collision box in the admissible set");
      CHECK(intervade_workspace_result(ws, N_NEIGHBOURS, &r, NULL) == INTERVADE_STATUS_OUT_OF_RANGE,
            "step 0: results past the last decision's secondaries are out of range");
      printf("# step 0: preferred (%.3f, %.3f) -> chosen (%.3f, %.3f), %zu inclusion tests\n", preferred.speed,
             preferred.yaw, d.command.speed, d.command.yaw, d.tests);
    }
    proved += d.proved_free;
    fallbacks += d.fallback_used;
    reported &= d.proved_free != d.fallback_used; /* never silently unproved */

    /* Everybody moves for one step. */
    intervade_vec3 v;
    MUST(intervade_command_velocity(&d.command, &v, NULL));
    robot.state.position = add_scaled(robot.state.position, v, config.dt);
    robot.state.speed = d.command.speed;
    robot.state.yaw = d.command.yaw;
    robot.state.pitch = d.command.pitch;
    ahead = add_scaled(ahead, v3(cos(ahead_yaw), sin(ahead_yaw), 0), config.dt);
    ahead_yaw = fmax(PI / 2, ahead_yaw - limits.yaw_rate_max * config.dt);
    crosser = add_scaled(crosser, v3(0, 1, 0), config.dt);
    intervade_vec3 pv;
    MUST(intervade_command_velocity(&peer_command, &pv, NULL));
    peer = add_scaled(peer, pv, config.dt);

    /* Clearance at the end of the step from every neighbour: distance - sum of radii. */
    const intervade_vec3 p = robot.state.position;
    const double gaps[N_NEIGHBOURS] = {
        dist(p, ahead) - 1.0,
        dist(p, v3(0.6, 1.2, 0)) - 0.8,
        dist(p, crosser) - 0.9,
        dist(p, on_path(patrol_path, 3, now + config.dt)) - 0.9,
        dist(p, peer) - 1.0,
        dist_box(p, v3(3, 2, -1), v3(4, 3, 1)) - 0.5,
    };
    double gap = gaps[0];
    for (int j = 1; j < N_NEIGHBOURS; j++) gap = fmin(gap, gaps[j]);
    if (gap < min_gap) min_gap = gap;
    if (getenv("INTERVADE_TRACE"))
      printf("# t=%.3f robot (%.2f, %.2f) v %.2f yaw %.2f %s | ahead (%.2f, %.2f) peer (%.2f, %.2f) gap %.3f\n", now,
             robot.state.position.x, robot.state.position.y, d.command.speed, d.command.yaw,
             d.proved_free ? "proved" : "FALLBACK", ahead.x, ahead.y, peer.x, peer.y, gap);
  }
  printf("# %d steps: %d proved free, %d fallbacks, min gap %.3f m, final position (%.2f, %.2f)\n", steps, proved,
         fallbacks, min_gap, robot.state.position.x, robot.state.position.y);
  /* Boxed in for a step or two (a fast robot cannot brake within the look-ahead), the
   * decision says so: the fallback chose, and the robot still never collided. */
  CHECK(reported, "each step's command is either proved free or flagged as the fallback's");
  CHECK(proved >= 3 * steps / 4, "at least three quarters of the steps were proved free");
  CHECK(min_gap > 0.0, "no collision with the neighbours over the loop");
  CHECK(robot.state.position.x > 4.0, "the robot made progress toward its goal");
}

static void bad_inputs(void) {
  intervade_workspace *ws = NULL;
  MUST(intervade_workspace_init(workspace_memory, sizeof workspace_memory, MAX_NEIGHBOURS, 0, &ws, NULL));
  intervade_config config;
  MUST(intervade_config_default(&config, NULL));
  intervade_agent robot;
  memset(&robot, 0, sizeof robot);
  robot.limits = ground_limits();
  robot.radius = 0.5;
  intervade_command preferred = {1.0, 0.0, 0.0};
  intervade_decision d;
  intervade_error err;

  robot.limits.speed_max = NAN;
  intervade_status s = intervade_decide(&robot, &preferred, NULL, 0, &config, ws, &d, &err);
  printf("# %s: %s: %s\n", intervade_status_name(s), err.field, err.reason);
  CHECK(s == INTERVADE_STATUS_INVALID_ARGUMENT && err.status == s, "NaN speed_max is INVALID_ARGUMENT");
  CHECK(strcmp(err.field, "agent.limits.speed_max") == 0, "the error names agent.limits.speed_max");
  CHECK(strcmp(intervade_status_name(s), "INTERVADE_STATUS_INVALID_ARGUMENT") == 0, "status names are the C names");
  robot.limits = ground_limits();

  intervade_secondary bad[2];
  memset(bad, 0, sizeof bad);
  bad[0].kind = INTERVADE_SECONDARY_SPHERE;
  bad[0].radius = 0.3;
  bad[0].data.sphere.center = v3(3, 0, 0);
  bad[1].kind = INTERVADE_SECONDARY_RANDOM;
  bad[1].radius = 0.5;
  bad[1].data.random.state = exact(v3(2, 2, 0), 1.0, 0.0);
  bad[1].data.random.state.speed = iv(1.0, 0.5); /* empty interval */
  bad[1].data.random.limits = ground_limits();
  bad[1].data.random.dt = config.dt;
  s = intervade_decide(&robot, &preferred, bad, 2, &config, ws, &d, &err);
  printf("# %s: %s: %s\n", intervade_status_name(s), err.field, err.reason);
  CHECK(s == INTERVADE_STATUS_INVALID_ARGUMENT && strcmp(err.field, "secondaries[1].sensed.speed") == 0,
        "an empty sensed speed names secondaries[1].sensed.speed");

  s = intervade_decide(NULL, &preferred, NULL, 0, &config, ws, &d, &err);
  CHECK(s == INTERVADE_STATUS_NULL_POINTER && strcmp(err.field, "agent") == 0, "a NULL agent is NULL_POINTER on agent");

  s = intervade_decide(&robot, &preferred, bad, MAX_NEIGHBOURS + 1, &config, ws, &d, &err);
  CHECK(s == INTERVADE_STATUS_CAPACITY && strcmp(err.field, "secondaries_len") == 0,
        "more secondaries than the workspace holds is CAPACITY");

  config.method = 7;
  s = intervade_decide(&robot, &preferred, NULL, 0, &config, ws, &d, &err);
  CHECK(s == INTERVADE_STATUS_INVALID_ARGUMENT && strcmp(err.field, "config.method") == 0,
        "an unknown method value is rejected on config.method");

  config.method = INTERVADE_METHOD_BISECT;
  config.continuation = 7;
  s = intervade_decide(&robot, &preferred, NULL, 0, &config, ws, &d, &err);
  printf("# %s: %s: %s\n", intervade_status_name(s), err.field, err.reason);
  CHECK(s == INTERVADE_STATUS_INVALID_ARGUMENT && strcmp(err.field, "config.continuation") == 0,
        "an unknown continuation value is rejected on config.continuation");
  intervade_command_box u;
  MUST(intervade_admissible(&robot, config.dt, &u, NULL));
  intervade_inclusion t;
  s = intervade_test_box_secondary(&robot, &u, &bad[0], &config, &t, &err);
  CHECK(s == INTERVADE_STATUS_INVALID_ARGUMENT && strcmp(err.field, "config.continuation") == 0,
        "intervade_test_box_secondary rejects it too");
  config.continuation = INTERVADE_CONTINUATION_HOLD;

  config.method = INTERVADE_METHOD_PAVING;
  s = intervade_decide(&robot, &preferred, NULL, 0, &config, ws, &d, &err);
  CHECK(s == INTERVADE_STATUS_CAPACITY, "paving needs workspace boxes");

  static _Alignas(16) unsigned char junk[256];
  s = intervade_decide(&robot, &preferred, NULL, 0, &config, (intervade_workspace *)junk, &d, &err);
  CHECK(s == INTERVADE_STATUS_BAD_WORKSPACE, "memory that was never initialised is BAD_WORKSPACE");

  s = intervade_workspace_init(workspace_memory + 8, 1024, 1, 0, &ws, &err);
  CHECK(s == INTERVADE_STATUS_MISALIGNED && strcmp(err.field, "memory") == 0, "misaligned workspace memory");

  s = intervade_workspace_init(workspace_memory, 100, 1, 0, &ws, &err);
  CHECK(s == INTERVADE_STATUS_CAPACITY && strcmp(err.field, "size") == 0, "too small workspace memory");

  intervade_sector tilted = sector(v3(0, 0, 0), 0.5, 1.0, 0, 90);
  tilted.pitch = iv(0.1, 0.2);
  intervade_inclusion r;
  s = intervade_test_sector_sector(&tilted, &tilted, &r, &err);
  CHECK(s == INTERVADE_STATUS_INVALID_ARGUMENT, "the geometric test rejects sectors out of the plane");

  CHECK(strcmp(intervade_status_name(12345), "INTERVADE_STATUS_UNKNOWN") == 0, "unknown codes have a name too");
}

/* The braking contingency, passive safety and the refinement switch: a robot that brakes after
 * each step (INTERVADE_CONTINUATION_BRAKE), or brakes to rest with each test ending once at
 * rest (INTERVADE_CONTINUATION_STOP), among a random mover and a cooperative peer that brakes
 * after its shared step (brakes_after), with and without refinement. */
static void continuation_and_refine(void) {
  intervade_workspace *ws = NULL;
  MUST(intervade_workspace_init(workspace_memory, sizeof workspace_memory, MAX_NEIGHBOURS, 0, &ws, NULL));
  const intervade_limits limits = ground_limits();
  intervade_agent robot;
  memset(&robot, 0, sizeof robot);
  robot.state.speed = 1.0;
  robot.limits = limits;
  robot.radius = 0.5;

  intervade_secondary around[2];
  memset(around, 0, sizeof around);
  around[0].kind = INTERVADE_SECONDARY_RANDOM;
  around[0].radius = 0.5;
  around[0].data.random.state = exact(v3(2.2, 0, 0), 1.0, PI);
  around[0].data.random.limits = limits;
  around[0].data.random.dt = 0.125;
  const intervade_command peer_command = {0.8, PI / 2, 0.0};
  around[1].kind = INTERVADE_SECONDARY_COOPERATIVE;
  around[1].radius = 0.5;
  around[1].data.cooperative.mover.state = exact(v3(1.0, -2.0, 0), peer_command.speed, peer_command.yaw);
  around[1].data.cooperative.mover.limits = limits;
  around[1].data.cooperative.mover.dt = 0.125;
  around[1].data.cooperative.has_shared = 1;
  around[1].data.cooperative.shared = peer_command;
  around[1].data.cooperative.brakes_after = 1;

  intervade_config config;
  MUST(intervade_config_default(&config, NULL));
  config.horizon = 0.5;
  intervade_command preferred = {2.0, 0.0, 0.0};
  size_t tests[3][2]; /* [continuation][refine] */
  int reported = 1, confirmed = 1;
  const intervade_continuation continuations[3] = {INTERVADE_CONTINUATION_HOLD, INTERVADE_CONTINUATION_BRAKE,
                                                   INTERVADE_CONTINUATION_STOP};
  const char *names[3] = {"hold", "brake", "stop"};
  for (int c = 0; c < 3; c++) {
    for (int r = 0; r < 2; r++) {
      config.continuation = continuations[c];
      /* Stop continues its last proof when nothing is free, and its horizon holds the longest
       * stop: dt + speed_max/accel_max = 0.625 s. */
      config.fallback = c == 2 ? INTERVADE_FALLBACK_BRAKE : INTERVADE_FALLBACK_MAX_CLEARANCE;
      config.horizon = c == 2 ? 0.75 : 0.5;
      config.refine = (uint32_t)r;
      intervade_decision d;
      intervade_error err;
      intervade_status s = intervade_decide(&robot, &preferred, around, 2, &config, ws, &d, &err);
      if (s != INTERVADE_STATUS_OK) {
        printf("not ok - continuation %d refine %d: %s %s: %s\n", c, r, intervade_status_name(s), err.field, err.reason);
        exit(1);
      }
      printf("# continuation %s, refine %d: command (%.3f, %.3f), proved free %d, %zu tests\n", names[c], r,
             d.command.speed, d.command.yaw, d.proved_free, d.tests);
      reported &= d.proved_free != d.fallback_used;
      tests[c][r] = d.tests;
      if (d.proved_free) { /* the test of the command alone, with the same continuation, agrees */
        intervade_config check = config;
        check.max_slices = 32;
        intervade_command_box chosen = {pt(d.command.speed), pt(d.command.yaw), pt(d.command.pitch)};
        for (int j = 0; j < 2; j++) {
          intervade_inclusion t;
          MUST(intervade_test_box_secondary(&robot, &chosen, &around[j], &check, &t, NULL));
          confirmed &= t == INTERVADE_INCLUSION_FREE;
        }
      }
    }
  }
  CHECK(reported, "every continuation and refine setting decides, proved free or flagged as the fallback's");
  CHECK(confirmed, "each proved-free command passes intervade_test_box_secondary with its continuation");
  CHECK(tests[0][0] <= tests[0][1] && tests[1][0] <= tests[1][1] && tests[2][0] <= tests[2][1],
        "refinement only adds inclusion tests");

  intervade_decision d;
  intervade_error err;
  config.continuation = INTERVADE_CONTINUATION_STOP;
  config.fallback = INTERVADE_FALLBACK_BRAKE;
  config.horizon = 0.5;
  intervade_status s = intervade_decide(&robot, &preferred, around, 2, &config, ws, &d, &err);
  CHECK(s == INTERVADE_STATUS_INVALID_ARGUMENT && strcmp(err.field, "config.horizon") == 0,
        "stop refuses a horizon shorter than the longest stop, naming config.horizon");
  config.horizon = 0.75;
  config.fallback = INTERVADE_FALLBACK_MAX_CLEARANCE;
  s = intervade_decide(&robot, &preferred, around, 2, &config, ws, &d, &err);
  CHECK(s == INTERVADE_STATUS_INVALID_ARGUMENT && strcmp(err.field, "config.fallback") == 0,
        "stop refuses a fallback that does not continue the stop, naming config.fallback");
}

/* One call at a time per workspace, enforced. The robot heads +x at 1 m/s toward a pillar
 * (straight on collides); the cost prefers fast and straight ahead, so any command wrongly
 * taken as free would win. The callback, on its first call, calls intervade_decide on the
 * workspace of the call in progress (re-entrant), or has another thread do it: refused with
 * INTERVADE_STATUS_BUSY, and the call in progress decides exactly as it does alone. */
typedef struct {
  intervade_workspace *ws;
  int mode; /* 0: no call back, 1: re-entrant, 2: from another thread */
  int calls;
  intervade_status inner;
  char field[INTERVADE_ERROR_FIELD_LEN];
} reenter_t;

static intervade_agent heading_x(void) {
  intervade_agent robot;
  memset(&robot, 0, sizeof robot);
  robot.state.speed = 1.0;
  robot.limits = ground_limits();
  robot.radius = 0.5;
  return robot;
}

static intervade_config short_horizon(void) {
  intervade_config config;
  MUST(intervade_config_default(&config, NULL));
  config.horizon = 0.5;
  return config;
}

/* intervade_decide on r->ws, something else entirely (nobody near); the status in r. */
static void decide_elsewhere(reenter_t *r) {
  intervade_secondary far;
  memset(&far, 0, sizeof far);
  far.kind = INTERVADE_SECONDARY_SPHERE;
  far.radius = 0.3;
  far.data.sphere.center = v3(100, 100, 0);
  const intervade_agent robot = heading_x();
  const intervade_config config = short_horizon();
  const intervade_command preferred = {2.0, 0.0, 0.0};
  intervade_decision d;
  intervade_error err;
  r->inner = intervade_decide(&robot, &preferred, &far, 1, &config, r->ws, &d, &err);
  strncpy(r->field, err.field, sizeof r->field - 1);
  r->field[sizeof r->field - 1] = 0;
}

static void *decide_elsewhere_thread(void *arg) {
  decide_elsewhere((reenter_t *)arg);
  return NULL;
}

static double fast_ahead(const intervade_command *c, void *user_data) {
  reenter_t *r = (reenter_t *)user_data;
  if (r->calls++ == 0) {
    if (r->mode == 1) decide_elsewhere(r);
    if (r->mode == 2) {
      pthread_t t;
      if (pthread_create(&t, NULL, decide_elsewhere_thread, r) == 0) pthread_join(t, NULL);
    }
  }
  return -c->speed + 4.0 * fabs(c->yaw);
}

static void one_call_at_a_time(void) {
  static _Alignas(INTERVADE_WORKSPACE_ALIGN) unsigned char memory[INTERVADE_WORKSPACE_SIZE(2, 0)];
  intervade_workspace *ws = NULL;
  MUST(intervade_workspace_init(memory, sizeof memory, 2, 0, &ws, NULL));
  intervade_secondary around[2];
  memset(around, 0, sizeof around);
  around[0].kind = INTERVADE_SECONDARY_SPHERE; /* the pillar, straight ahead */
  around[0].radius = 0.3;
  around[0].data.sphere.center = v3(1.2, 0, 0);
  around[1].kind = INTERVADE_SECONDARY_RANDOM;
  around[1].radius = 0.3;
  around[1].data.random.state = exact(v3(-1.0, 2.5, 0), 1.0, 0.0);
  around[1].data.random.limits = ground_limits();
  around[1].data.random.dt = 0.125;
  const intervade_agent robot = heading_x();
  const intervade_config config = short_horizon();
  const intervade_command preferred = {2.0, 0.0, 0.0};

  intervade_decision alone, d;
  reenter_t r;
  memset(&r, 0, sizeof r);
  r.ws = ws;
  MUST(intervade_decide_with_cost(&robot, &preferred, around, 2, &config, ws, fast_ahead, &r, &alone, NULL));
  const char *what[3] = {"", "re-entrant (from the cost callback)", "from another thread during the call"};
  for (int mode = 1; mode <= 2; mode++) {
    memset(&r, 0, sizeof r);
    r.ws = ws;
    r.mode = mode;
    r.inner = INTERVADE_STATUS_OK;
    MUST(intervade_decide_with_cost(&robot, &preferred, around, 2, &config, ws, fast_ahead, &r, &d, NULL));
    printf("# %s: %s on %s\n", what[mode], intervade_status_name(r.inner), r.field);
    CHECK(r.calls > 0 && r.inner == INTERVADE_STATUS_BUSY && strcmp(r.field, "workspace") == 0,
          mode == 1 ? "a re-entrant intervade_decide on the workspace in use is BUSY on workspace"
                    : "another thread's intervade_decide on the workspace in use is BUSY on workspace");
    CHECK(memcmp(&d.command, &alone.command, sizeof d.command) == 0 && d.proved_free == alone.proved_free &&
              d.tests == alone.tests,
          "the call in progress decides as it does alone");
    int all_free = d.proved_free;
    intervade_command_box chosen = {pt(d.command.speed), pt(d.command.yaw), pt(d.command.pitch)};
    for (int j = 0; j < 2; j++) {
      intervade_inclusion t;
      MUST(intervade_test_box_secondary(&robot, &chosen, &around[j], &config, &t, NULL));
      all_free &= t == INTERVADE_INCLUSION_FREE;
    }
    CHECK(all_free, "its proof holds: the command passes the interval test against every secondary");
  }
  intervade_secondary_result res;
  CHECK(intervade_workspace_result(ws, 0, &res, NULL) == INTERVADE_STATUS_OK, "the workspace is free again");
}

/* Bytes a memset or an uninitialised struct leaves are rejected on a named field, never
 * crash; and counts beyond their bound name the field, the bound and the value. */
static void raw_bytes_and_bounds(void) {
  static _Alignas(INTERVADE_WORKSPACE_ALIGN) unsigned char memory[INTERVADE_WORKSPACE_SIZE(1, 4)];
  intervade_workspace *ws = NULL;
  MUST(intervade_workspace_init(memory, sizeof memory, 1, 4, &ws, NULL));
  const intervade_agent robot = heading_x();
  const intervade_command preferred = {1.0, 0.0, 0.0};
  intervade_decision d;
  intervade_error err;

  intervade_config config = short_horizon();
  config.refine = 2;
  intervade_status s = intervade_decide(&robot, &preferred, NULL, 0, &config, ws, &d, &err);
  printf("# refine = 2: %s on %s: %s\n", intervade_status_name(s), err.field, err.reason);
  CHECK(s == INTERVADE_STATUS_INVALID_ARGUMENT && strcmp(err.field, "config.refine") == 0,
        "a refine of 2 is INVALID_ARGUMENT on config.refine");
  const unsigned char patterns[4] = {0x00, 0x01, 0x02, 0xFF};
  int named = 1;
  for (int k = 0; k < 4; k++) {
    memset(&config, patterns[k], sizeof config);
    s = intervade_decide(&robot, &preferred, NULL, 0, &config, ws, &d, &err);
    printf("# config of bytes 0x%02X: %s on %s: %s\n", patterns[k], intervade_status_name(s), err.field, err.reason);
    named &= s == INTERVADE_STATUS_INVALID_ARGUMENT && err.field[0] != 0;
  }
  CHECK(named, "a config of bytes 0x00, 0x01, 0x02 or 0xFF is rejected on a named field");

  config = short_horizon();
  config.method = INTERVADE_METHOD_PAVING;
  config.paving_max_boxes = 1000000000;
  s = intervade_decide(&robot, &preferred, NULL, 0, &config, ws, &d, &err);
  printf("# %s on %s: %s\n", intervade_status_name(s), err.field, err.reason);
  CHECK(s == INTERVADE_STATUS_INVALID_ARGUMENT && strcmp(err.field, "config.paving_max_boxes") == 0 &&
            strstr(err.reason, "1048576") != NULL && strstr(err.reason, "1000000000") != NULL,
        "a paving budget of 10^9 boxes names config.paving_max_boxes, the bound and the value");
  CHECK(intervade_workspace_size(INTERVADE_MAX_SECONDARIES + 1, 0) == 0, "no workspace beyond INTERVADE_MAX_SECONDARIES");
  s = intervade_workspace_init(memory, sizeof memory, 1, (size_t)INTERVADE_MAX_BOXES + 1, &ws, &err);
  CHECK(s == INTERVADE_STATUS_INVALID_ARGUMENT && strcmp(err.field, "max_boxes") == 0,
        "a workspace beyond INTERVADE_MAX_BOXES is refused on max_boxes");
}

int main(void) {
  printf("# intervade %s\n", intervade_version());
  table1();
  decision_loop();
  bad_inputs();
  continuation_and_refine();
  one_call_at_a_time();
  raw_bytes_and_bounds();
  printf("# %d checks passed\n", checks);
  return 0;
}
