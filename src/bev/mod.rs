//! The bird's-eye-view raster the planner sees: 4 channels, ego-centred and ego-rotated.
//!
//! # Frame and pixel convention
//! The raster is `size_px` x `size_px` at `m_per_px`, centred on the ego's centre, rotated so that
//! the ego's heading points up. Row 0 is the farthest ahead, column 0 the farthest to the left.
//! Pixel (row, col) has its centre at ego-frame forward `(size/2 - row - 0.5) * m_per_px` and left
//! `(size/2 - col - 0.5) * m_per_px`. With [`RasterEdges::Coverage`] (every preset's default), a
//! pixel of the drivable area or the route holds the share of it the shapes cover, so an edge
//! half-way across a pixel reads half the value: the planner can place itself to a fraction of
//! a pixel. With [`RasterEdges::Snapped`] (the models trained before it), a pixel belongs to a
//! shape when its centre lies inside it. Regulation lines keep the centre rule in both: their
//! values name kinds, and a partial value would read as another kind. A pixel belongs to an
//! agent's box when the box touches it at all (conservative coverage), so that a pedestrian
//! (0.2 x 0.5 m) covers at least one pixel even at 2 m/px. The same conventions hold for the
//! world-frame static cache (row index grows northwards).
//!
//! # Channels (u8, channel-major `[4][size][size]`; value / 255 is the normalized value)
//! 0. Obstacles: the ego's box at 255; every other agent's box (vehicles, cyclists,
//!    pedestrians, static obstacles) at [`speed_value`]: 26 at standstill up to 230 at 45 m/s.
//! 1. Drivable area: [`limit_value`] of the speed limit, 255 at 40 m/s.
//! 2. Ego route: the union of the route's lanes (internal junction lanes included) at
//!    [`speed_value`] of the ego's speed.
//! 3. Regulations: yield lines 64, stop signs 102, all-way stops 128, traffic lights by state:
//!    off 140, green 166, yellow 204, red 255. A lane's light line shows the signal of the link
//!    the route takes from it; a lane off the route (or the route's last) shows its straight-on
//!    link's signal, or else its lowest link index's (the link a driver going ahead watches).
//!
//! Static layers (drivable area, route, non-signal lines) are drawn once per episode into a
//! world-aligned raster and sampled per frame through the ego transform (the nearest cell when
//! snapped; bilinearly between the four nearest cells with coverage, so the cache's grid does
//! not snap an edge a second time); agents and light states are drawn per frame. The output buffer is reused: rendering allocates nothing.
pub mod augment;
pub mod png;

use crate::geom::{Pose2, Vec2, heading_vec, left_vec, v2};
use crate::map::{LaneId, LineKind, Map, RoadShapes};
pub use crate::protocol::RasterEdges;
use crate::traffic::{Agent, LightState, SignalState};

pub use crate::protocol::Preset;

/// Size and resolution of a raster.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RasterSpec {
    pub size_px: usize,
    pub m_per_px: f64,
    /// How the static layers draw the map's edges (absent where written before it: snapped).
    #[serde(default = "RasterEdges::legacy")]
    pub edges: RasterEdges,
}

impl RasterSpec {
    /// The paper's raster: 768 px at 0.25 m/px, 192 m square.
    pub const PAPER: RasterSpec = RasterSpec::of(Preset::Paper);
    /// CPU preset: 192 px at 1 m/px, the same 192 m square.
    pub const SMALL: RasterSpec = RasterSpec::of(Preset::Small);
    /// Test preset: 64 px at 2 m/px, 128 m square.
    pub const TINY: RasterSpec = RasterSpec::of(Preset::Tiny);

    pub const fn of(preset: Preset) -> RasterSpec {
        RasterSpec {
            size_px: preset.raster_px(),
            m_per_px: preset.m_per_px(),
            edges: RasterEdges::Coverage,
        }
    }

    pub fn extent_m(&self) -> f64 {
        self.size_px as f64 * self.m_per_px
    }
}

pub const CHANNELS: usize = 4;

pub const CH_OBSTACLES: usize = 0;
pub const CH_DRIVABLE: usize = 1;
pub const CH_ROUTE: usize = 2;
pub const CH_REGULATIONS: usize = 3;

pub const EGO_VALUE: u8 = 255;
pub const YIELD_VALUE: u8 = 64;
pub const STOP_SIGN_VALUE: u8 = 102;
pub const ALLWAY_STOP_VALUE: u8 = 128;
pub const LIGHT_OFF_VALUE: u8 = 140;
pub const LIGHT_GREEN_VALUE: u8 = 166;
pub const LIGHT_YELLOW_VALUE: u8 = 204;
pub const LIGHT_RED_VALUE: u8 = 255;
/// Speeds at and above this saturate the obstacle and route values: above the fastest in any
/// scenario (the 130 km/h motorway's limit times the fastest driver's speed factor, 41.5 m/s).
pub const SPEED_SCALE_MPS: f64 = 45.0;
/// Speed limits at and above this give 255 in the drivable channel.
pub const LIMIT_SCALE_MPS: f64 = 40.0;

/// Obstacle and route value of a speed: 26 + 204 * min(v / 45 m/s, 1), never 0, so a standing
/// car is still visible.
pub fn speed_value(speed_mps: f64) -> u8 {
    (26.0 + 204.0 * (speed_mps.max(0.0) / SPEED_SCALE_MPS).min(1.0)).round() as u8
}

/// Drivable-area value of a speed limit: 255 * min(limit / 40 m/s, 1), at least 1.
pub fn limit_value(limit_mps: f64) -> u8 {
    (255.0 * (limit_mps / LIMIT_SCALE_MPS).min(1.0))
        .round()
        .max(1.0) as u8
}

/// Channel-4 value of a traffic light's state.
pub fn light_value(signal: SignalState) -> u8 {
    match signal {
        SignalState::Green | SignalState::PermissiveGreen => LIGHT_GREEN_VALUE,
        SignalState::Yellow => LIGHT_YELLOW_VALUE,
        SignalState::Stop => LIGHT_RED_VALUE,
        SignalState::Dark => LIGHT_OFF_VALUE,
    }
}

/// A 4-channel raster, channel-major, with the scratch space rendering reuses.
#[derive(Debug, Clone, PartialEq)]
pub struct Bev {
    pub spec: RasterSpec,
    pub data: Vec<u8>,
    scratch: Vec<f64>,
}

impl Bev {
    pub fn new(spec: RasterSpec) -> Self {
        Self {
            spec,
            data: vec![0; CHANNELS * spec.size_px * spec.size_px],
            scratch: Vec::with_capacity(64),
        }
    }
    pub fn channel(&self, c: usize) -> &[u8] {
        let n = self.spec.size_px * self.spec.size_px;
        &self.data[c * n..(c + 1) * n]
    }
    pub fn at(&self, c: usize, row: usize, col: usize) -> u8 {
        self.channel(c)[row * self.spec.size_px + col]
    }
}

/// A traffic-light stop line, drawn per frame in its light's state.
#[derive(Debug, Clone)]
struct LightLine {
    corners: [Vec2; 4],
    tl_id: String,
    link_index: usize,
}

/// Side of the square tiles the world cache is stored in. A rotated raster walks the cache
/// diagonally; tiles keep neighbouring cells in the same cache lines.
const TILE: usize = 8;

fn tiled_index(row: usize, col: usize, cols: usize) -> usize {
    ((row / TILE) * (cols / TILE) + col / TILE) * TILE * TILE + (row % TILE) * TILE + col % TILE
}

/// The static layers of one episode, in a world-aligned raster: per cell drivable value, route
/// mask (255 on the route) and static regulation value.
#[derive(Debug, Clone)]
pub struct StaticLayers {
    spec: RasterSpec,
    origin: Vec2,
    cols: usize,
    rows: usize,
    cells: Vec<[u8; 4]>,
    light_lines: Vec<LightLine>,
}

impl StaticLayers {
    /// Whether world point `p` falls in a cell of the route mask (the route channel's lanes): a
    /// cell at least half covered by them.
    pub fn on_route(&self, p: Vec2) -> bool {
        let gx = ((p.x - self.origin.x) / self.spec.m_per_px).floor();
        let gy = ((p.y - self.origin.y) / self.spec.m_per_px).floor();
        if gx < 0.0 || gy < 0.0 || gx >= self.cols as f64 || gy >= self.rows as f64 {
            return false;
        }
        self.cells[tiled_index(gy as usize, gx as usize, self.cols)][1] >= 128
    }
}

/// The lowest and highest y of `points`.
fn y_range(points: &[(f64, f64)]) -> (f64, f64) {
    points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.1), hi.max(p.1))
        })
}

/// Fills a simple polygon given in pixel coordinates (x right, y down, pixel (i, j) centred at
/// (j + 0.5, i + 0.5)) with the even-odd rule, calling `put(row, col_start, col_end)` per span.
fn fill_polygon(
    points: &[(f64, f64)],
    rows: usize,
    cols: usize,
    xs: &mut Vec<f64>,
    mut put: impl FnMut(usize, usize, usize),
) {
    if points.len() < 3 || rows == 0 || cols == 0 {
        return;
    }
    let (ymin, ymax) = y_range(points);
    let r0 = ((ymin - 0.5).ceil().max(0.0)) as usize;
    let r1 = ((ymax - 0.5).floor().min(rows as f64 - 1.0)) as i64;
    let mut r = r0 as i64;
    while r <= r1 {
        let y = r as f64 + 0.5;
        xs.clear();
        let n = points.len();
        for i in 0..n {
            let (a, b) = (points[i], points[(i + 1) % n]);
            if (a.1 <= y) != (b.1 <= y) {
                xs.push(a.0 + (y - a.1) * (b.0 - a.0) / (b.1 - a.1));
            }
        }
        xs.sort_by(f64::total_cmp);
        for pair in xs.chunks_exact(2) {
            // Columns whose centres lie in [x0, x1).
            let c0 = (pair[0] - 0.5).ceil().max(0.0);
            let c1 = (pair[1] - 0.5).ceil().min(cols as f64);
            if c1 > c0 {
                put(r as usize, c0 as usize, c1 as usize);
            }
        }
        r += 1;
    }
}

/// Fills every pixel whose inside a convex polygon in pixel coordinates overlaps (conservative
/// coverage), calling `put(row, col_start, col_end)` per row. Small shapes (a pedestrian at
/// 2 m/px) never vanish between pixel centres; a box on pixel borders covers just its pixels.
fn fill_convex_touched(
    points: &[(f64, f64)],
    rows: usize,
    cols: usize,
    mut put: impl FnMut(usize, usize, usize),
) {
    // Rounding in the ego transform must not spill a shape that ends on a border into the next
    // pixel.
    const EPS: f64 = 1e-9;
    if points.len() < 3 || rows == 0 || cols == 0 {
        return;
    }
    let (ymin, ymax) = y_range(points);
    let r0 = (ymin + EPS).floor().max(0.0);
    let r1 = ((ymax - EPS).ceil()).min(rows as f64);
    if r1 <= r0 {
        return;
    }
    let n = points.len();
    for r in r0 as usize..r1 as usize {
        // The polygon's x extent within the row's strip: its vertices inside the strip and its
        // edges' crossings of the strip's two borders.
        let (y0, y1) = ((r as f64).max(ymin), (r as f64 + 1.0).min(ymax));
        let (mut x0, mut x1) = (f64::INFINITY, f64::NEG_INFINITY);
        for i in 0..n {
            let (a, b) = (points[i], points[(i + 1) % n]);
            if (y0..=y1).contains(&a.1) {
                x0 = x0.min(a.0);
                x1 = x1.max(a.0);
            }
            for y in [y0, y1] {
                if (a.1 - y) * (b.1 - y) < 0.0 {
                    let x = a.0 + (y - a.1) * (b.0 - a.0) / (b.1 - a.1);
                    x0 = x0.min(x);
                    x1 = x1.max(x);
                }
            }
        }
        if x1 <= 0.0 || x0 >= cols as f64 {
            continue;
        }
        let c0 = (x0 + EPS).floor().max(0.0);
        let c1 = (x1 - EPS).ceil().max(c0 + 1.0).min(cols as f64);
        if c1 > c0 {
            put(r, c0 as usize, c1 as usize);
        }
    }
}

/// Area coverage on the world cache's grid: each cell is sampled at 8 x 8 points, one bit each
/// in a `u64` (row-major, bit `8 * sub_row + sub_col`), so that shapes unite sample by sample
/// (two lanes that share an edge cover its cells fully) before a cell's share is taken.
struct Coverage {
    origin: Vec2,
    inv_res: f64,
    cols: usize,
    rows: usize,
    xs: Vec<f64>,
}

impl Coverage {
    const SUB: usize = 8;

    fn new(layers: &StaticLayers) -> Self {
        Coverage {
            origin: layers.origin,
            inv_res: 1.0 / layers.spec.m_per_px,
            cols: layers.cols,
            rows: layers.rows,
            xs: Vec::new(),
        }
    }

    /// Calls `f(row-major cell index, sample bits)` for every cell the world polygon covers
    /// samples of (a sample is covered when the polygon holds its centre).
    fn draw(&mut self, points: &[Vec2], mut f: impl FnMut(usize, u64)) {
        let sub = Self::SUB as f64;
        let pts: Vec<(f64, f64)> = points
            .iter()
            .map(|p| {
                (
                    (p.x - self.origin.x) * self.inv_res * sub,
                    (p.y - self.origin.y) * self.inv_res * sub,
                )
            })
            .collect();
        let cols = self.cols;
        fill_polygon(
            &pts,
            self.rows * Self::SUB,
            cols * Self::SUB,
            &mut self.xs,
            |r, c0, c1| {
                let (row, shift) = (r / Self::SUB, 8 * (r % Self::SUB));
                for cell in c0 / Self::SUB..c1.div_ceil(Self::SUB) {
                    let lo = c0.max(cell * Self::SUB) - cell * Self::SUB;
                    let hi = c1.min((cell + 1) * Self::SUB) - cell * Self::SUB;
                    let bits = ((0xFFu64 >> (Self::SUB - (hi - lo))) << lo) << shift;
                    f(row * cols + cell, bits);
                }
            },
        );
    }

    /// `value` scaled by the share of the 64 samples set in `bits`, rounded.
    fn scale(value: u8, bits: u64) -> u8 {
        ((u32::from(value) * bits.count_ones() + 32) / 64) as u8
    }
}

fn line_corners(center: Vec2, heading_rad: f64, width_m: f64, depth_m: f64) -> [Vec2; 4] {
    let f = heading_vec(heading_rad) * (depth_m / 2.0);
    let l = left_vec(heading_rad) * (width_m / 2.0);
    // Centred half a depth behind the lane end, so the line sits on the lane.
    let c = center - f;
    [c + f + l, c - f + l, c - f - l, c + f - l]
}

impl StaticLayers {
    /// Draws the map's drivable area and regulation lines, and the route's lanes, around the
    /// map's extent plus the raster's half-size, so frames near the edge sample empty cells.
    /// Only what lies on `level` is drawn: a car on a bridge does not see the road below as its
    /// own (a flat net has only level 0).
    pub fn build(map: &Map, route_lanes: &[LaneId], spec: RasterSpec, level: i32) -> StaticLayers {
        Self::draw(
            map.location.conv_boundary,
            &map.road_shapes(route_lanes, level),
            spec,
        )
    }

    /// Draws the shapes the map gave (`Map::road_shapes`) over the boundary `b` (x0, y0, x1,
    /// y1, m): the raster asks the map nothing more.
    fn draw(b: [f64; 4], shapes: &RoadShapes, spec: RasterSpec) -> StaticLayers {
        let margin = spec.extent_m() / 2.0 + 10.0;
        let origin = v2(b[0] - margin, b[1] - margin);
        let res = spec.m_per_px;
        let cols = ((b[2] - b[0] + 2.0 * margin) / res).ceil() as usize;
        let rows = ((b[3] - b[1] + 2.0 * margin) / res).ceil() as usize;
        // Whole tiles only: round the grid up to a multiple of the tile size.
        let (cols, rows) = (cols.div_ceil(TILE) * TILE, rows.div_ceil(TILE) * TILE);
        let mut layers = StaticLayers {
            spec,
            origin,
            cols,
            rows,
            cells: vec![[0; 4]; cols * rows],
            light_lines: Vec::new(),
        };
        // Drivable area: the faster limit wins where areas overlap.
        let polys: Vec<(&crate::geom::Polygon, u8)> = shapes
            .lanes
            .iter()
            .map(|(p, speed_mps)| (p, limit_value(*speed_mps)))
            .collect();
        // Junction areas carry no limit of their own: an urban 50 km/h, minus walking areas.
        let junction_value = limit_value(50.0 / 3.6);
        let (walking, junctions, route) = (&shapes.walking, &shapes.junctions, &shapes.route);
        match spec.edges {
            RasterEdges::Snapped => {
                for j in junctions {
                    let (origin, res) = (layers.origin, res);
                    layers.fill_world_at(&j.points, |cell, row, col| {
                        let p = origin + v2((col as f64 + 0.5) * res, (row as f64 + 0.5) * res);
                        if !walking.iter().any(|w| w.contains(p)) {
                            cell[0] = cell[0].max(junction_value);
                        }
                    });
                }
                for (poly, value) in &polys {
                    layers.fill_world(&poly.points, |cell| cell[0] = cell[0].max(*value));
                }
                for poly in route {
                    layers.fill_world(&poly.points, |cell| cell[1] = 255);
                }
            }
            RasterEdges::Coverage => {
                let mut cover = Coverage::new(&layers);
                let mut drivable = vec![0u64; cols * rows];
                let mut value = vec![0u8; cols * rows];
                for (poly, v) in &polys {
                    cover.draw(&poly.points, |i, bits| {
                        drivable[i] |= bits;
                        value[i] = value[i].max(*v);
                    });
                }
                // Junctions less walking areas, sample by sample.
                let mut junction = vec![0u64; cols * rows];
                for j in junctions {
                    cover.draw(&j.points, |i, bits| junction[i] |= bits);
                }
                for w in walking {
                    cover.draw(&w.points, |i, bits| junction[i] &= !bits);
                }
                for (i, bits) in junction.iter().enumerate() {
                    if *bits != 0 {
                        drivable[i] |= bits;
                        value[i] = value[i].max(junction_value);
                    }
                }
                // The junction samples are merged: their buffer holds the route's now.
                let mut on_route = junction;
                on_route.fill(0);
                for poly in route {
                    cover.draw(&poly.points, |i, bits| on_route[i] |= bits);
                }
                for r in 0..rows {
                    for c in 0..cols {
                        let i = r * cols + c;
                        let cell = &mut layers.cells[tiled_index(r, c, cols)];
                        cell[0] = Coverage::scale(value[i], drivable[i]);
                        cell[1] = Coverage::scale(255, on_route[i]);
                    }
                }
            }
        }
        let depth = (1.5 * res).max(0.5);
        for (line, link) in &shapes.lines {
            let corners = line_corners(line.center, line.heading_rad, line.width_m, depth);
            let value = match line.kind {
                LineKind::Yield => YIELD_VALUE,
                LineKind::Stop => STOP_SIGN_VALUE,
                LineKind::AllWayStop => ALLWAY_STOP_VALUE,
                LineKind::TrafficLight => {
                    if let (Some(tl), Some(k)) = (&line.tl, link) {
                        layers.light_lines.push(LightLine {
                            corners,
                            tl_id: tl.clone(),
                            link_index: *k as usize,
                        });
                    }
                    continue;
                }
            };
            layers.fill_world(&corners, |cell| cell[2] = cell[2].max(value));
        }
        layers
    }

    fn fill_world(&mut self, points: &[Vec2], mut f: impl FnMut(&mut [u8; 4])) {
        self.fill_world_at(points, |cell, _, _| f(cell));
    }

    /// Calls `f(cell, row, col)` for every cell whose centre lies inside the world polygon.
    fn fill_world_at(&mut self, points: &[Vec2], mut f: impl FnMut(&mut [u8; 4], usize, usize)) {
        let res = self.spec.m_per_px;
        let pts: Vec<(f64, f64)> = points
            .iter()
            .map(|p| ((p.x - self.origin.x) / res, (p.y - self.origin.y) / res))
            .collect();
        let cols = self.cols;
        let cells = &mut self.cells;
        let mut xs = Vec::new();
        fill_polygon(&pts, self.rows, cols, &mut xs, |r, c0, c1| {
            for c in c0..c1 {
                f(&mut cells[tiled_index(r, c, cols)], r, c);
            }
        });
    }

    pub fn spec(&self) -> RasterSpec {
        self.spec
    }

    /// Centre, tlLogic and link index of every traffic-light stop line.
    pub fn light_points(&self) -> Vec<(Vec2, String, usize)> {
        self.light_lines
            .iter()
            .map(|l| {
                (
                    (l.corners[0] + l.corners[2]) / 2.0,
                    l.tl_id.clone(),
                    l.link_index,
                )
            })
            .collect()
    }
}

/// What one frame draws besides the static layers.
#[derive(Debug, Clone, Copy)]
pub struct FrameInput<'a> {
    /// The ego's centre and heading in the world frame.
    pub ego: Pose2,
    pub ego_speed_mps: f64,
    pub ego_length_m: f64,
    pub ego_width_m: f64,
    pub agents: &'a [Agent],
    pub lights: &'a [LightState],
}

/// Pixel coordinates (x = column, y = row, continuous) of a world point for this frame.
#[derive(Debug, Clone, Copy)]
pub struct PixelFromWorld {
    ego: Vec2,
    cos: f64,
    sin: f64,
    half: f64,
    inv_res: f64,
}

impl PixelFromWorld {
    pub fn new(ego: Pose2, spec: RasterSpec) -> Self {
        Self {
            ego: ego.position(),
            cos: ego.heading_rad.cos(),
            sin: ego.heading_rad.sin(),
            half: spec.size_px as f64 / 2.0,
            inv_res: 1.0 / spec.m_per_px,
        }
    }
    pub fn apply(&self, p: Vec2) -> (f64, f64) {
        let d = p - self.ego;
        let forward = self.cos * d.x + self.sin * d.y;
        let left = -self.sin * d.x + self.cos * d.y;
        (
            self.half - left * self.inv_res,
            self.half - forward * self.inv_res,
        )
    }
}

fn fill_box(plane: &mut [u8], size: usize, to_px: &PixelFromWorld, corners: &[Vec2; 4], value: u8) {
    let pts = corners.map(|c| to_px.apply(c));
    fill_convex_touched(&pts, size, size, |r, c0, c1| {
        plane[r * size + c0..r * size + c1].fill(value)
    });
}

/// Renders one frame into `out` (same spec as the layers): the static layers sampled at the
/// ego's pose, then the agents, the ego and the light states drawn over them.
pub fn render(layers: &StaticLayers, frame: &FrameInput<'_>, out: &mut Bev) {
    debug_assert_eq!(out.spec, layers.spec);
    let n = layers.spec.size_px * layers.spec.size_px;
    let (obstacles, rest) = out.data.split_at_mut(n);
    let (drivable, rest) = rest.split_at_mut(n);
    let (route, regulations) = rest.split_at_mut(n);
    sample_static(layers, frame, drivable, route, regulations);
    draw_dynamic(layers, frame, obstacles, regulations, &mut out.scratch);
}

/// The drivable, route and regulation channels of one frame, from the world-frame cache.
fn sample_static(
    layers: &StaticLayers,
    frame: &FrameInput<'_>,
    drivable: &mut [u8],
    route: &mut [u8],
    regulations: &mut [u8],
) {
    let spec = layers.spec;
    let size = spec.size_px;
    // Static layers: step through the world raster in 16.16 fixed point along each output row.
    let (c, s) = (frame.ego.heading_rad.cos(), frame.ego.heading_rad.sin());
    let half = size as f64 / 2.0;
    let to_grid = |forward_px: f64, left_px: f64| -> (f64, f64) {
        let wx = frame.ego.x_m + (c * forward_px - s * left_px) * spec.m_per_px;
        let wy = frame.ego.y_m + (s * forward_px + c * left_px) * spec.m_per_px;
        (
            (wx - layers.origin.x) / spec.m_per_px,
            (wy - layers.origin.y) / spec.m_per_px,
        )
    };
    const ONE: f64 = 65536.0;
    // The cache has the output's resolution; one column right is one pixel less "left".
    let (du, dv) = ((s * ONE) as i64, (-c * ONE) as i64);
    let route_value = speed_value(frame.ego_speed_mps);
    let (cols, rows) = (layers.cols as u64, layers.rows as u64);
    let tiles_per_row = layers.cols / TILE;
    let at = |ix: u64, iy: u64| -> [u8; 4] {
        if ix < cols && iy < rows {
            let (r, c) = (iy as usize, ix as usize);
            layers.cells[((r / TILE) * tiles_per_row + c / TILE) * TILE * TILE
                + (r % TILE) * TILE
                + c % TILE]
        } else {
            [0; 4]
        }
    };
    for r in 0..size {
        let (gx, gy) = to_grid(half - r as f64 - 0.5, half - 0.5);
        let mut u = (gx * ONE) as i64;
        let mut v = (gy * ONE) as i64;
        let row = r * size..(r + 1) * size;
        let (drow, rrow, grow) = (
            &mut drivable[row.clone()],
            &mut route[row.clone()],
            &mut regulations[row],
        );
        match spec.edges {
            RasterEdges::Snapped => {
                for col in 0..size {
                    let cell = at((u >> 16) as u64, (v >> 16) as u64);
                    drow[col] = cell[0];
                    rrow[col] = cell[1] & route_value;
                    grow[col] = cell[2];
                    u += du;
                    v += dv;
                }
            }
            RasterEdges::Coverage => {
                // Cell centres sit at half-integers of the grid: interpolate between the four
                // cells around (u, v), with 8-bit weights (a 256th of a pixel).
                const HALF: i64 = 1 << 15;
                let stride_down = tiles_per_row * TILE * TILE;
                for col in 0..size {
                    let (bu, bv) = (u - HALF, v - HALF);
                    let (ix, iy) = (bu >> 16, bv >> 16);
                    let (fx, fy) = (((bu >> 8) & 0xFF) as u32, ((bv >> 8) & 0xFF) as u32);
                    let (c00, c10, c01, c11) =
                        if ix >= 0 && iy >= 0 && (ix as u64) + 1 < cols && (iy as u64) + 1 < rows {
                            // Inside: the neighbours by the tiles' layout, without bounds checks.
                            let (x, y) = (ix as usize, iy as usize);
                            let i = ((y / TILE) * tiles_per_row + x / TILE) * TILE * TILE
                                + (y % TILE) * TILE
                                + x % TILE;
                            let right = if x % TILE == TILE - 1 {
                                TILE * TILE - (TILE - 1)
                            } else {
                                1
                            };
                            let down = if y % TILE == TILE - 1 {
                                stride_down - (TILE - 1) * TILE
                            } else {
                                TILE
                            };
                            let cells = &layers.cells;
                            (
                                cells[i],
                                cells[i + right],
                                cells[i + down],
                                cells[i + down + right],
                            )
                        } else {
                            let (x, y) = (ix as u64, iy as u64);
                            (
                                at(x, y),
                                at(x.wrapping_add(1), y),
                                at(x, y.wrapping_add(1)),
                                at(x.wrapping_add(1), y.wrapping_add(1)),
                            )
                        };
                    let (w00, w10) = ((256 - fx) * (256 - fy), fx * (256 - fy));
                    let (w01, w11) = ((256 - fx) * fy, fx * fy);
                    // Both channels in one u64, one per 32-bit lane: a lane's sum stays under
                    // 255 * 2^16, so the lanes never carry into each other.
                    let lanes = |c: [u8; 4]| u64::from(c[0]) | (u64::from(c[1]) << 32);
                    let sum = lanes(c00) * u64::from(w00)
                        + lanes(c10) * u64::from(w10)
                        + lanes(c01) * u64::from(w01)
                        + lanes(c11) * u64::from(w11)
                        + ((1 << 15) | (1 << 47));
                    drow[col] = ((sum >> 16) & 0xFF) as u8;
                    let on_route = ((sum >> 48) & 0xFF) as u32;
                    rrow[col] = ((on_route * u32::from(route_value) + 127) / 255) as u8;
                    // Regulation values name kinds: the nearest of the four cells, never a blend.
                    grow[col] = match (fx >= 128, fy >= 128) {
                        (false, false) => c00[2],
                        (true, false) => c10[2],
                        (false, true) => c01[2],
                        (true, true) => c11[2],
                    };
                    u += du;
                    v += dv;
                }
            }
        }
    }
}

/// The obstacle channel (agents within reach and the ego) and the light lines over the
/// regulation channel.
fn draw_dynamic(
    layers: &StaticLayers,
    frame: &FrameInput<'_>,
    obstacles: &mut [u8],
    regulations: &mut [u8],
    xs: &mut Vec<f64>,
) {
    let spec = layers.spec;
    let size = spec.size_px;
    obstacles.fill(0);
    let to_px = PixelFromWorld::new(frame.ego, spec);
    let reach = spec.extent_m() * std::f64::consts::FRAC_1_SQRT_2 + 20.0;
    let ego_center = frame.ego.position();
    for a in frame.agents {
        if (a.center - ego_center).norm() > reach {
            continue;
        }
        fill_box(
            obstacles,
            size,
            &to_px,
            &a.footprint().corners(),
            speed_value(a.speed_mps),
        );
    }
    let ego_box = crate::geom::OrientedBox {
        center: ego_center,
        heading_rad: frame.ego.heading_rad,
        length_m: frame.ego_length_m,
        width_m: frame.ego_width_m,
    };
    fill_box(obstacles, size, &to_px, &ego_box.corners(), EGO_VALUE);
    for line in &layers.light_lines {
        let value = light_value(SignalState::of(frame.lights, &line.tl_id, line.link_index));
        let pts = line.corners.map(|p| to_px.apply(p));
        fill_polygon(&pts, size, size, xs, |r, c0, c1| {
            for px in &mut regulations[r * size + c0..r * size + c1] {
                *px = (*px).max(value);
            }
        });
    }
}
