//! What the tests drive the swarm with, written here and not taken from the simulator: a
//! layout, an integrator, bounded noise, and a continuous-time contact check.

#![allow(dead_code)]

use intervade::secondary::SensedState;
use intervade::{AgentState, Command, IBox3, Interval, Vec3};
use intervade_swarm::{AgentDecision, Measured};

/// A small deterministic generator (xorshift64*), uniform in `[-1, 1]`.
pub struct Noise(u64);

impl Noise {
    pub fn new(seed: u64) -> Self {
        Self(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11;
        2.0 * (x as f64 / (1u64 << 53) as f64) - 1.0
    }
}

/// `n` points on a sphere of radius `r` (Fibonacci lattice: evenly spread).
pub fn fibonacci_sphere(n: usize, r: f64) -> Vec<Vec3> {
    let golden = core::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|i| {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
            let rho = (1.0 - z * z).sqrt();
            let phi = golden * i as f64;
            Vec3::new(r * rho * phi.cos(), r * rho * phi.sin(), r * z)
        })
        .collect()
}

/// Least distance over `[0, dt]` between `p + t v` and `q + t w`.
pub fn closest_approach(p: Vec3, v: Vec3, q: Vec3, w: Vec3, dt: f64) -> f64 {
    let d = q - p;
    let u = w - v;
    let uu = u.dot(u);
    let t = if uu > 0.0 { (-d.dot(u) / uu).clamp(0.0, dt) } else { 0.0 };
    (d + u * t).norm()
}

/// Robots moved by the test's own integrator: each holds its command for `dt`.
pub struct Bodies {
    pub position: Vec<Vec3>,
    pub command: Vec<Command>,
    pub goal: Vec<Vec3>,
    pub radius: f64,
    pub reached_at: Vec<Option<f64>>,
}

/// What a run found: contacts, violations, arrivals.
#[derive(Debug, Default, Clone, Copy, PartialEq)]
pub struct Tally {
    pub contacts: usize,
    pub violations: usize,
    pub min_ratio: f64,
    pub reached: usize,
    pub makespan: f64,
    pub fallbacks: usize,
}

impl Bodies {
    pub fn new(start: Vec<Vec3>, goal: Vec<Vec3>, radius: f64) -> Self {
        let n = start.len();
        let command = start
            .iter()
            .zip(&goal)
            .map(|(p, g)| Command::new(0.0, Command::toward(*p, *g, 1.0, 1.0).yaw, 0.0))
            .collect();
        Self { position: start, command, goal, radius, reached_at: vec![None; n] }
    }

    /// Robot `i`'s true state.
    pub fn state(&self, i: usize) -> AgentState {
        let c = self.command[i];
        AgentState { position: self.position[i], speed: c.speed, yaw: c.yaw, pitch: c.pitch }
    }

    /// What robot `i` knows of itself at `now`: its position within `bound` per axis (the
    /// measurement is off by noise within the bound), its speed and heading exactly.
    pub fn measured(&self, i: usize, now: f64, bound: f64, noise: &mut Noise) -> Measured {
        let mut m = Measured::exact(now, &self.state(i));
        if bound > 0.0 {
            let p = self.position[i];
            let (x, y, z) = (p.x + bound * noise.next(), p.y + bound * noise.next(), p.z + bound * noise.next());
            // The slack covers the rounding of the measurement's arithmetic.
            let w = |c: f64| {
                Interval::new_unchecked(c - bound - 1e-9 * (1.0 + c.abs()), c + bound + 1e-9 * (1.0 + c.abs()))
            };
            m.state = SensedState { position: IBox3::new(w(x), w(y), w(z)), ..m.state };
        }
        m
    }

    /// Applies one step of the decisions (by robot index), checks every pair in continuous
    /// time, and moves the robots. A contact is a violation when a decision covers the pair.
    pub fn step(&mut self, decisions: &[AgentDecision], now: f64, dt: f64, tolerance: f64, tally: &mut Tally) {
        let n = self.position.len();
        let v: Vec<Vec3> = decisions.iter().map(|d| d.command.velocity()).collect();
        let sum = 2.0 * self.radius;
        for i in 0..n {
            for j in i + 1..n {
                if (self.position[i] - self.position[j]).norm() > sum + (v[i].norm() + v[j].norm()) * dt + 1.0 {
                    continue;
                }
                let d = closest_approach(self.position[i], v[i], self.position[j], v[j], dt);
                tally.min_ratio = tally.min_ratio.min(d / sum);
                if d < sum {
                    tally.contacts += 1;
                    if decisions[i].covers(j as u64) || decisions[j].covers(i as u64) {
                        tally.violations += 1;
                    }
                }
            }
        }
        tally.fallbacks += decisions.iter().filter(|d| d.fallback).count();
        for i in 0..n {
            self.position[i] = self.position[i] + v[i] * dt;
            self.command[i] = decisions[i].command;
            if self.reached_at[i].is_none() && (self.position[i] - self.goal[i]).norm() <= tolerance {
                self.reached_at[i] = Some(now + dt);
            }
        }
        tally.reached = self.reached_at.iter().flatten().count();
        tally.makespan = self.reached_at.iter().flatten().fold(0.0, |a: f64, &b| a.max(b));
    }

    pub fn all_home(&self) -> bool {
        self.reached_at.iter().all(Option::is_some)
    }
}

pub fn new_tally() -> Tally {
    Tally { min_ratio: f64::INFINITY, ..Tally::default() }
}
