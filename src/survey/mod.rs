//! TEMPORARY stand-in, replaced by the survey module from its worktree.
#[derive(Debug, Clone, Copy)]
pub struct Station { pub md_m: f64, pub inclination_rad: f64, pub azimuth_rad: f64 }
#[derive(Debug, Clone, Copy)]
pub struct SurveyPoint { pub md_m: f64, pub inclination_rad: f64, pub azimuth_rad: f64, pub tvd_m: f64, pub north_m: f64, pub east_m: f64, pub dogleg_severity_rad_per_m: f64 }
#[derive(Debug, Clone)]
pub struct Survey { s: Vec<Station> }
#[derive(Debug, thiserror::Error)]
#[error("survey error")]
pub struct SurveyError;
pub enum LengthUnit { Metre, Foot }
impl Survey {
    pub fn new(s: Vec<Station>) -> Result<Survey, SurveyError> { Ok(Survey { s }) }
    pub fn final_md_m(&self) -> f64 { self.s.last().unwrap().md_m }
    pub fn stations(&self) -> &[Station] { &self.s }
    pub fn at(&self, md: f64) -> SurveyPoint {
        let i = self.s.iter().position(|x| x.md_m >= md).unwrap_or(self.s.len() - 1).max(1);
        let (a, b) = (self.s[i - 1], self.s[i]);
        let x = ((md - a.md_m) / (b.md_m - a.md_m)).clamp(0.0, 1.0);
        SurveyPoint { md_m: md, inclination_rad: a.inclination_rad + x * (b.inclination_rad - a.inclination_rad), azimuth_rad: a.azimuth_rad, tvd_m: 0.0, north_m: 0.0, east_m: 0.0, dogleg_severity_rad_per_m: 0.0 }
    }
}
pub fn read_csv(_p: &std::path::Path, _u: LengthUnit) -> Result<Vec<Station>, SurveyError> { Err(SurveyError) }
