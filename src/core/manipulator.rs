//! One mode of the physical manipulator joint of the paper's eq. (1):
//! `(I + dI) theta'' + (d + dd) theta' + delta0 theta + m l g cos(theta) = u - f_c(theta')`,
//! with the friction `f_c(theta') = F_v theta' + F_c tanh(theta' / v_s)`.
//!
//! Coulomb friction `F_c sgn(theta')` is discontinuous at rest, which an error-controlled
//! integrator meets as a wall of rejected steps; `tanh(theta' / v_s)` is the smooth
//! stand-in, equal to the sign to within 1e-4 once `|theta'| > 5 v_s`. It models no
//! sticking: at rest the joint creeps under a torque below `F_c` instead of holding.
//!
//! The controller knows the nominal `a = 1/I` and `b = d/I` of eq. (3); everything else is
//! the lumped disturbance of eq. (4), which [`PhysicalMode::lumped_disturbance`] computes
//! from the physics so that an observer's estimate can be compared with it.
//!
//! With `u` held, a mode is integrated by the Dormand-Prince 5(4) method with step-size
//! control ([`super::dormand_prince`]), from the start of a segment to its end exactly.

use super::dormand_prince::{self, Autonomous};
use super::plant::JointState;

/// The most steps one segment may take.
const MAX_SOLVER_STEPS: u32 = 100_000;

/// The link and its uncertainties in one mode, in SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Link {
    /// Nominal moment of inertia `I`, kg.m^2 (the paper's `4/3 m l^2` for a uniform rod).
    pub inertia: f64,
    /// Its error `dI`: the true inertia is `I + dI`.
    pub inertia_error: f64,
    /// Nominal viscous friction coefficient `d`, N.m.s/rad.
    pub damping: f64,
    /// Its error `dd`.
    pub damping_error: f64,
    /// The elastic coefficient `delta0`, N.m/rad.
    pub stiffness: f64,
    /// Mass `m`, kg.
    pub mass: f64,
    /// Distance `l` from the joint to the centre of mass, m.
    pub length: f64,
    /// Viscous part of the friction `F_v`, N.m.s/rad.
    pub viscous_friction: f64,
    /// Coulomb part of the friction `F_c`, N.m.
    pub coulomb_friction: f64,
}

/// A mode of eq. (1): its link, gravity and the friction's smoothing velocity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhysicalMode {
    pub link: Link,
    /// Gravitational acceleration `g`, m/s^2.
    pub gravity: f64,
    /// The velocity `v_s` over which Coulomb friction changes sign, rad/s.
    pub stiction_velocity: f64,
}

/// The integrator's error control: a step is kept when its local error estimate, scaled per
/// component by `absolute + relative max(|y|, |y_next|)`, has an rms norm of at most 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    pub relative: f64,
    pub absolute: f64,
}

impl PhysicalMode {
    /// `f_c(theta')`, the friction torque.
    pub fn friction(&self, omega: f64) -> f64 {
        let link = &self.link;
        link.viscous_friction * omega
            + link.coulomb_friction * libm::tanh(omega / self.stiction_velocity)
    }

    /// The torques other than `u` and inertia's: eq. (1)'s left side without the inertia
    /// term, plus the friction.
    fn load(&self, theta: f64, omega: f64) -> f64 {
        let link = &self.link;
        (link.damping + link.damping_error) * omega
            + link.stiffness * theta
            + link.mass * link.length * self.gravity * libm::cos(theta)
            + self.friction(omega)
    }

    /// `theta''` of eq. (1) under the torque `u`.
    pub fn acceleration(&self, theta: f64, omega: f64, u: f64) -> f64 {
        (u - self.load(theta, omega)) / (self.link.inertia + self.link.inertia_error)
    }

    /// The lumped `f` of eq. (4), so that eq. (3) with the nominal `a = 1/I`, `b = d/I`
    /// holds exactly: `(dI theta'' + dd theta' + delta0 theta + m l g cos(theta) + f_c) / I`
    /// with the true `theta''`. It depends on `u` through `theta''` unless `dI = 0`.
    pub fn lumped_disturbance(&self, theta: f64, omega: f64, u: f64) -> f64 {
        let link = &self.link;
        let acceleration = self.acceleration(theta, omega, u);
        (link.inertia_error * acceleration + self.load(theta, omega) - link.damping * omega)
            / link.inertia
    }

    /// The state at the end of `duration` from `state` with the torque `u` held; an empty
    /// segment (two switches within rounding of each other) leaves the state as it is. On
    /// failure, the solver's message, whose `x` counts from the segment's start.
    pub fn advance(
        &self,
        state: JointState,
        u: f64,
        duration: f64,
        tolerances: Tolerances,
    ) -> Result<JointState, String> {
        if duration <= 0.0 {
            return Ok(state);
        }
        let held = HeldTorque { mode: self, u };
        let steps = integrate(&held, state, duration, tolerances, 0.0)?;
        Ok(steps.last().map_or(state, |&(_, joint)| joint))
    }
}

/// Dormand-Prince 5(4) over `[0, duration]` from `start`: every accepted step's end time
/// and state, the last at `duration` exactly (or where the system stops). There is no
/// stiffness test: near rest the tanh friction makes eq. (1) stiff for a while, which an
/// explicit method crosses with small stable steps rather than a failure (a segment that
/// needs too many still fails). `first` is the first step to try (0: the method's guess).
pub(crate) fn integrate(
    system: &impl Autonomous,
    start: JointState,
    duration: f64,
    tolerances: Tolerances,
    first: f64,
) -> Result<Vec<(f64, JointState)>, String> {
    let settings = dormand_prince::Settings {
        relative: tolerances.relative,
        absolute: tolerances.absolute,
        first_step: first,
        max_steps: MAX_SOLVER_STEPS,
    };
    let steps = dormand_prince::integrate(system, [start.theta, start.omega], duration, &settings)?;
    Ok(steps
        .into_iter()
        .map(|(x, [theta, omega])| (x, JointState { theta, omega }))
        .collect())
}

/// Eq. (1) as a first-order system in `(theta, theta')` with the torque held.
struct HeldTorque<'a> {
    mode: &'a PhysicalMode,
    u: f64,
}

impl Autonomous for HeldTorque<'_> {
    fn derivative(&self, y: [f64; 2]) -> [f64; 2] {
        [y[1], self.mode.acceleration(y[0], y[1], self.u)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::plant::{Disturbance, ModeDynamics};

    const TIGHT: Tolerances = Tolerances {
        relative: 1e-12,
        absolute: 1e-14,
    };

    const DEFAULTS: Tolerances = Tolerances {
        relative: 1e-10,
        absolute: 1e-12,
    };

    /// The defaults of mode 1: a = 6, b = 12 nominally, l = 0.5 m.
    fn mode_one() -> PhysicalMode {
        PhysicalMode {
            link: Link {
                inertia: 1.0 / 6.0,
                inertia_error: 1.0 / 60.0,
                damping: 2.0,
                damping_error: 0.2,
                stiffness: 0.2,
                mass: 0.5,
                length: 0.5,
                viscous_friction: 0.05,
                coulomb_friction: 0.1,
            },
            gravity: 9.81,
            stiction_velocity: 0.01,
        }
    }

    /// Without gravity, friction, stiffness and errors, eq. (1) is eq. (3) with f = 0.
    #[test]
    fn the_bare_link_is_the_lumped_model_without_disturbance() {
        let bare = PhysicalMode {
            link: Link {
                inertia_error: 0.0,
                damping_error: 0.0,
                stiffness: 0.0,
                viscous_friction: 0.0,
                coulomb_friction: 0.0,
                ..mode_one().link
            },
            gravity: 0.0,
            ..mode_one()
        };
        let lumped = ModeDynamics {
            a: 6.0,
            b: 12.0,
            disturbance: Disturbance {
                offset: 0.0,
                amplitude: 0.0,
                frequency: 1.0,
            },
        };
        let mut physical = JointState {
            theta: 0.3,
            omega: -0.5,
        };
        let mut exact = physical;
        for k in 0..2_000 {
            let u = (0.01 * f64::from(k)).sin();
            physical = bare.advance(physical, u, 1e-3, TIGHT).unwrap();
            exact = lumped.advance(exact, u, 1e-3 * f64::from(k), 1e-3);
            assert!(
                bare.lumped_disturbance(physical.theta, physical.omega, u)
                    .abs()
                    < 1e-13
            );
        }
        assert!(
            (physical.theta - exact.theta).abs() < 1e-11,
            "{physical:?} {exact:?}"
        );
        assert!(
            (physical.omega - exact.omega).abs() < 1e-11,
            "{physical:?} {exact:?}"
        );
    }

    /// Eq. (4) is what makes eq. (3) hold: theta'' = -b theta' + a u - f.
    #[test]
    fn the_lumped_disturbance_closes_the_nominal_model() {
        let mode = mode_one();
        for (theta, omega, u) in [(0.0, 0.0, 0.0), (1.2, -3.0, 2.5), (-0.4, 0.004, -1.0)] {
            let f = mode.lumped_disturbance(theta, omega, u);
            let nominal = -12.0 * omega + 6.0 * u - f;
            let true_acceleration = mode.acceleration(theta, omega, u);
            assert!(
                (nominal - true_acceleration).abs() < 1e-12,
                "{nominal} {true_acceleration}"
            );
        }
    }

    #[test]
    fn the_link_without_spring_or_coulomb_friction_comes_to_hang_straight_down() {
        let mode = PhysicalMode {
            link: Link {
                stiffness: 0.0,
                coulomb_friction: 0.0,
                ..mode_one().link
            },
            ..mode_one()
        };
        // from horizontal with no torque the link falls to theta = -pi/2, where cos = 0
        let mut state = JointState {
            theta: 0.0,
            omega: 0.0,
        };
        for _ in 0..200 {
            state = mode.advance(state, 0.0, 0.1, TIGHT).unwrap();
        }
        assert!(
            (state.theta + std::f64::consts::FRAC_PI_2).abs() < 1e-6,
            "{state:?}"
        );
    }

    #[test]
    fn an_empty_segment_leaves_the_state_as_it_is() {
        let start = JointState {
            theta: 0.1,
            omega: 1.0,
        };
        assert_eq!(mode_one().advance(start, 1.0, 0.0, TIGHT), Ok(start));
    }

    /// With a tiny smoothing velocity the friction is stiff near rest; the explicit method
    /// crosses that with small steps instead of stopping at its stiffness test.
    #[test]
    fn a_stiff_friction_near_rest_is_integrated_through() {
        let stiff = PhysicalMode {
            stiction_velocity: 1e-4,
            ..mode_one()
        };
        let mut state = JointState {
            theta: -1.0,
            omega: 0.0,
        };
        for _ in 0..20 {
            state = stiff.advance(state, 2.0, 10.0, DEFAULTS).unwrap();
        }
        assert!(state.is_finite());
    }

    #[test]
    fn a_tolerance_the_integrator_cannot_meet_is_an_error() {
        let impossible = Tolerances {
            relative: 0.0,
            absolute: 0.0,
        };
        let start = JointState {
            theta: 0.1,
            omega: 1.0,
        };
        assert!(mode_one().advance(start, 1.0, 1.0, impossible).is_err());
    }
}
