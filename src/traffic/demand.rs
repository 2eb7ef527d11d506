//! SUMO demand from a scenario's traffic spec: vTypes with per-agent parameters, vehicles spawned
//! at the entries as a time-varying Poisson process on routes sampled uniformly from the
//! precomputed set, cyclists and pedestrians, queues and static obstacles. Written as one sorted
//! `.rou.xml`; every draw comes from a generator seeded by the episode seed.
use std::fmt::Write as _;

use crate::geom::Vec2;
use crate::map::{EdgeFunction, Map};
use crate::rng::SplitMix64;
use crate::scenario::{EntryDensity, ObstaclePlacement, Scenario};
use crate::vehicle::VehicleParams;

/// The ego's vType: a mid-size SUV like the paper's Lexus RX 350h. speedFactor 2 keeps SUMO from
/// clamping the speed implied by our moves.
pub const EGO_TYPE: &str = "ego";
const EGO: VehicleParams = VehicleParams::mid_size_suv();
/// How far before the junction a crawling queue crawls, m.
pub const CRAWL_M: f64 = 60.0;

/// The fastest background driver's speed factor (`0.85 + 0.3 * desired`, desired at most 1):
/// on a 130 km/h motorway it drives at 41.5 m/s.
pub const MAX_SPEED_FACTOR: f64 = 1.15;
/// Prefix of the vTypes of static obstacles (parked or broken-down vehicles).
pub const STATIC_PREFIX: &str = "static";

struct Item {
    depart_secs: f64,
    xml: String,
}

#[derive(Clone, Copy)]
struct ClassSpec {
    vclass: &'static str,
    shape: &'static str,
    length_m: (f64, f64),
    width_m: (f64, f64),
    accel_mps2: f64,
    decel_mps2: f64,
    max_speed_mps: f64,
}

const CAR: ClassSpec = ClassSpec {
    vclass: "passenger",
    shape: "passenger",
    length_m: (4.0, 4.9),
    width_m: (1.7, 1.9),
    accel_mps2: 2.6,
    decel_mps2: 4.5,
    max_speed_mps: 50.0,
};
const TRUCK: ClassSpec = ClassSpec {
    vclass: "truck",
    shape: "truck",
    length_m: (7.5, 12.0),
    width_m: (2.4, 2.55),
    accel_mps2: 1.3,
    decel_mps2: 4.0,
    max_speed_mps: 25.0,
};
const BUS: ClassSpec = ClassSpec {
    vclass: "bus",
    shape: "bus",
    length_m: (11.5, 12.5),
    width_m: (2.5, 2.55),
    accel_mps2: 1.2,
    decel_mps2: 4.0,
    max_speed_mps: 22.0,
};
const MOTORCYCLE: ClassSpec = ClassSpec {
    vclass: "motorcycle",
    shape: "motorcycle",
    length_m: (1.9, 2.3),
    width_m: (0.7, 0.9),
    accel_mps2: 4.0,
    decel_mps2: 6.0,
    max_speed_mps: 50.0,
};
const BICYCLE: ClassSpec = ClassSpec {
    vclass: "bicycle",
    shape: "bicycle",
    length_m: (1.6, 1.9),
    width_m: (0.6, 0.7),
    accel_mps2: 1.2,
    decel_mps2: 3.0,
    max_speed_mps: 7.0,
};

/// The factor of a density profile at `t_secs`: linear between points, held beyond the ends.
pub fn profile_factor(profile: &[[f64; 2]], t_secs: f64) -> f64 {
    match profile {
        [] => 1.0,
        [only] => only[1],
        _ => {
            if t_secs <= profile[0][0] {
                return profile[0][1];
            }
            for w in profile.windows(2) {
                let ([t0, f0], [t1, f1]) = (w[0], w[1]);
                if t_secs <= t1 {
                    return f0 + (f1 - f0) * (t_secs - t0) / (t1 - t0);
                }
            }
            profile[profile.len() - 1][1]
        }
    }
}

/// Departure times on `[0, horizon)` of a Poisson process with the entry's varying rate
/// (thinning: draw at the peak rate, keep with probability rate/peak).
fn arrivals(d: &EntryDensity, horizon_secs: f64, rng: &mut SplitMix64) -> Vec<f64> {
    let peak = d.profile.iter().map(|p| p[1]).fold(0.0, f64::max) * d.vehicles_per_hour / 3600.0;
    let mut out = Vec::new();
    if peak <= 0.0 {
        return out;
    }
    let mut t = 0.0;
    loop {
        t += -(1.0 - rng.unit()).ln() / peak;
        if t >= horizon_secs {
            return out;
        }
        let rate = profile_factor(&d.profile, t) * d.vehicles_per_hour / 3600.0;
        if rng.unit() * peak < rate {
            out.push(t);
        }
    }
}

/// Arrival times on `[0, horizon)` of a Poisson process with constant `rate_per_sec`.
fn poisson_times(rate_per_sec: f64, horizon_secs: f64, rng: &mut SplitMix64) -> Vec<f64> {
    let mut out = Vec::new();
    let mut t = 0.0;
    loop {
        t += -(1.0 - rng.unit()).ln() / rate_per_sec;
        if t >= horizon_secs {
            return out;
        }
        out.push(t);
    }
}

/// The per-agent driver: desired speed, gaps, accelerations, junction impatience and merging
/// assertiveness, spread around the middle by `spread`.
fn vtype_xml(id: &str, c: &ClassSpec, spread: f64, rng: &mut SplitMix64) -> String {
    let mut draw = || 0.5 + (rng.unit() - 0.5) * spread;
    let aggressive = draw();
    let assertive = draw();
    let desired = draw();
    let length = c.length_m.0 + (c.length_m.1 - c.length_m.0) * rng.unit();
    let width = c.width_m.0 + (c.width_m.1 - c.width_m.0) * rng.unit();
    format!(
        r#"    <vType id="{id}" vClass="{vc}" guiShape="{shape}" length="{length:.2}" width="{width:.2}" maxSpeed="{max:.1}" accel="{accel:.2}" decel="{decel:.2}" emergencyDecel="9" carFollowModel="IDM" tau="{tau:.2}" minGap="{gap:.2}" speedFactor="{sf:.3}" speedDev="0" lcAssertive="{lca:.2}" lcSpeedGain="{lcs:.2}" jmTimegapMinor="{tg:.2}" impatience="{imp:.2}"/>
"#,
        vc = c.vclass,
        shape = c.shape,
        max = c.max_speed_mps,
        accel = c.accel_mps2 * (0.8 + 0.4 * aggressive),
        decel = c.decel_mps2,
        tau = 1.6 - 0.8 * aggressive,
        gap = 3.0 - 1.5 * aggressive,
        sf = 0.85 + 0.3 * desired,
        lca = 0.7 + 1.3 * assertive,
        lcs = 0.5 + 1.0 * assertive,
        tg = 1.6 - 1.0 * aggressive,
        imp = aggressive * 0.5,
    )
}

/// Roadside obstacles (parked cars, skips, road works) are flowsim's own static boxes, half on
/// the kerb: their centre sits 0.6 m outside the outer edge of the edge's outermost vehicle lane (right, or left on a left-hand net), so a car on
/// the lane centre passes with about 0.35 m to spare. SUMO does not see them; the ego's collision
/// check and the raster do.
pub const ROADSIDE_OFFSET_M: f64 = 0.6;

pub fn roadside_obstacles(scenario: &Scenario, map: &Map) -> Vec<crate::traffic::Agent> {
    let mut out = Vec::new();
    for (si, o) in scenario
        .traffic
        .static_obstacles
        .iter()
        .enumerate()
        .filter(|(_, o)| o.placement == ObstaclePlacement::Roadside)
    {
        let Some(named) = map.lane_by_name(&o.lane) else {
            continue;
        };
        // Parked at the kerb: beside the edge's outermost vehicle lane, whichever lane the
        // scenario names (a "roadside" car between two lanes would block the one it names).
        // Where another road's lane runs along that side (a slip road that leaves from the
        // offside lane of a left-hand trunk road has its kerb side against the trunk road), the
        // car parks on the edge's other side, or nowhere if both sides are road.
        let edge_id = map.lane(named).edge;
        let edge = map.edge(edge_id);
        let vehicle_lanes = || {
            edge.lanes
                .iter()
                .map(|l| map.lane(*l))
                .filter(|l| l.for_vehicles)
        };
        let outer = vehicle_lanes()
            .min_by_key(|l| l.index)
            .unwrap_or(map.lane(named));
        let inner = vehicle_lanes()
            .max_by_key(|l| l.index)
            .unwrap_or(map.lane(named));
        let (length_m, width_m) = (4.5, 1.8);
        // The kerb: lane 0 is the outermost lane on either side of the road.
        let kerb_sign = if map.lefthand { 1.0 } else { -1.0 };
        let Some((lane, s, h, center)) = [(outer, kerb_sign), (inner, -kerb_sign)]
            .into_iter()
            .map(|(lane, side)| {
                let s = o
                    .pos_m
                    .clamp(length_m, (lane.shape.length_m() - length_m).max(length_m));
                let h = lane.shape.heading_at(s);
                let out = crate::geom::left_vec(h) * side;
                let center =
                    lane.shape.point_at(s) + out * (lane.width_m / 2.0 + ROADSIDE_OFFSET_M);
                (lane, s, h, center)
            })
            .find(|(_, _, h, center)| {
                let body = crate::geom::OrientedBox {
                    center: *center,
                    heading_rad: *h,
                    length_m,
                    width_m,
                };
                !body
                    .corners()
                    .iter()
                    .chain([center])
                    .any(|p| on_other_road(map, edge_id, *p))
            })
        else {
            continue;
        };
        out.push(crate::traffic::Agent {
            id: format!("{STATIC_PREFIX}{si}"),
            class: crate::traffic::AgentClass::Static,
            center,
            heading_rad: h,
            speed_mps: 0.0,
            length_m,
            width_m,
            z_m: lane.elevation_at(s),
        });
    }
    out
}

/// Whether `p` lies on a vehicle lane of a normal edge other than `edge`.
fn on_other_road(map: &Map, edge: crate::map::EdgeId, p: Vec2) -> bool {
    map.edges.iter().enumerate().any(|(i, e)| {
        e.function == EdgeFunction::Normal
            && i != edge.idx()
            && e.lanes.iter().any(|l| {
                let lane = map.lane(*l);
                lane.for_vehicles && lane.shape.project(p).d_m.abs() < lane.width_m / 2.0
            })
    })
}

/// A `.rou.xml` in the making: the vehicle types, the departures, and the one draw they share
/// in order (background vehicles, cyclists, pedestrians, queues).
struct Demand {
    types: String,
    items: Vec<Item>,
    rng: SplitMix64,
}

/// Background vehicles, arriving at each entry at its density, on that entry's routes.
fn background_vehicles(scenario: &Scenario, map: &Map, horizon_secs: f64, d: &mut Demand) {
    let t = &scenario.traffic;
    let mix = &t.vehicle_mix;
    let classes = [
        (mix.car, CAR),
        (mix.truck, TRUCK),
        (mix.bus, BUS),
        (mix.motorcycle, MOTORCYCLE),
    ];
    let mut n = 0usize;
    for dens in &t.density {
        let routes: Vec<&crate::scenario::RouteSpec> = scenario
            .routes
            .iter()
            .filter(|r| r.entry == dens.entry)
            .collect();
        if routes.is_empty() {
            continue;
        }
        for depart in arrivals(dens, horizon_secs, &mut d.rng) {
            let route = routes[d.rng.below(routes.len())];
            let mut u = d.rng.unit();
            let class = classes.iter().find(|(share, _)| {
                u -= share;
                u < 0.0
            });
            let class = class.map_or(CAR, |(_, c)| *c);
            let id = format!("v{n:05}");
            n += 1;
            let type_id = format!("t_{id}");
            d.types
                .push_str(&vtype_xml(&type_id, &class, t.driver_spread, &mut d.rng));
            let depart_speed = 0.3 + 0.6 * d.rng.unit();
            d.items.push(Item {
                depart_secs: depart,
                xml: format!(
                    "    <vehicle id=\"{id}\" type=\"{type_id}\" depart=\"{depart:.2}\" departLane=\"best\" departSpeed=\"{:.2}\"><route edges=\"{}\"/></vehicle>\n",
                    depart_speed * first_lane_speed(map, &route.edges[0]),
                    route.edges.join(" ")
                ),
            });
        }
    }
}

/// Cyclists ride the scenario's routes.
fn cyclists(scenario: &Scenario, horizon_secs: f64, d: &mut Demand) {
    let t = &scenario.traffic;
    let cyclist_rate = t.cyclists_per_hour / 3600.0;
    if cyclist_rate > 0.0 {
        for (k, time) in poisson_times(cyclist_rate, horizon_secs, &mut d.rng)
            .into_iter()
            .enumerate()
        {
            let route = &scenario.routes[d.rng.below(scenario.routes.len())];
            let id = format!("c{k:04}");
            let type_id = format!("t_{id}");
            d.types
                .push_str(&vtype_xml(&type_id, &BICYCLE, t.driver_spread, &mut d.rng));
            d.items.push(Item {
                depart_secs: time,
                xml: format!("    <trip id=\"{id}\" type=\"{type_id}\" depart=\"{time:.2}\" departLane=\"best\" from=\"{}\" to=\"{}\"/>\n", route.edges[0], route.edges[route.edges.len() - 1]),
            });
        }
    }
}

/// Pedestrians walk between sidewalks, crossing where the network has crossings.
fn pedestrians(scenario: &Scenario, walk_edges: &[&str], horizon_secs: f64, d: &mut Demand) {
    let t = &scenario.traffic;
    let ped_rate = t.pedestrians_per_hour / 3600.0;
    if ped_rate > 0.0 && walk_edges.len() >= 2 {
        for (k, time) in poisson_times(ped_rate, horizon_secs, &mut d.rng)
            .into_iter()
            .enumerate()
        {
            let from = walk_edges[d.rng.below(walk_edges.len())];
            let mut to = walk_edges[d.rng.below(walk_edges.len())];
            if to == from {
                to = walk_edges[(walk_edges.iter().position(|e| *e == from).unwrap_or(0) + 1)
                    % walk_edges.len()];
            }
            let id = format!("p{k:04}");
            d.items.push(Item {
                depart_secs: time,
                xml: format!("    <person id=\"{id}\" depart=\"{time:.2}\" departPos=\"random\" speed=\"{:.2}\"><personTrip from=\"{from}\" to=\"{to}\"/></person>\n", 1.0 + 0.5 * d.rng.unit()),
            });
        }
    }
}

/// Queues: vehicles that wait (or crawl) at the end of the approach to the route's junction.
fn queues(scenario: &Scenario, map: &Map, d: &mut Demand) {
    let t = &scenario.traffic;
    for (qi, q) in t.queues.iter().enumerate() {
        let Some(route) = scenario.route(&q.route) else {
            continue;
        };
        let approach_idx = (route.edges.len() / 2)
            .saturating_sub(1)
            .min(route.edges.len() - 1);
        let approach = &route.edges[approach_idx];
        let Some(edge) = map.edge_by_name(approach) else {
            continue;
        };
        let lane = map
            .edge(edge)
            .lanes
            .iter()
            .copied()
            .find(|l| map.lane(*l).for_vehicles);
        let Some(lane) = lane else { continue };
        let lane = map.lane(lane);
        let type_id = format!("t_q{qi}");
        d.types
            .push_str(&vtype_xml(&type_id, &CAR, t.driver_spread, &mut d.rng));
        for k in 0..q.vehicles {
            // A standing queue waits 15-45 s at the line; a slow one (speed_mps > 0) crawls
            // at its speed over the approach's last CRAWL_M (a SUMO waypoint: a stop with a
            // speed), then both drive on normally, so no queue blocks a route for good.
            let wait = 15.0 + 30.0 * d.rng.unit();
            let end_m = (lane.length_m - 1.0).max(1.0);
            let stop = if q.speed_mps > 0.0 {
                format!(
                    "<stop lane=\"{}\" startPos=\"{:.1}\" endPos=\"{end_m:.1}\" speed=\"{:.2}\"/>",
                    lane.sumo_id,
                    (end_m - CRAWL_M).max(0.0),
                    q.speed_mps
                )
            } else {
                format!(
                    "<stop lane=\"{}\" endPos=\"{end_m:.1}\" duration=\"{wait:.0}\"/>",
                    lane.sumo_id
                )
            };
            d.items.push(Item {
                depart_secs: 0.5 * f64::from(k),
                xml: format!(
                    "    <vehicle id=\"q{qi}_{k}\" type=\"{type_id}\" depart=\"{:.2}\" departLane=\"best\"><route edges=\"{}\"/>{stop}</vehicle>\n",
                    0.5 * f64::from(k),
                    route.edges[approach_idx..].join(" ")
                ),
            });
        }
    }
}

/// The scenario's standing obstacles in a named lane.
fn lane_obstacles(scenario: &Scenario, map: &Map, d: &mut Demand) {
    let t = &scenario.traffic;
    for (si, o) in t
        .static_obstacles
        .iter()
        .enumerate()
        .filter(|(_, o)| o.placement == ObstaclePlacement::Lane)
    {
        // In the lane the scenario names (`LoadedScenario::load` checked that it exists).
        let Some(named) = map.lane_by_name(&o.lane) else {
            continue;
        };
        let lane = map.lane(named);
        let edge = &map.edge(lane.edge).sumo_id;
        let pos = o.pos_m.clamp(5.0, (lane.length_m - 1.0).max(5.0));
        d.items.push(Item {
            depart_secs: 0.0,
            xml: format!(
                "    <vehicle id=\"{STATIC_PREFIX}{si}\" type=\"{STATIC_PREFIX}_obstacle\" depart=\"0.00\" departLane=\"{}\" departPos=\"{:.1}\" departSpeed=\"0\"><route edges=\"{edge}\"/><stop lane=\"{}\" endPos=\"{:.1}\" duration=\"1000000\" parking=\"{}\"/></vehicle>\n",
                lane.index,
                pos - 0.5,
                lane.sumo_id,
                pos,
                false
            ),
        });
    }
}

/// The sidewalks' edges, sorted: where pedestrians start and end.
fn walk_edges(map: &Map) -> Vec<&str> {
    let mut v: Vec<&str> = map
        .edges
        .iter()
        .filter(|e| {
            e.function == EdgeFunction::Normal
                && e.lanes
                    .iter()
                    .any(|l| map.lane(*l).allow.iter().any(|a| a == "pedestrian"))
        })
        .map(|e| e.sumo_id.as_str())
        .collect();
    v.sort_unstable();
    v
}

/// The whole `.rou.xml` for an episode that lasts `horizon_secs`.
pub fn demand_xml(scenario: &Scenario, map: &Map, seed: u64, horizon_secs: f64) -> String {
    let mut types = String::new();
    let _ = writeln!(
        types,
        r#"    <vType id="{EGO_TYPE}" vClass="passenger" length="{}" width="{}" minGap="0.5" accel="2" decel="3" emergencyDecel="9" maxSpeed="50" speedFactor="2" speedDev="0" carFollowModel="IDM" color="0,200,255"/>"#,
        EGO.length_m, EGO.width_m
    );
    let _ = writeln!(
        types,
        r#"    <vType id="{STATIC_PREFIX}_obstacle" vClass="passenger" length="4.5" width="1.8" maxSpeed="0.1" color="128,128,128"/>"#
    );
    let mut d = Demand {
        types,
        items: Vec::new(),
        rng: SplitMix64::new(seed ^ 0x05ee_d0ff_10e5),
    };
    background_vehicles(scenario, map, horizon_secs, &mut d);
    cyclists(scenario, horizon_secs, &mut d);
    pedestrians(scenario, &walk_edges(map), horizon_secs, &mut d);
    queues(scenario, map, &mut d);
    lane_obstacles(scenario, map, &mut d);
    let Demand {
        types, mut items, ..
    } = d;
    items.sort_by(|a, b| {
        a.depart_secs
            .total_cmp(&b.depart_secs)
            .then_with(|| a.xml.cmp(&b.xml))
    });
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<routes>\n");
    out.push_str(&types);
    for i in items {
        out.push_str(&i.xml);
    }
    out.push_str("</routes>\n");
    out
}

fn first_lane_speed(map: &Map, edge: &str) -> f64 {
    map.edge_by_name(edge)
        .and_then(|e| {
            map.edge(e)
                .lanes
                .iter()
                .find(|l| map.lane(**l).for_vehicles)
                .map(|l| map.lane(*l).speed_mps)
        })
        .unwrap_or(10.0)
}
