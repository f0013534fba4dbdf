//! The validation context of a scenario file: its path, text (for line numbers) and unit
//! system, and the checks of one value (SI conversion, sign, range), each error naming the
//! file, line and key.

use super::*;

/// The sign a value must have ([`Ctx::signed`]).
#[derive(Clone, Copy)]
pub(in crate::scenario) enum Sign {
    /// Above 0.
    Positive,
    /// 0 or above.
    NonNegative,
}

/// Validation context: the file, its text (for line numbers) and its unit system.
pub(in crate::scenario) struct Ctx<'a> {
    pub(super) file: &'a Path,
    pub(super) text: &'a str,
    pub(super) units: UnitSystem,
}

impl Ctx<'_> {
    pub(in crate::scenario) fn err(&self, key: &str, message: impl Into<String>) -> ScenarioError {
        ScenarioError::Invalid {
            location: Location {
                file: self.file.to_path_buf(),
                line: line_of(self.text, key),
                column: None,
            },
            key: key.to_string(),
            message: message.into(),
        }
    }

    /// A quantity in SI, finite.
    pub(in crate::scenario) fn qty(&self, key: &str, q: &Quantity, dim: Dimension) -> Result<f64> {
        let value = match q {
            Quantity::Number(x) => units::number_to_si(*x, dim, self.units),
            Quantity::Text(t) => units::parse_quantity(t, dim, self.units)
                .map_err(|e| self.err(key, e.to_string()))?,
        };
        if value.is_finite() {
            Ok(value)
        } else {
            Err(self.err(key, format!("expected a finite value, found {value}")))
        }
    }

    /// The value of `q` in SI with the sign `sign` asks for, else an error quoting `q`.
    pub(in crate::scenario) fn signed(
        &self,
        sign: Sign,
        key: &str,
        q: &Quantity,
        dim: Dimension,
        what: &str,
    ) -> Result<f64> {
        let v = self.qty(key, q, dim)?;
        let (ok, rule) = match sign {
            Sign::Positive => (v > 0.0, "must be greater than zero"),
            Sign::NonNegative => (v >= 0.0, "must not be negative"),
        };
        if ok {
            Ok(v)
        } else {
            Err(self.err(key, format!("{what} {rule}, found {}", shown(q))))
        }
    }

    /// `v` (SI, already checked finite) within `range`, else an error quoting `q` and the range in `unit`.
    pub(in crate::scenario) fn within(
        &self,
        key: &str,
        v: f64,
        q: &Quantity,
        range: (f64, f64),
        unit: &str,
        what: &str,
    ) -> Result<f64> {
        if v >= range.0 && v <= range.1 {
            Ok(v)
        } else {
            Err(self.err(
                key,
                format!(
                    "{what} must be within {} to {} {unit}, found {}",
                    number(range.0),
                    number(range.1),
                    shown(q)
                ),
            ))
        }
    }

    pub(super) fn opt_positive(
        &self,
        key: &str,
        q: &Option<Quantity>,
        dim: Dimension,
        what: &str,
        default: f64,
    ) -> Result<f64> {
        q.as_ref().map_or(Ok(default), |q| {
            self.signed(Sign::Positive, key, q, dim, what)
        })
    }

    /// A bare number checked against `limit`, its default where the key is left out.
    pub(in crate::scenario) fn limited(
        &self,
        key: &str,
        value: Option<f64>,
        limit: &ValueLimit,
    ) -> Result<f64> {
        let v = value.or(limit.default).unwrap_or(f64::NAN);
        limit.check(v).map_err(|m| self.err(key, m))
    }

    /// A quantity (SI, with its unit) checked against `limit`, its default where the key is
    /// left out; the error quotes the value as written.
    pub(in crate::scenario) fn quantity_limited(
        &self,
        key: &str,
        q: &Option<Quantity>,
        dim: Dimension,
        limit: &ValueLimit,
    ) -> Result<f64> {
        let v = self.optional_limited(key, q, dim, limit)?;
        Ok(v.or(limit.default).unwrap_or(f64::NAN))
    }

    /// A quantity (SI) checked against `limit` where the key is given; `None` where it is not.
    pub(in crate::scenario) fn optional_limited(
        &self,
        key: &str,
        q: &Option<Quantity>,
        dim: Dimension,
        limit: &ValueLimit,
    ) -> Result<Option<f64>> {
        q.as_ref()
            .map(|q| self.quantity_in(key, q, dim, limit))
            .transpose()
    }

    /// A quantity (SI) checked against `limit`; the error quotes the value as written.
    pub(in crate::scenario) fn quantity_in(
        &self,
        key: &str,
        q: &Quantity,
        dim: Dimension,
        limit: &ValueLimit,
    ) -> Result<f64> {
        let v = self.qty(key, q, dim)?;
        limit
            .check_shown(v, &shown(q))
            .map_err(|m| self.err(key, m))
    }

    /// A mud density at `key` (kg/m³) within [`MUD_DENSITY_KG_M3`](crate::limits::hydraulics::MUD_DENSITY_KG_M3): `q` where given, else
    /// the mud's `mud_density_kg_m3`.
    pub(in crate::scenario) fn density_or(
        &self,
        key: &str,
        q: &Option<Quantity>,
        mud_density_kg_m3: f64,
    ) -> Result<f64> {
        q.as_ref().map_or(Ok(mud_density_kg_m3), |q| {
            self.quantity_in(
                key,
                q,
                Dimension::Density,
                &crate::limits::hydraulics::MUD_DENSITY_KG_M3,
            )
        })
    }

    /// One of a key's words (`"rock"`, `"force"`; case and surrounding blanks ignored), its
    /// default where the key is left out, else an error listing the words.
    pub(in crate::scenario) fn choice<T: Copy>(
        &self,
        key: &str,
        text: Option<&str>,
        words: &[(&str, T)],
        default: T,
    ) -> Result<T> {
        let Some(text) = text else { return Ok(default) };
        words
            .iter()
            .find(|(w, _)| text.trim().eq_ignore_ascii_case(w))
            .map(|&(_, v)| v)
            .ok_or_else(|| {
                let listed: Vec<String> = words.iter().map(|(w, _)| format!("\"{w}\"")).collect();
                self.err(
                    key,
                    format!("expected {}, found `{text}`", listed.join(" or ")),
                )
            })
    }

    /// A bare number within `range`, `default` where the key is left out.
    pub(in crate::scenario) fn number_in(
        &self,
        key: &str,
        value: Option<f64>,
        default: f64,
        range: (f64, f64),
        what: &str,
    ) -> Result<f64> {
        let v = value.unwrap_or(default);
        if v.is_finite() && v >= range.0 && v <= range.1 {
            Ok(v)
        } else {
            Err(self.err(
                key,
                format!(
                    "{what} must be within {} to {}, found {v}",
                    range.0, range.1
                ),
            ))
        }
    }

    pub(super) fn range(
        &self,
        key: &str,
        q: &Option<Vec<Quantity>>,
        dim: Dimension,
        limit: &ValueLimit,
        default: (f64, f64),
    ) -> Result<(f64, f64)> {
        let Some(values) = q else { return Ok(default) };
        let (lo, hi) = self.pair(key, values)?;
        let bound = |q: &Quantity| -> Result<f64> {
            let v = self.qty(key, q, dim)?;
            limit
                .check_shown(v, &shown(q))
                .map_err(|m| self.err(key, format!("a range bound: {m}")))
        };
        let (lo, hi) = (bound(lo)?, bound(hi)?);
        if lo > hi {
            return Err(self.err(key, format!("range minimum {lo} is above its maximum {hi}")));
        }
        Ok((lo, hi))
    }

    /// A `[min, max]` flow range (m³/s): each bound within
    /// [`crate::limits::hydraulics::FLOW_RANGE_BOUND_M3_S`], min < max.
    pub(super) fn flow_range(&self, key: &str, values: &[Quantity]) -> Result<(f64, f64)> {
        let limit = &crate::limits::hydraulics::FLOW_RANGE_BOUND_M3_S;
        let (lo, hi) = self.pair(key, values)?;
        let (lo, hi) = (
            self.quantity_in(key, lo, Dimension::FlowRate, limit)?,
            self.quantity_in(key, hi, Dimension::FlowRate, limit)?,
        );
        if hi <= lo {
            return Err(self.err(
                key,
                format!("expected 0 ≤ min < max, found [{lo}, {hi}] m³/s"),
            ));
        }
        Ok((lo, hi))
    }

    /// The two values of a `[min, max]` range as written.
    fn pair<'q>(&self, key: &str, values: &'q [Quantity]) -> Result<(&'q Quantity, &'q Quantity)> {
        match values {
            [lo, hi] => Ok((lo, hi)),
            _ => Err(self.err(
                key,
                format!(
                    "expected a two-element range [min, max], found {} values",
                    values.len()
                ),
            )),
        }
    }
}

pub(super) fn shown(q: &Quantity) -> String {
    match q {
        Quantity::Number(x) => number(*x),
        Quantity::Text(t) => format!("`{t}`"),
    }
}
