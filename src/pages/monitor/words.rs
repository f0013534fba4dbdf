//! The monitor's data as the page and the console read it (issue 30): one wording function
//! per enum or JSON token that reaches them (the JSON keeps its snake_case names), and
//! [`Shown`], the library sentences' quantities in the display units.

use crate::monitor::{AlarmKind, Operation, Quantities, RigState};
use crate::pages::plain_text::key_in_words;
use crate::pages::quantity::{self, Kind};
use crate::units::UnitSystem;

/// A rig state in words, e.g. `in slips`.
pub fn rig_state(state: RigState) -> &'static str {
    match state {
        RigState::RotaryDrilling => "rotary drilling",
        RigState::SlideDrilling => "slide drilling",
        RigState::OnBottom => "on bottom, not drilling",
        RigState::Reaming => "reaming",
        RigState::BackReaming => "back-reaming",
        RigState::TrippingIn => "tripping in",
        RigState::TrippingOut => "tripping out",
        RigState::RotatingOffBottom => "rotating off bottom",
        RigState::StationaryOffBottom => "stationary off bottom",
        RigState::InSlips => "in slips",
        RigState::Unknown => "unknown (a curve is missing)",
    }
}

/// An alarm's kind in words, e.g. `outside the expected band`.
pub fn alarm_kind(kind: AlarmKind) -> &'static str {
    match kind {
        AlarmKind::OutsideBand => "outside the expected band",
        AlarmKind::RisingTrend => "rising trend",
        AlarmKind::FreeRotatingOffModel => "free-rotating weight off the model",
        AlarmKind::SlideBelowHMin => "slide hook load below the minimum",
        AlarmKind::HotNotReducingDrag => "the HOT not reducing the drag",
    }
}

/// A reading's operation in words, e.g. `pick-up`.
pub fn operation(op: Operation) -> &'static str {
    match op {
        Operation::PickUp => "pick-up",
        Operation::SlackOff => "slack-off",
        Operation::FreeRotating => "free-rotating",
        Operation::OffBottomTorque => "off-bottom torque",
        Operation::Slide => "slide",
    }
}

/// Where a measured factor comes from (the plan update's `basis`, a slide's
/// `sliding_factor_basis`: `slack_off`, `pick_up` or `planned`) in words.
pub fn factor_basis(basis: &str) -> String {
    match basis {
        "slack_off" => "slack-off".into(),
        "pick_up" => "pick-up".into(),
        "planned" => "planned".into(),
        other => key_in_words(other),
    }
}

/// Which factor a plan update replaces (`cased` or `open_hole`) in words.
pub fn factor_applies_to(applies_to: &str) -> String {
    match applies_to {
        "cased" => "cased-hole".into(),
        "open_hole" => "open-hole".into(),
        other => key_in_words(other),
    }
}

/// The library's sentences with their quantities in `.0`, the display units (the other
/// system beside; a depth alone), scenario keys and `H_min` in words and commands without
/// backticks.
pub struct Shown(pub UnitSystem);

impl Quantities for Shown {
    fn force(&self, newtons: f64) -> String {
        quantity::force(newtons, self.0)
    }
    fn torque(&self, newton_metres: f64) -> String {
        quantity::torque(newton_metres, self.0)
    }
    // A depth inside a sentence is in the display units alone (tables put the other
    // system beside it).
    fn depth(&self, metres: f64) -> String {
        format!("{} MD", quantity::one(metres, Kind::Depth, self.0))
    }
    fn length(&self, metres: f64) -> String {
        quantity::length(metres, self.0)
    }
    fn flow(&self, m3_per_s: f64) -> String {
        quantity::flow_rate(m3_per_s, self.0)
    }
    fn key(&self, key: &str) -> String {
        match key {
            "H_min" => "the least hook load a slide needs".into(),
            _ => key_in_words(key),
        }
    }
    fn command(&self, command: &str) -> String {
        command.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depths_in_the_display_units() {
        // 2616 m = 2616 / 0.3048 ft = 8582.7 ft.
        assert_eq!(Shown(UnitSystem::Oilfield).depth(2616.0), "8583 ft MD");
        assert_eq!(Shown(UnitSystem::Si).depth(2616.0), "2616 m MD");
        assert_eq!(rig_state(RigState::InSlips), "in slips");
        assert_eq!(factor_applies_to("open_hole"), "open-hole");
    }
}
