//! Which side traffic drives on, from where an extract lies. OSM rarely tags it on the roads, so
//! the answer comes from coarse boxes around the countries that drive on the left; borders are
//! approximate (`scenarios new --lefthand yes|no` overrides the guess).

/// (name, west, south, east, north) in degrees.
const LEFT_HAND: &[(&str, f64, f64, f64, f64)] = &[
    ("Great Britain (south coast)", -6.5, 49.85, 1.0, 51.0),
    ("Great Britain", -8.7, 51.0, 1.8, 60.9),
    ("Ireland", -10.7, 51.3, -5.4, 55.5),
    ("Channel Islands", -2.7, 49.15, -2.0, 49.75),
    ("Malta", 14.1, 35.8, 14.6, 36.1),
    ("Cyprus", 32.2, 34.5, 34.6, 35.7),
    ("Japan", 129.6, 30.9, 146.0, 45.6),
    ("Japan (Kyushu)", 128.6, 30.9, 129.6, 34.2),
    ("Japan (Okinawa)", 122.9, 24.0, 128.4, 28.5),
    ("Hong Kong", 113.8, 22.1, 114.5, 22.55),
    ("Macau", 113.5, 22.1, 113.6, 22.22),
    ("Australia", 112.9, -43.7, 153.7, -10.0),
    ("New Zealand", 165.8, -47.4, 178.7, -34.3),
    ("Papua New Guinea", 141.0, -11.7, 156.0, -1.0),
    ("Fiji", 176.8, -19.2, 180.0, -16.0),
    ("Indonesia and Malaysia", 95.0, -11.0, 141.0, 4.5),
    ("Malaysia (Sabah)", 115.0, 4.5, 119.3, 7.4),
    ("Malaysia and Singapore", 99.6, 1.2, 104.5, 6.7),
    ("Thailand", 99.7, 5.6, 102.0, 20.5),
    ("India, Bangladesh and Sri Lanka", 68.1, 5.9, 92.7, 27.0),
    ("Pakistan and northern India", 68.1, 27.0, 80.5, 35.5),
    ("Nepal, Bhutan and north-east India", 80.5, 27.0, 92.7, 28.4),
    ("Pakistan (Balochistan)", 63.3, 24.0, 68.1, 30.0),
    ("Southern Africa", 16.4, -35.0, 41.0, -17.5),
    ("Zambia, Malawi and Mozambique", 22.0, -17.5, 41.0, -8.2),
    ("Kenya, Uganda and Tanzania", 31.0, -11.8, 41.9, 4.6),
    ("Guyana and Suriname", -61.4, 1.1, -54.0, 8.6),
    ("Jamaica", -78.4, 17.7, -76.2, 18.6),
    ("The Bahamas", -79.3, 20.9, -72.7, 27.3),
    ("Cayman Islands", -81.5, 19.2, -79.7, 19.8),
    ("Virgin Islands", -65.1, 17.6, -64.2, 18.8),
    ("Anguilla", -63.2, 18.1, -62.9, 18.3),
    ("Saint Kitts and Nevis", -62.9, 17.0, -62.5, 17.5),
    ("Antigua and Barbuda", -62.0, 16.9, -61.6, 17.8),
    ("Dominica", -61.5, 15.2, -61.2, 15.7),
    ("Saint Lucia", -61.1, 13.7, -60.8, 14.1),
    ("Saint Vincent", -61.5, 12.5, -61.1, 13.4),
    ("Grenada", -61.8, 11.9, -61.5, 12.6),
    ("Barbados", -59.7, 13.0, -59.4, 13.4),
    ("Trinidad and Tobago", -61.95, 10.0, -60.5, 11.4),
    ("Bermuda", -64.9, 32.2, -64.6, 32.4),
];

/// The left-hand-traffic region that holds this point, if any.
pub fn left_hand_region(lon_deg: f64, lat_deg: f64) -> Option<&'static str> {
    LEFT_HAND
        .iter()
        .find(|(_, w, s, e, n)| (*w..=*e).contains(&lon_deg) && (*s..=*n).contains(&lat_deg))
        .map(|(name, ..)| *name)
}

/// What OSM says where it says it: the `driving_side` of the roads that tag one, the most
/// common value (`left` or `right`).
pub fn tagged_side(data: &super::OsmData) -> Option<&str> {
    let (mut left, mut right) = (0, 0);
    for w in data.ways.values() {
        match w.tags.get("driving_side").map(String::as_str) {
            Some("left") => left += 1,
            Some("right") => right += 1,
            _ => {}
        }
    }
    match (left, right) {
        (0, 0) => None,
        (l, r) if l > r => Some("left"),
        _ => Some("right"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_regions_hold_the_cities_that_drive_on_the_left_and_not_their_neighbours() {
        for (lon, lat) in [
            (-0.13, 51.51),   // London
            (-6.26, 53.35),   // Dublin
            (115.86, -31.95), // Perth
            (139.69, 35.69),  // Tokyo
            (-64.88, 17.71),  // Frederiksted
            (28.05, -26.2),   // Johannesburg
            (77.21, 28.61),   // Delhi
            (100.5, 13.75),   // Bangkok
        ] {
            assert!(left_hand_region(lon, lat).is_some(), "{lon},{lat}");
        }
        for (lon, lat) in [
            (10.33, 44.8),   // Parma
            (1.86, 50.95),   // Calais
            (1.08, 49.92),   // Dieppe
            (129.04, 35.1),  // Busan
            (-122.33, 47.6), // Seattle
            (-61.53, 16.24), // Guadeloupe
            (121.0, 14.6),   // Manila
        ] {
            assert!(left_hand_region(lon, lat).is_none(), "{lon},{lat}");
        }
    }
}
