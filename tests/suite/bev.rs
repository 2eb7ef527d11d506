//! The BEV raster: analytic coverage, orientation, value encodings, the route channel, light
//! states, and golden PNGs for one scene per scenario category.
use crate::common;

use common::root;

use flowsim::bev::{self, Bev, FrameInput, RasterSpec, StaticLayers, render};
use flowsim::geom::{Pose2, v2};
use flowsim::map::{LineKind, Map};
use flowsim::scenario::Scenario;
use flowsim::sim::EgoRoute;
use flowsim::traffic::{Agent, AgentClass, LightState, SignalState};
use flowsim::vehicle::VehicleParams;

/// The ego in the rendered scenes.
const SUV: VehicleParams = VehicleParams::mid_size_suv();

fn load(name: &str) -> (Scenario, Map) {
    let (s, _) = Scenario::resolve(name).expect("scenario");
    let map = Map::load(&s.net_path(&root())).expect("map");
    (s, map)
}

fn car(
    id: &str,
    x: f64,
    y: f64,
    heading_rad: f64,
    speed_mps: f64,
    length_m: f64,
    width_m: f64,
) -> Agent {
    Agent {
        id: id.to_owned(),
        class: AgentClass::Car,
        center: v2(x, y),
        heading_rad,
        speed_mps,
        length_m,
        width_m,
        z_m: 0.0,
    }
}

/// How many links traffic light `tl` controls (the length of its state strings).
fn link_count(map: &Map, tl: &str) -> usize {
    map.tl_logics
        .iter()
        .find(|t| t.sumo_id == tl)
        .expect("logic")
        .phases[0]
        .state
        .len()
}

/// Static layers of a map with nothing on it, far from the world origin.
fn empty_layers(spec: RasterSpec) -> StaticLayers {
    let (_, map) = load("parma_street_01");
    StaticLayers::build(&map, &[], spec, 0)
}

fn frame<'a>(ego: Pose2, agents: &'a [Agent], lights: &'a [LightState]) -> FrameInput<'a> {
    FrameInput {
        ego,
        ego_speed_mps: 5.0,
        ego_length_m: 4.0,
        ego_width_m: 2.0,
        agents,
        lights,
    }
}

#[test]
fn a_box_covers_exactly_the_expected_pixels() {
    let spec = RasterSpec {
        size_px: 64,
        m_per_px: 0.5,
        edges: flowsim::bev::RasterEdges::Coverage,
    };
    let layers = empty_layers(spec);
    let ego = Pose2 {
        x_m: -5000.0,
        y_m: -5000.0,
        heading_rad: std::f64::consts::FRAC_PI_2,
    };
    // Ego heading north: a 4 m x 2 m car 10 m north and 3 m east, heading north, covers rows
    // (32 - (10 + 2)/0.5 ..= 32 - (10 - 2)/0.5 - 1) = 8..=15 and cols 32 + (3 - 1)/0.5 .. +4 = 36..=39.
    let agents = [car(
        "a",
        ego.x_m + 3.0,
        ego.y_m + 10.0,
        std::f64::consts::FRAC_PI_2,
        0.0,
        4.0,
        2.0,
    )];
    let mut out = Bev::new(spec);
    render(&layers, &frame(ego, &agents, &[]), &mut out);
    let mut expected = Vec::new();
    for r in 8..=15 {
        for c in 36..=39 {
            expected.push((r, c));
        }
    }
    // The ego's own box: rows 28..=35, cols 30..=33.
    let mut got = Vec::new();
    for r in 0..64 {
        for c in 0..64 {
            let v = out.at(bev::CH_OBSTACLES, r, c);
            if v != 0 && v != bev::EGO_VALUE {
                got.push((r, c));
            }
            if v == bev::EGO_VALUE {
                assert!(
                    (28..=35).contains(&r) && (30..=33).contains(&c),
                    "ego pixel at {r},{c}"
                );
            }
        }
    }
    assert_eq!(got, expected);
    assert_eq!(
        (0..64)
            .flat_map(|r| (0..64).map(move |c| (r, c)))
            .filter(|(r, c)| out.at(bev::CH_OBSTACLES, *r, *c) == bev::EGO_VALUE)
            .count(),
        32
    );
}

#[test]
fn ahead_is_up_and_left_is_left_whatever_the_heading() {
    let spec = RasterSpec::TINY;
    let layers = empty_layers(spec);
    for heading in [0.0, 0.7, 2.0, -2.5] {
        let ego = Pose2 {
            x_m: -5000.0,
            y_m: -5000.0,
            heading_rad: heading,
        };
        let (f, l) = (
            v2(heading.cos(), heading.sin()),
            v2(-heading.sin(), heading.cos()),
        );
        let ahead = ego.position() + f * 30.0;
        let left = ego.position() + l * 30.0;
        let agents = [
            car("ahead", ahead.x, ahead.y, heading, 10.0, 6.0, 6.0),
            car("left", left.x, left.y, heading, 0.0, 6.0, 6.0),
        ];
        let mut out = Bev::new(spec);
        render(&layers, &frame(ego, &agents, &[]), &mut out);
        let find = |value: u8| -> (usize, usize) {
            let hits: Vec<(usize, usize)> = (0..64)
                .flat_map(|r| (0..64).map(move |c| (r, c)))
                .filter(|(r, c)| out.at(0, *r, *c) == value)
                .collect();
            let n = hits.len();
            assert!(n > 0, "value {value} not drawn at heading {heading}");
            (
                hits.iter().map(|h| h.0).sum::<usize>() / n,
                hits.iter().map(|h| h.1).sum::<usize>() / n,
            )
        };
        let (ar, ac) = find(bev::speed_value(10.0));
        let (lr, lc) = find(bev::speed_value(0.0));
        assert!(
            ar < 20 && (30..34).contains(&ac),
            "ahead at {ar},{ac} for heading {heading}"
        );
        assert!(
            lc < 20 && (30..34).contains(&lr),
            "left at {lr},{lc} for heading {heading}"
        );
    }
}

#[test]
fn values_encode_as_documented() {
    assert_eq!(bev::speed_value(0.0), 26);
    assert_eq!(bev::speed_value(22.5), 128);
    assert_eq!(bev::speed_value(45.0), 230);
    assert_eq!(bev::speed_value(99.0), 230);
    assert_eq!(bev::limit_value(40.0), 255);
    assert_eq!(bev::limit_value(50.0 / 3.6), 89);
    assert_eq!(
        (
            bev::light_value(SignalState::from_letter('r')),
            bev::light_value(SignalState::from_letter('y')),
            bev::light_value(SignalState::from_letter('G')),
            bev::light_value(SignalState::from_letter('o'))
        ),
        (255, 204, 166, 140)
    );
    // And in a rendered frame: a car at 22.5 m/s reads 128, the drivable channel under the ego
    // reads its lane's speed limit.
    let (s, map) = load("parma_street_03");
    let route = EgoRoute::new(&map, &s.routes[0].edges).expect("route");
    let layers = StaticLayers::build(&map, &route.lanes.lanes, RasterSpec::SMALL, 0);
    let p = route.centerline.point_at(60.0);
    let h = route.centerline.heading_at(60.0);
    let ahead = p + v2(h.cos(), h.sin()) * 20.0;
    let agents = [car("a", ahead.x, ahead.y, h, 22.5, 4.5, 1.8)];
    let mut out = Bev::new(RasterSpec::SMALL);
    render(
        &layers,
        &FrameInput {
            ego: Pose2 {
                x_m: p.x,
                y_m: p.y,
                heading_rad: h,
            },
            ego_speed_mps: 15.0,
            ego_length_m: SUV.length_m,
            ego_width_m: SUV.width_m,
            agents: &agents,
            lights: &[],
        },
        &mut out,
    );
    assert_eq!(out.at(bev::CH_OBSTACLES, 96 - 20, 95), 128);
    let limit = map.lane(route.lanes.lanes[0]).speed_mps;
    assert_eq!(out.at(bev::CH_DRIVABLE, 96, 95), bev::limit_value(limit));
    assert_eq!(out.at(bev::CH_ROUTE, 96, 95), bev::speed_value(15.0));
}

#[test]
fn the_route_channel_lights_up_only_the_route_lanes() {
    let (s, map) = load("parma_crossroad_01");
    let route = EgoRoute::new(&map, &s.routes[0].edges).expect("route");
    let spec = RasterSpec {
        size_px: 256,
        m_per_px: 0.5,
        edges: flowsim::bev::RasterEdges::Coverage,
    };
    let layers = StaticLayers::build(&map, &route.lanes.lanes, spec, 0);
    let p = route.centerline.point_at(100.0);
    let ego = Pose2 {
        x_m: p.x,
        y_m: p.y,
        heading_rad: route.centerline.heading_at(100.0),
    };
    let mut out = Bev::new(spec);
    render(
        &layers,
        &FrameInput {
            ego,
            ego_speed_mps: 5.0,
            ego_length_m: SUV.length_m,
            ego_width_m: SUV.width_m,
            agents: &[],
            lights: &[],
        },
        &mut out,
    );
    // With coverage edges a pixel at least half lit lies within a pixel of its lane; a pixel lit
    // at all, within 2.5 pixels (its four cells reach a pixel beyond it, and a partly covered
    // cell's centre lies up to 0.7 of a cell off the lane).
    let buffered = |px: f64| -> Vec<_> {
        route
            .lanes
            .lanes
            .iter()
            .map(|l| {
                map.lane(*l)
                    .shape
                    .buffer(map.lane(*l).width_m + 2.0 * px * spec.m_per_px)
            })
            .collect()
    };
    let (polys, fringe) = (buffered(1.0), buffered(2.5));
    let half_lit = bev::speed_value(5.0) / 2;
    let (c, sn) = (ego.heading_rad.cos(), ego.heading_rad.sin());
    let mut lit = 0;
    for r in 0..256 {
        for col in 0..256 {
            let v = out.at(bev::CH_ROUTE, r, col);
            if v == 0 {
                continue;
            }
            lit += 1;
            let (f, l) = (
                (128.0 - r as f64 - 0.5) * 0.5,
                (128.0 - col as f64 - 0.5) * 0.5,
            );
            let w = v2(ego.x_m + c * f - sn * l, ego.y_m + sn * f + c * l);
            let near = if v >= half_lit { &polys } else { &fringe };
            assert!(
                near.iter().any(|poly| poly.contains(w)),
                "route pixel {r},{col} ({v}) off the route"
            );
        }
    }
    assert!(lit > 1000, "{lit} route pixels");
    // A lane that is not on the route, away from it, stays dark: the first point along any
    // off-route vehicle lane that lies well inside the raster and clear of the route lanes.
    let to_px = flowsim::bev::PixelFromWorld::new(ego, spec);
    let inside = |q: (f64, f64)| (16.0..240.0).contains(&q.0) && (16.0..240.0).contains(&q.1);
    let (off, w_off) = map
        .lanes
        .iter()
        .enumerate()
        .filter(|(i, l)| l.for_vehicles && !route.lanes.lanes.iter().any(|x| x.idx() == *i))
        .find_map(|(_, l)| {
            (0..l.shape.length_m() as usize)
                .map(|s| l.shape.point_at(s as f64))
                .find(|w| inside(to_px.apply(*w)) && fringe.iter().all(|p| !p.contains(*w)))
                .map(|w| (l, w))
        })
        .expect("a point of an off-route lane inside the raster, clear of the route");
    let q = to_px.apply(w_off);
    let (r, col) = (q.1 as usize, q.0 as usize);
    assert_eq!(out.at(bev::CH_ROUTE, r, col), 0, "{} is lit", off.sumo_id);
    assert!(
        out.at(bev::CH_DRIVABLE, r, col) > 0,
        "but {} is drivable",
        off.sumo_id
    );
    // `on_route` (what the loader's leader frames use) reads the same mask: the route's
    // centreline is on it, the off-route lane's point is not.
    for s_m in [20.0, 60.0, 100.0, 140.0] {
        assert!(layers.on_route(route.centerline.point_at(s_m)), "{s_m} m");
    }
    assert!(!layers.on_route(w_off), "{} is on the route", off.sumo_id);
}

#[test]
fn a_light_state_change_shows_in_channel_4() {
    let (s, map) = load("parma_crossroad_05");
    let line = map
        .stop_lines()
        .into_iter()
        .find(|l| l.kind == LineKind::TrafficLight)
        .expect("signal line");
    let tl = line.tl.clone().expect("tl");
    let n = link_count(&map, &tl);
    let spec = RasterSpec::SMALL;
    let layers = StaticLayers::build(&map, &[], spec, 0);
    let h = line.heading_rad;
    let ego_p = line.center - v2(h.cos(), h.sin()) * 15.0;
    let ego = Pose2 {
        x_m: ego_p.x,
        y_m: ego_p.y,
        heading_rad: h,
    };
    let px = flowsim::bev::PixelFromWorld::new(ego, spec)
        .apply(line.center - v2(h.cos(), h.sin()) * 0.5);
    let mut values = Vec::new();
    for letter in ['r', 'y', 'G'] {
        let lights = [LightState {
            tl_id: tl.clone(),
            state: std::iter::repeat_n(letter, n).collect(),
        }];
        let mut out = Bev::new(spec);
        render(
            &layers,
            &FrameInput {
                ego,
                ego_speed_mps: 0.0,
                ego_length_m: SUV.length_m,
                ego_width_m: SUV.width_m,
                agents: &[],
                lights: &lights,
            },
            &mut out,
        );
        values.push(out.at(bev::CH_REGULATIONS, px.1 as usize, px.0 as usize));
    }
    assert_eq!(
        values,
        vec![
            bev::LIGHT_RED_VALUE,
            bev::LIGHT_YELLOW_VALUE,
            bev::LIGHT_GREEN_VALUE
        ],
        "{}",
        s.name
    );
}

#[test]
fn golden_rasters_one_scene_per_category() {
    let spec = RasterSpec::SMALL;
    let goldens = [
        "parma_street_02",
        "parma_tjunction_02",
        "parma_crossroad_06",
        "parma_roundabout_03",
        "parma_highway_03",
        "parma_heldout_03",
    ]
    .map(|name| {
        let (s, map) = load(name);
        let ic = &s.initial_conditions[0];
        let route = EgoRoute::new(&map, &s.route(&ic.route).expect("route").edges).expect("route");
        let layers = StaticLayers::build(&map, &route.lanes.lanes, spec, 0);
        // A fixed scene: the ego 40% along its route, cars ahead and behind on it.
        let len = route.length_m();
        let at = |f: f64| {
            (
                route.centerline.point_at(f * len),
                route.centerline.heading_at(f * len),
            )
        };
        let (p, h) = at(0.4);
        let agents: Vec<Agent> = [0.25, 0.5, 0.6]
            .iter()
            .enumerate()
            .map(|(i, f)| {
                let (q, hq) = at(*f);
                car(&format!("c{i}"), q.x, q.y, hq, 4.0 * i as f64, 4.5, 1.8)
            })
            .collect();
        let lights: Vec<LightState> = map
            .tl_logics
            .iter()
            .map(|t| LightState {
                tl_id: t.sumo_id.clone(),
                state: t.phases[0].state.clone(),
            })
            .collect();
        let mut out = Bev::new(spec);
        render(
            &layers,
            &FrameInput {
                ego: Pose2 {
                    x_m: p.x,
                    y_m: p.y,
                    heading_rad: h,
                },
                ego_speed_mps: 6.0,
                ego_length_m: SUV.length_m,
                ego_width_m: SUV.width_m,
                agents: &agents,
                lights: &lights,
            },
            &mut out,
        );
        let png = flowsim::fsutil::encode_png(
            spec.size_px,
            spec.size_px,
            png_color(),
            &flowsim::bev::png::composite(&out),
        )
        .expect("png");
        (format!("bev/{name}.png"), png)
    });
    common::assert_goldens(goldens);
}

fn png_color() -> png::ColorType {
    png::ColorType::Rgb
}

#[test]
fn pedestrians_and_cyclists_are_visible_in_every_frame_at_every_preset() {
    let mut rng = flowsim::rng::SplitMix64::new(14);
    for spec in [RasterSpec::PAPER, RasterSpec::SMALL, RasterSpec::TINY] {
        let layers = empty_layers(spec);
        let mut out = Bev::new(spec);
        for (class, length_m, width_m) in [
            (AgentClass::Pedestrian, 0.5, 0.2),
            (AgentClass::Bicycle, 1.6, 0.65),
        ] {
            for k in 0..400 {
                let ego = Pose2 {
                    x_m: -5000.0 + rng.range(-1.0, 1.0),
                    y_m: -5000.0 + rng.range(-1.0, 1.0),
                    heading_rad: rng.range(-3.2, 3.2),
                };
                // Anywhere in the raster but clear of the ego's box.
                let reach = spec.extent_m() / 2.0 - 2.0;
                let at = v2(rng.range(8.0, reach), 0.0);
                let at = flowsim::geom::Pose2 {
                    heading_rad: rng.range(-3.2, 3.2),
                    ..ego
                }
                .world_from_ego(at);
                let agents = [Agent {
                    id: "a".into(),
                    class,
                    center: at,
                    heading_rad: rng.range(-3.2, 3.2),
                    speed_mps: 1.0,
                    length_m,
                    width_m,
                    z_m: 0.0,
                }];
                render(&layers, &frame(ego, &agents, &[]), &mut out);
                let value = bev::speed_value(1.0);
                let seen = out
                    .channel(bev::CH_OBSTACLES)
                    .iter()
                    .filter(|v| **v == value)
                    .count();
                assert!(
                    seen >= 1,
                    "{class:?} at {at:?} invisible at {} px / {} m/px (frame {k})",
                    spec.size_px,
                    spec.m_per_px
                );
            }
        }
    }
}

#[test]
fn no_speed_in_any_scenario_saturates_the_raster() {
    let fastest_limit_mps = flowsim::scenario::list(&root())
        .expect("catalog")
        .iter()
        .map(|s| {
            let map = Map::load(&s.net_path(&root())).expect("map");
            map.lanes.iter().map(|l| l.speed_mps).fold(0.0, f64::max)
        })
        .fold(0.0, f64::max);
    let fastest_agent_mps = fastest_limit_mps * flowsim::traffic::demand::MAX_SPEED_FACTOR;
    assert!(
        fastest_limit_mps > 36.0,
        "the 130 km/h motorway: {fastest_limit_mps}"
    );
    assert!(
        fastest_agent_mps < bev::SPEED_SCALE_MPS,
        "{fastest_agent_mps} m/s saturates at {} m/s",
        bev::SPEED_SCALE_MPS
    );
    assert!(bev::speed_value(fastest_agent_mps) < bev::speed_value(bev::SPEED_SCALE_MPS));
}

#[test]
fn a_light_line_shows_the_signal_of_the_link_the_route_takes() {
    // A signalized lane with two links; a state (as a real OSM net's program can have) that
    // holds one of them on red while the other goes.
    let mut found = None;
    'scan: for s in flowsim::scenario::list(&root()).expect("catalog") {
        let map = Map::load(&s.net_path(&root())).expect("map");
        for line in map.stop_lines() {
            let Some(tl) = line.tl.clone() else { continue };
            let conns: Vec<_> = map
                .outgoing(line.lane)
                .filter(|c| c.link_index.is_some())
                .cloned()
                .collect();
            if let Some(b) = conns.iter().find(|b| b.link_index != conns[0].link_index) {
                let n = link_count(&map, &tl);
                let mut state: Vec<char> = vec!['G'; n];
                state[conns[0].link_index.expect("index") as usize] = 'r';
                let state: String = state.into_iter().collect();
                found = Some((
                    s.name.clone(),
                    line.lane,
                    conns[0].clone(),
                    b.clone(),
                    state,
                    tl,
                ));
                break 'scan;
            }
        }
    }
    let (name, lane, red, green, state, tl) = found.expect("a lane with two signalled links");
    let (_, map) = load(&name);
    let spec = RasterSpec::SMALL;
    for (taken, expected) in [
        (&red, bev::LIGHT_RED_VALUE),
        (&green, bev::LIGHT_GREEN_VALUE),
    ] {
        let route = [lane, taken.via.unwrap_or(taken.to_lane)];
        let layers = StaticLayers::build(&map, &route, spec, 0);
        let line = map
            .stop_lines()
            .into_iter()
            .find(|l| l.lane == lane)
            .expect("line");
        let (_, _, link) = layers
            .light_points()
            .into_iter()
            .filter(|(_, t, _)| *t == tl)
            .min_by(|a, b| {
                (a.0 - line.center)
                    .norm()
                    .total_cmp(&(b.0 - line.center).norm())
            })
            .expect("this lane's light line");
        assert_eq!(link, taken.link_index.expect("index") as usize, "{name}");
        let h = line.heading_rad;
        let ego = Pose2 {
            x_m: line.center.x - h.cos() * 15.0,
            y_m: line.center.y - h.sin() * 15.0,
            heading_rad: h,
        };
        let lights = [LightState {
            tl_id: tl.clone(),
            state: state.clone(),
        }];
        let mut out = Bev::new(spec);
        render(&layers, &frame(ego, &[], &lights), &mut out);
        let px = flowsim::bev::PixelFromWorld::new(ego, spec)
            .apply(line.center - v2(h.cos(), h.sin()) * 0.5);
        assert_eq!(
            out.at(bev::CH_REGULATIONS, px.1 as usize, px.0 as usize),
            expected,
            "{name}: the route takes link {:?} in phase {state}",
            taken.link_index
        );
    }
}

/// Where the drivable area's edge crosses half the lane's value along the raster row through
/// the ego, left of it (column, interpolated between the two pixels around the crossing).
fn left_edge_col(out: &Bev, lane_value: u8) -> f64 {
    let size = out.spec.size_px;
    let row = size / 2;
    let half = f64::from(lane_value) / 2.0;
    let at = |c: usize| f64::from(out.at(bev::CH_DRIVABLE, row, c));
    // From the ego's column leftwards, to the first pixel under half the value.
    let mut c = size / 2;
    while c > 0 && at(c - 1) >= half {
        c -= 1;
    }
    assert!(c > 0, "no edge left of the ego");
    let (inside, outside) = (at(c), at(c - 1));
    // Pixel centres are at c + 0.5 and c - 0.5.
    (c as f64 - 0.5) + (half - outside) / (inside - outside)
}

/// The edge a planner must place itself against: with coverage edges, the drivable area's edge
/// in the raster moves with the ego's lateral offset in steps of a quarter metre, to within a
/// tenth of a pixel at 1 m/px; snapped edges jump by whole pixels. Measured on a straight
/// street and in a roundabout, printed for the note.
#[test]
fn coverage_edges_follow_quarter_metre_offsets_and_snapped_edges_do_not() {
    for (name, at_m) in [("parma_street_01", 60.0), ("parma_roundabout_03", 0.0)] {
        let (s, map) = load(name);
        let ic = &s.initial_conditions[0];
        let route = EgoRoute::new(&map, &s.route(&ic.route).expect("route").edges).expect("route");
        // In the roundabout: the first point of the route inside the ring.
        let at_m = if at_m > 0.0 {
            at_m
        } else {
            let ring: Vec<_> = map
                .roundabouts
                .iter()
                .flat_map(|r| r.edges.clone())
                .collect();
            (0..route.length_m() as usize)
                .map(|s| s as f64)
                .find(|s| {
                    let p = route.centerline.point_at(*s);
                    map.lanes
                        .iter()
                        .filter(|l| ring.contains(&l.edge))
                        .any(|l| l.drivable_polygon().contains(p))
                })
                .expect("the route enters the ring")
                + 5.0
        };
        let p = route.centerline.point_at(at_m);
        let h = route.centerline.heading_at(at_m);
        let left = v2(-h.sin(), h.cos());
        let mut worst = Vec::new();
        for edges in [bev::RasterEdges::Snapped, bev::RasterEdges::Coverage] {
            let spec = RasterSpec {
                edges,
                ..RasterSpec::SMALL
            };
            let layers = StaticLayers::build(&map, &route.lanes.lanes, spec, 0);
            let lane_value = {
                let mut out = Bev::new(spec);
                render(
                    &layers,
                    &frame(
                        Pose2 {
                            x_m: p.x,
                            y_m: p.y,
                            heading_rad: h,
                        },
                        &[],
                        &[],
                    ),
                    &mut out,
                );
                out.at(bev::CH_DRIVABLE, spec.size_px / 2, spec.size_px / 2)
            };
            let mut cols = Vec::new();
            for k in 0..=8 {
                let offset_m = 0.25 * k as f64 - 1.0;
                let q = p + left * offset_m;
                let mut out = Bev::new(spec);
                render(
                    &layers,
                    &frame(
                        Pose2 {
                            x_m: q.x,
                            y_m: q.y,
                            heading_rad: h,
                        },
                        &[],
                        &[],
                    ),
                    &mut out,
                );
                cols.push((offset_m, left_edge_col(&out, lane_value)));
            }
            // Moving the ego left by d moves the edge right in the raster by d / m_per_px.
            let (o0, c0) = cols[4];
            let err = cols
                .iter()
                .map(|(o, c)| ((c - c0) - (o - o0) / spec.m_per_px).abs())
                .fold(0.0, f64::max);
            eprintln!(
                "{name} at {at_m:.0} m, {edges:?}: edge column against the ego's offset {:?}; worst error {err:.3} px",
                cols.iter()
                    .map(|(o, c)| format!("{o:+.2} m: {c:.2}"))
                    .collect::<Vec<_>>()
            );
            worst.push(err);
        }
        assert!(
            worst[1] < 0.1,
            "{name}: coverage edges off by {} px",
            worst[1]
        );
        assert!(
            worst[0] > 0.2,
            "{name}: snapped edges off by only {} px",
            worst[0]
        );
    }
}

/// `train --m-per-px 0.5` starts from the shipped model by spreading its stem over 2 x 2 finer
/// pixels, which computes the same only where the fine raster's 2 x 2 blocks average to the
/// coarse raster: with coverage edges, each pixel is the share of its area that a layer covers,
/// so they do, up to the byte's rounding and the resampling into the ego's frame. Measured on a
/// roundabout's ring, with no traffic (agents keep their conservative, not their area, coverage,
/// and regulation lines their depth in pixels).
#[test]
fn a_raster_at_half_the_pixel_size_averages_back_to_the_coarse_one() {
    let (s, map) = load("parma_roundabout_05");
    let ic = &s.initial_conditions[0];
    let route = EgoRoute::new(&map, &s.route(&ic.route).expect("route").edges).expect("route");
    let at_m = 0.5 * route.length_m();
    let p = route.centerline.point_at(at_m);
    let ego = Pose2 {
        x_m: p.x,
        y_m: p.y,
        heading_rad: route.centerline.heading_at(at_m),
    };
    let coarse = RasterSpec::SMALL;
    let fine = RasterSpec {
        size_px: 2 * coarse.size_px,
        m_per_px: coarse.m_per_px / 2.0,
        ..coarse
    };
    let draw = |spec: RasterSpec| {
        let layers = StaticLayers::build(&map, &route.lanes.lanes, spec, 0);
        let mut out = Bev::new(spec);
        render(&layers, &frame(ego, &[], &[]), &mut out);
        out
    };
    let (c, f) = (draw(coarse), draw(fine));
    let n = coarse.size_px;
    for ch in [bev::CH_DRIVABLE, bev::CH_ROUTE, bev::CH_REGULATIONS] {
        let (mut sum, mut worst, mut lit) = (0.0, 0f64, 0usize);
        for r in 0..n {
            for col in 0..n {
                let mean = [(0, 0), (0, 1), (1, 0), (1, 1)]
                    .iter()
                    .map(|(a, b)| f64::from(f.at(ch, 2 * r + a, 2 * col + b)))
                    .sum::<f64>()
                    / 4.0;
                let want = f64::from(c.at(ch, r, col));
                if want > 0.0 || mean > 0.0 {
                    lit += 1;
                    sum += (mean - want).abs();
                    worst = worst.max((mean - want).abs());
                }
            }
        }
        let mean_err = sum / lit.max(1) as f64;
        eprintln!(
            "channel {ch}: {lit} lit pixels, block mean against the coarse pixel: mean |error| {mean_err:.2}, worst {worst:.1} (of 255)"
        );
        // Regulation lines are drawn 1.5 pixels deep whatever the resolution, so that a
        // line stays visible: they are the one layer that the stem's spread does not carry over.
        if ch != bev::CH_REGULATIONS {
            assert!(lit > 1000, "channel {ch}: {lit} lit pixels");
            assert!(
                mean_err < 4.0,
                "channel {ch}: block means off the coarse raster by {mean_err:.2} on average"
            );
        }
    }
}
