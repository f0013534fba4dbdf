//! Sweep grids: `--grid` specs (full factorial) and listed points, in a canonical order with a
//! stable index and `point_id` per point.

use super::SweepError;
use crate::dynamics::FrictionScheme;
use crate::evaluate::HotSetting;
use crate::scenario::Scenario;
use crate::units::{parse_quantity, Dimension, UnitSystem};
use sha2::{Digest, Sha256};

/// One point of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    /// Position in the grid's canonical order (0-based).
    pub index: usize,
    /// Friction scheme of the run.
    pub scheme: FrictionScheme,
    /// HOT amplitude, frequency and placement (SI).
    pub setting: HotSetting,
    /// Stable id: 16 hex digits of the SHA-256 of the inputs (independent of the index).
    pub id: String,
}

impl SweepPoint {
    /// A point at `index`, with its id computed from the inputs.
    pub fn new(index: usize, scheme: FrictionScheme, setting: HotSetting) -> SweepPoint {
        let key = format!(
            "{}|{:016x}|{:016x}|{:016x}",
            scheme.name(),
            setting.amplitude_n.to_bits(),
            setting.frequency_hz.to_bits(),
            setting.placement_m.to_bits()
        );
        SweepPoint {
            index,
            scheme,
            setting,
            id: short_hash(key.as_bytes()),
        }
    }
}

/// The points of a sweep and how they were described.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// The points in canonical order (`points[i].index == i`).
    pub points: Vec<SweepPoint>,
    /// Canonical description: SI value lists per dimension, or the listed points' source.
    pub description: String,
    /// 16 hex digits hashing every point id in order: equal ids mean the same sweep.
    pub id: String,
}

const DIMENSIONS: &str = "amplitude, frequency, placement, scheme";

impl Grid {
    /// A full-factorial grid from a spec such as
    /// `amplitude=10kN:40kN:4,frequency=10:25:4,placement=100:800:8,scheme=dr+dahl;coulomb`.
    ///
    /// Each dimension is a range `start:stop:count` (inclusive, evenly spaced) or a list
    /// `a;b;c`; values may carry units. Unset dimensions take the scenario's value. Values are
    /// sorted (schemes in [`FrictionScheme::ALL`] order), so equivalent specs give the same
    /// grid; the order is scheme outermost, then amplitude, frequency, placement innermost.
    pub fn factorial(spec: &str, scenario: &Scenario) -> Result<Grid, SweepError> {
        let mut schemes: Option<Vec<FrictionScheme>> = None;
        let mut values: [Option<Vec<f64>>; 3] = [None, None, None];
        for part in spec.split(',').map(str::trim).filter(|p| !p.is_empty()) {
            let (name, body) = part.split_once('=').ok_or_else(|| {
                bad(format!(
                    "`{part}` is not NAME=VALUES (dimensions: {DIMENSIONS})"
                ))
            })?;
            let name = name.trim().to_ascii_lowercase();
            let slot = match name.as_str() {
                "scheme" => None,
                "amplitude" => Some(0),
                "frequency" => Some(1),
                "placement" => Some(2),
                _ => {
                    return Err(bad(format!(
                        "unknown dimension `{name}` (dimensions: {DIMENSIONS})"
                    )))
                }
            };
            let taken = match slot {
                None => schemes.is_some(),
                Some(i) => values[i].is_some(),
            };
            if taken {
                return Err(bad(format!("dimension `{name}` is given twice")));
            }
            match slot {
                None => schemes = Some(parse_schemes(body)?),
                Some(i) => values[i] = Some(parse_values(&name, body)?),
            }
        }
        let schemes = schemes.unwrap_or_else(|| vec![scenario.friction.scheme]);
        let [a, f, d] = values;
        let a = a.unwrap_or_else(|| vec![scenario.hot.amplitude_n]);
        let f = f.unwrap_or_else(|| vec![scenario.hot.frequency_hz]);
        let d = d.unwrap_or_else(|| vec![scenario.hot.placement_from_bit_m]);
        let mut points = Vec::with_capacity(schemes.len() * a.len() * f.len() * d.len());
        for &scheme in &schemes {
            for &amplitude_n in &a {
                for &frequency_hz in &f {
                    for &placement_m in &d {
                        let setting = HotSetting {
                            amplitude_n,
                            frequency_hz,
                            placement_m,
                        };
                        points.push(SweepPoint::new(points.len(), scheme, setting));
                    }
                }
            }
        }
        let list = |v: &[f64]| {
            v.iter()
                .map(|x| format!("{x}"))
                .collect::<Vec<_>>()
                .join(";")
        };
        let description = format!(
            "scheme={},amplitude_N={},frequency_Hz={},placement_m={}",
            schemes
                .iter()
                .map(|s| s.name())
                .collect::<Vec<_>>()
                .join(";"),
            list(&a),
            list(&f),
            list(&d)
        );
        Ok(Grid::from_points(points, description))
    }

    /// A grid of the given points in the given order (listed sweeps: [`Grid::listed`]).
    pub fn from_points(points: Vec<SweepPoint>, description: String) -> Grid {
        let ids: Vec<&str> = points.iter().map(|p| p.id.as_str()).collect();
        let id = short_hash(ids.join(",").as_bytes());
        Grid {
            points,
            description,
            id,
        }
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether the grid has no points.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }
}

/// 16 hex digits of SHA-256.
pub(super) fn short_hash(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .take(8)
        .map(|b| format!("{b:02x}"))
        .collect()
}

fn bad(message: String) -> SweepError {
    SweepError::usage("--grid", message)
}

fn parse_schemes(body: &str) -> Result<Vec<FrictionScheme>, SweepError> {
    let mut out = Vec::new();
    for name in body.split(';') {
        let scheme = FrictionScheme::parse(name).ok_or_else(|| {
            bad(format!(
                "unknown friction scheme `{}` (schemes: {})",
                name.trim(),
                FrictionScheme::NAMES
            ))
        })?;
        if out.contains(&scheme) {
            return Err(bad(format!("scheme `{scheme}` is listed twice")));
        }
        out.push(scheme);
    }
    out.sort_by_key(|s| FrictionScheme::ALL.iter().position(|x| x == s));
    Ok(out)
}

/// The dimension, its lower bound and whether the bound itself is allowed.
fn dimension_of(name: &str) -> (Dimension, f64, bool) {
    match name {
        "amplitude" => (Dimension::Force, 0.0, true),
        "frequency" => (Dimension::Frequency, 0.0, false),
        _ => (Dimension::Length, 0.0, true),
    }
}

fn parse_values(name: &str, body: &str) -> Result<Vec<f64>, SweepError> {
    let (dimension, low, inclusive) = dimension_of(name);
    let quantity = |text: &str| {
        let v = parse_quantity(text, dimension, UnitSystem::Si)
            .map_err(|e| bad(format!("{name}: {e}")))?;
        if v < low || (!inclusive && v == low) {
            let rule = if inclusive { "at least" } else { "above" };
            return Err(bad(format!(
                "{name}: each value must be {rule} {low}, found `{}`",
                text.trim()
            )));
        }
        Ok(v)
    };
    let mut values = if body.contains(':') {
        let parts: Vec<&str> = body.split(':').collect();
        let [start, stop, count] = parts[..] else {
            return Err(bad(format!(
                "{name}: a range is start:stop:count, found `{body}`"
            )));
        };
        let (start, stop) = (quantity(start)?, quantity(stop)?);
        let count: usize = count
            .trim()
            .parse()
            .ok()
            .filter(|&c| (1..=100_000).contains(&c))
            .ok_or_else(|| {
                bad(format!(
                    "{name}: the count must be a whole number from 1 to 100000, found `{}`",
                    count.trim()
                ))
            })?;
        if count == 1 && start != stop {
            return Err(bad(format!(
                "{name}: a range of 1 value needs start = stop, found `{body}`"
            )));
        }
        if count > 1 && start >= stop {
            return Err(bad(format!(
                "{name}: a range needs start < stop, found `{body}`"
            )));
        }
        (0..count)
            .map(|i| {
                if i + 1 == count {
                    stop
                } else {
                    start + (stop - start) * i as f64 / (count - 1) as f64
                }
            })
            .collect()
    } else {
        body.split(';')
            .map(quantity)
            .collect::<Result<Vec<f64>, _>>()?
    };
    values.sort_by(f64::total_cmp);
    if let Some(w) = values.windows(2).find(|w| w[0] == w[1]) {
        return Err(bad(format!("{name}: the value {} is listed twice", w[0])));
    }
    Ok(values)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scenario() -> Scenario {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/well-xx1.toml");
        Scenario::from_path(&path).expect("well-xx1 loads")
    }

    #[test]
    fn factorial_order_ids_and_defaults() {
        let s = scenario();
        let g = Grid::factorial(
            "placement=100:400:4, amplitude=10kN;20kN, scheme=dr+dahl;coulomb",
            &s,
        )
        .unwrap();
        assert_eq!(g.len(), 16);
        assert_eq!(g.points[0].scheme, FrictionScheme::Coulomb);
        assert_eq!(
            g.points[0].setting,
            HotSetting {
                amplitude_n: 10e3,
                frequency_hz: 16.0,
                placement_m: 100.0
            }
        );
        assert_eq!(g.points[1].setting.placement_m, 200.0);
        assert_eq!(g.points[4].setting.amplitude_n, 20e3);
        assert_eq!(g.points[8].scheme, FrictionScheme::DrDahl);
        assert!(g
            .points
            .iter()
            .enumerate()
            .all(|(i, p)| p.index == i && p.id.len() == 16));
        assert_eq!(g.description, "scheme=coulomb;dr+dahl,amplitude_N=10000;20000,frequency_Hz=16,placement_m=100;200;300;400");
        let same = Grid::factorial(
            "amplitude=20000;10kN,scheme=coulomb;dr+dahl,placement=100;200;300;400",
            &s,
        )
        .unwrap();
        assert_eq!(same.id, g.id);
        let other = Grid::factorial("amplitude=20000;10kN", &s).unwrap();
        assert_ne!(other.id, g.id);
        assert_eq!(Grid::factorial("", &s).unwrap().len(), 1);
    }

    #[test]
    fn ranges_end_exactly_and_units_convert() {
        let v = parse_values("placement", "1000ft:1300ft:3").unwrap();
        assert_eq!(v.len(), 3);
        assert_eq!(
            v[2],
            parse_quantity("1300ft", Dimension::Length, UnitSystem::Si).unwrap()
        );
        assert_eq!(
            parse_values("frequency", "10:25:4").unwrap(),
            vec![10.0, 15.0, 20.0, 25.0]
        );
    }

    #[test]
    fn bad_specs_are_usage_errors() {
        let s = scenario();
        for (spec, needle) in [
            ("amp=1", "unknown dimension"),
            ("amplitude", "NAME=VALUES"),
            ("amplitude=1;1", "twice"),
            ("amplitude=1,amplitude=2", "given twice"),
            ("frequency=0;10", "above 0"),
            ("frequency=10:5:3", "start < stop"),
            ("frequency=10:20", "start:stop:count"),
            ("frequency=10:20:0", "count"),
            ("amplitude=20 kg", "kN"),
            ("scheme=stiction", "unknown friction scheme"),
        ] {
            let e = Grid::factorial(spec, &s).unwrap_err();
            assert!(e.is_usage(), "{spec}");
            assert!(e.to_string().contains(needle), "{spec}: {e}");
        }
    }
}
