//! The paper's protocol, which every layer shares (the simulator, the drivers, the learned
//! models and the data): the step, the horizon and the control bounds.

/// 20 Hz simulation and re-planning.
pub const STEP_HZ: f64 = 20.0;
pub const DT_SECS: f64 = 1.0 / STEP_HZ;
/// The planner's horizon: 64 controls, 3.2 s.
pub const HORIZON: usize = 64;
/// The paper's control bounds.
pub const ACCEL_MIN_MPS2: f64 = -3.0;
pub const ACCEL_MAX_MPS2: f64 = 2.0;
pub const KAPPA_MAX_PER_M: f64 = 0.2;
/// The plan's short term, 10 controls (0.5 s): what diagnostics compare plans by.
pub const SHORT_TERM_STEPS: usize = 10;

/// The mean (acceleration, curvature) of the first [`SHORT_TERM_STEPS`] of `controls` (fewer
/// when it is shorter; zeros when it is empty).
pub fn short_term_mean(controls: impl IntoIterator<Item = (f64, f64)>) -> (f64, f64) {
    let (mut a, mut k, mut n) = (0.0, 0.0, 0usize);
    for (ai, ki) in controls.into_iter().take(SHORT_TERM_STEPS) {
        a += ai;
        k += ki;
        n += 1;
    }
    let n = n.max(1) as f64;
    (a / n, k / n)
}
