//! Sweep grids: `--grid` specs (full factorial) and listed points, in a canonical order with a
//! stable index and `point_id` per point.

use super::{SweepError, SweepInput, SweepRow};
use crate::dynamics::FrictionScheme;
use crate::limits::{GRID_RANGE_VALUES, SWEEP_POINTS};
use crate::scenario::HotSetting;
use crate::scenario::{setting_value, Scenario};
use crate::units::{parse_quantity, UnitSystem};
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

impl SweepPoint {
    /// The point a sweep row's parameters give (index, scheme, amplitude, frequency,
    /// placement); an error when its id is not the row's `point_id` (an edited or corrupt
    /// row).
    pub fn of_row(row: &SweepRow) -> Result<SweepPoint, String> {
        let scheme = FrictionScheme::parse(&row.scheme).ok_or_else(|| {
            format!(
                "unknown friction scheme `{}` (schemes: {})",
                row.scheme,
                FrictionScheme::NAMES
            )
        })?;
        let setting = HotSetting {
            amplitude_n: row.amplitude_n,
            frequency_hz: row.frequency_hz,
            placement_m: row.placement_m,
            further_placements_m: Default::default(),
        };
        let point = SweepPoint::new(row.index, scheme, setting);
        if point.id != row.point_id {
            return Err(format!(
                "point_id {} does not match the row's parameters ({}, {} N, {} Hz, {} m give {}): the row was edited or is corrupt",
                row.point_id, row.scheme, row.amplitude_n, row.frequency_hz, row.placement_m, point.id
            ));
        }
        Ok(point)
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
        let a = a.unwrap_or_else(|| vec![scenario.hot.setting.amplitude_n]);
        let f = f.unwrap_or_else(|| vec![scenario.hot.setting.frequency_hz]);
        let d = d.unwrap_or_else(|| vec![scenario.hot.setting.placement_m]);
        Grid::full_factorial(&schemes, [&a, &f, &d]).map_err(bad)
    }

    /// The factorial grid a sweep file's header describes (its `grid`, as written by
    /// [`Grid::factorial`]), or `None` for a listed sweep (`listed: ...`), whose points are
    /// not in the header. An error says what in the description is wrong.
    pub fn from_description(description: &str) -> Result<Option<Grid>, String> {
        if description.starts_with("listed:") {
            return Ok(None);
        }
        let mut schemes = None;
        let mut values: [Option<Vec<f64>>; 3] = [None, None, None];
        for part in description.split(',') {
            let (name, body) = part
                .split_once('=')
                .ok_or_else(|| format!("`{part}` is not NAME=VALUES"))?;
            let numbers = || {
                body.split(';')
                    .map(|v| v.parse::<f64>().ok().filter(|x| x.is_finite()))
                    .collect::<Option<Vec<f64>>>()
                    .ok_or_else(|| format!("`{part}`: expected numbers separated by `;`"))
            };
            match name {
                "scheme" => {
                    schemes = Some(
                        body.split(';')
                            .map(FrictionScheme::parse)
                            .collect::<Option<Vec<_>>>()
                            .ok_or_else(|| format!("`{part}`: unknown friction scheme"))?,
                    )
                }
                "amplitude_N" => values[0] = Some(numbers()?),
                "frequency_Hz" => values[1] = Some(numbers()?),
                "placement_m" => values[2] = Some(numbers()?),
                _ => return Err(format!("unknown dimension `{name}`")),
            }
        }
        let (Some(schemes), [Some(a), Some(f), Some(d)]) = (schemes, values) else {
            return Err("expected scheme, amplitude_N, frequency_Hz and placement_m".into());
        };
        Grid::full_factorial(&schemes, [&a, &f, &d]).map(Some)
    }

    /// Every combination of `schemes` and the amplitude, frequency and placement values, in
    /// canonical order; more than [`SWEEP_POINTS`] points is refused before any is made.
    fn full_factorial(schemes: &[FrictionScheme], [a, f, d]: [&[f64]; 3]) -> Result<Grid, String> {
        let counts = [schemes.len(), a.len(), f.len(), d.len()];
        let total = counts.iter().try_fold(1usize, |p, &n| p.checked_mul(n));
        if total.is_none_or(|n| SWEEP_POINTS.check(n).is_err()) {
            let product: Vec<String> = counts.iter().map(usize::to_string).collect();
            return Err(format!(
                "the grid has {} points (schemes × amplitudes × frequencies × placements), more than the {} {} a sweep may have; use fewer values, or split the sweep into several grids",
                product.join(" × "),
                SWEEP_POINTS.max,
                SWEEP_POINTS.what
            ));
        }
        let mut points = Vec::with_capacity(counts.iter().product());
        for &scheme in schemes {
            for &amplitude_n in a {
                for &frequency_hz in f {
                    for &placement_m in d {
                        let setting = HotSetting {
                            amplitude_n,
                            frequency_hz,
                            placement_m,
                            further_placements_m: Default::default(),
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
            list(a),
            list(f),
            list(d)
        );
        Ok(Grid::from_points(points, description))
    }

    /// A grid of the given points in the given order (listed sweeps: [`Grid::listed`]).
    pub fn from_points(points: Vec<SweepPoint>, description: String) -> Grid {
        let id = grid_id(points.iter().map(|p| p.id.as_str()));
        Grid {
            points,
            description,
            id,
        }
    }

    /// Check that `row` is point `row.index` of this grid: its parameters give its
    /// `point_id` and that point sits at that index.
    pub fn check_row(&self, row: &SweepRow) -> Result<(), String> {
        let point = SweepPoint::of_row(row)?;
        match self.points.get(row.index) {
            Some(p) if p.id == point.id => Ok(()),
            Some(p) => Err(format!(
                "point {} of the grid is {}, {} N, {} Hz, {} m (id {}), but the row has {}, {} N, {} Hz, {} m (id {})",
                p.index,
                p.scheme,
                p.setting.amplitude_n,
                p.setting.frequency_hz,
                p.setting.placement_m,
                p.id,
                row.scheme,
                row.amplitude_n,
                row.frequency_hz,
                row.placement_m,
                row.point_id
            )),
            None => Err(format!(
                "point index {} is outside the grid of {} points",
                row.index,
                self.len()
            )),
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

/// The id of a grid whose points have the ids `ids`, in point order.
pub(super) fn grid_id<'a>(ids: impl Iterator<Item = &'a str>) -> String {
    let ids: Vec<&str> = ids.collect();
    short_hash(ids.join(",").as_bytes())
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
    SweepError::usage(SweepInput::Grid, message)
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

fn parse_values(name: &str, body: &str) -> Result<Vec<f64>, SweepError> {
    let Some((dimension, limit)) = setting_value(name) else {
        return Err(bad(format!("unknown grid key `{name}`")));
    };
    let quantity = |text: &str| {
        let v = parse_quantity(text, dimension, UnitSystem::Si)
            .map_err(|e| bad(format!("{name}: {e}")))?;
        limit
            .check_shown(v, &format!("`{}`", text.trim()))
            .map_err(|e| bad(format!("{name}: {e}")))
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
            .and_then(|c| GRID_RANGE_VALUES.check(c).ok())
            .ok_or_else(|| {
                bad(format!(
                    "{name}: the count must be a whole number from {} to {}, found `{}`",
                    GRID_RANGE_VALUES.min,
                    GRID_RANGE_VALUES.max,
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
        assert_eq!(g.points[0].setting, HotSetting::single(10e3, 16.0, 100.0));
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
            parse_quantity("1300ft", crate::units::Dimension::Length, UnitSystem::Si).unwrap()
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
