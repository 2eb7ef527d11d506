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
/// How the raster's static layers (drivable area, route) draw the map's edges. A model is
/// served the convention it was trained on, so it is part of the model's config.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RasterEdges {
    /// A cell is in a shape when its centre is, and a frame takes the nearest cell: an edge
    /// moves by up to a pixel with the ego's pose (the models of sessions 1 to 11).
    Snapped,
    /// A cell holds the share of it that the shapes cover (8 x 8 samples), and a frame
    /// interpolates the cells bilinearly: an edge sits where it is, to about an eighth of a pixel.
    Coverage,
}

impl RasterEdges {
    /// What a config written before the field existed was trained on.
    pub fn legacy() -> Self {
        RasterEdges::Snapped
    }
}

/// The presets by name, one table for a raster and the model that reads it: `paper` (768 px at
/// 0.25 m/px, about 15M parameters, 85% of them in the CNN, meant for a GPU), `small` (192 px at
/// 1 m/px, the CPU model's) and `tiny` (64 px at 2 m/px, for tests). The raster's size lives
/// here; the model's layers live in `model::ModelConfig::preset`.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum Preset {
    Paper,
    Small,
    Tiny,
}

names!(Preset { Paper => "paper", Small => "small", Tiny => "tiny" });

impl Preset {
    /// The raster's side in pixels.
    pub const fn raster_px(self) -> usize {
        match self {
            Preset::Paper => 768,
            Preset::Small => 192,
            Preset::Tiny => 64,
        }
    }

    pub const fn m_per_px(self) -> f64 {
        match self {
            Preset::Paper => 0.25,
            Preset::Small => 1.0,
            Preset::Tiny => 2.0,
        }
    }
}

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
