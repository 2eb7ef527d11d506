//! Background traffic. `sumo` wraps libsumo; it is the only place that touches pyo3.
pub mod sumo;

pub use sumo::{Sumo, SumoConfig, SumoError, libsumo_version};
