//! ODE solvers for dx/dt = u(x, t) from t = 0 to 1. `nfe` counts network evaluations: Euler
//! uses 1 per step, Heun 2 and RK4 4, so an NFE the solver cannot divide into whole steps is an
//! error.
use serde::{Deserialize, Serialize};
use tch::Tensor;

use super::ModelError;

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Solver {
    Euler,
    Heun,
    Rk4,
}

names!(Solver { Euler => "euler", Heun => "heun", Rk4 => "rk4" });

impl Solver {
    /// Network evaluations per step.
    pub fn evals_per_step(self) -> usize {
        match self {
            Solver::Euler => 1,
            Solver::Heun => 2,
            Solver::Rk4 => 4,
        }
    }

    /// The steps that `nfe` evaluations make.
    pub fn steps_for(self, nfe: usize) -> Result<usize, ModelError> {
        let k = self.evals_per_step();
        if nfe == 0 || !nfe.is_multiple_of(k) {
            return Err(ModelError::Torch(format!(
                "--nfe {nfe}: {} takes {k} network evaluation(s) per step, so NFE must be a positive multiple of {k}",
                self.as_str()
            )));
        }
        Ok(nfe / k)
    }

    /// Integrates `u` from `x0` at t = 0 to t = 1 in `steps` equal steps.
    pub fn integrate(
        self,
        x0: Tensor,
        steps: usize,
        mut u: impl FnMut(&Tensor, f64) -> Tensor,
    ) -> Tensor {
        let h = 1.0 / steps as f64;
        let mut x = x0;
        for i in 0..steps {
            let t = i as f64 * h;
            x = match self {
                Solver::Euler => {
                    let k1 = u(&x, t);
                    x + k1 * h
                }
                Solver::Heun => {
                    let k1 = u(&x, t);
                    let x_pred = &x + &k1 * h;
                    let k2 = u(&x_pred, t + h);
                    x + (k1 + k2) * (0.5 * h)
                }
                Solver::Rk4 => {
                    let k1 = u(&x, t);
                    let k2 = u(&(&x + &k1 * (0.5 * h)), t + 0.5 * h);
                    let k3 = u(&(&x + &k2 * (0.5 * h)), t + 0.5 * h);
                    let k4 = u(&(&x + &k3 * h), t + h);
                    x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0)
                }
            };
        }
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tch::{Kind, Tensor};

    /// dx/dt = x cos(t) from x0 = 1 has x(1) = exp(sin 1).
    fn error(s: Solver, nfe: usize) -> f64 {
        let steps = s.steps_for(nfe).expect("divides");
        let x0 = Tensor::ones([1], (Kind::Double, tch::Device::Cpu));
        let x1 = s.integrate(x0, steps, |x, t| x * t.cos());
        (x1.double_value(&[0]) - 1f64.sin().exp()).abs()
    }

    #[test]
    fn euler_heun_and_rk4_converge_at_their_orders() {
        for (s, order) in [
            (Solver::Euler, 1.0),
            (Solver::Heun, 2.0),
            (Solver::Rk4, 4.0),
        ] {
            let k = s.evals_per_step();
            let (e1, e2) = (error(s, 8 * k), error(s, 16 * k));
            let observed = (e1 / e2).log2();
            assert!(
                (observed - order).abs() < 0.25,
                "{s:?}: errors {e1:.3e} -> {e2:.3e}, order {observed:.2}, expected {order}"
            );
        }
    }

    #[test]
    fn an_nfe_the_solver_cannot_divide_is_refused() {
        assert!(Solver::Heun.steps_for(3).is_err());
        assert!(Solver::Rk4.steps_for(10).is_err());
        assert!(Solver::Euler.steps_for(0).is_err());
        assert_eq!(Solver::Rk4.steps_for(8).ok(), Some(2));
    }
}
