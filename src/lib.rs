//! flowsim couples Eclipse SUMO (background traffic, in-process through libsumo) with a learned
//! ego planner: a conditional flow-matching model that reads a bird's-eye-view raster and
//! outputs 64 future controls (acceleration, curvature) at 20 Hz.
//!
//! # Pipeline
//! `osm/parma.osm` -> per-scenario crop -> netconvert -> `sumo_nets/NAME.net.xml` -> map;
//! each 50 ms step: traffic (libsumo) -> observation -> BEV raster -> planner -> vehicle
//! dynamics -> ego pose back into SUMO -> observers (metrics, recorder, rerun).
//!
//! # Conventions
//! - Units and frames are in names: `speed_mps`, `dt_secs`, `heading_rad`, `world_from_ego`.
//! - SUMO's network frame (x east, y north, metres, UTM-projected by netconvert) is the world
//!   frame. Headings are mathematical: radians, counter-clockwise from +x (east). SUMO's
//!   navigational angles (degrees clockwise from north) are converted at the traffic boundary.
//! - Anything whose order could vary is sorted (agent ids, lanes), so that runs are
//!   reproducible bit for bit.
//!
//! See ARCHITECTURE.md for the modules and what each may depend on.
/// An enum's names from one list: `ALL` (every variant, in order), `as_str` (its name in files,
/// tables and on the command line: its serde name, which `cli/choices.rs`'s test holds it to),
/// `Display` and `FromStr`. The command line's values (`cli/choices.rs`) read the same list.
macro_rules! names {
    ($t:ident { $($v:ident => $name:literal),+ $(,)? }) => {
        impl $t {
            /// Every variant, in declaration order.
            pub const ALL: [$t; [$($name),+].len()] = [$($t::$v),+];

            /// Its name (its serde name).
            pub const fn as_str(self) -> &'static str {
                match self {
                    $($t::$v => $name),+
                }
            }
        }

        impl std::fmt::Display for $t {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.as_str())
            }
        }

        impl std::str::FromStr for $t {
            type Err = String;
            fn from_str(name: &str) -> Result<Self, String> {
                Self::ALL.into_iter().find(|v| v.as_str() == name).ok_or_else(|| {
                    format!("{name:?}: not one of {}", [$($name),+].join(", "))
                })
            }
        }
    };
}

pub mod bench;
pub mod bev;
pub mod cli;
pub mod dataset;
pub mod doctor;
pub mod eval;
pub mod explain;
pub mod fsutil;
pub mod geom;
pub mod map;
pub mod metrics;
pub mod model;
pub mod osm;
pub mod planner;
pub mod plot;
pub mod pool;
pub mod protocol;
pub mod report;
pub mod rng;
pub mod runtime;
pub mod scenario;
pub mod sim;
pub mod traffic;
pub mod training;
pub mod vehicle;
pub mod viz;
