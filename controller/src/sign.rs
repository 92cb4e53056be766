//! The sign function of the sliding-mode law and its reaching laws.

/// `sgn` with `sgn(0) = 0`, as in the paper's Lyapunov argument (`s sgn(s) = |s|`).
pub fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::sgn;

    #[test]
    fn zero_has_no_sign() {
        assert_eq!(sgn(0.0), 0.0);
        assert_eq!(sgn(-0.0), 0.0);
        assert_eq!(sgn(1e-300), 1.0);
        assert_eq!(sgn(-2.0), -1.0);
    }
}
