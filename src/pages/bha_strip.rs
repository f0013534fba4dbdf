//! A string drawn as a strip, bit on the left, in two rows: the whole string to the surface
//! (thin), and below it the lower string from the bit to past the HOT, magnified, with dashed
//! lines showing the zoom. Each section is a box whose width is proportional to its length and
//! whose height is proportional to its OD, coloured by kind; the HOT is highlighted and
//! labelled with its distance from the bit. Hand-written SVG (no plotters): boxes and labels.

use super::quantity::{depth_axis, one, Kind};
use crate::report::xml_escape;
use crate::scenario::Scenario;
use crate::string::{place_hots, Section, SectionKind};
use crate::units::UnitSystem;

const WIDTH_PX: f64 = 1000.0;
const HEIGHT_PX: f64 = 215.0;
const LEFT_PX: f64 = 20.0;
const RIGHT_PX: f64 = 20.0;
/// Centre line and tallest box of the whole-string row (px).
const OVERVIEW_Y_PX: f64 = 26.0;
const OVERVIEW_BOX_PX: f64 = 14.0;
/// Centre line and tallest box of the magnified row (px).
const DETAIL_Y_PX: f64 = 118.0;
const DETAIL_BOX_PX: f64 = 50.0;
/// Narrowest drawn box (px), so a bit or a HOT never vanishes at a long strip's scale.
const MIN_BOX_PX: f64 = 2.0;
/// Width of one character of an 11-px label (px), to keep labels from overlapping.
const CHAR_PX: f64 = 6.2;

/// Fill colour of a section kind; the HOT's stands out.
fn fill(kind: SectionKind) -> &'static str {
    match kind {
        SectionKind::Hot => "#ff7f0e",
        SectionKind::Bit | SectionKind::Motor => "#555555",
        SectionKind::Mwd | SectionKind::Dc | SectionKind::Jar | SectionKind::Stabilizer => {
            "#8c6d31"
        }
        SectionKind::Hwdp | SectionKind::Nmhwdp => "#3a6ea5",
        SectionKind::Dp => "#9ecae9",
        SectionKind::Other => "#b0b0b0",
    }
}

/// A round tick step giving at most about ten ticks over `length` (in the axis's unit).
fn tick_step(length: f64) -> f64 {
    [
        10.0, 20.0, 50.0, 100.0, 200.0, 250.0, 500.0, 1000.0, 2000.0, 5000.0,
    ]
    .into_iter()
    .find(|s| length / s <= 10.0)
    .unwrap_or(10_000.0)
}

/// One row of boxes from the bit to `shown_m` at `scale` px/m, centred on `centre_y`.
struct Row {
    shown_m: f64,
    scale: f64,
    centre_y: f64,
    max_box_px: f64,
    /// Name and size labels under boxes wide enough, and the `<desc>` lines.
    detailed: bool,
    /// The units of the labels, ticks and tooltips (the `<desc>` stays SI).
    units: UnitSystem,
}

impl Row {
    /// The boxes (and, for a detailed row, their labels, the HOT's label and the `<desc>`
    /// lines) of `sections`.
    fn draw(&self, sections: &[Section], max_od: f64, desc: &mut String) -> String {
        let mut out = String::new();
        let mut labels_right_px = f64::NEG_INFINITY;
        let mut below_m = 0.0;
        // Several HOTs (MODEL.md Section 15): numbered, each label a line higher.
        let tools = sections
            .iter()
            .filter(|s| s.kind == SectionKind::Hot)
            .count();
        let mut tool = 0usize;
        for s in sections {
            let (from_m, to_m) = (below_m, below_m + s.length_m);
            below_m = to_m;
            if from_m >= self.shown_m {
                break;
            }
            let x = LEFT_PX + from_m * self.scale;
            let w = ((to_m.min(self.shown_m) - from_m) * self.scale).max(MIN_BOX_PX);
            let h = self.max_box_px * s.outer_diameter_m / max_od;
            let y = self.centre_y - h / 2.0;
            let is_hot = s.kind == SectionKind::Hot;
            let tip = format!(
                "{}: {:?}, {}, OD {}, ID {}, {:.1} kg/m, {}–{} from the bit",
                s.name,
                s.kind,
                self.length(s.length_m),
                one(s.outer_diameter_m, Kind::Diameter, self.units),
                one(s.inner_diameter_m, Kind::Diameter, self.units),
                s.linear_mass_kg_per_m,
                self.length(from_m),
                self.length(to_m)
            )
            .to_lowercase();
            out.push_str(&format!(
                "<rect{} x=\"{x:.2}\" y=\"{y:.2}\" width=\"{w:.2}\" height=\"{h:.2}\" fill=\"{}\" stroke=\"{}\" stroke-width=\"{}\"><title>{}</title></rect>\n",
                match (is_hot, self.detailed) {
                    (true, true) => " class=\"hot\"",
                    (true, false) => " class=\"hot overview\"",
                    (false, true) => "",
                    (false, false) => " class=\"overview\"",
                },
                fill(s.kind),
                if is_hot { "#a04000" } else { "#333333" },
                if is_hot { 1.5 } else { 0.6 },
                xml_escape(&tip)
            ));
            if !self.detailed {
                continue;
            }
            desc.push_str(&format!(
                "section \"{}\" kind={:?} from_bit_m={from_m} to_bit_m={to_m} od_m={} x={x:.2} width={w:.2}\n",
                s.name, s.kind, s.outer_diameter_m
            ));
            let cx = x + w / 2.0;
            if is_hot {
                let number = match tools {
                    1 => String::new(),
                    _ => format!(" {}", tool + 1),
                };
                let text = format!(
                    "HOT{number} {} from the bit ({}, OD {})",
                    one(from_m, Kind::Depth, self.units),
                    self.length(s.length_m),
                    one(s.outer_diameter_m, Kind::Diameter, self.units)
                );
                let half = CHAR_PX * text.chars().count() as f64 / 2.0;
                let tx = cx.clamp(LEFT_PX + half, WIDTH_PX - RIGHT_PX - half);
                let top = self.centre_y - self.max_box_px / 2.0 - 15.0 * (tools - 1 - tool) as f64;
                tool += 1;
                out.push_str(&format!(
                    "<line x1=\"{cx:.2}\" y1=\"{:.1}\" x2=\"{cx:.2}\" y2=\"{:.2}\" stroke=\"#a04000\" stroke-width=\"1.2\"/>\n\
                     <text x=\"{tx:.2}\" y=\"{:.1}\" text-anchor=\"middle\" font-size=\"12\" font-weight=\"bold\" fill=\"#a04000\">{}</text>\n",
                    top - 8.0,
                    y - 1.0,
                    top - 12.0,
                    xml_escape(&text)
                ));
                continue;
            }
            let name = xml_escape(&s.name);
            let size = format!(
                "{} · OD {}",
                one(s.length_m, Kind::Depth, self.units),
                one(s.outer_diameter_m, Kind::Diameter, self.units)
            );
            let half = CHAR_PX * s.name.chars().count().max(size.chars().count()) as f64 / 2.0;
            if 2.0 * half <= w && cx - half > labels_right_px + 8.0 {
                labels_right_px = cx + half;
                let base = self.centre_y + self.max_box_px / 2.0;
                out.push_str(&format!(
                    "<text x=\"{cx:.2}\" y=\"{:.1}\" text-anchor=\"middle\" font-size=\"11\">{name}</text>\n\
                     <text x=\"{cx:.2}\" y=\"{:.1}\" text-anchor=\"middle\" font-size=\"11\" fill=\"#444\">{size}</text>\n",
                    base + 14.0,
                    base + 27.0
                ));
            }
        }
        out
    }

    /// A length along the string (m) to one decimal in the row's units.
    fn length(&self, metres: f64) -> String {
        let (unit, per_m) = depth_axis(self.units);
        format!("{:.1} {unit}", metres * per_m)
    }

    /// Ticks of distance from the bit under the row, from `top_px`.
    fn axis(&self, top_px: f64) -> String {
        let right = LEFT_PX + self.shown_m * self.scale;
        let mut out = format!(
            "<line x1=\"{LEFT_PX}\" y1=\"{top_px}\" x2=\"{right:.2}\" y2=\"{top_px}\" stroke=\"#333\" stroke-width=\"0.8\"/>\n"
        );
        let (unit, per_m) = depth_axis(self.units);
        let step = tick_step(self.shown_m * per_m);
        let mut d: f64 = 0.0;
        while d <= self.shown_m * per_m + 1e-9 {
            let x = LEFT_PX + d / per_m * self.scale;
            let label = if d == 0.0 {
                "bit".to_string()
            } else {
                format!("{d:.0} {unit}")
            };
            out.push_str(&format!(
                "<line x1=\"{x:.2}\" y1=\"{top_px}\" x2=\"{x:.2}\" y2=\"{:.1}\" stroke=\"#333\" stroke-width=\"0.8\"/>\
                 <text x=\"{x:.2}\" y=\"{:.1}\" text-anchor=\"middle\" font-size=\"10\" fill=\"#333\">{label}</text>\n",
                top_px + 4.0,
                top_px + 14.0
            ));
            d += step;
        }
        out
    }
}

/// The strip of `sections` (listed from the bit upward, the HOT where it runs) as a
/// standalone SVG: the whole string on top, and the lower string from the bit to
/// `detail_length_m` magnified below it. Its `<desc>` lists each section of the magnified row
/// `section "NAME" kind=KIND from_bit_m=A to_bit_m=B od_m=OD x=PX width=PX` (SI); its
/// labels, ticks and tooltips are in `units`.
pub fn bha_strip_svg(
    title: &str,
    sections: &[Section],
    detail_length_m: f64,
    units: UnitSystem,
) -> String {
    let total_m: f64 = sections.iter().map(|s| s.length_m).sum::<f64>().max(1e-9);
    let detail_m = if detail_length_m.is_finite() && detail_length_m > 0.0 {
        detail_length_m.min(total_m)
    } else {
        total_m
    };
    let width = WIDTH_PX - LEFT_PX - RIGHT_PX;
    let max_od = sections
        .iter()
        .map(|s| s.outer_diameter_m)
        .fold(0.0, f64::max)
        .max(1e-9);
    let overview = Row {
        shown_m: total_m,
        scale: width / total_m,
        centre_y: OVERVIEW_Y_PX,
        max_box_px: OVERVIEW_BOX_PX,
        detailed: false,
        units,
    };
    let detail = Row {
        shown_m: detail_m,
        scale: width / detail_m,
        centre_y: DETAIL_Y_PX,
        max_box_px: DETAIL_BOX_PX,
        detailed: true,
        units,
    };
    let mut desc =
        format!("hotadvisor BHA strip \"{title}\"; string_m={total_m} detail_m={detail_m}\n");
    let overview_boxes = overview.draw(sections, max_od, &mut String::new());
    let detail_boxes = detail.draw(sections, max_od, &mut desc);
    let zoom_right = LEFT_PX + detail_m * overview.scale;
    let zoom = format!(
        "<path d=\"M {LEFT_PX} {:.1} L {LEFT_PX} {:.1} M {zoom_right:.2} {:.1} L {:.2} {:.1}\" stroke=\"#888\" stroke-width=\"0.8\" stroke-dasharray=\"4 3\" fill=\"none\"/>\n\
         <text x=\"{:.2}\" y=\"{:.1}\" text-anchor=\"end\" font-size=\"10\" fill=\"#444\">whole string, {} to surface</text>\n",
        OVERVIEW_Y_PX + OVERVIEW_BOX_PX / 2.0 + 2.0,
        DETAIL_Y_PX - DETAIL_BOX_PX / 2.0 - 22.0,
        OVERVIEW_Y_PX + OVERVIEW_BOX_PX / 2.0 + 2.0,
        WIDTH_PX - RIGHT_PX,
        DETAIL_Y_PX - DETAIL_BOX_PX / 2.0 - 22.0,
        WIDTH_PX - RIGHT_PX,
        OVERVIEW_Y_PX - OVERVIEW_BOX_PX / 2.0 - 4.0,
        one(total_m, Kind::Depth, units),
    );
    format!(
        "<svg width=\"{WIDTH_PX}\" height=\"{HEIGHT_PX}\" viewBox=\"0 0 {WIDTH_PX} {HEIGHT_PX}\" xmlns=\"http://www.w3.org/2000/svg\" font-family=\"sans-serif\">\n\
         <desc>{}</desc>\n<title>{}</title>\n\
         <rect x=\"0\" y=\"0\" width=\"{WIDTH_PX}\" height=\"{HEIGHT_PX}\" fill=\"#ffffff\"/>\n\
         {overview_boxes}{zoom}{detail_boxes}{}</svg>\n",
        xml_escape(desc.trim_end()),
        xml_escape(title),
        detail.axis(DETAIL_Y_PX + DETAIL_BOX_PX / 2.0 + 34.0)
    )
}

/// The string a case runs with: its sections with each HOT at the case's placement, bit
/// first (as listed if the placements do not fit).
pub fn string_as_run(scenario: &Scenario, placements_m: &[f64]) -> Vec<Section> {
    place_hots(&scenario.sections, placements_m).unwrap_or_else(|_| scenario.sections.clone())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn section(name: &str, kind: SectionKind, length_m: f64, od_m: f64) -> Section {
        Section {
            name: name.into(),
            kind,
            length_m,
            outer_diameter_m: od_m,
            inner_diameter_m: 0.05,
            linear_mass_kg_per_m: 30.0,
            youngs_modulus_pa: Section::DEFAULT_YOUNGS_MODULUS_PA,
            steel_density_kg_per_m3: Section::DEFAULT_STEEL_DENSITY_KG_PER_M3,
            joint_length_m: None,
            tool_joint_od_m: None,
        }
    }

    /// Attribute `name` of every `<rect ...>` start tag with the given marker in it.
    fn rect_attr(svg: &str, marker: &str, name: &str) -> Vec<f64> {
        svg.split("<rect")
            .skip(1)
            .filter(|r| r.contains(marker))
            .map(|r| {
                let at = r.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
                r[at..at + r[at..].find('"').unwrap()].parse().unwrap()
            })
            .collect()
    }

    #[test]
    fn boxes_are_proportional_to_length_and_od_and_the_hot_is_marked() {
        let string = [
            section("bit", SectionKind::Bit, 10.0, 0.2),
            section("DP below", SectionKind::Dp, 300.0, 0.1),
            section("HOT", SectionKind::Hot, 10.0, 0.12),
            section("DP", SectionKind::Dp, 1680.0, 0.1),
        ];
        // Shown to 960 m: 1 px per metre over the 960 px between the margins.
        let svg = bha_strip_svg("test", &string, 960.0, UnitSystem::Si);
        roxmltree::Document::parse(&svg).expect("well-formed");
        // The magnified row (boxes without the `overview` class): 1 px per metre.
        let detail = |attr| {
            rect_attr(&svg, "<title>", attr)
                .into_iter()
                .skip(string.len())
                .collect::<Vec<f64>>()
        };
        assert_eq!(detail("width"), vec![10.0, 300.0, 10.0, 640.0]);
        let heights = detail("height");
        assert!((heights[0] - 2.0 * heights[1]).abs() < 1e-9, "{heights:?}");
        assert_eq!(rect_attr(&svg, "class=\"hot\"", "x"), vec![LEFT_PX + 310.0]);
        assert!(
            svg.contains("HOT 310 m from the bit (10.0 m, OD 120.0 mm)"),
            "{svg}"
        );
        // The whole-string row: 2000 m over 960 px, every section drawn once.
        let overview = rect_attr(&svg, "overview", "width");
        assert_eq!(overview.len(), string.len());
        assert!(
            (overview[3] - 1680.0 * 960.0 / 2000.0).abs() < 1e-2,
            "{overview:?}"
        );
        assert!(svg.contains("whole string, 2000 m to surface"));
        // Oilfield labels, the same drawing: 310 m = 1017 ft, 10 m = 32.8 ft, 120 mm =
        // 4.72 in, 2000 m = 6562 ft; the 960 m shown (3150 ft) ticked every 500 ft.
        let oilfield = bha_strip_svg("test", &string, 960.0, UnitSystem::Oilfield);
        assert!(oilfield.contains("HOT 1017 ft from the bit (32.8 ft, OD 4.72 in)"));
        assert!(oilfield.contains("whole string, 6562 ft to surface"));
        assert!(oilfield.contains(">500 ft<") && oilfield.contains(">3000 ft<"));
        assert!(!oilfield.contains(" m<") && !oilfield.contains(">3500 ft<"));
        assert_eq!(
            rect_attr(&oilfield, "class=\"hot\"", "x"),
            vec![LEFT_PX + 310.0]
        );
    }
}
