//! Speeds on the command line: one parser and one set of checks for every speed that reaches
//! a solver (`--speed`, `--speeds`, `--spin`, `--spins`, `--max`, `--max-frequency`,
//! `--lambda`).
//!
//! A speed is a number with an optional unit suffix: `rad/s` (the default), `rpm` or `Hz`
//! (case-insensitive), as in `1715.59`, `1715.59rad/s`, `16383rpm`, `500Hz`. It is converted
//! to rad/s at once; every output gives speeds in rad/s. It must be finite, not negative
//! (except where a sign means a sense of whirl) and at most [`MAX_SPEED`] rad/s, the range the
//! solvers cover.
//!
//! A grid `START:STOP:COUNT` holds `COUNT` evenly spaced speeds, both ends included. A unit
//! on one end only applies to both (`0:30000rpm:301` is 0 to 30000 rpm); with a unit on each
//! end, each end has its own.

use std::f64::consts::PI;

/// The fastest speed any command accepts [rad/s]: the range the root finders are certified
/// over ([`dsm_runtime::MAX_SPEED`]).
pub const MAX_SPEED: f64 = dsm_runtime::MAX_SPEED;

/// A speed unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpeedUnit {
    /// rad/s.
    RadPerS,
    /// Revolutions a minute.
    Rpm,
    /// Revolutions (cycles) a second.
    Hz,
}

impl SpeedUnit {
    /// rad/s per unit.
    pub fn factor(self) -> f64 {
        match self {
            SpeedUnit::RadPerS => 1.0,
            SpeedUnit::Rpm => PI / 30.0,
            SpeedUnit::Hz => 2.0 * PI,
        }
    }
}

/// Splits `text` into its number and its unit suffix (`None` without one).
fn split_unit(text: &str) -> Result<(&str, Option<SpeedUnit>), String> {
    let t = text.trim();
    let lower = t.to_ascii_lowercase();
    for (suffix, unit) in [
        ("rad/s", SpeedUnit::RadPerS),
        ("rpm", SpeedUnit::Rpm),
        ("hz", SpeedUnit::Hz),
    ] {
        if lower.ends_with(suffix) {
            return Ok((t[..t.len() - suffix.len()].trim_end(), Some(unit)));
        }
    }
    match t.find(|c: char| c.is_ascii_alphabetic() && !"eEinfINFaAN".contains(c)) {
        Some(i) if !t[..i].is_empty() => Err(format!(
            "`{text}`: unknown unit `{}` (give rad/s, rpm or Hz)",
            &t[i..]
        )),
        _ => Ok((t, None)),
    }
}

/// The number of `text` (no unit) checked as a speed in `unit`, converted to rad/s.
fn checked(text: &str, number: &str, unit: SpeedUnit, signed: bool) -> Result<f64, String> {
    let v: f64 = number.parse().map_err(|_| {
        format!("`{text}` is not a number (with an optional unit rad/s, rpm or Hz)")
    })?;
    if !v.is_finite() {
        return Err(format!("`{text}` is not finite"));
    }
    if v < 0.0 && !signed {
        return Err(format!(
            "`{text}` is negative: speeds are given as positive values"
        ));
    }
    let w = v * unit.factor();
    if w.abs() > MAX_SPEED {
        return Err(format!(
            "`{text}` is above the limit of {MAX_SPEED:e} rad/s the solvers cover"
        ));
    }
    Ok(w)
}

/// A speed [rad/s] from `text` (`1715.59`, `16383rpm`, `500Hz`, `100rad/s`): finite, not
/// negative, at most [`MAX_SPEED`].
pub fn parse_speed(text: &str) -> Result<f64, String> {
    let (number, unit) = split_unit(text)?;
    checked(text, number, unit.unwrap_or(SpeedUnit::RadPerS), false)
}

/// As [`parse_speed`], a sign allowed (a whirl frequency: positive forward, negative backward).
pub fn parse_signed_speed(text: &str) -> Result<f64, String> {
    let (number, unit) = split_unit(text)?;
    checked(text, number, unit.unwrap_or(SpeedUnit::RadPerS), true)
}

/// As [`parse_speed`], and above zero (an upper bound of a search).
pub fn parse_positive_speed(text: &str) -> Result<f64, String> {
    let w = parse_speed(text)?;
    if w > 0.0 {
        Ok(w)
    } else {
        Err(format!("`{text}` must be above zero"))
    }
}

/// `START:STOP:COUNT`: `COUNT` speeds [rad/s] from `START` to `STOP` inclusive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedRange {
    /// First speed [rad/s].
    pub start: f64,
    /// Last speed [rad/s].
    pub stop: f64,
    /// Number of speeds (at least 1).
    pub count: usize,
}

impl SpeedRange {
    /// The `k`-th speed [rad/s] (`k < count`); the last is `stop` exactly.
    pub fn at(&self, k: usize) -> f64 {
        if k + 1 == self.count {
            self.stop
        } else if k == 0 {
            self.start
        } else {
            let step = (self.stop - self.start) / (self.count - 1) as f64;
            self.start + step * k as f64
        }
    }

    /// The speeds `from..to` of the grid [rad/s].
    pub fn slice(&self, from: usize, to: usize) -> Vec<f64> {
        (from..to.min(self.count)).map(|k| self.at(k)).collect()
    }

    /// Every speed of the grid [rad/s].
    #[cfg(test)]
    pub fn speeds(&self) -> Vec<f64> {
        self.slice(0, self.count)
    }
}

/// Parses `START:STOP:COUNT` (see the module documentation for units).
pub fn parse_speeds(s: &str) -> Result<SpeedRange, String> {
    let parts: Vec<&str> = s.split(':').collect();
    let [a, b, c] = parts.as_slice() else {
        return Err(format!("`{s}` is not START:STOP:COUNT"));
    };
    let count: usize = c
        .trim()
        .parse()
        .map_err(|_| format!("COUNT `{c}` is not a whole number"))?;
    if count == 0 {
        return Err(format!("COUNT `{c}`: give at least 1"));
    }
    let (na, ua) = split_unit(a).map_err(|e| format!("START {e}"))?;
    let (nb, ub) = split_unit(b).map_err(|e| format!("STOP {e}"))?;
    let (ua, ub) = match (ua, ub) {
        (Some(x), None) | (None, Some(x)) => (x, x),
        (x, y) => (
            x.unwrap_or(SpeedUnit::RadPerS),
            y.unwrap_or(SpeedUnit::RadPerS),
        ),
    };
    let start = checked(a, na, ua, false).map_err(|e| format!("START {e}"))?;
    let stop = checked(b, nb, ub, false).map_err(|e| format!("STOP {e}"))?;
    if stop < start {
        return Err(format!("`{s}` is reversed: STOP is below START"));
    }
    if stop == start && count > 1 {
        return Err(format!(
            "`{s}` is empty: START = STOP with COUNT {count} (use COUNT 1 for one speed)"
        ));
    }
    Ok(SpeedRange { start, stop, count })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_convert_to_rad_per_s() {
        assert_eq!(parse_speed("1715.59").unwrap(), 1715.59);
        assert_eq!(parse_speed("1715.59rad/s").unwrap(), 1715.59);
        assert_eq!(parse_speed("30rpm").unwrap(), PI);
        assert_eq!(parse_speed("30 RPM").unwrap(), PI);
        assert_eq!(parse_speed("0.5Hz").unwrap(), PI);
        assert_eq!(parse_speed("1e3").unwrap(), 1000.0);
        assert!(parse_speed("5 furlongs")
            .unwrap_err()
            .contains("unknown unit"));
        assert!(parse_speed("abc").is_err());
        assert_eq!(parse_signed_speed("-30rpm").unwrap(), -PI);
        assert!(parse_positive_speed("0").is_err());
    }

    #[test]
    fn one_cap_for_every_speed() {
        assert_eq!(parse_speed("1e8").unwrap(), 1e8);
        for bad in ["1e9", "1e300", "inf", "NaN", "-1", "2e7Hz"] {
            let e = parse_speed(bad).unwrap_err();
            assert!(e.len() < 120, "short message: {e}");
        }
        assert!(parse_speed("1e12").unwrap_err().contains("1e8 rad/s"));
        assert!(parse_signed_speed("-1e9").is_err());
    }

    #[test]
    fn grids_with_units() {
        let r = parse_speeds("0:30000rpm:301").unwrap();
        assert_eq!(
            (r.start, r.stop, r.count),
            (0.0, 30000.0 * (PI / 30.0), 301)
        );
        // A unit on each end: each its own (60 rpm = 1 Hz = 2 pi rad/s).
        let r = parse_speeds("60rpm:2Hz:2").unwrap();
        assert_eq!(r.speeds(), vec![2.0 * PI, 4.0 * PI]);
        assert_eq!(
            parse_speeds("10:20:3").unwrap().speeds(),
            vec![10.0, 15.0, 20.0]
        );
        assert_eq!(parse_speeds("5:5:1").unwrap().speeds(), vec![5.0]);
        assert!(parse_speeds("1:1e9:3").is_err());
        assert!(parse_speeds("1:2:0").is_err());
        assert!(parse_speeds("2:1:3").is_err());
        let r = parse_speeds("10:4000:1000000").unwrap();
        assert_eq!(r.at(999_999), 4000.0);
        assert_eq!(r.slice(0, 3), vec![r.at(0), r.at(1), r.at(2)]);
    }
}
