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
