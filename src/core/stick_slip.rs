//! Stick-slip friction for a mode of eq. (1): Coulomb friction `F_c sgn(theta')` while the
//! joint slides, and static friction up to `F_s >= F_c` while it sticks.
//!
//! - The torque friction must hold at rest is everything but inertia, damping and friction
//!   at `theta' = 0`: `tau(theta, u) = u - delta0 theta - m l g cos(theta)`.
//! - **Stuck**: `theta' = 0` and `theta'' = 0`, the friction torque is `tau` itself, as long
//!   as `|tau| <= F_s`. When `|tau|` exceeds `F_s` the joint breaks away in the direction of
//!   `tau`.
//! - **Sliding in direction `s`** (+1 or -1): `(I + dI) theta'' = tau - (d + dd + F_v)
//!   theta' - F_c s`. The direction is a state of its own, so that the equations are smooth
//!   within a phase and `theta'' ` is defined at the instant of breakaway, where `theta' = 0`.
//!   The phase ends when `theta'` reaches 0 against `s`: the joint then sticks if
//!   `|tau| <= F_s` there, and slides the other way otherwise.
//!
//! In co-simulation a step is integrated phase by phase: the stops inside a sliding phase
//! are located by Newton's method on the integrated `theta'` (each evaluation a fresh
//! integration from the last accepted point before the sign change, so the function is the
//! solver's own solution), to `1e-15 max(1, t)` s; a stuck phase needs no integration, its
//! state is constant with `u` held, and it ends only at a step's start or a switch.

use super::dormand_prince::Autonomous;
use super::manipulator::{self, PhysicalMode, Tolerances};
use super::plant::JointState;
use serde::{Deserialize, Serialize};

/// Stops a runaway step (a chatter of stops and breakaways) with an error.
const MAX_TRANSITIONS_PER_STEP: u32 = 10_000;

/// Where the friction is: holding the joint, or sliding one way.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum FrictionPhase {
    #[default]
    Stuck,
    /// Sliding forwards (`theta' >= 0`) or backwards.
    Sliding { forwards: bool },
}

impl FrictionPhase {
    fn direction(self) -> f64 {
        match self {
            FrictionPhase::Sliding { forwards: true } => 1.0,
            FrictionPhase::Sliding { forwards: false } => -1.0,
            FrictionPhase::Stuck => 0.0,
        }
    }
}

/// A change of phase inside a step: its time from the step's start and the phase entered.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transition {
    pub after: f64,
    pub phase: FrictionPhase,
}

/// A mode of eq. (1) with stick-slip friction: the smooth model's link and gravity (its
/// `v_s` unused) and the static friction `F_s`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StickSlipMode {
    pub mode: PhysicalMode,
    pub static_friction: f64,
}

impl StickSlipMode {
    /// `tau(theta, u)`: the torque friction must hold at rest.
    pub fn held_torque(&self, theta: f64, u: f64) -> f64 {
        let link = &self.mode.link;
        u - link.stiffness * theta - link.mass * link.length * self.mode.gravity * libm::cos(theta)
    }

    /// The phase of a joint at rest: stuck while friction can hold it, else sliding the way
    /// the torque pushes.
    pub fn at_rest(&self, theta: f64, u: f64) -> FrictionPhase {
        let held = self.held_torque(theta, u);
        if held.abs() <= self.static_friction {
            FrictionPhase::Stuck
        } else {
            FrictionPhase::Sliding {
                forwards: held > 0.0,
            }
        }
    }

    /// The phase a state starts in: at rest as [`StickSlipMode::at_rest`] says, moving the
    /// way it moves.
    pub fn phase_of(&self, state: JointState, u: f64) -> FrictionPhase {
        if state.omega == 0.0 {
            self.at_rest(state.theta, u)
        } else {
            FrictionPhase::Sliding {
                forwards: state.omega > 0.0,
            }
        }
    }

    /// The friction torque in `phase`.
    pub fn friction(&self, phase: FrictionPhase, state: JointState, u: f64) -> f64 {
        let link = &self.mode.link;
        match phase {
            FrictionPhase::Stuck => self.held_torque(state.theta, u),
            FrictionPhase::Sliding { .. } => {
                link.viscous_friction * state.omega + link.coulomb_friction * phase.direction()
            }
        }
    }

    /// `theta''` in `phase`.
    pub fn acceleration(&self, phase: FrictionPhase, state: JointState, u: f64) -> f64 {
        let link = &self.mode.link;
        match phase {
            FrictionPhase::Stuck => 0.0,
            FrictionPhase::Sliding { .. } => {
                (self.held_torque(state.theta, u)
                    - (link.damping + link.damping_error) * state.omega
                    - self.friction(phase, state, u))
                    / (link.inertia + link.inertia_error)
            }
        }
    }

    /// The lumped `f` of eq. (4), as the smooth model's: `(dI theta'' + dd theta' + delta0
    /// theta + m l g cos(theta) + f_c) / I` with the phase's `theta''` and friction. While
    /// stuck it is `u / I`: eq. (3) then holds with `theta'' = theta' = 0`.
    pub fn lumped_disturbance(&self, phase: FrictionPhase, state: JointState, u: f64) -> f64 {
        let link = &self.mode.link;
        let gravity = link.mass * link.length * self.mode.gravity * libm::cos(state.theta);
        (link.inertia_error * self.acceleration(phase, state, u)
            + link.damping_error * state.omega
            + link.stiffness * state.theta
            + gravity
            + self.friction(phase, state, u))
            / link.inertia
    }

    /// The event indicator of Model Exchange: `theta' s` while sliding (it reaches 0 at a
    /// stop), `F_s - |tau|` while stuck (it reaches 0 at breakaway).
    pub fn indicator(&self, phase: FrictionPhase, state: JointState, u: f64) -> f64 {
        match phase {
            FrictionPhase::Stuck => self.static_friction - self.held_torque(state.theta, u).abs(),
            FrictionPhase::Sliding { .. } => state.omega * phase.direction(),
        }
    }

    /// The state and phase after `duration` from `state` in `phase` with `u` held, and the
    /// transitions on the way.
    pub fn advance(
        &self,
        mut state: JointState,
        mut phase: FrictionPhase,
        u: f64,
        duration: f64,
        tolerances: Tolerances,
        transitions: &mut Vec<Transition>,
    ) -> Result<(JointState, FrictionPhase), String> {
        let mut now = 0.0;
        let mut count = 0;
        loop {
            // at rest the phase is the forces' to decide, at a step's start as after a stop
            if state.omega == 0.0 {
                let decided = self.at_rest(state.theta, u);
                if decided != phase {
                    phase = decided;
                    transitions.push(Transition { after: now, phase });
                }
            }
            if phase == FrictionPhase::Stuck || now >= duration {
                return Ok((state, phase));
            }
            match self.slide(state, phase, u, duration - now, tolerances)? {
                Slid::Through(end) => return Ok((end, phase)),
                Slid::Stopped { after, theta } => {
                    now += after;
                    state = JointState { theta, omega: 0.0 };
                    // at the stop the forces decide: stuck, or sliding back
                    phase = self.at_rest(theta, u);
                    transitions.push(Transition { after: now, phase });
                }
            }
            count += 1;
            if count > MAX_TRANSITIONS_PER_STEP {
                return Err(format!(
                    "more than {MAX_TRANSITIONS_PER_STEP} stops and breakaways in one step"
                ));
            }
        }
    }

    /// Integrates a sliding phase for `duration`, or until `theta'` reaches 0 against its
    /// direction.
    fn slide(
        &self,
        state: JointState,
        phase: FrictionPhase,
        u: f64,
        duration: f64,
        tolerances: Tolerances,
    ) -> Result<Slid, String> {
        let system = Sliding {
            mode: self,
            phase,
            u,
            watching: true,
        };
        let steps = integrate(&system, state, duration, tolerances, true)?;
        // every accepted step is kept: the last is where theta' turned, the one before it
        // the bracket's other end
        let end = steps.last().map_or(state, |&(_, joint)| joint);
        if end.omega * phase.direction() >= 0.0 {
            return Ok(Slid::Through(end));
        }
        let n = steps.len();
        let (from, start) = match n {
            0 | 1 => (0.0, state),
            _ => steps[n - 2],
        };
        let to = steps[n - 1].0;
        let (after, theta) = self.locate_stop(start, phase, u, to - from, tolerances)?;
        Ok(Slid::Stopped {
            after: from + after,
            theta,
        })
    }

    /// The time within `(0, span]` from `start` at which the integrated `theta'` is 0, by
    /// Newton's method kept inside the bracket (bisection where it would leave it); and
    /// `theta` there.
    fn locate_stop(
        &self,
        start: JointState,
        phase: FrictionPhase,
        u: f64,
        span: f64,
        tolerances: Tolerances,
    ) -> Result<(f64, f64), String> {
        let direction = phase.direction();
        let (mut low, mut high) = (0.0, span);
        let mut t = span;
        let mut at = self.integrate(start, phase, u, t, tolerances)?;
        for _ in 0..100 {
            let g = at.omega * direction;
            if g == 0.0 {
                break;
            }
            if g > 0.0 {
                low = t;
            } else {
                high = t;
            }
            let slope = self.acceleration(phase, at, u) * direction;
            let newton = t - g / slope;
            let next = if newton > low && newton < high {
                newton
            } else {
                0.5 * (low + high)
            };
            if (next - t).abs() <= 1e-15 * t.abs().max(1.0) {
                t = next;
                at = self.integrate(start, phase, u, t, tolerances)?;
                break;
            }
            t = next;
            at = self.integrate(start, phase, u, t, tolerances)?;
        }
        Ok((t, at.theta))
    }

    /// The sliding phase's state after `duration` from `start`, without stopping.
    fn integrate(
        &self,
        start: JointState,
        phase: FrictionPhase,
        u: f64,
        duration: f64,
        tolerances: Tolerances,
    ) -> Result<JointState, String> {
        if duration <= 0.0 {
            return Ok(start);
        }
        let system = Sliding {
            mode: self,
            phase,
            u,
            watching: false,
        };
        let steps = integrate(&system, start, duration, tolerances, false)?;
        Ok(steps.last().map_or(start, |&(_, joint)| joint))
    }
}

enum Slid {
    Through(JointState),
    Stopped { after: f64, theta: f64 },
}

/// The smooth model's integration, with a first step small enough that a phase starting at
/// rest moves off it before any sign change is looked for.
fn integrate(
    system: &Sliding<'_>,
    start: JointState,
    duration: f64,
    tolerances: Tolerances,
    watching: bool,
) -> Result<Vec<(f64, JointState)>, String> {
    let first = if watching {
        (duration * 1e-6).max(f64::MIN_POSITIVE)
    } else {
        0.0
    };
    manipulator::integrate(system, start, duration, tolerances, first)
}

/// A sliding phase as a first-order system; while watching, it stops the integration at
/// the first accepted step whose `theta'` has the wrong sign.
struct Sliding<'a> {
    mode: &'a StickSlipMode,
    phase: FrictionPhase,
    u: f64,
    watching: bool,
}

impl Autonomous for Sliding<'_> {
    fn derivative(&self, y: [f64; 2]) -> [f64; 2] {
        let state = JointState {
            theta: y[0],
            omega: y[1],
        };
        [y[1], self.mode.acceleration(self.phase, state, self.u)]
    }

    fn stops_at(&self, y: [f64; 2]) -> bool {
        self.watching && y[1] * self.phase.direction() < 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::manipulator::Link;

    /// A link without gravity, spring or damping: sliding decelerates at `F_c / I`.
    fn bare(static_friction: f64) -> StickSlipMode {
        StickSlipMode {
            mode: PhysicalMode {
                link: Link {
                    inertia: 0.5,
                    inertia_error: 0.0,
                    damping: 0.0,
                    damping_error: 0.0,
                    stiffness: 0.0,
                    mass: 0.0,
                    length: 1.0,
                    viscous_friction: 0.0,
                    coulomb_friction: 0.1,
                },
                gravity: 9.81,
                stiction_velocity: 0.01,
            },
            static_friction,
        }
    }

    const TOLERANCES: Tolerances = Tolerances {
        relative: 1e-10,
        absolute: 1e-12,
    };

    #[test]
    fn a_sliding_joint_stops_where_coulomb_friction_has_taken_its_speed() {
        let link = bare(0.15);
        let start = JointState {
            theta: 0.3,
            omega: 0.8,
        };
        let mut transitions = Vec::new();
        let phase = link.phase_of(start, 0.0);
        let (end, phase) = link
            .advance(start, phase, 0.0, 10.0, TOLERANCES, &mut transitions)
            .unwrap();
        // omega = 0.8 - (0.1 / 0.5) t: at rest at t = 4, theta = 0.3 + 0.8 * 4 / 2
        assert_eq!(phase, FrictionPhase::Stuck);
        assert_eq!(transitions.len(), 1);
        assert!(
            (transitions[0].after - 4.0).abs() < 1e-12,
            "{transitions:?}"
        );
        assert!((end.theta - 1.9).abs() < 1e-11, "{end:?}");
        assert_eq!(end.omega, 0.0);
    }

    #[test]
    fn a_torque_beyond_the_static_friction_breaks_the_joint_away_and_one_within_holds_it() {
        let link = bare(0.15);
        let rest = JointState {
            theta: 0.0,
            omega: 0.0,
        };
        assert_eq!(link.at_rest(0.0, 0.149), FrictionPhase::Stuck);
        assert_eq!(
            link.at_rest(0.0, -0.151),
            FrictionPhase::Sliding { forwards: false }
        );
        let mut transitions = Vec::new();
        let (held, phase) = link
            .advance(
                rest,
                FrictionPhase::Stuck,
                0.12,
                1.0,
                TOLERANCES,
                &mut transitions,
            )
            .unwrap();
        assert_eq!((held, phase), (rest, FrictionPhase::Stuck));
        assert!(transitions.is_empty());
        // u = 0.2: theta'' = (0.2 - 0.1) / 0.5 = 0.2 from breakaway on
        let (moved, phase) = link
            .advance(
                rest,
                FrictionPhase::Stuck,
                0.2,
                1.0,
                TOLERANCES,
                &mut transitions,
            )
            .unwrap();
        assert_eq!(phase, FrictionPhase::Sliding { forwards: true });
        assert_eq!(transitions[0].after, 0.0);
        assert!((moved.omega - 0.2).abs() < 1e-12 && (moved.theta - 0.1).abs() < 1e-12);
        // stuck, the friction holds the whole torque and f is u / I
        let stuck = FrictionPhase::Stuck;
        assert_eq!(link.friction(stuck, rest, 0.12), 0.12);
        assert_eq!(link.lumped_disturbance(stuck, rest, 0.12), 0.12 / 0.5);
    }
}
