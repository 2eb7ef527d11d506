//! The generator of `osm/parma.osm`, flowsim's stand-in for the OpenStreetMap extract of Parma
//! (which cannot be downloaded on the project's machines), and of its catalog: the fixed 50
//! scenarios and the extra split's fast highways.
//!
//! Each scenario is one layout drawn in its own 300 m tile, in local metres (x east, y north)
//! around the tile centre, and placed at real coordinates near Parma. In-distribution tiles lie
//! on a grid north-west of 44.80 N 10.33 E; out-of-distribution tiles lie on a grid ~5 km to the
//! south-east, so the two regions are disjoint. Tags follow OSM practice (highway, lanes, oneway,
//! maxspeed, junction=roundabout, traffic_signals, stop, give_way, crossing, sidewalk).
//! Everything is deterministic: the same call gives the same bytes.
use std::collections::BTreeMap;
use std::f64::consts::PI;

use super::{Category, Split};
use crate::osm::{BBox, M_PER_DEG_LAT, Node, OsmData, Tags, Way};

/// Half the side of a scenario tile, metres. Roads stay 10 m inside it.
pub const TILE_HALF_M: f64 = 150.0;
const ARM_M: f64 = 140.0;
/// An unmarked mid-block crossing keeps this far from a street's ends, junctions and tagged
/// nodes, m.
const UNMARKED_CLEAR_M: f64 = 30.0;
const TILE_PITCH_M: f64 = 420.0;
const PARMA_ID_ORIGIN: (f64, f64) = (44.812, 10.296); // lat, lon of the first ID tile
const PARMA_OOD_ORIGIN: (f64, f64) = (44.770, 10.372);

/// One scenario of the catalog: where its tile is and what it holds.
#[derive(Debug, Clone)]
pub struct CatalogEntry {
    pub name: String,
    pub split: Split,
    pub category: Category,
    pub bbox: BBox,
    pub description: String,
}

/// A road class with OSM's tags.
#[derive(Debug, Clone, Copy)]
struct Road {
    highway: &'static str,
    lanes: u32,
    oneway: bool,
    maxspeed_kmh: u32,
    sidewalk: bool,
}

impl Road {
    const fn urban(highway: &'static str, lanes: u32, maxspeed_kmh: u32) -> Self {
        Road {
            highway,
            lanes,
            oneway: false,
            maxspeed_kmh,
            sidewalk: true,
        }
    }
    fn tags(&self, name: &str) -> Vec<(String, String)> {
        let mut t = vec![
            ("highway".to_owned(), self.highway.to_owned()),
            ("lanes".to_owned(), self.lanes.to_string()),
            ("maxspeed".to_owned(), self.maxspeed_kmh.to_string()),
            ("name".to_owned(), name.to_owned()),
        ];
        if self.oneway {
            t.push(("oneway".to_owned(), "yes".to_owned()));
        }
        if self.sidewalk {
            t.push(("sidewalk".to_owned(), "both".to_owned()));
        }
        t
    }
}

const RESIDENTIAL: Road = Road::urban("residential", 2, 30);
const TERTIARY: Road = Road::urban("tertiary", 2, 50);
const SECONDARY4: Road = Road::urban("secondary", 4, 50);
const PRIMARY4: Road = Road::urban("primary", 4, 50);

type P = (f64, f64);

/// Draws one tile in local metres.
struct Tile<'a> {
    lat0: f64,
    lon0: f64,
    data: &'a mut OsmData,
    next_node: i64,
    next_way: i64,
    street_no: u32,
    prefix: String,
}

impl Tile<'_> {
    fn node(&mut self, p: P, tags: &[(&str, &str)]) -> i64 {
        let id = self.next_node;
        self.next_node += 1;
        let lat_deg = self.lat0 + p.1 / M_PER_DEG_LAT;
        let lon_deg = self.lon0 + p.0 / (M_PER_DEG_LAT * self.lat0.to_radians().cos());
        // Round to OSM's 7 decimals here, so the data in memory equals the data written.
        let r = |v: f64| (v * 1e7).round() / 1e7;
        let tags: Tags = tags
            .iter()
            .map(|(k, v)| ((*k).to_owned(), (*v).to_owned()))
            .collect();
        self.data.nodes.insert(
            id,
            Node {
                lat_deg: r(lat_deg),
                lon_deg: r(lon_deg),
                tags,
            },
        );
        id
    }

    fn way(&mut self, node_ids: Vec<i64>, tags: Vec<(String, String)>) -> i64 {
        let id = self.next_way;
        self.next_way += 1;
        self.data.ways.insert(
            id,
            Way {
                node_ids,
                tags: tags.into_iter().collect(),
            },
        );
        id
    }

    fn street_name(&mut self) -> String {
        self.street_no += 1;
        format!("Via {} {}", self.prefix, self.street_no)
    }

    /// A road through existing or new nodes; `None` makes a plain shape node.
    fn road(
        &mut self,
        points: &[(P, Option<i64>)],
        road: Road,
        extra: &[(&str, &str)],
    ) -> Vec<i64> {
        let name = self.street_name();
        let points = if road.sidewalk {
            self.with_unmarked_crossing(points, &name)
        } else {
            points.to_vec()
        };
        let ids: Vec<i64> = points
            .iter()
            .map(|(p, id)| id.unwrap_or_else(|| self.node(*p, &[])))
            .collect();
        let mut tags = road.tags(&name);
        tags.extend(
            extra
                .iter()
                .map(|(k, v)| ((*k).to_owned(), (*v).to_owned())),
        );
        self.way(ids.clone(), tags);
        ids
    }

    /// `points` with an unmarked crossing node (`crossing=unmarked`) inserted mid-block, where
    /// pedestrians cross with no marking and no priority: they wait for a gap, and drivers see
    /// them step out away from any crosswalk. Its place along the street is drawn from the street's
    /// name, at least `UNMARKED_CLEAR_M` from either end and from every node the caller gave (junctions,
    /// signs, crossings). Streets too
    /// short for that get none.
    fn with_unmarked_crossing(
        &mut self,
        points: &[(P, Option<i64>)],
        name: &str,
    ) -> Vec<(P, Option<i64>)> {
        let mut arc = vec![0.0];
        for w in points.windows(2) {
            let d = ((w[1].0.0 - w[0].0.0).powi(2) + (w[1].0.1 - w[0].0.1).powi(2)).sqrt();
            arc.push(arc.last().copied().unwrap_or(0.0) + d);
        }
        let total = arc.last().copied().unwrap_or(0.0);
        let keep_clear: Vec<f64> = points
            .iter()
            .zip(&arc)
            .filter(|((_, id), _)| id.is_some())
            .map(|(_, s)| *s)
            .collect();
        let mut rng = crate::rng::SplitMix64::from_name(&format!("{}/{name}", self.prefix));
        let (lo, hi) = (UNMARKED_CLEAR_M, total - UNMARKED_CLEAR_M);
        if hi <= lo {
            return points.to_vec();
        }
        let at = rng.range(lo, hi);
        if keep_clear.iter().any(|s| (s - at).abs() < UNMARKED_CLEAR_M) {
            return points.to_vec();
        }
        let Some(i) = arc.windows(2).position(|w| w[0] < at && at < w[1]) else {
            return points.to_vec();
        };
        let f = (at - arc[i]) / (arc[i + 1] - arc[i]);
        let (a, b) = (points[i].0, points[i + 1].0);
        let p = (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1));
        let id = self.node(p, &[("highway", "crossing"), ("crossing", "unmarked")]);
        let mut out = points.to_vec();
        out.insert(i + 1, (p, Some(id)));
        out
    }

    /// A straight arm from junction node `from` (at `origin`) out to `ARM_M` at `angle_rad`, with
    /// an optional regulation node (stop / give_way) and crossing node near the junction.
    fn arm(
        &mut self,
        from: i64,
        origin: P,
        angle_rad: f64,
        road: Road,
        sign: Option<&str>,
        crossing: Option<&str>,
    ) -> Vec<i64> {
        let at = |d: f64| {
            (
                origin.0 + d * angle_rad.cos(),
                origin.1 + d * angle_rad.sin(),
            )
        };
        let len = arm_length(origin, angle_rad);
        let mut pts = vec![(origin, Some(from))];
        if let Some(kind) = sign {
            let id = self.node(at(6.0), &[("highway", kind), ("direction", "backward")]);
            pts.push((at(6.0), Some(id)));
        }
        if let Some(kind) = crossing {
            let id = self.node(at(14.0), &[("highway", "crossing"), ("crossing", kind)]);
            pts.push((at(14.0), Some(id)));
        }
        pts.push((at(len), None));
        self.road(&pts, road, &[])
    }
}

/// Distance from `origin` along `angle_rad` to 10 m inside the tile's square boundary.
fn arm_length(origin: P, angle_rad: f64) -> f64 {
    let (c, s) = (angle_rad.cos(), angle_rad.sin());
    let mut best = f64::INFINITY;
    for (o, d) in [(origin.0, c), (origin.1, s)] {
        if d.abs() > 1e-9 {
            let lim = if d > 0.0 { ARM_M - o } else { -ARM_M - o };
            best = best.min(lim / d);
        }
    }
    best
}

fn arc(center: P, radius_m: f64, from_rad: f64, to_rad: f64, step_m: f64) -> Vec<P> {
    let n = ((radius_m * (to_rad - from_rad).abs() / step_m).ceil() as usize).max(2);
    (0..=n)
        .map(|i| {
            let a = from_rad + (to_rad - from_rad) * i as f64 / n as f64;
            (center.0 + radius_m * a.cos(), center.1 + radius_m * a.sin())
        })
        .collect()
}

fn deg(d: f64) -> f64 {
    d.to_radians()
}

/// What each layout draws.
#[derive(Debug, Clone)]
enum Layout {
    Straight {
        road: Road,
        crossing: Option<&'static str>,
    },
    Curved {
        road: Road,
        radius_m: f64,
    },
    SCurve {
        road: Road,
    },
    Tjunction {
        main: Road,
        minor: Road,
        minor_angle_deg: f64,
        sign: Option<&'static str>,
        signals: bool,
    },
    Crossroad {
        a: Road,
        b: Road,
        skew_deg: f64,
        control: Control,
    },
    /// A ring, or an oval with `aspect` < 1: semi-axes `radius_m` (east-west) and
    /// `aspect * radius_m` (north-south).
    Roundabout {
        radius_m: f64,
        aspect: f64,
        lanes: u32,
        arm_angles_deg: Vec<f64>,
        arm: Road,
    },
    Highway {
        lanes: u32,
        maxspeed_kmh: u32,
        on_ramp: bool,
        off_ramp: bool,
        both_directions: bool,
    },
    OffsetCrossroad,
    TurnLaneJunction,
}

#[derive(Debug, Clone, Copy)]
enum Control {
    Priority,
    AllWayStop,
    Signals,
}

fn draw(tile: &mut Tile<'_>, layout: &Layout) {
    match layout {
        Layout::Straight { road, crossing } => {
            let mut pts = vec![((-ARM_M, 0.0), None)];
            if let Some(kind) = crossing {
                let id = tile.node((0.0, 0.0), &[("highway", "crossing"), ("crossing", kind)]);
                pts.push(((0.0, 0.0), Some(id)));
            }
            pts.push(((ARM_M, 0.0), None));
            tile.road(&pts, *road, &[]);
        }
        Layout::Curved { road, radius_m } => {
            // A bend of up to 120 degrees, centred vertically in the tile.
            let half = (ARM_M / radius_m).min(1.0).asin().min(deg(60.0));
            let c = (0.0, -(radius_m + radius_m * half.cos()) / 2.0);
            let pts: Vec<(P, Option<i64>)> =
                arc(c, *radius_m, PI / 2.0 + half, PI / 2.0 - half, 10.0)
                    .into_iter()
                    .map(|p| (p, None))
                    .collect();
            tile.road(&pts, *road, &[]);
        }
        Layout::SCurve { road } => {
            let pts: Vec<(P, Option<i64>)> = (0..=28)
                .map(|i| {
                    let x = -ARM_M + 10.0 * f64::from(i);
                    ((x, 35.0 * (x * PI / 140.0).sin()), None)
                })
                .collect();
            tile.road(&pts, *road, &[]);
        }
        Layout::Tjunction {
            main,
            minor,
            minor_angle_deg,
            sign,
            signals,
        } => draw_tjunction(tile, main, minor, minor_angle_deg, sign, signals),
        Layout::Crossroad {
            a,
            b,
            skew_deg,
            control,
        } => draw_crossroad(tile, a, b, skew_deg, control),
        Layout::Roundabout {
            radius_m,
            aspect,
            lanes,
            arm_angles_deg,
            arm,
        } => draw_roundabout(tile, radius_m, aspect, lanes, arm_angles_deg, arm),
        Layout::Highway {
            lanes,
            maxspeed_kmh,
            on_ramp,
            off_ramp,
            both_directions,
        } => draw_highway(
            tile,
            lanes,
            maxspeed_kmh,
            on_ramp,
            off_ramp,
            both_directions,
        ),
        Layout::OffsetCrossroad => draw_offset_crossroad(tile),
        Layout::TurnLaneJunction => draw_turn_lane_junction(tile),
    }
}

/// A minor road meeting a through road at `minor_angle_deg`, under a sign or signals.
fn draw_tjunction(
    tile: &mut Tile<'_>,
    main: &Road,
    minor: &Road,
    minor_angle_deg: &f64,
    sign: &Option<&'static str>,
    signals: &bool,
) {
    let tags: &[(&str, &str)] = if *signals {
        &[("highway", "traffic_signals")]
    } else {
        &[]
    };
    let j = tile.node((0.0, 0.0), tags);
    tile.road(
        &[
            ((-ARM_M, 0.0), None),
            ((0.0, 0.0), Some(j)),
            ((ARM_M, 0.0), None),
        ],
        *main,
        &[],
    );
    let crossing = if *signals {
        Some("traffic_signals")
    } else {
        None
    };
    tile.arm(
        j,
        (0.0, 0.0),
        deg(-*minor_angle_deg),
        *minor,
        *sign,
        crossing,
    );
}

/// Two roads crossing at the tile's centre, `b` turned by `skew_deg`, under `control`.
fn draw_crossroad(tile: &mut Tile<'_>, a: &Road, b: &Road, skew_deg: &f64, control: &Control) {
    let tags: &[(&str, &str)] = match control {
        Control::Signals => &[("highway", "traffic_signals")],
        _ => &[],
    };
    let j = tile.node((0.0, 0.0), tags);
    let (sign_a, sign_b) = match control {
        Control::Priority => (None, Some("give_way")),
        Control::AllWayStop => (Some("stop"), Some("stop")),
        Control::Signals => (None, None),
    };
    let crossing = match control {
        Control::Signals => Some("traffic_signals"),
        _ => Some("zebra"),
    };
    for (k, angle) in [0.0, 180.0].into_iter().enumerate() {
        tile.arm(
            j,
            (0.0, 0.0),
            deg(angle),
            *a,
            sign_a,
            if k == 0 { crossing } else { None },
        );
    }
    for angle in [90.0 + skew_deg, 270.0 + skew_deg] {
        tile.arm(j, (0.0, 0.0), deg(angle), *b, sign_b, None);
    }
}

/// A ring (or an oval) of one-way nodes with give-way arms at `arm_angles_deg`.
fn draw_roundabout(
    tile: &mut Tile<'_>,
    radius_m: &f64,
    aspect: &f64,
    lanes: &u32,
    arm_angles_deg: &[f64],
    arm: &Road,
) {
    // About a node every 6 m of ring (Ramanujan's perimeter for an oval).
    let perimeter_m = if *aspect == 1.0 {
        2.0 * PI * radius_m
    } else {
        let (a, b) = (*radius_m, radius_m * aspect);
        PI * (3.0 * (a + b) - ((3.0 * a + b) * (a + 3.0 * b)).sqrt())
    };
    let n = ((perimeter_m / 6.0).round() as usize).max(12);
    let step = 360.0 / n as f64;
    let at_angle = |a: f64| (radius_m * a.cos(), radius_m * aspect * a.sin());
    // Ring nodes counter-clockwise (right-hand traffic); arms attach at the nearest one.
    let ring: Vec<i64> = (0..n)
        .map(|i| tile.node(at_angle(deg(step * i as f64)), &[]))
        .collect();
    let mut ids = ring.clone();
    ids.push(ring[0]);
    let ring_road = Road {
        highway: if *lanes > 1 { "secondary" } else { "tertiary" },
        lanes: *lanes,
        oneway: true,
        maxspeed_kmh: 40,
        sidewalk: false,
    };
    let name = tile.street_name();
    let mut tags = ring_road.tags(&format!("Rotatoria {name}"));
    tags.push(("junction".to_owned(), "roundabout".to_owned()));
    tile.way(ids, tags);
    for a in arm_angles_deg {
        let i = ((a / step).round() as usize) % n;
        let ang = deg(step * i as f64);
        let at = at_angle(ang);
        tile.arm(ring[i], at, ang, *arm, Some("give_way"), Some("zebra"));
    }
}

/// A motorway east, with an on-ramp and an off-ramp where asked, and the other direction.
fn draw_highway(
    tile: &mut Tile<'_>,
    lanes: &u32,
    maxspeed_kmh: &u32,
    on_ramp: &bool,
    off_ramp: &bool,
    both_directions: &bool,
) {
    let mw = Road {
        highway: "motorway",
        lanes: *lanes,
        oneway: true,
        maxspeed_kmh: *maxspeed_kmh,
        sidewalk: false,
    };
    let link = Road {
        highway: "motorway_link",
        lanes: 1,
        oneway: true,
        maxspeed_kmh: 60,
        sidewalk: false,
    };
    let y_east = -4.0 * f64::from(*lanes);
    let merge = tile.node((-30.0, y_east), &[]);
    let diverge = tile.node((60.0, y_east), &[]);
    let mut east = vec![((-ARM_M, y_east), None)];
    if *on_ramp {
        east.push(((-30.0, y_east), Some(merge)));
    }
    if *off_ramp {
        east.push(((60.0, y_east), Some(diverge)));
    }
    east.push(((ARM_M, y_east), None));
    tile.road(&east, mw, &[]);
    if *on_ramp {
        let pts = [
            (-ARM_M, y_east - 70.0),
            (-110.0, y_east - 45.0),
            (-80.0, y_east - 20.0),
            (-55.0, y_east - 6.0),
        ];
        let mut r: Vec<(P, Option<i64>)> = pts.iter().map(|p| (*p, None)).collect();
        r.push(((-30.0, y_east), Some(merge)));
        tile.road(&r, link, &[]);
    }
    if *off_ramp {
        let pts = [
            (85.0, y_east - 6.0),
            (110.0, y_east - 20.0),
            (ARM_M, y_east - 45.0),
        ];
        let mut r: Vec<(P, Option<i64>)> = vec![((60.0, y_east), Some(diverge))];
        r.extend(pts.iter().map(|p| (*p, None)));
        tile.road(&r, link, &[]);
    }
    if *both_directions {
        tile.road(
            &[((ARM_M, -y_east), None), ((-ARM_M, -y_east), None)],
            mw,
            &[],
        );
    }
}

/// Two minor roads meeting a through road 50 m apart, on either side.
fn draw_offset_crossroad(tile: &mut Tile<'_>) {
    let a = tile.node((-25.0, 0.0), &[]);
    let b = tile.node((25.0, 0.0), &[]);
    tile.road(
        &[
            ((-ARM_M, 0.0), None),
            ((-25.0, 0.0), Some(a)),
            ((25.0, 0.0), Some(b)),
            ((ARM_M, 0.0), None),
        ],
        TERTIARY,
        &[],
    );
    tile.arm(
        a,
        (-25.0, 0.0),
        deg(90.0),
        RESIDENTIAL,
        Some("give_way"),
        None,
    );
    tile.arm(b, (25.0, 0.0), deg(-90.0), RESIDENTIAL, Some("stop"), None);
}

/// A signalised junction of a six-lane road with turn lanes and two arms.
fn draw_turn_lane_junction(tile: &mut Tile<'_>) {
    let j = tile.node((0.0, 0.0), &[("highway", "traffic_signals")]);
    let turn = [
        ("turn:lanes:forward", "left|through|through;right"),
        ("turn:lanes:backward", "left|through|through;right"),
    ];
    let main = Road::urban("primary", 6, 50);
    for angle in [0.0_f64, 180.0] {
        let at = |d: f64| (d * deg(angle).cos(), d * deg(angle).sin());
        // Drawn towards the junction, so "forward" is the approach direction.
        tile.road(&[(at(ARM_M), None), (at(0.0), Some(j))], main, &turn[..1]);
    }
    for angle in [90.0, 270.0] {
        tile.arm(
            j,
            (0.0, 0.0),
            deg(angle),
            SECONDARY4,
            None,
            Some("traffic_signals"),
        );
    }
}

fn catalog_layouts() -> Vec<(Category, Split, Layout, &'static str)> {
    use Category as C;
    use Layout as L;
    let one_way = Road {
        oneway: true,
        lanes: 1,
        ..RESIDENTIAL
    };
    let ring = |r: f64, lanes: u32, arms: &[f64], arm: Road| L::Roundabout {
        radius_m: r,
        aspect: 1.0,
        lanes,
        arm_angles_deg: arms.to_vec(),
        arm,
    };
    vec![
        (
            C::Street,
            Split::Id,
            L::Straight {
                road: RESIDENTIAL,
                crossing: None,
            },
            "straight single-lane residential street, 30 km/h",
        ),
        (
            C::Street,
            Split::Id,
            L::Curved {
                road: RESIDENTIAL,
                radius_m: 120.0,
            },
            "curved single-lane street, radius 120 m",
        ),
        (
            C::Street,
            Split::Id,
            L::Straight {
                road: SECONDARY4,
                crossing: None,
            },
            "straight dual-lane street, 50 km/h",
        ),
        (
            C::Street,
            Split::Id,
            L::Curved {
                road: SECONDARY4,
                radius_m: 160.0,
            },
            "curved dual-lane street, radius 160 m",
        ),
        (
            C::Street,
            Split::Id,
            L::Straight {
                road: TERTIARY,
                crossing: Some("zebra"),
            },
            "single-lane street with a mid-block zebra crossing",
        ),
        (
            C::Street,
            Split::Id,
            L::Straight {
                road: SECONDARY4,
                crossing: Some("traffic_signals"),
            },
            "dual-lane street with a signalized pedestrian crossing",
        ),
        (
            C::Street,
            Split::Id,
            L::SCurve { road: TERTIARY },
            "S-curve single-lane street",
        ),
        (
            C::Street,
            Split::Id,
            L::Straight {
                road: one_way,
                crossing: None,
            },
            "one-way single-lane residential street",
        ),
        (
            C::Tjunction,
            Split::Id,
            L::Tjunction {
                main: TERTIARY,
                minor: RESIDENTIAL,
                minor_angle_deg: 90.0,
                sign: Some("give_way"),
                signals: false,
            },
            "T-junction, single-lane priority road, give-way arm",
        ),
        (
            C::Tjunction,
            Split::Id,
            L::Tjunction {
                main: TERTIARY,
                minor: RESIDENTIAL,
                minor_angle_deg: 90.0,
                sign: Some("stop"),
                signals: false,
            },
            "T-junction with a stop sign on the minor arm",
        ),
        (
            C::Tjunction,
            Split::Id,
            L::Tjunction {
                main: SECONDARY4,
                minor: RESIDENTIAL,
                minor_angle_deg: 90.0,
                sign: Some("give_way"),
                signals: false,
            },
            "T-junction on a dual-lane priority road",
        ),
        (
            C::Tjunction,
            Split::Id,
            L::Tjunction {
                main: TERTIARY,
                minor: RESIDENTIAL,
                minor_angle_deg: 65.0,
                sign: Some("give_way"),
                signals: false,
            },
            "skewed T-junction (65 degrees)",
        ),
        (
            C::Tjunction,
            Split::Id,
            L::Tjunction {
                main: TERTIARY,
                minor: TERTIARY,
                minor_angle_deg: 115.0,
                sign: Some("stop"),
                signals: false,
            },
            "skewed T-junction (115 degrees) with a stop sign",
        ),
        (
            C::Tjunction,
            Split::Id,
            L::Tjunction {
                main: SECONDARY4,
                minor: SECONDARY4,
                minor_angle_deg: 90.0,
                sign: Some("give_way"),
                signals: false,
            },
            "T-junction of two dual-lane roads",
        ),
        (
            C::Tjunction,
            Split::Id,
            L::Tjunction {
                main: TERTIARY,
                minor: TERTIARY,
                minor_angle_deg: 90.0,
                sign: None,
                signals: true,
            },
            "signalized T-junction",
        ),
        (
            C::Tjunction,
            Split::Id,
            L::Tjunction {
                main: SECONDARY4,
                minor: TERTIARY,
                minor_angle_deg: 90.0,
                sign: None,
                signals: true,
            },
            "signalized T-junction on a dual-lane road",
        ),
        (
            C::Crossroad,
            Split::Id,
            L::Crossroad {
                a: TERTIARY,
                b: RESIDENTIAL,
                skew_deg: 0.0,
                control: Control::Priority,
            },
            "4-way crossroads, priority road and give-way arms",
        ),
        (
            C::Crossroad,
            Split::Id,
            L::Crossroad {
                a: SECONDARY4,
                b: RESIDENTIAL,
                skew_deg: 0.0,
                control: Control::Priority,
            },
            "4-way crossroads on a dual-lane priority road",
        ),
        (
            C::Crossroad,
            Split::Id,
            L::Crossroad {
                a: TERTIARY,
                b: RESIDENTIAL,
                skew_deg: 15.0,
                control: Control::Priority,
            },
            "skewed 4-way crossroads without lights",
        ),
        (
            C::Crossroad,
            Split::Id,
            L::Crossroad {
                a: RESIDENTIAL,
                b: RESIDENTIAL,
                skew_deg: 0.0,
                control: Control::AllWayStop,
            },
            "4-way all-way-stop crossroads",
        ),
        (
            C::Crossroad,
            Split::Id,
            L::Crossroad {
                a: TERTIARY,
                b: TERTIARY,
                skew_deg: 0.0,
                control: Control::Signals,
            },
            "signalized 4-way crossroads, single lanes",
        ),
        (
            C::Crossroad,
            Split::Id,
            L::Crossroad {
                a: SECONDARY4,
                b: TERTIARY,
                skew_deg: 0.0,
                control: Control::Signals,
            },
            "signalized crossroads, dual-lane main road",
        ),
        (
            C::Crossroad,
            Split::Id,
            L::Crossroad {
                a: SECONDARY4,
                b: SECONDARY4,
                skew_deg: 0.0,
                control: Control::Signals,
            },
            "signalized crossroads of two dual-lane roads",
        ),
        (
            C::Crossroad,
            Split::Id,
            L::Crossroad {
                a: PRIMARY4,
                b: TERTIARY,
                skew_deg: 10.0,
                control: Control::Signals,
            },
            "skewed signalized crossroads",
        ),
        (
            C::Crossroad,
            Split::Id,
            L::Crossroad {
                a: TERTIARY,
                b: TERTIARY,
                skew_deg: 0.0,
                control: Control::Priority,
            },
            "4-way crossroads of two single-lane roads, priority",
        ),
        (
            C::Roundabout,
            Split::Id,
            ring(10.0, 1, &[0.0, 120.0, 240.0], RESIDENTIAL),
            "mini roundabout, radius 10 m, 3 arms",
        ),
        (
            C::Roundabout,
            Split::Id,
            ring(12.0, 1, &[0.0, 90.0, 180.0, 270.0], RESIDENTIAL),
            "small roundabout, radius 12 m, 4 arms",
        ),
        (
            C::Roundabout,
            Split::Id,
            ring(18.0, 1, &[0.0, 90.0, 180.0, 270.0], TERTIARY),
            "roundabout, radius 18 m, 4 arms, 1 circulating lane",
        ),
        (
            C::Roundabout,
            Split::Id,
            ring(15.0, 1, &[30.0, 150.0, 270.0], TERTIARY),
            "roundabout, radius 15 m, 3 arms",
        ),
        (
            C::Roundabout,
            Split::Id,
            ring(20.0, 1, &[0.0, 72.0, 144.0, 216.0, 288.0], TERTIARY),
            "roundabout, radius 20 m, 5 arms",
        ),
        (
            C::Roundabout,
            Split::Id,
            ring(22.0, 2, &[0.0, 90.0, 180.0, 270.0], SECONDARY4),
            "roundabout, radius 22 m, 2 circulating lanes",
        ),
        (
            C::Roundabout,
            Split::Id,
            ring(25.0, 1, &[10.0, 100.0, 190.0, 280.0], TERTIARY),
            "roundabout, radius 25 m, 4 arms",
        ),
        (
            C::Roundabout,
            Split::Id,
            ring(28.0, 2, &[0.0, 120.0, 240.0], SECONDARY4),
            "roundabout, radius 28 m, 3 arms, 2 lanes",
        ),
        (
            C::Roundabout,
            Split::Id,
            ring(30.0, 2, &[0.0, 72.0, 144.0, 216.0, 288.0], SECONDARY4),
            "large roundabout, radius 30 m, 5 arms, 2 lanes",
        ),
        (
            C::Roundabout,
            Split::Id,
            ring(32.0, 1, &[45.0, 135.0, 225.0, 315.0], TERTIARY),
            "large roundabout, radius 32 m, diagonal arms",
        ),
        (
            C::Roundabout,
            Split::Id,
            ring(35.0, 2, &[0.0, 90.0, 180.0, 270.0], SECONDARY4),
            "large roundabout, radius 35 m, 2 lanes",
        ),
        (
            C::Roundabout,
            Split::Id,
            ring(40.0, 2, &[0.0, 90.0, 180.0, 270.0], PRIMARY4),
            "large roundabout, radius 40 m, 4 arms, 2 lanes",
        ),
        (
            C::Roundabout,
            Split::Id,
            ring(14.0, 1, &[0.0, 100.0, 200.0, 290.0], RESIDENTIAL),
            "small roundabout, radius 14 m, irregular arms",
        ),
        (
            C::Roundabout,
            Split::Id,
            ring(38.0, 1, &[0.0, 120.0, 240.0], TERTIARY),
            "large roundabout, radius 38 m, 3 arms, 1 lane",
        ),
        (
            C::Roundabout,
            Split::Id,
            ring(24.0, 1, &[20.0, 110.0, 200.0, 290.0], RESIDENTIAL),
            "roundabout, radius 24 m, residential arms",
        ),
        (
            C::Highway,
            Split::Ood,
            L::Highway {
                lanes: 2,
                maxspeed_kmh: 90,
                on_ramp: true,
                off_ramp: false,
                both_directions: true,
            },
            "2-lane highway, 90 km/h, on-ramp",
        ),
        (
            C::Highway,
            Split::Ood,
            L::Highway {
                lanes: 2,
                maxspeed_kmh: 80,
                on_ramp: false,
                off_ramp: true,
                both_directions: true,
            },
            "2-lane highway, 80 km/h, off-ramp",
        ),
        (
            C::Highway,
            Split::Ood,
            L::Highway {
                lanes: 3,
                maxspeed_kmh: 90,
                on_ramp: true,
                off_ramp: true,
                both_directions: true,
            },
            "3-lane motorway, 90 km/h, on- and off-ramp",
        ),
        (
            C::Highway,
            Split::Ood,
            L::Highway {
                lanes: 2,
                maxspeed_kmh: 70,
                on_ramp: true,
                off_ramp: true,
                both_directions: false,
            },
            "2-lane carriageway, 70 km/h, on- and off-ramp",
        ),
        (
            C::Highway,
            Split::Ood,
            L::Highway {
                lanes: 3,
                maxspeed_kmh: 90,
                on_ramp: true,
                off_ramp: false,
                both_directions: true,
            },
            "3-lane highway, 90 km/h, on-ramp",
        ),
        (
            C::Highway,
            Split::Ood,
            L::Highway {
                lanes: 3,
                maxspeed_kmh: 90,
                on_ramp: false,
                off_ramp: true,
                both_directions: false,
            },
            "3-lane carriageway, 90 km/h, off-ramp",
        ),
        (
            C::Heldout,
            Split::Ood,
            L::Roundabout {
                radius_m: 50.0,
                aspect: 0.55,
                lanes: 1,
                arm_angles_deg: vec![0.0, 100.0, 180.0, 280.0],
                arm: TERTIARY,
            },
            "held-out oval roundabout (100 m x 55 m), 4 arms, two on its long sides",
        ),
        (
            C::Heldout,
            Split::Ood,
            L::OffsetCrossroad,
            "held-out offset crossroads (two staggered T-junctions)",
        ),
        (
            C::Heldout,
            Split::Ood,
            L::TurnLaneJunction,
            "held-out multi-lane signalized junction with turn lanes",
        ),
        (
            C::Heldout,
            Split::Ood,
            L::Tjunction {
                main: PRIMARY4,
                minor: SECONDARY4,
                minor_angle_deg: 35.0,
                sign: None,
                signals: true,
            },
            "held-out sharp Y-junction (35 degrees), signalized",
        ),
        // The paper's highways run up to 90 km/h; the faster ones stay as a category of the extra
        // split, after the fixed catalog so that its tiles and ids keep their places.
        (
            C::HighwayFast,
            Split::Extra,
            L::Highway {
                lanes: 2,
                maxspeed_kmh: 110,
                on_ramp: false,
                off_ramp: true,
                both_directions: true,
            },
            "fast 2-lane highway, 110 km/h, off-ramp",
        ),
        (
            C::HighwayFast,
            Split::Extra,
            L::Highway {
                lanes: 3,
                maxspeed_kmh: 130,
                on_ramp: true,
                off_ramp: true,
                both_directions: true,
            },
            "fast 3-lane motorway, 130 km/h, on- and off-ramp",
        ),
        (
            C::HighwayFast,
            Split::Extra,
            L::Highway {
                lanes: 2,
                maxspeed_kmh: 100,
                on_ramp: true,
                off_ramp: true,
                both_directions: false,
            },
            "fast 2-lane carriageway, 100 km/h, on- and off-ramp",
        ),
        (
            C::HighwayFast,
            Split::Extra,
            L::Highway {
                lanes: 3,
                maxspeed_kmh: 110,
                on_ramp: true,
                off_ramp: false,
                both_directions: true,
            },
            "fast 3-lane highway, 110 km/h, on-ramp",
        ),
    ]
}

/// The whole extract and its catalog, in catalog order.
pub fn generate() -> (OsmData, Vec<CatalogEntry>) {
    let mut data = OsmData::default();
    let mut catalog = Vec::new();
    let mut per_category: BTreeMap<Category, u32> = BTreeMap::new();
    let (mut id_k, mut ood_k) = (0u32, 0u32);
    for (k, (category, split, layout, description)) in catalog_layouts().into_iter().enumerate() {
        let no = per_category.entry(category).or_insert(0);
        *no += 1;
        let name = format!("parma_{}_{:02}", category.as_str(), no);
        let (origin, idx, cols) = match split {
            Split::Id => (PARMA_ID_ORIGIN, &mut id_k, 8),
            Split::Ood | Split::Extra => (PARMA_OOD_ORIGIN, &mut ood_k, 5),
        };
        let (col, row) = (f64::from(*idx % cols), f64::from(*idx / cols));
        *idx += 1;
        let lat0 = origin.0 - row * TILE_PITCH_M / M_PER_DEG_LAT;
        let lon0 = origin.1 + col * TILE_PITCH_M / (M_PER_DEG_LAT * origin.0.to_radians().cos());
        let base = 1_000_000 + 10_000 * k as i64;
        let mut tile = Tile {
            lat0,
            lon0,
            data: &mut data,
            next_node: base,
            next_way: base,
            street_no: 0,
            prefix: format!("{} {:02}", category.as_str(), no),
        };
        draw(&mut tile, &layout);
        let dlat = TILE_HALF_M / M_PER_DEG_LAT;
        let dlon = TILE_HALF_M / (M_PER_DEG_LAT * lat0.to_radians().cos());
        let r = |v: f64| (v * 1e6).round() / 1e6;
        let bbox = BBox {
            west_deg: r(lon0 - dlon),
            south_deg: r(lat0 - dlat),
            east_deg: r(lon0 + dlon),
            north_deg: r(lat0 + dlat),
        };
        catalog.push(CatalogEntry {
            name,
            split,
            category,
            bbox,
            description: description.to_owned(),
        });
    }
    (data, catalog)
}
