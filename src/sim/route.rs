//! The ego's route as the episode uses it: lanes, a centreline for progress and steering, speed
//! limits along it, and the corridor that decides out-of-route.
use crate::geom::{Band, Polyline, Vec2};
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
    /// Lane changes within an edge: the lane moved to, and the arc length where its edge ends.
    pub lane_changes: Vec<(crate::map::LaneId, f64)>,
    /// Every vehicle lane of the route's normal edges and the route's internal lanes, widened
    /// by the margin on each side.
    corridor: Vec<Band>,
}

impl EgoRoute {
    pub fn new(map: &Map, edges: &[String]) -> Result<EgoRoute, String> {
        let (Some(first), Some(last)) = (
            edges.first().and_then(|e| map.edge_by_name(e)),
            edges.last().and_then(|e| map.edge_by_name(e)),
        ) else {
            return Err(format!("route {edges:?}: unknown first or last edge"));
        };
        let lanes = map.route(first, last).ok_or_else(|| {
            format!(
                "no lane route from {} to {}",
                edges[0],
                edges[edges.len() - 1]
            )
        })?;
        if map.route_edges(&lanes) != edges {
            return Err(format!(
                "route {edges:?} is not the shortest lane route on this map"
            ));
        }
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
            if first != *l {
                lane_changes.push((*l, s));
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
        Ok(EgoRoute {
            edges: edges.to_vec(),
            lanes,
            centerline,
            speed_limits,
            driven: driven_at,
            lane_changes,
            corridor,
        })
    }

    pub fn length_m(&self) -> f64 {
        self.centerline.length_m()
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
