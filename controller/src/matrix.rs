//! The 2 x 2 arithmetic of the observer's discretization, and the exponential it needs.
//! nalgebra's matrix exponential needs the standard library, and a fixed 2 x 2 block is all
//! the observer uses.

use core::ops::{Add, Mul};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Matrix2(pub [[f64; 2]; 2]);

impl Matrix2 {
    pub const IDENTITY: Matrix2 = Matrix2([[1.0, 0.0], [0.0, 1.0]]);

    pub fn scaled(self, factor: f64) -> Matrix2 {
        Matrix2(self.0.map(|row| row.map(|x| x * factor)))
    }

    pub fn apply(self, v: [f64; 2]) -> [f64; 2] {
        let m = self.0;
        [
            m[0][0] * v[0] + m[0][1] * v[1],
            m[1][0] * v[0] + m[1][1] * v[1],
        ]
    }

    /// The largest row sum of absolute values.
    fn norm(self) -> f64 {
        let m = self.0;
        (m[0][0].abs() + m[0][1].abs()).max(m[1][0].abs() + m[1][1].abs())
    }

    pub fn entries(self) -> impl Iterator<Item = f64> {
        self.0.into_iter().flatten()
    }
}

impl Add for Matrix2 {
    type Output = Matrix2;
    fn add(self, other: Matrix2) -> Matrix2 {
        let (a, b) = (self.0, other.0);
        Matrix2([
            [a[0][0] + b[0][0], a[0][1] + b[0][1]],
            [a[1][0] + b[1][0], a[1][1] + b[1][1]],
        ])
    }
}

impl Mul for Matrix2 {
    type Output = Matrix2;
    fn mul(self, other: Matrix2) -> Matrix2 {
        let (a, b) = (self.0, other.0);
        Matrix2([
            [
                a[0][0] * b[0][0] + a[0][1] * b[1][0],
                a[0][0] * b[0][1] + a[0][1] * b[1][1],
            ],
            [
                a[1][0] * b[0][0] + a[1][1] * b[1][0],
                a[1][0] * b[0][1] + a[1][1] * b[1][1],
            ],
        ])
    }
}

/// The Taylor degree at a scaled norm of at most 1/2: the first term left out is below
/// 0.5^17 / 17! = 2e-20, far under a double's resolution.
const TAYLOR_DEGREE: u32 = 16;

/// `(e^{A h}, integral of e^{A s} over [0, h])`, the two blocks of the exponential of the
/// augmented matrix `[[A h, I h], [0, 0]]`, by scaling and squaring: the augmented matrix is
/// halved (exactly) until its norm is at most 1/2, its blocks' Taylor series are summed, and
/// the result is squared back, `[[P, G], [0, I]]^2 = [[P P, P G + G], [0, I]]`. The caller
/// keeps `A h` and `h` finite and far from overflow.
pub fn exponential_and_integral(a: Matrix2, h: f64) -> (Matrix2, Matrix2) {
    let mut scaled = a.scaled(h);
    let mut step = h;
    let mut squarings = 0;
    while scaled.norm() + step.abs() > 0.5 {
        scaled = scaled.scaled(0.5);
        step *= 0.5;
        squarings += 1;
    }
    // P = sum M^k / k!, G = (sum M^k / (k + 1)!) h
    let mut term = Matrix2::IDENTITY;
    let mut transition = Matrix2::IDENTITY;
    let mut integral = Matrix2::IDENTITY;
    for k in 1..=TAYLOR_DEGREE {
        term = (term * scaled).scaled(1.0 / f64::from(k));
        transition = transition + term;
        integral = integral + term.scaled(1.0 / f64::from(k + 1));
    }
    let mut integral = integral.scaled(step);
    for _ in 0..squarings {
        integral = transition * integral + integral;
        transition = transition * transition;
    }
    (transition, integral)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_diagonal_matrix_gives_the_scalar_exponentials_and_integrals() {
        let (lambda, mu, h) = (-3.0, 0.5, 0.7);
        let (transition, integral) =
            exponential_and_integral(Matrix2([[lambda, 0.0], [0.0, mu]]), h);
        let exact = |l: f64| libm::exp(l * h);
        let exact_integral = |l: f64| libm::expm1(l * h) / l;
        assert!((transition.0[0][0] - exact(lambda)).abs() < 1e-15);
        assert!((transition.0[1][1] - exact(mu)).abs() < 4e-16 * exact(mu));
        assert!((integral.0[0][0] - exact_integral(lambda)).abs() < 1e-15);
        assert!((integral.0[1][1] - exact_integral(mu)).abs() < 1e-15);
        assert_eq!([transition.0[0][1], transition.0[1][0]], [0.0, 0.0]);
    }

    #[test]
    fn a_nilpotent_matrix_gives_its_finite_series() {
        // N^2 = 0: e^{N h} = I + N h, integral = I h + N h^2 / 2
        let n = Matrix2([[0.0, 2.0], [0.0, 0.0]]);
        let (transition, integral) = exponential_and_integral(n, 3.0);
        assert_eq!(transition, Matrix2([[1.0, 6.0], [0.0, 1.0]]));
        assert_eq!(integral, Matrix2([[3.0, 9.0], [0.0, 3.0]]));
    }
}
