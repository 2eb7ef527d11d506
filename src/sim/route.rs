//! The ego's route as the episode uses it: lanes, a centreline for progress and steering, speed
//! limits along it, and the corridor that decides out-of-route.
use crate::geom::{Band, Polygon, Polyline, Vec2};
use crate::map::{EdgeFunction, LaneRoute, Map};

/// How far outside its route lanes (beyond their edges) the ego's centre may stray before the
/// episode ends as out-of-route.
pub const OUT_OF_ROUTE_MARGIN_M: f64 = 1.0;

#[derive(Debug, Clone)]
pub struct EgoRoute {
    pub edges: Vec<String>,
    pub lanes: LaneRoute,
    pub centerline: Polyline,
    /// (start arc length, speed limit) for each lane on the centreline, in order.
    pub speed_limits: Vec<(f64, f64)>,
    /// The lanes the centreline follows, each with its start arc length.
    pub driven: Vec<(crate::map::LaneId, f64)>,
    /// Lane changes within an edge: each lane moved onto (across two lanes, both), and the arc
    /// length where its edge ends.
    pub lane_changes: Vec<(crate::map::LaneId, f64)>,
    /// Every vehicle lane of the route's normal edges and the route's internal lanes, widened
    /// by the margin on each side.
    corridor: Vec<Band>,
    /// The outlines of the junctions the route crosses: inside a junction all of its area is
    /// road, and a car that cuts a corner over a neighbouring connection's lane (on real
    /// junctions, by a few centimetres past the margin) has not left its route.
    junction_areas: Vec<Polygon>,
}

impl EgoRoute {
    pub fn new(map: &Map, edges: &[String]) -> Result<EgoRoute, String> {
        let lanes = map
            .route_via(edges)
            .map_err(|cause| format!("route {edges:?}: {cause}"))?;
        // Before a lane change the car is still on the earlier lane; the centreline follows the
        // lane it ends up on.
        let driven: Vec<_> = lanes
            .lanes
            .iter()
            .enumerate()
            .filter(|(i, l)| {
                lanes
                    .lanes
                    .get(i + 1)
                    .is_none_or(|n| map.lane(*n).edge != map.lane(**l).edge)
            })
            .map(|(_, l)| *l)
            .collect();
        // Where the route changes lanes within an edge, the centreline moves across over most of
        // the edge (not in a step at its start, which no car can follow).
        let mut shapes: Vec<Polyline> = Vec::new();
        let mut speed_limits = Vec::new();
        let mut driven_at = Vec::new();
        let mut lane_changes = Vec::new();
        let mut s = 0.0;
        for l in &driven {
            let lane = map.lane(*l);
            let first = lanes
                .lanes
                .iter()
                .copied()
                .find(|x| map.lane(*x).edge == lane.edge)
                .unwrap_or(*l);
            let shape = if first == *l {
                lane.shape.clone()
            } else {
                lane_change_path(&map.lane(first).shape, &lane.shape)
            };
            speed_limits.push((s, lane.speed_mps));
            driven_at.push((*l, s));
            s += shape.length_m();
            // Every lane moved onto, the ones crossed on the way included: each needs its gap.
            for x in lanes
                .lanes
                .iter()
                .filter(|x| map.lane(**x).edge == lane.edge)
                .skip(1)
            {
                lane_changes.push((*x, s));
            }
            shapes.push(shape);
        }
        let centerline = Polyline::concat(&shapes.iter().collect::<Vec<_>>());
        let mut corridor = Vec::new();
        for l in &lanes.lanes {
            let lane = map.lane(*l);
            let edge = map.edge(lane.edge);
            let members: Vec<_> = if edge.function == EdgeFunction::Normal {
                edge.lanes
                    .iter()
                    .copied()
                    .filter(|x| map.lane(*x).for_vehicles)
                    .collect()
            } else {
                vec![*l]
            };
            for m in members {
                let ml = map.lane(m);
                corridor.push(Band::new(
                    ml.shape.clone(),
                    ml.width_m / 2.0 + OUT_OF_ROUTE_MARGIN_M,
                ));
            }
        }
        let mut junction_areas = Vec::new();
        for j in &map.junctions {
            if let Some(shape) = &j.shape
                && j.int_lanes.iter().any(|l| lanes.lanes.contains(l))
            {
                junction_areas.push(shape.clone());
            }
        }
        Ok(EgoRoute {
            edges: edges.to_vec(),
            lanes,
            centerline,
            speed_limits,
            driven: driven_at,
            lane_changes,
            corridor,
            junction_areas,
        })
    }

    pub fn length_m(&self) -> f64 {
        self.centerline.length_m()
    }

    /// The route's elevation at arc length `s_m`, from the lane the centreline follows there
    /// (0 on a flat net).
    pub fn elevation_at(&self, map: &Map, s_m: f64) -> f64 {
        let i = self
            .driven
            .partition_point(|(_, s0)| *s0 <= s_m)
            .saturating_sub(1);
        let Some((lane, s0)) = self.driven.get(i) else {
            return 0.0;
        };
        let lane = map.lane(*lane);
        // A lane-change path is about as long as the lane it ends on; scale to be sure.
        let end = self
            .driven
            .get(i + 1)
            .map_or(self.length_m(), |(_, s1)| *s1);
        let along = if end > *s0 {
            (s_m - s0) / (end - s0) * lane.shape.length_m()
        } else {
            0.0
        };
        lane.elevation_at(along)
    }

    /// The level the ego drives on at `s_m`.
    pub fn level_at(&self, map: &Map, s_m: f64) -> i32 {
        crate::map::level_at(self.elevation_at(map, s_m))
    }

    /// The raster's static layers of this route on the level it drives at `s_m`: what the
    /// planner, `run`'s recording and `bev render` draw the episode's map from.
    pub fn layers_at(
        &self,
        map: &Map,
        spec: crate::bev::RasterSpec,
        s_m: f64,
    ) -> crate::bev::StaticLayers {
        crate::bev::StaticLayers::build(map, &self.lanes.lanes, spec, self.level_at(map, s_m))
    }

    pub fn speed_limit_at(&self, s_m: f64) -> f64 {
        let i = self
            .speed_limits
            .partition_point(|(s0, _)| *s0 <= s_m)
            .saturating_sub(1);
        self.speed_limits.get(i).map_or(13.9, |(_, v)| *v)
    }

    pub fn contains(&self, p: Vec2) -> bool {
        self.corridor.iter().any(|b| b.contains(p))
            || self.junction_areas.iter().any(|j| j.contains(p))
    }

    /// How far `p` lies outside the corridor, m (negative inside; at most 0 inside a junction
    /// the route crosses).
    pub fn beyond_m(&self, p: Vec2) -> f64 {
        let lanes = self
            .corridor
            .iter()
            .map(|b| b.beyond_m(p))
            .fold(f64::INFINITY, f64::min);
        if self.junction_areas.iter().any(|j| j.contains(p)) {
            lanes.min(0.0)
        } else {
            lanes
        }
    }
}

impl EgoRoute {
    /// The tightest curvature along the centreline, |1/m| as the heading change over
    /// [`TIGHTEST_HALF_M`] either side, sampled every metre, and where it is: what a car that
    /// steers to at most [`crate::protocol::KAPPA_MAX_PER_M`] must follow, give or take what
    /// the lane's width lets it cut.
    pub fn tightest_curvature(&self) -> (f64, f64) {
        let len = self.length_m();
        let mut best = (0.0, 0.0);
        let mut s = 0.0;
        while s <= len {
            let k = self.centerline.curvature_at(s, TIGHTEST_HALF_M).abs();
            if k > best.0 {
                best = (k, s);
            }
            s += 1.0;
        }
        best
    }
}

/// Half the window of [`EgoRoute::tightest_curvature`]: a corner's curvature over 10 m of
/// centreline, not the kinks between the short segments of a junction's internal lanes.
pub const TIGHTEST_HALF_M: f64 = 5.0;

/// One endpoint of `map routes`: a scenario's entry or exit, its edge and that edge's lanes.
#[derive(Debug, Clone, serde::Serialize)]
pub struct EndpointListing {
    pub id: String,
    pub edge: String,
    pub lanes: Vec<String>,
    /// Why the edge cannot be an endpoint (not in the net, no car lane), if it cannot.
    pub error: Option<String>,
}

/// One route of `map routes`.
#[derive(Debug, Clone, serde::Serialize)]
pub struct RouteListing {
    pub id: String,
    pub entry: String,
    pub exit: String,
    pub edges: Vec<String>,
    /// The lanes the ego drives, internal junction lanes included.
    pub lanes: Vec<String>,
    pub length_m: f64,
    /// The tightest curvature on the route ([`EgoRoute::tightest_curvature`]) and where.
    pub tightest_kappa_per_m: f64,
    pub tightest_at_m: f64,
    /// Why the route cannot be driven, if it cannot.
    pub error: Option<String>,
}

/// `map routes`: a scenario's entries, exits and routes on its net, and the other
/// entry-to-exit routes the net has (edges where traffic can enter and leave, the shortest lane
/// route between them).
#[derive(Debug, Clone, serde::Serialize)]
pub struct RoutesListing {
    pub scenario: String,
    pub entries: Vec<EndpointListing>,
    pub exits: Vec<EndpointListing>,
    pub routes: Vec<RouteListing>,
    /// Entry-to-exit routes of the net that no route of the scenario drives.
    pub unlisted: Vec<RouteListing>,
    /// The car's curvature limit.
    pub kappa_max_per_m: f64,
}

impl RoutesListing {
    /// What is wrong with the scenario's routes: one that does not resolve, and one whose
    /// tightest curve needs more curvature than the car has.
    pub fn warnings(&self) -> Vec<String> {
        let mut out = Vec::new();
        for r in &self.routes {
            match &r.error {
                Some(e) => out.push(format!("route {}: {e}", r.id)),
                None if r.tightest_kappa_per_m > self.kappa_max_per_m => out.push(format!(
                    "route {} needs {:.3} 1/m at {:.0} m, more than the car's {} 1/m",
                    r.id, r.tightest_kappa_per_m, r.tightest_at_m, self.kappa_max_per_m
                )),
                None => {}
            }
        }
        out
    }

    pub fn of(scenario: &crate::scenario::Scenario, map: &Map) -> Self {
        let endpoint = |p: &crate::scenario::Endpoint| {
            let (lanes, error) = match map.edge_by_name(&p.edge) {
                None => (
                    Vec::new(),
                    Some(format!("edge {:?} is not in the net", p.edge)),
                ),
                Some(e) => {
                    let lanes: Vec<String> = map
                        .edge(e)
                        .lanes
                        .iter()
                        .filter(|l| map.lane(**l).for_vehicles)
                        .map(|l| map.lane(*l).sumo_id.clone())
                        .collect();
                    let error = lanes
                        .is_empty()
                        .then(|| format!("edge {:?} has no lane that cars may use", p.edge));
                    (lanes, error)
                }
            };
            EndpointListing {
                id: p.id.clone(),
                edge: p.edge.clone(),
                lanes,
                error,
            }
        };
        let listing =
            |id: String, entry: String, exit: String, edges: &[String]| match EgoRoute::new(
                map, edges,
            ) {
                Ok(r) => {
                    let (k, at) = r.tightest_curvature();
                    RouteListing {
                        id,
                        entry,
                        exit,
                        edges: edges.to_vec(),
                        lanes: r
                            .lanes
                            .lanes
                            .iter()
                            .map(|l| map.lane(*l).sumo_id.clone())
                            .collect(),
                        length_m: r.length_m(),
                        tightest_kappa_per_m: k,
                        tightest_at_m: at,
                        error: None,
                    }
                }
                Err(e) => RouteListing {
                    id,
                    entry,
                    exit,
                    edges: edges.to_vec(),
                    lanes: Vec::new(),
                    length_m: 0.0,
                    tightest_kappa_per_m: 0.0,
                    tightest_at_m: 0.0,
                    error: Some(e),
                },
            };
        let routes: Vec<RouteListing> = scenario
            .routes
            .iter()
            .map(|r| listing(r.id.clone(), r.entry.clone(), r.exit.clone(), &r.edges))
            .collect();
        let driven: std::collections::BTreeSet<&[String]> =
            scenario.routes.iter().map(|r| r.edges.as_slice()).collect();
        let unlisted = map
            .all_routes()
            .iter()
            .map(|(e, x, r)| {
                (
                    map.edge(*e).sumo_id.clone(),
                    map.edge(*x).sumo_id.clone(),
                    map.route_edges(r),
                )
            })
            .filter(|(_, _, edges)| !driven.contains(edges.as_slice()))
            .map(|(e, x, edges)| listing(String::new(), e, x, &edges))
            .collect();
        Self {
            scenario: scenario.name.clone(),
            entries: scenario.entries.iter().map(endpoint).collect(),
            exits: scenario.exits.iter().map(endpoint).collect(),
            routes,
            unlisted,
            kappa_max_per_m: crate::protocol::KAPPA_MAX_PER_M,
        }
    }
}

/// A path from lane `from` to the parallel lane `to` of the same edge: on `from` for the first
/// 15% of the edge, across over the next 60% (at most 60 m) with a smoothstep, then on `to`.
pub fn lane_change_path(from: &Polyline, to: &Polyline) -> Polyline {
    let (len_from, len_to) = (from.length_m(), to.length_m());
    let start = 0.15 * len_from;
    let across = (0.6 * len_from).clamp(1e-6, 60.0);
    let n = (len_from.ceil() as usize).max(2);
    let pts = (0..=n)
        .map(|i| {
            let s = len_from * i as f64 / n as f64;
            let t = ((s - start) / across).clamp(0.0, 1.0);
            let w = t * t * (3.0 - 2.0 * t);
            from.point_at(s) * (1.0 - w) + to.point_at(s / len_from * len_to) * w
        })
        .collect();
    Polyline::new(pts)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::v2;

    #[test]
    fn a_lane_change_path_moves_across_gently_and_ends_on_the_target_lane() {
        let from = Polyline::new(vec![v2(0.0, 0.0), v2(100.0, 0.0)]);
        let to = Polyline::new(vec![v2(0.0, 3.2), v2(100.0, 3.2)]);
        let path = lane_change_path(&from, &to);
        assert_eq!(path.points.first().copied(), Some(v2(0.0, 0.0)));
        assert!((path.points.last().expect("end") - v2(100.0, 3.2)).norm() < 1e-9);
        // Across 3.2 m over 60 m: the steepest heading of a smoothstep is 1.5 x 3.2 / 60.
        let steepest = path
            .points
            .windows(2)
            .map(|w| ((w[1].y - w[0].y) / (w[1].x - w[0].x)).atan())
            .fold(0.0, f64::max);
        assert!(
            (steepest - (1.5f64 * 3.2 / 60.0).atan()).abs() < 0.005,
            "{steepest}"
        );
        assert_eq!(path.point_at(10.0).y, 0.0, "still on the first lane");
    }
}
