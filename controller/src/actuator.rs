//! What the actuator can do: a range for `u` and a rate at which it may change.

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActuatorLimits {
    pub u_min: f64,
    pub u_max: f64,
    /// The largest `|du/dt|`, per second.
    pub du_max: f64,
}

impl ActuatorLimits {
    /// The torque applied for `demand` at `time`, given the torque applied at the previous
    /// sample (time, value), if there was one: first the rate, then the range.
    pub fn applied(&self, demand: f64, time: f64, previous: Option<(f64, f64)>) -> f64 {
        // min and max would turn a NaN into a bound: a failed law must show as one
        if demand.is_nan() {
            return demand;
        }
        let rated = match previous {
            Some((then, u)) => {
                let reach = self.du_max * (time - then);
                demand.max(u - reach).min(u + reach)
            }
            None => demand,
        };
        rated.max(self.u_min).min(self.u_max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_range_and_the_rate_bind_and_wide_limits_change_no_bit() {
        let limits = ActuatorLimits {
            u_min: -2.0,
            u_max: 2.0,
            du_max: 100.0,
        };
        assert_eq!(limits.applied(5.0, 0.0, None), 2.0);
        assert_eq!(limits.applied(-5.0, 0.0, None), -2.0);
        // 1 ms at 100 per second: at most 0.1 from the previous torque
        assert_eq!(limits.applied(1.5, 1e-3, Some((0.0, 1.0))), 1.1);
        assert_eq!(limits.applied(0.95, 1e-3, Some((0.0, 1.0))), 0.95);
        assert!(limits.applied(f64::NAN, 1e-3, Some((0.0, 1.0))).is_nan());
        let none = ActuatorLimits {
            u_min: f64::MIN,
            u_max: f64::MAX,
            du_max: f64::MAX,
        };
        for demand in [0.3, -1e300, 1e-300, 7.0] {
            for h in [1e-3, 1.0, 10.0] {
                let applied = none.applied(demand, h, Some((0.0, -0.4)));
                assert_eq!(applied.to_bits(), demand.to_bits());
            }
        }
    }
}
