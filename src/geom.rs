//! Planar geometry in SUMO's network frame (x east, y north, metres). Headings are radians,
//! counter-clockwise from +x.
use nalgebra::Vector2;

pub type Vec2 = Vector2<f64>;

pub fn v2(x: f64, y: f64) -> Vec2 {
    Vec2::new(x, y)
}

/// The unit vector along `heading_rad`: an ego frame's forward axis in the world.
pub fn heading_vec(heading_rad: f64) -> Vec2 {
    v2(heading_rad.cos(), heading_rad.sin())
}

/// The unit vector 90 degrees left of `heading_rad`: an ego frame's left axis in the world.
pub fn left_vec(heading_rad: f64) -> Vec2 {
    v2(-heading_rad.sin(), heading_rad.cos())
}

/// A position and a heading.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Pose2 {
    pub x_m: f64,
    pub y_m: f64,
    pub heading_rad: f64,
}

impl Pose2 {
    pub fn position(&self) -> Vec2 {
        v2(self.x_m, self.y_m)
    }

    /// A direction in this pose's frame (x forward, y left) as a world direction.
    pub fn world_from_ego_dir(&self, v_ego: Vec2) -> Vec2 {
        let (c, s) = (self.heading_rad.cos(), self.heading_rad.sin());
        v2(c * v_ego.x - s * v_ego.y, s * v_ego.x + c * v_ego.y)
    }

    /// A point in this pose's frame (x forward, y left) in the world frame.
    pub fn world_from_ego(&self, p_ego: Vec2) -> Vec2 {
        self.position() + self.world_from_ego_dir(p_ego)
    }

    /// A world direction in this pose's frame (x forward, y left).
    pub fn ego_from_world_dir(&self, v_world: Vec2) -> Vec2 {
        let (c, s) = (self.heading_rad.cos(), self.heading_rad.sin());
        v2(
            c * v_world.x + s * v_world.y,
            -s * v_world.x + c * v_world.y,
        )
    }

    /// A world point in this pose's frame (x forward, y left).
    pub fn ego_from_world(&self, p_world: Vec2) -> Vec2 {
        self.ego_from_world_dir(p_world - self.position())
    }
}

/// Where a point falls along a polyline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frenet {
    /// Arc length of the closest point, metres from the start.
    pub s_m: f64,
    /// Signed lateral offset, metres: positive to the left of the direction of travel.
    pub d_m: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Polyline {
    pub points: Vec<Vec2>,
    /// Cumulative arc length at each point.
    cum_m: Vec<f64>,
}

impl Polyline {
    pub fn new(points: Vec<Vec2>) -> Self {
        let mut cum_m = Vec::with_capacity(points.len());
        let mut acc = 0.0;
        for (i, p) in points.iter().enumerate() {
            if i > 0 {
                acc += (p - points[i - 1]).norm();
            }
            cum_m.push(acc);
        }
        Self { points, cum_m }
    }

    pub fn length_m(&self) -> f64 {
        self.cum_m.last().copied().unwrap_or(0.0)
    }

    /// The point at arc length `s_m`, clamped to the ends.
    pub fn point_at(&self, s_m: f64) -> Vec2 {
        let (i, t) = self.segment_at(s_m);
        if i + 1 >= self.points.len() {
            return self.points.last().copied().unwrap_or_else(Vec2::zeros);
        }
        self.points[i] + (self.points[i + 1] - self.points[i]) * t
    }

    /// Heading of the segment at arc length `s_m`.
    pub fn heading_at(&self, s_m: f64) -> f64 {
        let (i, _) = self.segment_at(s_m);
        let i = i.min(self.points.len().saturating_sub(2));
        if self.points.len() < 2 {
            return 0.0;
        }
        let d = self.points[i + 1] - self.points[i];
        d.y.atan2(d.x)
    }

    /// Signed curvature at `s_m` (positive left), from the heading change over `half_m` either
    /// side, 1/m.
    pub fn curvature_at(&self, s_m: f64, half_m: f64) -> f64 {
        wrap_angle(self.heading_at(s_m + half_m) - self.heading_at(s_m - half_m)) / (2.0 * half_m)
    }

    pub fn segment_at(&self, s_m: f64) -> (usize, f64) {
        let n = self.points.len();
        if n < 2 {
            return (0, 0.0);
        }
        let s = s_m.clamp(0.0, self.length_m());
        let i = self
            .cum_m
            .partition_point(|c| *c <= s)
            .saturating_sub(1)
            .min(n - 2);
        let seg = self.cum_m[i + 1] - self.cum_m[i];
        let t = if seg > 0.0 {
            (s - self.cum_m[i]) / seg
        } else {
            0.0
        };
        (i, t)
    }

    /// The closest point's arc length and the signed lateral offset.
    pub fn project(&self, p: Vec2) -> Frenet {
        let mut best = (f64::INFINITY, 0.0, 0.0);
        for i in 0..self.points.len().saturating_sub(1) {
            let (a, b) = (self.points[i], self.points[i + 1]);
            let ab = b - a;
            let len2 = ab.norm_squared();
            let t = if len2 > 0.0 {
                ((p - a).dot(&ab) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let q = a + ab * t;
            let dist = (p - q).norm();
            if dist < best.0 {
                let side = ab.x * (p - a).y - ab.y * (p - a).x;
                best = (
                    dist,
                    self.cum_m[i] + t * len2.sqrt(),
                    if side >= 0.0 { dist } else { -dist },
                );
            }
        }
        Frenet {
            s_m: best.1,
            d_m: best.2,
        }
    }

    /// The polygon covering `width_m` around the line (left side forward, right side back).
    pub fn buffer(&self, width_m: f64) -> Polygon {
        let n = self.points.len();
        let half = width_m / 2.0;
        let mut left = Vec::with_capacity(n);
        let mut right = Vec::with_capacity(n);
        for i in 0..n {
            // The mean of the adjacent segment normals keeps the width at bends.
            let dir_in = if i > 0 {
                (self.points[i] - self.points[i - 1]).try_normalize(1e-12)
            } else {
                None
            };
            let dir_out = if i + 1 < n {
                (self.points[i + 1] - self.points[i]).try_normalize(1e-12)
            } else {
                None
            };
            let dir = match (dir_in, dir_out) {
                (Some(a), Some(b)) => (a + b).try_normalize(1e-12).unwrap_or(a),
                (Some(a), None) | (None, Some(a)) => a,
                (None, None) => v2(1.0, 0.0),
            };
            let normal = v2(-dir.y, dir.x);
            left.push(self.points[i] + normal * half);
            right.push(self.points[i] - normal * half);
        }
        right.reverse();
        left.extend(right);
        Polygon::new(left)
    }
}

/// A simple polygon (closed implicitly) with its bounding box.
#[derive(Debug, Clone, PartialEq)]
pub struct Polygon {
    pub points: Vec<Vec2>,
    pub min: Vec2,
    pub max: Vec2,
}

impl Polygon {
    pub fn new(points: Vec<Vec2>) -> Self {
        let mut min = v2(f64::INFINITY, f64::INFINITY);
        let mut max = v2(f64::NEG_INFINITY, f64::NEG_INFINITY);
        for p in &points {
            min = min.inf(p);
            max = max.sup(p);
        }
        Self { points, min, max }
    }

    /// Even-odd rule.
    pub fn contains(&self, p: Vec2) -> bool {
        if p.x < self.min.x || p.y < self.min.y || p.x > self.max.x || p.y > self.max.y {
            return false;
        }
        let mut inside = false;
        let n = self.points.len();
        let mut j = n.wrapping_sub(1);
        for i in 0..n {
            let (a, b) = (self.points[i], self.points[j]);
            if (a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x {
                inside = !inside;
            }
            j = i;
        }
        inside
    }

    /// Absolute area by the shoelace formula, square metres.
    pub fn area_m2(&self) -> f64 {
        let n = self.points.len();
        let mut acc = 0.0;
        for i in 0..n {
            let (a, b) = (self.points[i], self.points[(i + 1) % n]);
            acc += a.x * b.y - b.x * a.y;
        }
        acc.abs() / 2.0
    }
}

/// A vehicle's footprint: centre, heading, length and width.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrientedBox {
    pub center: Vec2,
    pub heading_rad: f64,
    pub length_m: f64,
    pub width_m: f64,
}

impl OrientedBox {
    /// Corners counter-clockwise from front-left.
    pub fn corners(&self) -> [Vec2; 4] {
        let f = heading_vec(self.heading_rad) * (self.length_m / 2.0);
        let l = left_vec(self.heading_rad) * (self.width_m / 2.0);
        [
            self.center + f + l,
            self.center - f + l,
            self.center - f - l,
            self.center + f - l,
        ]
    }
}

/// Parses SUMO's "x,y x,y ..." shape strings.
/// The third coordinate of each point of a SUMO shape, m: netconvert writes one where the net has
/// elevation (`--osm.layer-elevation`). Empty when no point has one.
pub fn parse_shape_z(text: &str) -> Vec<f64> {
    let z: Vec<Option<f64>> = text
        .split_whitespace()
        .map(|p| p.split(',').nth(2).and_then(|v| v.parse::<f64>().ok()))
        .collect();
    if z.iter().all(Option::is_none) {
        return Vec::new();
    }
    z.into_iter().map(|v| v.unwrap_or(0.0)).collect()
}

pub fn parse_shape(text: &str) -> Result<Vec<Vec2>, String> {
    text.split_whitespace()
        .map(|pair| {
            let mut it = pair.split(',');
            let x = it.next().and_then(|v| v.parse::<f64>().ok());
            let y = it.next().and_then(|v| v.parse::<f64>().ok());
            match (x, y) {
                (Some(x), Some(y)) => Ok(v2(x, y)),
                _ => Err(format!("bad shape point {pair:?}")),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn projection_gives_arc_length_and_signed_offset() {
        let line = Polyline::new(vec![v2(0.0, 0.0), v2(10.0, 0.0), v2(10.0, 10.0)]);
        assert_eq!(line.length_m(), 20.0);
        let f = line.project(v2(4.0, 1.5));
        assert!((f.s_m - 4.0).abs() < 1e-12 && (f.d_m - 1.5).abs() < 1e-12);
        let f = line.project(v2(11.0, 5.0));
        assert!(
            (f.s_m - 15.0).abs() < 1e-12 && (f.d_m + 1.0).abs() < 1e-12,
            "right of travel is negative: {f:?}"
        );
        assert_eq!(line.point_at(15.0), v2(10.0, 5.0));
        assert!((line.heading_at(15.0) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }

    #[test]
    fn buffer_polygon_has_the_lane_area() {
        let line = Polyline::new(vec![v2(0.0, 0.0), v2(100.0, 0.0)]);
        let poly = line.buffer(3.2);
        assert!((poly.area_m2() - 320.0).abs() < 1e-9);
        assert!(poly.contains(v2(50.0, 1.5)) && !poly.contains(v2(50.0, 1.7)));
    }

    #[test]
    fn box_corners() {
        let b = OrientedBox {
            center: v2(1.0, 2.0),
            heading_rad: std::f64::consts::FRAC_PI_2,
            length_m: 4.0,
            width_m: 2.0,
        };
        let c = b.corners();
        assert!((c[0] - v2(0.0, 4.0)).norm() < 1e-12, "{c:?}");
    }
}

impl OrientedBox {
    /// Separating-axis test: do the two boxes overlap (touching counts)?
    pub fn intersects(&self, other: &OrientedBox) -> bool {
        let a = self.corners();
        let b = other.corners();
        let axes = [
            heading_vec(self.heading_rad),
            left_vec(self.heading_rad),
            heading_vec(other.heading_rad),
            left_vec(other.heading_rad),
        ];
        axes.iter().all(|axis| {
            let (amin, amax) = project(&a, axis);
            let (bmin, bmax) = project(&b, axis);
            amax >= bmin && bmax >= amin
        })
    }
}

fn project(points: &[Vec2; 4], axis: &Vec2) -> (f64, f64) {
    points
        .iter()
        .map(|p| p.dot(axis))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        })
}

/// Wraps an angle to (-pi, pi].
pub fn wrap_angle(a: f64) -> f64 {
    a.sin().atan2(a.cos())
}

#[cfg(test)]
mod box_tests {
    use super::*;

    #[test]
    fn oriented_boxes_overlap_only_when_they_touch() {
        let a = OrientedBox {
            center: v2(0.0, 0.0),
            heading_rad: 0.0,
            length_m: 4.0,
            width_m: 2.0,
        };
        let mut b = OrientedBox {
            center: v2(4.1, 0.0),
            heading_rad: 0.0,
            length_m: 4.0,
            width_m: 2.0,
        };
        assert!(!a.intersects(&b));
        b.center.x = 3.9;
        assert!(a.intersects(&b));
        // Rotated 45 degrees, the corner reaches 2 + sqrt(2) ahead.
        b = OrientedBox {
            center: v2(3.6, 0.0),
            heading_rad: std::f64::consts::FRAC_PI_4,
            length_m: 2.0,
            width_m: 2.0,
        };
        assert!(!a.intersects(&b));
        b.center.x = 3.3;
        assert!(a.intersects(&b));
    }
}

/// The points within `half_m` of a polyline (round caps), with its bounding box for a quick
/// reject. A distance test rather than a buffered polygon: the buffer of a sharply bent line
/// folds over itself, and an even-odd point test reads the fold as outside.
#[derive(Debug, Clone)]
pub struct Band {
    pub line: Polyline,
    pub half_m: f64,
    lo: Vec2,
    hi: Vec2,
}

impl Band {
    pub fn new(line: Polyline, half_m: f64) -> Self {
        let b = Polygon::new(line.points.clone());
        let pad = v2(half_m, half_m);
        Band {
            lo: b.min - pad,
            hi: b.max + pad,
            line,
            half_m,
        }
    }

    pub fn contains(&self, p: Vec2) -> bool {
        p.x >= self.lo.x
            && p.y >= self.lo.y
            && p.x <= self.hi.x
            && p.y <= self.hi.y
            && self.line.project(p).d_m.abs() <= self.half_m
    }

    /// How far `p` lies beyond the band's edge (negative inside).
    pub fn beyond_m(&self, p: Vec2) -> f64 {
        self.line.project(p).d_m.abs() - self.half_m
    }

    /// Whether the band's bounding box meets the box `[lo, hi]`.
    pub fn meets(&self, lo: Vec2, hi: Vec2) -> bool {
        self.lo.x <= hi.x && self.lo.y <= hi.y && self.hi.x >= lo.x && self.hi.y >= lo.y
    }
}

impl Polyline {
    /// Like [`project`](Self::project), restricted to arc lengths in `[s_lo, s_hi]`: tracking
    /// progress along a route that passes near itself (a roundabout) must not jump.
    pub fn project_window(&self, p: Vec2, s_lo: f64, s_hi: f64) -> Frenet {
        let mut best = (f64::INFINITY, s_lo.max(0.0), 0.0);
        let n = self.points.len().saturating_sub(1);
        // Only the segments that overlap the window: from the one holding s_lo on.
        let first = self.cum_m.partition_point(|c| *c < s_lo).saturating_sub(1);
        for i in first..n {
            if self.cum_m[i] > s_hi {
                break;
            }
            if self.cum_m[i + 1] < s_lo {
                continue;
            }
            let (a, b) = (self.points[i], self.points[i + 1]);
            let ab = b - a;
            let len2 = ab.norm_squared();
            let seg = len2.sqrt();
            let t_lo = if seg > 0.0 {
                ((s_lo - self.cum_m[i]) / seg).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let t_hi = if seg > 0.0 {
                ((s_hi - self.cum_m[i]) / seg).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let t = if len2 > 0.0 {
                ((p - a).dot(&ab) / len2).clamp(t_lo, t_hi)
            } else {
                0.0
            };
            let q = a + ab * t;
            let dist = (p - q).norm();
            if dist < best.0 {
                let side = ab.x * (p - a).y - ab.y * (p - a).x;
                best = (
                    dist,
                    self.cum_m[i] + t * seg,
                    if side >= 0.0 { dist } else { -dist },
                );
            }
        }
        Frenet {
            s_m: best.1,
            d_m: best.2,
        }
    }

    /// The line lengthened by `m` straight ahead at both ends.
    pub fn extended(&self, m: f64) -> Polyline {
        let n = self.points.len();
        if n < 2 {
            return self.clone();
        }
        let mut pts = self.points.clone();
        let d0 = (pts[0] - pts[1])
            .try_normalize(1e-12)
            .unwrap_or_else(Vec2::zeros);
        let d1 = (pts[n - 1] - pts[n - 2])
            .try_normalize(1e-12)
            .unwrap_or_else(Vec2::zeros);
        pts[0] += d0 * m;
        pts[n - 1] += d1 * m;
        Polyline::new(pts)
    }

    /// Joins lines end to start, dropping a join point that repeats the previous end.
    pub fn concat(parts: &[&Polyline]) -> Polyline {
        let mut pts: Vec<Vec2> = Vec::new();
        for part in parts {
            for p in &part.points {
                if pts.last().is_none_or(|q| (q - p).norm() > 0.05) {
                    pts.push(*p);
                }
            }
        }
        Polyline::new(pts)
    }
}
