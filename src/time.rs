//! Dates and times, the one home for calendar arithmetic (layer 0): ISO 8601 date-times as
//! WITSML and CSV logs write them (`2016-10-05T00:15:00.000Z`, or with an offset `+02:00`) to
//! seconds since 1970-01-01T00:00:00Z and back to text (UTC), `YYYY-MM-DD` dates to days since
//! the epoch (sweep history), and today's date.

/// Seconds since the Unix epoch (UTC) of an ISO 8601 date-time; `None` if malformed. A time
/// without a zone designator is read as UTC.
pub fn parse_iso8601_s(text: &str) -> Option<f64> {
    let t = text.trim();
    let (date, rest) = t.split_once('T').or_else(|| t.split_once(' '))?;
    let days = days_of(date)?;
    let (clock, offset_s) = split_zone(rest)?;
    let mut c = clock.splitn(3, ':');
    let hour: i64 = c.next()?.parse().ok()?;
    let minute: i64 = c.next()?.parse().ok()?;
    let second: f64 = match c.next() {
        Some(s) => s.parse().ok()?,
        None => 0.0,
    };
    let valid =
        (0..=23).contains(&hour) && (0..=59).contains(&minute) && (0.0..61.0).contains(&second);
    if !valid {
        return None;
    }
    Some((days * 86_400 + hour * 3600 + minute * 60) as f64 + second - offset_s)
}

/// The clock part and the zone offset (s east of UTC).
fn split_zone(rest: &str) -> Option<(&str, f64)> {
    if let Some(clock) = rest.strip_suffix('Z') {
        return Some((clock, 0.0));
    }
    match rest.rfind(['+', '-']) {
        Some(i) => {
            let (clock, zone) = rest.split_at(i);
            let sign = if zone.starts_with('-') { -1.0 } else { 1.0 };
            let (h, m) = zone[1..].split_once(':').unwrap_or((&zone[1..], "0"));
            let h: f64 = h.parse().ok()?;
            let m: f64 = m.parse().ok()?;
            Some((clock, sign * (h * 3600.0 + m * 60.0)))
        }
        None => Some((rest, 0.0)),
    }
}

/// `YYYY-MM-DDTHH:MM:SSZ` (UTC, whole seconds) of seconds since the Unix epoch.
pub fn format_iso8601(seconds: f64) -> String {
    let s = seconds.round() as i64;
    let (days, sod) = (s.div_euclid(86_400), s.rem_euclid(86_400));
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}Z",
        sod / 3600,
        sod % 3600 / 60,
        sod % 60
    )
}

/// Days since 1970-01-01 of a `YYYY-MM-DD` date.
pub fn days_of(date: &str) -> Option<i64> {
    let mut it = date.trim().splitn(3, '-');
    let (y, m, d): (i64, i64, i64) = (
        it.next()?.parse().ok()?,
        it.next()?.parse().ok()?,
        it.next()?.parse().ok()?,
    );
    let month_days = [
        31,
        if (y % 4 == 0 && y % 100 != 0) || y % 400 == 0 {
            29
        } else {
            28
        },
        31,
        30,
        31,
        30,
        31,
        31,
        30,
        31,
        30,
        31,
    ];
    if !(1..=12).contains(&m)
        || d < 1
        || d > month_days[(m - 1) as usize]
        || date.trim().len() != 10
    {
        return None;
    }
    // Days from civil (H. Hinnant's algorithm).
    let y = if m <= 2 { y - 1 } else { y };
    let era = y.div_euclid(400);
    let yoe = y - era * 400;
    let doy = (153 * ((m + 9) % 12) + 2) / 5 + d - 1;
    let doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    Some(era * 146_097 + doe - 719_468)
}

/// Today's UTC date as `YYYY-MM-DD`.
pub fn today_utc() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs() as i64);
    format_iso8601(secs as f64)[..10].to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn epoch_and_known_dates() {
        assert_eq!(parse_iso8601_s("1970-01-01T00:00:00Z"), Some(0.0));
        // 2016-10-05T00:15:00Z = 1475626500 s (date -u -d ... +%s).
        assert_eq!(
            parse_iso8601_s("2016-10-05T00:15:00.000Z"),
            Some(1_475_626_500.0)
        );
        assert_eq!(
            parse_iso8601_s("2016-10-05T02:15:00+02:00"),
            Some(1_475_626_500.0)
        );
        assert_eq!(format_iso8601(1_475_626_500.0), "2016-10-05T00:15:00Z");
        assert_eq!(parse_iso8601_s("2016-13-05T00:15:00Z"), None);
        assert_eq!(parse_iso8601_s("yesterday"), None);
    }

    #[test]
    fn dates() {
        assert_eq!(days_of("1970-01-01"), Some(0));
        assert_eq!(days_of("2024-03-01"), Some(19_783));
        assert_eq!(days_of("2024-02-29").map(|d| d + 1), days_of("2024-03-01"));
        for bad in ["2023-02-29", "2024-13-01", "2024-1-1", "yesterday"] {
            assert_eq!(days_of(bad), None, "{bad}");
        }
        assert!(days_of(&today_utc()).is_some());
    }
}
