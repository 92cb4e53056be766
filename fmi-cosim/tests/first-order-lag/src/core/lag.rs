//! The first-order lag itself, plain Rust.

/// How a step advances `y`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// The exact solution with `u` held.
    Exact,
    /// One explicit Euler step.
    Euler,
}

/// `y` after `step` seconds with the input `u` held: `T y' = K u - y`.
pub fn advance(y: f64, u: f64, gain: f64, time_constant: f64, step: f64, method: Method) -> f64 {
    let target = gain * u;
    match method {
        Method::Exact => target + (y - target) * (-step / time_constant).exp(),
        Method::Euler => y + step * (target - y) / time_constant,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_exact_step_composes_and_euler_approaches_it_for_small_steps() {
        let once = advance(0.0, 1.0, 2.0, 0.5, 0.2, Method::Exact);
        let twice = advance(
            advance(0.0, 1.0, 2.0, 0.5, 0.1, Method::Exact),
            1.0,
            2.0,
            0.5,
            0.1,
            Method::Exact,
        );
        assert!((once - twice).abs() < 1e-15);
        assert!((once - 2.0 * (1.0 - (-0.4f64).exp())).abs() < 1e-15);
        let euler = advance(0.0, 1.0, 2.0, 0.5, 1e-6, Method::Euler);
        let exact = advance(0.0, 1.0, 2.0, 0.5, 1e-6, Method::Exact);
        assert!((euler - exact).abs() < 1e-11);
    }
}
