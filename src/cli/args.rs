//! Value parsers shared by the subcommands. Names come from the library's enums, so the
//! command line lists exactly what the library offers.

use clap::builder::{PossibleValuesParser, TypedValueParser};
use sphblast::config::{Limiter, Mode};
use sphblast::geometry::Geometry;
use sphblast::kernel::KernelKind;
use sphblast::riemann::RiemannSolverKind;
use sphblast::scenes::{ChargeModel, Layout, SceneKind};

pub fn scene_parser() -> impl TypedValueParser<Value = SceneKind> {
    PossibleValuesParser::new(SceneKind::EVERY.map(SceneKind::name)).map(|s| SceneKind::from_name(&s).expect("a possible value"))
}

pub fn solver_parser() -> impl TypedValueParser<Value = RiemannSolverKind> {
    PossibleValuesParser::new(RiemannSolverKind::ALL.map(RiemannSolverKind::name))
        .map(|s| RiemannSolverKind::from_name(&s).expect("a possible value"))
}

pub fn mode_parser() -> impl TypedValueParser<Value = Mode> {
    PossibleValuesParser::new(Mode::ALL.map(Mode::name)).map(|s| Mode::from_name(&s).expect("a possible value"))
}

pub fn limiter_parser() -> impl TypedValueParser<Value = Limiter> {
    PossibleValuesParser::new(Limiter::ALL.map(Limiter::name)).map(|s| Limiter::from_name(&s).expect("a possible value"))
}

pub fn layout_parser() -> impl TypedValueParser<Value = Layout> {
    PossibleValuesParser::new(Layout::ALL.map(Layout::name)).map(|s| Layout::from_name(&s).expect("a possible value"))
}

pub fn kernel_parser() -> impl TypedValueParser<Value = KernelKind> {
    PossibleValuesParser::new(KernelKind::ALL.map(KernelKind::name)).map(|s| KernelKind::from_name(&s).expect("a possible value"))
}

pub fn geometry_parser() -> impl TypedValueParser<Value = Geometry> {
    PossibleValuesParser::new(Geometry::ALL.map(Geometry::name)).map(|s| Geometry::from_name(&s).expect("a possible value"))
}

pub fn charge_model_parser() -> impl TypedValueParser<Value = ChargeModel> {
    PossibleValuesParser::new(ChargeModel::ALL.map(ChargeModel::name)).map(|s| ChargeModel::from_name(&s).expect("a possible value"))
}

/// `r1,r2,...`: one or more comma-separated numbers (range checks are the library's).
pub fn parse_list(s: &str) -> Result<Vec<f64>, String> {
    s.split(',')
        .map(str::trim)
        .enumerate()
        .map(|(k, p)| p.parse::<f64>().map_err(|_| format!("value {} = '{p}' is not a number (expected r1,r2,...)", k + 1)))
        .collect()
}

/// `rho,u,p`: exactly three comma-separated numbers (range checks are the library's).
pub fn parse_state(s: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(format!("expected 3 comma-separated numbers rho,u,p, got {} value(s)", parts.len()));
    }
    let mut out = [0.0; 3];
    for (k, (o, p)) in out.iter_mut().zip(&parts).enumerate() {
        let name = ["rho", "u", "p"][k];
        *o = p.parse::<f64>().map_err(|_| format!("{name} = '{p}' is not a number (expected rho,u,p)"))?;
    }
    Ok(out)
}

/// A count: a whole number >= 0 (`1e3` is accepted); ranges are checked later, with the
/// library's messages.
pub fn parse_count(s: &str) -> Result<usize, String> {
    let t = s.trim();
    if let Ok(n) = t.parse::<usize>() {
        return Ok(n);
    }
    match t.parse::<f64>() {
        Ok(v) if v >= 0.0 && v.fract() == 0.0 && v <= 9.007_199_254_740_992e15 => Ok(v as usize),
        _ => Err("expected a whole number >= 0".into()),
    }
}

/// `--particles`: a whole number in the range the scenes take
/// ([`sphblast::scenes::RESOLUTION`]), said in the parser's message instead of the generic
/// "whole number".
pub fn parse_particles(s: &str) -> Result<usize, String> {
    let range = sphblast::scenes::RESOLUTION;
    match parse_count(s) {
        Ok(n) if range.contains(&n) => Ok(n),
        _ => Err(format!("expected a whole number with {} <= N <= {}", range.start(), range.end())),
    }
}

/// `--max-steps`: a whole number >= 1 (`1e8` is accepted, as the docs write the default).
pub fn parse_max_steps(s: &str) -> Result<u64, String> {
    match parse_count(s) {
        Ok(n) if n >= 1 => Ok(n as u64),
        _ => Err("expected a whole number >= 1 (e.g. 1e8, the default)".into()),
    }
}

/// `--threads`: a whole number 1 ..= [`super::run::MAX_THREADS`].
pub fn parse_threads(s: &str) -> Result<usize, String> {
    let max = super::run::MAX_THREADS;
    match parse_count(s) {
        Ok(n) if (1..=max).contains(&n) => Ok(n),
        _ => Err(format!("expected a whole number with 1 <= N <= {max}")),
    }
}

/// `--order`: 1 or 2.
pub fn parse_order(s: &str) -> Result<u8, String> {
    match s.trim() {
        "1" => Ok(1),
        "2" => Ok(2),
        _ => Err("expected 1 or 2".into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn states() {
        assert_eq!(parse_state("1, -2,0.4"), Ok([1.0, -2.0, 0.4]));
        assert!(parse_state("1,0").unwrap_err().contains("got 2"));
        assert!(parse_state("1,x,2").unwrap_err().contains("'x'"));
        assert!(parse_state("1,nan,2").unwrap()[1].is_nan());
        assert_eq!(parse_count("400"), Ok(400));
        assert_eq!(parse_count("1e3"), Ok(1000));
        assert!(parse_count("-5").is_err());
        assert!(parse_count("2.5").is_err());
        assert!(parse_count("nan").is_err());
        assert_eq!(parse_particles("2"), Ok(2));
        for bad in ["-5", "1", "0", "1e8", "x"] {
            assert_eq!(parse_particles(bad), Err("expected a whole number with 2 <= N <= 10000000".to_string()), "{bad}");
        }
        assert_eq!(parse_threads("1"), Ok(1));
        assert!(parse_threads("0").unwrap_err().contains("1 <= N <= 1024"));
        assert!(parse_threads("-1").unwrap_err().contains("1 <= N <= 1024"));
        assert_eq!(parse_list("1, 2,5"), Ok(vec![1.0, 2.0, 5.0]));
        assert!(parse_list("1,,2").unwrap_err().contains("value 2"));
    }
}
