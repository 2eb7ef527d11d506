//! flowsim's integration tests, in one test binary: one link instead of one per file, and one
//! listing for nextest (which still runs each test in its own process, as libsumo needs).
mod common;

mod architecture;
mod bad_input;
mod bev;
mod collect;
mod cosim;
mod crash;
mod dynamics;
mod eval;
mod expert;
mod explain;
mod levels;
mod map_pipeline;
mod native_rerun;
mod native_sumo;
mod native_torch;
mod osm_import;
mod planner;
mod real_cities;
mod real_osm;
mod slurm;
mod sumo_nets;
mod traffic;
mod viz;
