//! rerun visual debugging: an [`Observer`] that logs an episode. The simulation never imports
//! this module; the CLI attaches the logger.
//!
//! Entities: `world/map/*` (static: lanes, drivable area, stop lines, crossings), `world/route`,
//! `world/ego`, `world/agents` (oriented boxes coloured by class, labelled with ids),
//! `world/lights`, `world/plan` (kinematic rollout of the 64 planned controls), `world/path`
//! (executed), `bev/*` (the 4 channels and a composite, every `bev_every` steps),
//! `scalars/*` (speed, a, kappa, jerk, route progress) and `events` (text log). Timelines:
//! `step` and `sim_time`.
pub mod capture;
pub mod episode;

use std::path::PathBuf;

use rerun::RecordingStream;

use crate::bev::{Bev, FrameInput, StaticLayers, render};
use crate::geom::{Pose2, Vec2, left_vec};
use crate::map::{EdgeFunction, LineKind, Map};
use crate::protocol::DT_SECS;
use crate::runtime::Runtime;
use crate::sim::{EgoRoute, EpisodeSummary, Observer, StepRecord};
use crate::traffic::{AgentClass, SignalState};
use crate::vehicle::{VehicleParams, rollout};

/// Where the recording goes.
#[derive(Debug, Clone)]
pub enum Sink {
    Save(PathBuf),
    Spawn,
    Connect(String),
}

#[derive(Debug, thiserror::Error)]
#[error("rerun: {0}")]
pub struct VizError(String);

fn err(e: impl std::fmt::Display) -> VizError {
    VizError(e.to_string())
}

/// A layout that opens on the world view, the raster and the scalars.
fn blueprint() -> rerun::blueprint::Blueprint {
    use rerun::blueprint::{
        Blueprint, Horizontal, Spatial2DView, TextLogView, TimeSeriesView, Vertical,
    };
    Blueprint::new(Horizontal::new([
        Spatial2DView::new("world").with_origin("world").into(),
        Vertical::new([
            Spatial2DView::new("BEV")
                .with_origin("bev/composite")
                .into(),
            TimeSeriesView::new("scalars").with_origin("scalars").into(),
            TextLogView::new("events").with_origin("events").into(),
        ])
        .into(),
    ]))
}

fn xy(p: Vec2) -> [f32; 2] {
    // rerun's 2D views put +y down; flip so north is up.
    [p.x as f32, -p.y as f32]
}

fn class_color(c: AgentClass) -> rerun::Color {
    let [r, g, b] = match c {
        AgentClass::Car => [255, 140, 0],
        AgentClass::Truck => [200, 60, 200],
        AgentClass::Bus => [220, 40, 40],
        AgentClass::Motorcycle => [250, 220, 0],
        AgentClass::Bicycle => [60, 200, 255],
        AgentClass::Pedestrian => [120, 255, 120],
        AgentClass::Static => [150, 150, 150],
    };
    rerun::Color::from_rgb(r, g, b)
}

pub struct RerunLogger {
    rec: RecordingStream,
    layers: StaticLayers,
    /// Centre, tlLogic and link index of each signal stop line, from the layers.
    light_points: Vec<(Vec2, String, usize)>,
    bev: Bev,
    bev_every: u64,
    params: VehicleParams,
    path: Vec<[f32; 2]>,
    prev_accel: Option<f64>,
    /// The first step an ego corner was outside the drivable area.
    left_drivable_at: Option<u64>,
    pub steps_logged: u64,
    first_error: Option<String>,
}

impl std::fmt::Debug for RerunLogger {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "RerunLogger({} steps)", self.steps_logged)
    }
}

impl RerunLogger {
    /// Opens the sink and logs the static map and the route.
    pub fn new(
        rt: &Runtime,
        sink: &Sink,
        map: &Map,
        route: &EgoRoute,
        layers: StaticLayers,
        bev_every: u64,
        params: VehicleParams,
    ) -> Result<Self, VizError> {
        let builder =
            rerun::RecordingStreamBuilder::new("flowsim").with_default_blueprint(blueprint());
        let rec = match sink {
            Sink::Save(path) => {
                if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
                    std::fs::create_dir_all(dir).map_err(err)?;
                }
                builder.save(path).map_err(err)?
            }
            Sink::Spawn => {
                let opts = rerun::SpawnOptions {
                    executable_path: Some(rt.venv_bin("rerun").display().to_string()),
                    ..Default::default()
                };
                builder.spawn_opts(&opts).map_err(err)?
            }
            Sink::Connect(addr) => builder.connect_grpc_opts(addr.clone()).map_err(err)?,
        };
        let bev = Bev::new(layers.spec());
        let light_points = layers.light_points();
        let logger = Self {
            rec,
            layers,
            light_points,
            bev,
            bev_every: bev_every.max(1),
            params,
            path: Vec::new(),
            prev_accel: None,
            left_drivable_at: None,
            steps_logged: 0,
            first_error: None,
        };
        logger.log_map(map, route)?;
        Ok(logger)
    }

    fn log_map(&self, map: &Map, route: &EgoRoute) -> Result<(), VizError> {
        let rec = &self.rec;
        let strips = |it: &mut dyn Iterator<Item = &crate::geom::Polyline>| -> Vec<Vec<[f32; 2]>> {
            it.map(|l| l.points.iter().map(|p| xy(*p)).collect())
                .collect()
        };
        let lanes = strips(
            &mut map
                .lanes
                .iter()
                .filter(|l| l.for_vehicles && map.edge(l.edge).function == EdgeFunction::Normal)
                .map(|l| &l.shape),
        );
        rec.log_static(
            "world/map/lanes",
            &rerun::LineStrips2D::new(lanes)
                .with_colors([rerun::Color::from_rgb(110, 110, 110)])
                .with_radii([0.15]),
        )
        .map_err(err)?;
        let drivable: Vec<Vec<[f32; 2]>> = map
            .drivable_polygons()
            .iter()
            .chain(map.walking_areas().iter())
            .map(|p| {
                let mut v: Vec<[f32; 2]> = p.points.iter().map(|q| xy(*q)).collect();
                v.extend(v.first().copied());
                v
            })
            .collect();
        rec.log_static(
            "world/map/drivable",
            &rerun::LineStrips2D::new(drivable)
                .with_colors([rerun::Color::from_rgb(60, 60, 60)])
                .with_radii([0.05]),
        )
        .map_err(err)?;
        let lines = map.stop_lines();
        let (mut strips_l, mut colors) = (Vec::new(), Vec::new());
        for l in &lines {
            let n = left_vec(l.heading_rad) * (l.width_m / 2.0);
            strips_l.push(vec![xy(l.center + n), xy(l.center - n)]);
            colors.push(match l.kind {
                LineKind::Yield => rerun::Color::from_rgb(255, 255, 255),
                LineKind::Stop | LineKind::AllWayStop => rerun::Color::from_rgb(255, 60, 60),
                LineKind::TrafficLight => rerun::Color::from_rgb(255, 200, 0),
            });
        }
        rec.log_static(
            "world/map/stop_lines",
            &rerun::LineStrips2D::new(strips_l)
                .with_colors(colors)
                .with_radii([0.3]),
        )
        .map_err(err)?;
        let crossings = strips(
            &mut map
                .lanes
                .iter()
                .filter(|l| map.edge(l.edge).function == EdgeFunction::Crossing)
                .map(|l| &l.shape),
        );
        rec.log_static(
            "world/map/crossings",
            &rerun::LineStrips2D::new(crossings)
                .with_colors([rerun::Color::from_rgb(230, 230, 230)])
                .with_radii([1.0]),
        )
        .map_err(err)?;
        rec.log_static(
            "world/route",
            &rerun::LineStrips2D::new([route
                .centerline
                .points
                .iter()
                .map(|p| xy(*p))
                .collect::<Vec<_>>()])
            .with_colors([rerun::Color::from_rgb(40, 90, 255)])
            .with_radii([0.6]),
        )
        .map_err(err)?;
        Ok(())
    }

    fn log_step(&mut self, r: &StepRecord<'_>) -> Result<(), VizError> {
        let rec = &self.rec;
        rec.set_time_sequence("step", r.step as i64);
        rec.set_duration_secs("sim_time", r.time_secs);
        let ego_box = crate::geom::OrientedBox {
            center: r.ego.position(),
            heading_rad: r.ego.heading_rad,
            length_m: self.params.length_m,
            width_m: self.params.width_m,
        };
        let closed = |b: &crate::geom::OrientedBox| -> Vec<[f32; 2]> {
            let c = b.corners();
            vec![xy(c[0]), xy(c[1]), xy(c[2]), xy(c[3]), xy(c[0])]
        };
        rec.log(
            "world/ego",
            &rerun::LineStrips2D::new([closed(&ego_box)])
                .with_colors([rerun::Color::from_rgb(255, 255, 255)])
                .with_radii([0.2])
                .with_labels(["ego"]),
        )
        .map_err(err)?;
        let agents = &r.traffic.agents;
        rec.log(
            "world/agents",
            &rerun::LineStrips2D::new(agents.iter().map(|a| closed(&a.footprint())))
                .with_colors(agents.iter().map(|a| class_color(a.class)))
                .with_radii([0.12])
                .with_labels(agents.iter().map(|a| a.id.clone())),
        )
        .map_err(err)?;
        let (mut pts, mut cols, mut labels) = (Vec::new(), Vec::new(), Vec::new());
        for l in &self.light_points {
            let letter = r
                .traffic
                .lights
                .iter()
                .find(|s| s.tl_id == l.1)
                .and_then(|s| s.state.chars().nth(l.2))
                .unwrap_or('O');
            pts.push(xy(l.0));
            cols.push(match SignalState::from_letter(letter) {
                SignalState::Green | SignalState::PermissiveGreen => {
                    rerun::Color::from_rgb(40, 230, 60)
                }
                SignalState::Yellow => rerun::Color::from_rgb(255, 210, 0),
                SignalState::Stop => rerun::Color::from_rgb(255, 40, 40),
                SignalState::Dark => rerun::Color::from_rgb(128, 128, 128),
            });
            labels.push(letter.to_string());
        }
        if !pts.is_empty() {
            rec.log(
                "world/lights",
                &rerun::Points2D::new(pts)
                    .with_colors(cols)
                    .with_radii([0.8])
                    .with_labels(labels),
            )
            .map_err(err)?;
        }
        let plan = rollout(r.ego, &r.plan.controls, DT_SECS, self.params.max_speed_mps);
        let mut strip = vec![xy(r.ego.position())];
        strip.extend(plan.iter().map(|s| xy(s.position())));
        rec.log(
            "world/plan",
            &rerun::LineStrips2D::new([strip])
                .with_colors([rerun::Color::from_rgb(0, 255, 200)])
                .with_radii([0.25]),
        )
        .map_err(err)?;
        self.path.push(xy(r.ego.position()));
        if r.step % 10 == 1 {
            rec.log(
                "world/path",
                &rerun::LineStrips2D::new([self.path.clone()])
                    .with_colors([rerun::Color::from_rgb(255, 255, 255)])
                    .with_radii([0.1]),
            )
            .map_err(err)?;
        }
        let a = r.control.accel_mps2;
        let jerk = self.prev_accel.map_or(0.0, |p| (a - p) / DT_SECS);
        self.prev_accel = Some(a);
        for (name, v) in [
            ("speed_mps", r.ego.speed_mps),
            ("accel_mps2", a),
            ("kappa_per_m", r.control.kappa_per_m),
            ("jerk_mps3", jerk),
            ("route_progress_m", r.progress_m),
        ] {
            rec.log(format!("scalars/{name}"), &rerun::Scalars::new([v]))
                .map_err(err)?;
        }
        if r.off_drivable.is_some() {
            self.left_drivable_at.get_or_insert(r.step);
            rec.log(
                "events",
                &rerun::TextLog::new(format!(
                    "step {}: ego corner outside the drivable area",
                    r.step
                ))
                .with_level(rerun::TextLogLevel::WARN),
            )
            .map_err(err)?;
        }
        // A learned planner's own raster, every step: what it saw. Otherwise a render at the
        // logger's preset every `bev_every` steps.
        if let Some(seen) = &r.plan.raster {
            log_bev(rec, seen).map_err(err)?;
        } else if (r.step - 1).is_multiple_of(self.bev_every) {
            let frame = FrameInput {
                ego: Pose2 {
                    x_m: r.ego.x_m,
                    y_m: r.ego.y_m,
                    heading_rad: r.ego.heading_rad,
                },
                ego_speed_mps: r.ego.speed_mps,
                ego_length_m: self.params.length_m,
                ego_width_m: self.params.width_m,
                agents,
                lights: &r.traffic.lights,
            };
            render(&self.layers, &frame, &mut self.bev);
            log_bev(rec, &self.bev).map_err(err)?;
        }
        self.steps_logged += 1;
        Ok(())
    }

    pub fn flush(&self) -> Result<(), VizError> {
        self.rec.flush_blocking().map_err(err)
    }

    /// The first logging error, if any (logging never stops the episode).
    pub fn error(&self) -> Option<&str> {
        self.first_error.as_deref()
    }
}

impl Observer for RerunLogger {
    fn on_step(&mut self, rec: &StepRecord<'_>) {
        if let Err(e) = self.log_step(rec)
            && self.first_error.is_none()
        {
            self.first_error = Some(e.to_string());
        }
    }

    fn on_end(&mut self, s: &EpisodeSummary) {
        let rec = &self.rec;
        let _ = rec.log(
            "world/path",
            &rerun::LineStrips2D::new([self.path.clone()])
                .with_colors([rerun::Color::from_rgb(255, 255, 255)])
                .with_radii([0.1]),
        );
        let text = format!(
            "{} init {}: {} after {:.1} s, {:.0} of {:.0} m along the route, {}",
            s.scenario,
            s.init,
            match &s.outcome {
                crate::sim::Outcome::Collision { with } => format!("collision with {with}"),
                crate::sim::Outcome::Error { cause } => format!("error: {cause}"),
                o => o.label().to_owned(),
            },
            s.duration_secs,
            s.progress_m,
            s.route_length_m,
            self.left_drivable_at
                .map_or("always inside the drivable area".to_owned(), |k| format!(
                    "outside the drivable area from step {k}"
                ))
        );
        let level = if matches!(s.outcome, crate::sim::Outcome::Success) {
            rerun::TextLogLevel::INFO
        } else {
            rerun::TextLogLevel::WARN
        };
        let _ = rec.log("events", &rerun::TextLog::new(text).with_level(level));
    }
}

/// Logs a raster's composite and channels, PNG-encoded (a raster of mostly flat regions
/// compresses ~50x).
fn log_bev(rec: &rerun::RecordingStream, bev: &Bev) -> Result<(), Box<dyn std::error::Error>> {
    let size = bev.spec.size_px;
    let composite = crate::fsutil::encode_png(
        size,
        size,
        png::ColorType::Rgb,
        &crate::bev::png::composite(bev),
    )?;
    rec.log(
        "bev/composite",
        &rerun::EncodedImage::from_file_contents(composite),
    )?;
    for (c, name) in crate::bev::png::CHANNEL_NAMES.iter().enumerate() {
        let bytes =
            crate::fsutil::encode_png(size, size, png::ColorType::Grayscale, bev.channel(c))?;
        rec.log(
            format!("bev/{name}"),
            &rerun::EncodedImage::from_file_contents(bytes),
        )?;
    }
    Ok(())
}
