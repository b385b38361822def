//! The classic fourth-order Runge–Kutta step both models take (the integrator of the
//! paper's Table 3, at 1 ms; the model with a winch at 10 ms for the ACADO replay): k₁ = f(x),
//! k₂ = f(x + h/2 k₁), k₃ = f(x + h/2 k₂), k₄ = f(x + h k₃), x ← x + h/6 (k₁ + 2k₂ + 2k₃ + k₄).
//!
//! Each model supplies its right-hand side and its own k₁ (whose whole evaluation it keeps
//! for its outputs); a model whose inputs vary within the step (the main model's roll angle
//! and the wind) reads the stage's time from [`Stage`].

/// The time within the step at which a stage evaluates the right-hand side.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// t + h/2 (k₂ and k₃).
    Mid,
    /// t + h (k₄).
    End,
}

/// Advance `s` by one step of length `dt`, given `k1 = f(s)` and `f(stage, x)` for the
/// other three stages.
#[inline]
pub fn step<const N: usize>(
    s: &mut [f64; N],
    dt: f64,
    k1: &[f64; N],
    mut f: impl FnMut(Stage, &[f64; N]) -> [f64; N],
) {
    let k2 = f(Stage::Mid, &axpy(s, 0.5 * dt, k1));
    let k3 = f(Stage::Mid, &axpy(s, 0.5 * dt, &k2));
    let k4 = f(Stage::End, &axpy(s, dt, &k3));
    for i in 0..N {
        s[i] += dt / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    }
}

/// s + a k.
#[inline]
fn axpy<const N: usize>(s: &[f64; N], a: f64, k: &[f64; N]) -> [f64; N] {
    let mut out = *s;
    for i in 0..N {
        out[i] += a * k[i];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn one_step_of_a_linear_equation_is_its_fourth_order_taylor_polynomial() {
        // ẋ = λx: RK4 multiplies x by 1 + z + z²/2 + z³/6 + z⁴/24, z = λh.
        let (lambda, h) = (-2.0, 0.25);
        let mut s = [1.0, 3.0];
        let f = |x: &[f64; 2]| [lambda * x[0], lambda * x[1]];
        let k1 = f(&s);
        step(&mut s, h, &k1, |_, x| f(x));
        let z: f64 = lambda * h;
        let g = 1.0 + z + z * z / 2.0 + z.powi(3) / 6.0 + z.powi(4) / 24.0;
        assert!(
            (s[0] - g).abs() < 1e-15 && (s[1] - 3.0 * g).abs() < 1e-15,
            "{s:?} vs {g}"
        );
    }
}
