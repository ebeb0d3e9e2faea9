//! `modelDescription.xml` of `Sdof.fmu`, rendered from [`crate::variables::VARIABLES`], and
//! its GUID: a stable hash (FNV-1a 64 with two seeds) of the XML rendered with `guid=""`,
//! so an XML that does not match the binary is refused at `fmi2Instantiate`. Element order
//! follows the FMI 2.0 XSD.

use crate::variables::{Causality, UNITS, VARIABLES, num};
use std::fmt::Write;
use std::sync::OnceLock;

/// `modelIdentifier` (the shared library is `binaries/<platform>/Sdof.<suffix>`).
pub const MODEL_IDENTIFIER: &str = "Sdof";

/// Default experiment: three natural periods of the default structure (T = 2 pi sqrt(M/K) = 62.8 ms).
pub const DEFAULT_STOP_TIME: f64 = 0.2;
/// Default communication step.
pub const DEFAULT_STEP_SIZE: f64 = 1e-4;

/// Log categories: name, description. Warnings, errors and discards are always logged.
pub const LOG_CATEGORIES: [(&str, &str); 4] = [
    ("logEvents", "Instantiation, initialisation, yield and unloading events"),
    ("logStatusWarning", "Warnings, e.g. unknown categories given to fmi2SetDebugLogging (always logged)"),
    ("logStatusDiscard", "Steps that failed and were discarded (always logged)"),
    ("logStatusError", "Errors (always logged)"),
];

fn real(x: f64) -> String {
    format!("{x:?}")
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The XML with the given guid.
pub fn render(guid: &str) -> String {
    let mut x = String::new();
    let w = &mut x;
    let v = env!("CARGO_PKG_VERSION");
    let _ = writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        w,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="Sdof" guid="{guid}" description="{}" author="sphblast contributors" version="{v}" license="MIT OR Apache-2.0" generationTool="sdof {v} (sdof/src/model_description.rs)" variableNamingConvention="flat" numberOfEventIndicators="0">"#,
        esc(
            "Single-degree-of-freedom elastic-perfectly-plastic structure (UFC 3-340-02 / Biggs), integrated exactly for a pressure held constant over each step: pressure in, displacement and velocity out"
        )
    );
    let _ = writeln!(
        w,
        r#"  <CoSimulation modelIdentifier="{MODEL_IDENTIFIER}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#
    );
    let _ = writeln!(w, "  <UnitDefinitions>");
    for (name, e) in UNITS {
        let mut a = String::new();
        for (k, n) in ["kg", "m", "s"].iter().zip(e) {
            if n != 0 {
                let _ = write!(a, r#" {k}="{n}""#);
            }
        }
        let _ = writeln!(w, r#"    <Unit name="{}"><BaseUnit{a}/></Unit>"#, esc(name));
    }
    let _ = writeln!(w, "  </UnitDefinitions>");
    let _ = writeln!(w, "  <LogCategories>");
    for (n, d) in LOG_CATEGORIES {
        let _ = writeln!(w, r#"    <Category name="{n}" description="{}"/>"#, esc(d));
    }
    let _ = writeln!(w, "  </LogCategories>");
    let _ = writeln!(
        w,
        r#"  <DefaultExperiment startTime="0.0" stopTime="{}" stepSize="{}"/>"#,
        real(DEFAULT_STOP_TIME),
        real(DEFAULT_STEP_SIZE)
    );
    let _ = writeln!(w, "  <ModelVariables>");
    let mut outputs = Vec::new();
    for (i, d) in VARIABLES.iter().enumerate() {
        let index = i + 1;
        let _ = writeln!(w, "    <!-- index {index} -->");
        let (causality, variability, initial) = match d.causality {
            Causality::Parameter => ("parameter", "fixed", r#" initial="exact""#),
            Causality::Input => ("input", "continuous", ""),
            Causality::Output => {
                outputs.push(index);
                ("output", "continuous", r#" initial="calculated""#)
            }
        };
        let _ = writeln!(
            w,
            r#"    <ScalarVariable name="{}" valueReference="{}" description="{}" causality="{causality}" variability="{variability}"{initial}>"#,
            d.name,
            d.vr,
            esc(d.description)
        );
        let mut a = String::new();
        if let Some(u) = d.unit {
            let _ = write!(a, r#" unit="{}""#, esc(u));
        }
        if let Some((lo, hi)) = d.range {
            let _ = write!(a, r#" min="{}" max="{}""#, num(lo), num(hi));
        }
        if let Some(s) = d.start {
            let _ = write!(a, r#" start="{}""#, real(s));
        }
        let _ = writeln!(w, "      <Real{a}/>");
        let _ = writeln!(w, "    </ScalarVariable>");
    }
    let _ = writeln!(w, "  </ModelVariables>");
    let _ = writeln!(w, "  <ModelStructure>");
    let _ = writeln!(w, "    <Outputs>");
    for i in &outputs {
        // No direct feedthrough: the pressure set at t acts over the following step only.
        let _ = writeln!(w, r#"      <Unknown index="{i}" dependencies=""/>"#);
    }
    let _ = writeln!(w, "    </Outputs>");
    let _ = writeln!(w, "    <InitialUnknowns>");
    for i in &outputs {
        // At the start time the outputs depend on the parameters (no dependencies attribute:
        // on all knowns).
        let _ = writeln!(w, r#"      <Unknown index="{i}"/>"#);
    }
    let _ = writeln!(w, "    </InitialUnknowns>");
    let _ = writeln!(w, "  </ModelStructure>");
    let _ = writeln!(w, "</fmiModelDescription>");
    x
}

/// FNV-1a 64 of `bytes` from `seed` (the offset basis).
pub(crate) fn fnv1a64(seed: u64, bytes: &[u8]) -> u64 {
    bytes.iter().fold(seed, |h, &b| (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3))
}

/// The GUID: the hash of the XML rendered with `guid=""`, as `{8-4-4-4-12}` hex digits.
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| {
        let xml = render("");
        let s = format!("{:016x}{:016x}", fnv1a64(0xcbf2_9ce4_8422_2325, xml.as_bytes()), fnv1a64(0x6c62_272e_07bb_0142, xml.as_bytes()));
        format!("{{{}-{}-{}-{}-{}}}", &s[0..8], &s[8..12], &s[12..16], &s[16..20], &s[20..32])
    })
}

/// The final `modelDescription.xml`.
pub fn model_description() -> String {
    render(guid())
}
