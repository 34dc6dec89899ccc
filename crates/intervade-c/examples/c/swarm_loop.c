/*
 * The swarm facade and the per-robot decision from C.
 *
 * 1. 24 robots swap places across a circle (2D, z = 0, holonomic, 1 m/s, radius 0.3 m,
 *    dt = horizon = 0.1 s) through an intervade_swarm. The example moves them with its own
 *    integrator, measures each position with bounded noise (+-0.01 m, a deterministic PRNG)
 *    and gives it to the swarm as a box, and checks every pair in continuous time over every
 *    step. It exits non-zero unless there is no contact, no guarantee violation (a contact
 *    that a decision covers: proved free, the other not modelled as yielding) and everyone
 *    got home.
 * 2. Two robots that decide on board (intervade_robot) from each other's messages, copied
 *    through a byte buffer as a middleware would.
 * 3. A few bad inputs, each reported with its status and field.
 * 4. A robot at rest localising itself (intervade_localiser): each noisy measurement
 *    intersected with where its last estimate and the command it executed since put it.
 * Every result is asserted; each check prints "ok N - ..." (scripts/test-c.sh runs it).
 *
 * Build: cargo build -p intervade-c --release
 *        gcc -Wall -Wextra -Werror -I crates/intervade-c/include swarm_loop.c \
 *            target/release/libintervade_c.a -lpthread -ldl -lm
 */
#include "intervade.h"

#include <math.h>
#include <stdint.h>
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

/* As MUST, for calls given &err: prints the field and the reason too. */
#define MUST_E(call)                                                                                          \
  do {                                                                                                        \
    intervade_status s_ = (call);                                                                             \
    if (s_ != INTERVADE_STATUS_OK) {                                                                          \
      printf("not ok - %s returned %s: %s: %s\n", #call, intervade_status_name(s_), err.field, err.reason); \
      exit(1);                                                                                                \
    }                                                                                                         \
  } while (0)

static const double PI = 3.14159265358979323846;

#define N 24
#define RADIUS 0.3
#define CIRCLE 5.0
#define DT 0.1
#define SPEED 1.0
#define NOISE 0.01
#define MAX_STEPS 2000
#define HOME 0.05 /* m: home when this close to the goal */

static intervade_vec3 v3(double x, double y, double z) {
  intervade_vec3 v = {x, y, z};
  return v;
}

static intervade_interval iv(double lo, double hi) {
  intervade_interval i = {lo, hi};
  return i;
}

static intervade_vec3 sub(intervade_vec3 a, intervade_vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static double dot(intervade_vec3 a, intervade_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static double norm(intervade_vec3 a) { return sqrt(dot(a, a)); }
static intervade_vec3 add_scaled(intervade_vec3 p, intervade_vec3 v, double k) {
  return v3(p.x + v.x * k, p.y + v.y * k, p.z + v.z * k);
}

/* A small deterministic generator (xorshift64*), uniform in [-1, 1]. */
static uint64_t rng_state = 0x9E3779B97F4A7C15ull;
static double noise(void) {
  rng_state ^= rng_state >> 12;
  rng_state ^= rng_state << 25;
  rng_state ^= rng_state >> 27;
  uint64_t x = (rng_state * 0x2545F4914F6CDD1Dull) >> 11;
  return 2.0 * ((double)x / 9007199254740992.0) - 1.0;
}

/* What a robot knows of itself at `now`: its position within +-NOISE per horizontal axis
 * (the reading is off by up to NOISE; the box around it, widened by a rounding slack, holds
 * the truth), z = 0, and its speed and heading exactly (the command it holds). */
static intervade_measured measure(intervade_vec3 p, intervade_command c, double now) {
  intervade_measured m;
  memset(&m, 0, sizeof m);
  m.time = now;
  const double x = p.x + NOISE * noise(), y = p.y + NOISE * noise();
  const double wx = NOISE + 1e-9 * (1.0 + fabs(x)), wy = NOISE + 1e-9 * (1.0 + fabs(y));
  m.state.position.x = iv(x - wx, x + wx);
  m.state.position.y = iv(y - wy, y + wy);
  m.state.position.z = iv(0.0, 0.0);
  m.state.speed = iv(c.speed, c.speed);
  m.state.yaw = iv(c.yaw, c.yaw);
  m.state.pitch = iv(c.pitch, c.pitch);
  return m;
}

/* Least distance over [0, dt] between p + t v and q + t w. */
static double closest_approach(intervade_vec3 p, intervade_vec3 v, intervade_vec3 q, intervade_vec3 w, double dt) {
  const intervade_vec3 d = sub(q, p), u = sub(w, v);
  const double uu = dot(u, u);
  double t = uu > 0.0 ? -dot(d, u) / uu : 0.0;
  t = fmin(fmax(t, 0.0), dt);
  return norm(add_scaled(d, u, t));
}

/* Planar holonomic limits: the library's holonomic limits with the elevation locked. */
static intervade_limits planar_limits(void) {
  intervade_limits l;
  MUST(intervade_holonomic_limits(SPEED, DT, &l, NULL));
  l.pitch_rate_max = 0.0;
  l.pitch_max = 0.0;
  return l;
}

static intervade_swarm_config settings(void) {
  intervade_swarm_config c;
  MUST(intervade_swarm_config_default(&c, NULL));
  c.dt = DT;
  c.horizon = DT;
  return c;
}

/* Whether decision d (of robot i) covers the pair with robot j: proved free, and j not
 * modelled as yielding (then j's own decision covers the pair). */
static int yielding[N][N];
static int covers(const intervade_agent_decision *d, int i, int j) { return d->proved_free && !yielding[i][j]; }

static void swarm_swap(void) {
  const intervade_swarm_config config = settings();
  CHECK(config.method == INTERVADE_SWARM_METHOD_BISECT && config.undecided == INTERVADE_UNDECIDED_YIELD,
        "default swarm config: bisect, undecided neighbours yield");
  intervade_error err;
  intervade_status status;
  intervade_swarm *swarm = intervade_swarm_new(&config, &status, &err);
  CHECK(swarm != NULL && status == INTERVADE_STATUS_OK, "intervade_swarm_new makes a swarm");

  const intervade_limits limits = planar_limits();
  intervade_vec3 position[N], goal[N];
  intervade_command command[N];
  for (int i = 0; i < N; i++) {
    const double a = 2.0 * PI * i / N;
    position[i] = v3(CIRCLE * cos(a), CIRCLE * sin(a), 0.0);
    goal[i] = v3(-position[i].x, -position[i].y, 0.0);
    command[i].speed = 0.0;
    command[i].yaw = atan2(goal[i].y - position[i].y, goal[i].x - position[i].x);
    command[i].pitch = 0.0;
  }
  int ids_in_order = 1;
  for (int i = 0; i < N; i++) {
    const intervade_measured m = measure(position[i], command[i], 0.0);
    intervade_target target;
    target.kind = INTERVADE_TARGET_GOAL;
    target.value = goal[i];
    uint64_t id;
    MUST_E(intervade_swarm_add_agent(swarm, RADIUS, &limits, &m, &target, &id, &err));
    ids_in_order &= id == (uint64_t)i;
  }
  CHECK(ids_in_order, "agents get the ids 0..23 in the order they are added");

  int contacts = 0, violations = 0, fallbacks = 0, unproved = 0, step = 0, home = 0;
  size_t max_rounds = 0, decisions_made = 0;
  double min_ratio = INFINITY;
  intervade_agent_decision d[N];
  for (; step < MAX_STEPS; step++) {
    const double now = step * DT;
    for (int i = 0; i < N; i++) {
      const intervade_measured m = measure(position[i], command[i], now);
      MUST_E(intervade_swarm_set_state(swarm, (uint64_t)i, &m, &err));
    }
    size_t rounds = 0, count = 0;
    MUST_E(intervade_swarm_decide(swarm, now, &rounds, &err));
    MUST_E(intervade_swarm_decision_count(swarm, &count, &err));
    if (count != N) {
      printf("not ok - %zu decisions for %d agents\n", count, N);
      exit(1);
    }
    if (rounds > max_rounds) max_rounds = rounds;
    for (int i = 0; i < N; i++) {
      MUST_E(intervade_swarm_decision(swarm, (size_t)i, &d[i], &err));
      memset(yielding[i], 0, sizeof yielding[i]);
      for (size_t k = 0; k < d[i].against_count; k++) {
        uint64_t other;
        int32_t model;
        MUST_E(intervade_swarm_decision_against(swarm, (size_t)i, k, &other, &model, &err));
        if (other < N && model == INTERVADE_MODEL_YIELDING) yielding[i][other] = 1;
      }
      fallbacks += d[i].fallback;
      unproved += !d[i].proved_free;
      decisions_made++;
    }
    /* Every pair over the step, in continuous time (each robot holds its command). */
    intervade_vec3 v[N];
    for (int i = 0; i < N; i++) MUST(intervade_command_velocity(&d[i].command, &v[i], NULL));
    for (int i = 0; i < N; i++) {
      for (int j = i + 1; j < N; j++) {
        const double dist = closest_approach(position[i], v[i], position[j], v[j], DT);
        if (dist / (2.0 * RADIUS) < min_ratio) min_ratio = dist / (2.0 * RADIUS);
        if (dist < 2.0 * RADIUS) {
          contacts++;
          if (covers(&d[i], i, j) || covers(&d[j], j, i)) violations++;
          printf("# contact at t=%.2f between %d and %d: %.4f m\n", now, i, j, dist);
        }
      }
    }
    home = 0;
    for (int i = 0; i < N; i++) {
      position[i] = add_scaled(position[i], v[i], DT);
      command[i] = d[i].command;
      home += norm(sub(position[i], goal[i])) <= HOME;
    }
    if (home == N) {
      step++;
      break;
    }
  }
  printf("# swarm swap: %d robots, %d steps (%.1f s), %d home, %d contacts, %d guarantee violations\n", N, step,
         step * DT, home, contacts, violations);
  printf("# least distance / sum of radii %.4f, %zu decisions, %d not proved free, %d fallbacks, at most %zu rounds\n",
         min_ratio, decisions_made, unproved, fallbacks, max_rounds);
  CHECK(contacts == 0, "no contact between any two robots, in continuous time");
  CHECK(violations == 0, "no guarantee violation");
  CHECK(home == N, "every robot got home");

  /* Changing the target and removing an agent. */
  MUST_E(intervade_swarm_set_preferred_velocity(swarm, 0, v3(0.5, 0.0, 0.0), &err));
  MUST_E(intervade_swarm_set_goal(swarm, 0, v3(0.0, 0.0, 0.0), &err));
  MUST_E(intervade_swarm_remove(swarm, N - 1, &err));
  size_t count = 0;
  for (int i = 0; i < N - 1; i++) { /* states measured at the time of the decision */
    const intervade_measured m = measure(position[i], command[i], step * DT);
    MUST_E(intervade_swarm_set_state(swarm, (uint64_t)i, &m, &err));
  }
  MUST_E(intervade_swarm_decide(swarm, step * DT, NULL, &err));
  MUST_E(intervade_swarm_decision_count(swarm, &count, &err));
  CHECK(count == N - 1, "a removed agent no longer decides");
  intervade_swarm_free(swarm);
}

/* Two robots deciding on board from each other's messages. */
static void two_robots(void) {
  const intervade_swarm_config config = settings();
  const intervade_limits limits = planar_limits();
  intervade_error err;
  intervade_robot *robot[2];
  intervade_vec3 position[2] = {{-2.0, 0.0, 0.0}, {2.0, 0.05, 0.0}};
  const intervade_vec3 goal[2] = {{2.0, 0.0, 0.0}, {-2.0, 0.0, 0.0}};
  intervade_command command[2] = {{0.0, 0.0, 0.0}, {0.0, PI, 0.0}};
  for (int i = 0; i < 2; i++) {
    intervade_target target;
    target.kind = INTERVADE_TARGET_GOAL;
    target.value = goal[i];
    intervade_status status;
    robot[i] = intervade_robot_new((uint64_t)i, RADIUS, &limits, &target, &config, &status, &err);
    if (robot[i] == NULL) {
      printf("not ok - intervade_robot_new: %s %s: %s\n", intervade_status_name(status), err.field, err.reason);
      exit(1);
    }
  }
  int waited = 0, shared = 0, contacts = 0, steps = 0, home = 0;
  double min_dist = INFINITY;
  for (; steps < 200 && home < 2; steps++) {
    const double now = steps * DT;
    intervade_measured own[2];
    intervade_message board[2]; /* what each robot last heard from each, itself included */
    for (int i = 0; i < 2; i++) {
      own[i] = measure(position[i], command[i], now);
      intervade_message m;
      MUST_E(intervade_robot_announce(robot[i], &own[i], &m, &err));
      /* "Sent": a message is plain data, copied byte for byte by any middleware. */
      unsigned char wire[sizeof(intervade_message)];
      memcpy(wire, &m, sizeof wire);
      memcpy(&board[i], wire, sizeof wire);
    }
    /* The priority rounds in miniature: a robot decides once nobody it waits for is
     * undecided; its decided message replaces its announcement on the board. */
    intervade_agent_decision d[2];
    int decided[2] = {0, 0};
    for (int round = 0; round < 2 && !(decided[0] && decided[1]); round++) {
      int ready[2] = {0, 0};
      for (int i = 0; i < 2; i++) {
        if (decided[i]) continue;
        uint64_t ids[2];
        size_t n = 0;
        MUST_E(intervade_robot_waiting_for(robot[i], &own[i], board, 2, NULL, 0, NULL, 0, now, ids, 2, &n, &err));
        ready[i] = n == 0;
        waited += n > 0;
      }
      for (int i = 0; i < 2; i++) {
        if (!ready[i]) continue;
        intervade_message out;
        MUST_E(intervade_robot_decide(robot[i], &own[i], board, 2, NULL, 0, NULL, 0, now, &d[i], &out, &err));
        for (size_t k = 0; k < d[i].against_count; k++) {
          uint64_t other;
          int32_t model;
          MUST_E(intervade_robot_decision_against(robot[i], k, &other, &model, &err));
          shared += model == INTERVADE_MODEL_SHARED;
        }
        decided[i] = 1;
        board[i] = out;
      }
    }
    if (!(decided[0] && decided[1])) {
      printf("not ok - step %d: a robot waited for itself\n", steps);
      exit(1);
    }
    intervade_vec3 v[2];
    for (int i = 0; i < 2; i++) MUST(intervade_command_velocity(&d[i].command, &v[i], NULL));
    const double dist = closest_approach(position[0], v[0], position[1], v[1], DT);
    if (dist < min_dist) min_dist = dist;
    contacts += dist < 2.0 * RADIUS;
    home = 0;
    for (int i = 0; i < 2; i++) {
      position[i] = add_scaled(position[i], v[i], DT);
      command[i] = d[i].command;
      home += norm(sub(position[i], goal[i])) <= HOME;
    }
  }
  printf("# two robots: %d steps, %d home, least distance %.3f m, %d waits, %d decisions on a shared command\n", steps,
         home, min_dist, waited, shared);
  CHECK(waited > 0, "within range, the lower-priority robot waits for the other's decision");
  CHECK(shared > 0, "the second decider models the first by its shared command");
  CHECK(contacts == 0, "the two robots never touch");
  CHECK(home == 2, "both robots got home");
  for (int i = 0; i < 2; i++) intervade_robot_free(robot[i]);
}

static void bad_inputs(void) {
  intervade_swarm_config config = settings();
  intervade_error err;
  intervade_status status;

  config.dt = NAN;
  intervade_swarm *swarm = intervade_swarm_new(&config, &status, &err);
  printf("# %s: %s: %s\n", intervade_status_name(status), err.field, err.reason);
  CHECK(swarm == NULL && status == INTERVADE_STATUS_INVALID_ARGUMENT && strcmp(err.field, "config.dt") == 0,
        "a NaN dt is INVALID_ARGUMENT on config.dt, and no swarm");
  config = settings();
  config.undecided = 9;
  swarm = intervade_swarm_new(&config, &status, &err);
  CHECK(swarm == NULL && strcmp(err.field, "config.undecided") == 0, "an unknown enum code names its field");
  CHECK(intervade_swarm_new(NULL, &status, NULL) == NULL && status == INTERVADE_STATUS_NULL_POINTER,
        "a NULL config is NULL_POINTER");

  config = settings();
  swarm = intervade_swarm_new(&config, NULL, NULL);
  CHECK(swarm != NULL, "status and error may be NULL");
  const intervade_limits limits = planar_limits();
  const intervade_command still = {0.0, 0.0, 0.0};
  const intervade_measured m = measure(v3(0, 0, 0), still, 0.0);
  intervade_target target;
  target.kind = INTERVADE_TARGET_GOAL;
  target.value = v3(1, 0, 0);
  uint64_t id;
  status = intervade_swarm_add_agent(swarm, -0.3, &limits, &m, &target, &id, &err);
  printf("# %s: %s: %s\n", intervade_status_name(status), err.field, err.reason);
  CHECK(status == INTERVADE_STATUS_INVALID_ARGUMENT && strcmp(err.field, "agents[0].radius") == 0,
        "a negative radius names agents[0].radius");
  status = intervade_swarm_set_state(swarm, 42, &m, &err);
  printf("# %s: %s: %s\n", intervade_status_name(status), err.field, err.reason);
  CHECK(status == INTERVADE_STATUS_INVALID_ARGUMENT && strcmp(err.field, "agents[42]") == 0,
        "an unknown id names agents[42]");
  status = intervade_swarm_decide(NULL, 0.0, NULL, &err);
  CHECK(status == INTERVADE_STATUS_NULL_POINTER && strcmp(err.field, "swarm") == 0, "a NULL swarm is NULL_POINTER");
  intervade_agent_decision d;
  status = intervade_swarm_decision(swarm, 0, &d, &err);
  CHECK(status == INTERVADE_STATUS_OUT_OF_RANGE && strcmp(err.field, "index") == 0,
        "no decision before the first intervade_swarm_decide");
  intervade_swarm_free(swarm);
  intervade_swarm_free(NULL);
}

static int box_contains(const intervade_ibox3 *b, intervade_vec3 p) {
  return b->x.lo <= p.x && p.x <= b->x.hi && b->y.lo <= p.y && p.y <= b->y.hi && b->z.lo <= p.z && p.z <= b->z.hi;
}

/* A robot at rest measured with noise for 10 steps: its estimate always holds the truth and
 * narrows below the measurement's box. */
static void localisation(void) {
  const intervade_swarm_config config = settings();
  intervade_error err;
  intervade_status status;
  intervade_localiser *localiser = intervade_localiser_new(&config, &status, &err);
  CHECK(localiser != NULL && status == INTERVADE_STATUS_OK, "intervade_localiser_new makes a localiser");
  const intervade_vec3 truth = v3(1.0, -2.0, 0.0);
  const intervade_command rest = {0.0, 0.0, 0.0};
  int contained = 1, never_wider = 1;
  intervade_measured m, estimate;
  memset(&m, 0, sizeof m);
  memset(&estimate, 0, sizeof estimate);
  for (int step = 0; step < 10; step++) {
    m = measure(truth, rest, step * DT);
    MUST_E(intervade_localiser_localise(localiser, &m, &estimate, &err));
    contained &= box_contains(&estimate.state.position, truth);
    never_wider &= estimate.state.position.x.hi - estimate.state.position.x.lo <=
                       m.state.position.x.hi - m.state.position.x.lo &&
                   estimate.state.position.y.hi - estimate.state.position.y.lo <=
                       m.state.position.y.hi - m.state.position.y.lo;
    MUST_E(intervade_localiser_executes(localiser, &rest, &err)); /* it holds still for a step */
  }
  const double wx = estimate.state.position.x.hi - estimate.state.position.x.lo;
  const double wy = estimate.state.position.y.hi - estimate.state.position.y.lo;
  const double measured_width = m.state.position.x.hi - m.state.position.x.lo;
  printf("# localisation at rest: estimate %.4f x %.4f m, measurement %.4f m wide\n", wx, wy, measured_width);
  CHECK(contained, "every estimate holds the true position");
  CHECK(never_wider, "no estimate is wider than its measurement");
  CHECK(wx < 0.5 * measured_width && wy < 0.5 * measured_width, "after 10 steps the estimate is much narrower");

  m.time = NAN;
  status = intervade_localiser_localise(localiser, &m, &estimate, &err);
  printf("# %s: %s: %s\n", intervade_status_name(status), err.field, err.reason);
  CHECK(status == INTERVADE_STATUS_INVALID_ARGUMENT && strcmp(err.field, "measured.time") == 0,
        "a NaN measurement time is INVALID_ARGUMENT on measured.time");
  status = intervade_localiser_executes(localiser, NULL, &err);
  CHECK(status == INTERVADE_STATUS_NULL_POINTER && strcmp(err.field, "command") == 0,
        "a NULL command is NULL_POINTER on command");
  intervade_localiser_free(localiser);
  intervade_localiser_free(NULL);
}

int main(void) {
  printf("# intervade %s\n", intervade_version());
  swarm_swap();
  two_robots();
  bad_inputs();
  localisation();
  printf("# %d checks passed\n", checks);
  return 0;
}
