//! Default speed limits where OSM has no `maxspeed`. netconvert's own typemap gives every road
//! type one speed worldwide (a trunk road 27.78 m/s, so a town whose main street is a trunk
//! road got highway traffic); a country's legal defaults by road type are closer. The country
//! comes from coarse boxes around the countries of the real extracts tried, like
//! [`super::driving`]; outside them netconvert's typemap stays.

use super::OsmData;

/// A country's default limits, km/h.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Defaults {
    pub country: &'static str,
    /// Roads in built-up areas: everything but trunk roads and motorways.
    pub urban_kmh: f64,
    /// Trunk roads: the limit outside built-up areas.
    pub rural_kmh: f64,
    pub motorway_kmh: f64,
}

const MPH: f64 = 1.609344;

/// (west, south, east, north), degrees.
type Box = (f64, f64, f64, f64);

/// A country's defaults and its boxes. The first box that holds the point decides, so the small
/// islands come before the mainlands.
const COUNTRIES: &[(Defaults, &[Box])] = &[
    (
        Defaults {
            country: "US Virgin Islands",
            urban_kmh: 20.0 * MPH,
            rural_kmh: 35.0 * MPH,
            motorway_kmh: 35.0 * MPH,
        },
        &[(-65.1, 17.6, -64.55, 18.45)],
    ),
    (
        Defaults {
            country: "Italy",
            urban_kmh: 50.0,
            rural_kmh: 110.0,
            motorway_kmh: 130.0,
        },
        &[(6.6, 36.6, 18.6, 47.1)],
    ),
    (
        Defaults {
            country: "United Kingdom",
            urban_kmh: 30.0 * MPH,
            rural_kmh: 60.0 * MPH,
            motorway_kmh: 70.0 * MPH,
        },
        &[(-6.5, 49.85, 1.8, 60.9), (-8.2, 54.0, -5.4, 55.4)],
    ),
    (
        Defaults {
            country: "Australia",
            urban_kmh: 50.0,
            rural_kmh: 100.0,
            motorway_kmh: 110.0,
        },
        &[(112.9, -43.7, 153.7, -10.0)],
    ),
    (
        Defaults {
            country: "United States",
            urban_kmh: 25.0 * MPH,
            rural_kmh: 55.0 * MPH,
            motorway_kmh: 65.0 * MPH,
        },
        &[(-125.0, 24.5, -66.9, 49.4)],
    ),
];

/// The defaults of the country that holds this point, if the table has it.
pub fn defaults_at(lon_deg: f64, lat_deg: f64) -> Option<Defaults> {
    COUNTRIES
        .iter()
        .find(|(_, boxes)| {
            boxes
                .iter()
                .any(|(w, s, e, n)| (*w..=*e).contains(&lon_deg) && (*s..=*n).contains(&lat_deg))
        })
        .map(|(d, _)| *d)
}

/// The default for one `highway` value, km/h; `None` for what is not a road for cars.
pub fn default_for(d: &Defaults, highway: &str) -> Option<f64> {
    let base = highway.strip_suffix("_link").unwrap_or(highway);
    match base {
        "motorway" => Some(d.motorway_kmh),
        "trunk" => Some(d.rural_kmh),
        "primary" | "secondary" | "tertiary" | "unclassified" | "residential" | "living_street"
        | "service" | "road" => Some(d.urban_kmh),
        _ => None,
    }
}

/// What [`fill_defaults`] did: the country, and how many ways of each type got its default.
#[derive(Debug, Clone, PartialEq)]
pub struct Filled {
    pub defaults: Defaults,
    /// (highway value, km/h, ways), sorted by highway value.
    pub by_type: Vec<(String, f64, usize)>,
}

impl Filled {
    /// One line for the `scenarios new` summary.
    pub fn describe(&self) -> String {
        if self.by_type.is_empty() {
            return format!(
                "speed limits: every road tags maxspeed (defaults of {} unused)",
                self.defaults.country
            );
        }
        let parts: Vec<String> = self
            .by_type
            .iter()
            .map(|(h, kmh, n)| format!("{h} {kmh:.0} km/h ({n} ways)"))
            .collect();
        format!(
            "speed limits: {}'s defaults where OSM has no maxspeed: {}",
            self.defaults.country,
            parts.join(", ")
        )
    }
}

/// Tags `maxspeed` (km/h) on every road of `data` that has none, from the defaults of the
/// country at (lon, lat); `None` (and nothing changed) where the table has no country there.
pub fn fill_defaults(data: &mut OsmData, lon_deg: f64, lat_deg: f64) -> Option<Filled> {
    let defaults = defaults_at(lon_deg, lat_deg)?;
    let mut counts: std::collections::BTreeMap<String, (f64, usize)> = Default::default();
    for way in data.ways.values_mut() {
        if way.tags.contains_key("maxspeed") {
            continue;
        }
        let Some(highway) = way.tags.get("highway").cloned() else {
            continue;
        };
        let Some(kmh) = default_for(&defaults, &highway) else {
            continue;
        };
        // netconvert reads a bare number as km/h.
        way.tags.insert(
            "maxspeed".to_owned(),
            format!("{}", (kmh * 100.0).round() / 100.0),
        );
        counts.entry(highway).or_insert((kmh, 0)).1 += 1;
    }
    Some(Filled {
        defaults,
        by_type: counts
            .into_iter()
            .map(|(h, (kmh, n))| (h, kmh, n))
            .collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_country_at_a_point_gives_its_limits_by_road_type() {
        let parma = defaults_at(10.33, 44.80).expect("Italy");
        assert_eq!(parma.country, "Italy");
        assert_eq!(default_for(&parma, "residential"), Some(50.0));
        assert_eq!(default_for(&parma, "trunk"), Some(110.0));
        assert_eq!(default_for(&parma, "motorway_link"), Some(130.0));
        assert_eq!(default_for(&parma, "footway"), None);
        // Frederiksted, St Croix: the island's 20 mph in town, not the mainland's.
        let vi = defaults_at(-64.88, 17.71).expect("US Virgin Islands");
        assert_eq!(vi.country, "US Virgin Islands");
        assert!((default_for(&vi, "trunk").expect("trunk") - 56.327).abs() < 1e-3);
        assert_eq!(
            defaults_at(-122.33, 47.6).map(|d| d.country),
            Some("United States")
        );
        assert_eq!(
            defaults_at(-0.09, 51.5).map(|d| d.country),
            Some("United Kingdom")
        );
        assert_eq!(
            defaults_at(115.75, -32.05).map(|d| d.country),
            Some("Australia")
        );
        // Where the table has no country, netconvert's typemap stays.
        assert_eq!(defaults_at(2.35, 48.85), None);
    }
}
