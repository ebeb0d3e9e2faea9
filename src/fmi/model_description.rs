//! `modelDescription.xml`, rendered from the table in [`super::variables`], and the GUID.
//!
//! The writer is our own (fmi-schema 0.8 cannot write valid FMI 2.0, docs/fmi.md §2.2). Element
//! order follows the XSD: CoSimulation, UnitDefinitions, TypeDefinitions, LogCategories,
//! DefaultExperiment, VendorAnnotations, ModelVariables, ModelStructure (Outputs,
//! InitialUnknowns).
//!
//! The GUID is a stable hash (FNV-1a 64 with two seeds, never `DefaultHasher`) of the XML
//! rendered with an empty guid, so a `modelDescription.xml` that does not match the binary is
//! refused at `fmi2Instantiate`. Nothing time- or machine-dependent goes into the text.

use super::variables::{Causality, EnumType, Initial, Kind, UNITS, Variability, variables};
use std::fmt::Write;
use std::sync::OnceLock;

/// `modelIdentifier` (the name of the shared library inside the .fmu).
pub const MODEL_IDENTIFIER: &str = "SphBlast";
/// `modelName`.
pub const MODEL_NAME: &str = "SphBlast";
/// The `Tool` of our `VendorAnnotations`: in its `Bounds`, `ExclusiveMin` elements name the
/// Real variables whose `min` is itself refused (`x > min`), with that `min`, and `Gap`
/// elements the Integers that refuse the values `first..=last` inside their `[min, max]`.
pub const VENDOR_TOOL: &str = "sphblast";

/// Default experiment of the default `charge` scene (measured at 400 particles/m): the shock
/// passes the farthest automatic probe (x = 2.347 m) at t = 0.292 ms and reaches the wall at
/// 2.5 m near 0.32 ms; its reflection is back at that probe only between 0.375 and 0.40 ms.
pub const DEFAULT_STOP_TIME: f64 = crate::scenes::DEFAULT_CHARGE_T_END;
/// Default communication step.
pub const DEFAULT_STEP_SIZE: f64 = 5e-6;

/// Log categories (all enabled by `fmi2SetDebugLogging(c, 1, 0, NULL)`).
pub const LOG_CATEGORIES: [(&str, &str); 5] = [
    ("logEvents", "Instantiation, initialisation, scene and solver set-up"),
    ("logStatusWarning", "Warnings"),
    ("logStatusDiscard", "Steps that failed and were discarded"),
    ("logStatusError", "Errors (always logged)"),
    ("logStep", "One line per fmi2DoStep: substeps and step sizes"),
];

/// A Real as xs:double: shortest round-trip form; INF/-INF/NaN spelled as the XSD wants.
pub fn fmt_real(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x == f64::INFINITY {
        "INF".into()
    } else if x == f64::NEG_INFINITY {
        "-INF".into()
    } else {
        format!("{x:?}")
    }
}

/// `s` escaped for XML (and HTML) text and attributes.
pub fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            c => o.push(c),
        }
    }
    o
}

/// Render the XML with the given guid.
pub fn render(guid: &str) -> String {
    let mut x = String::new();
    let w = &mut x;
    let _ = writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        w,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{MODEL_NAME}" guid="{guid}" description="{}" author="sphblast contributors" version="{}" license="MIT OR Apache-2.0" generationTool="sphblast {} (src/fmi/model_description.rs)" variableNamingConvention="structured" numberOfEventIndicators="0">"#,
        esc(
            "Godunov-type SPH (Sirotkin & Yoh 2013) blast-wave and shock-tube solver, planar, cylindrical or spherical: charge_energy in, probe pressure histories out"
        ),
        env!("CARGO_PKG_VERSION"),
        env!("CARGO_PKG_VERSION"),
    );
    let _ = writeln!(
        w,
        r#"  <CoSimulation modelIdentifier="{MODEL_IDENTIFIER}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#
    );
    let _ = writeln!(w, "  <UnitDefinitions>");
    for (name, [kg, m, s]) in UNITS {
        let mut attrs = String::new();
        for (k, e) in [("kg", kg), ("m", m), ("s", s)] {
            if e != 0 {
                let _ = write!(attrs, r#" {k}="{e}""#);
            }
        }
        let _ = writeln!(w, r#"    <Unit name="{}"><BaseUnit{attrs}/></Unit>"#, esc(name));
    }
    let _ = writeln!(w, "  </UnitDefinitions>");
    let _ = writeln!(w, "  <TypeDefinitions>");
    for t in EnumType::ALL {
        let _ = writeln!(w, r#"    <SimpleType name="{}" description="{}">"#, t.type_name(), esc(t.description()));
        let _ = writeln!(w, "      <Enumeration>");
        for it in t.items() {
            let _ = writeln!(w, r#"        <Item name="{}" value="{}" description="{}"/>"#, esc(it.name), it.value, esc(&it.description));
        }
        let _ = writeln!(w, "      </Enumeration>");
        let _ = writeln!(w, "    </SimpleType>");
    }
    let _ = writeln!(w, "  </TypeDefinitions>");
    let _ = writeln!(w, "  <LogCategories>");
    for (n, d) in LOG_CATEGORIES {
        let _ = writeln!(w, r#"    <Category name="{n}" description="{}"/>"#, esc(d));
    }
    let _ = writeln!(w, "  </LogCategories>");
    let _ = writeln!(
        w,
        r#"  <DefaultExperiment startTime="0.0" stopTime="{}" stepSize="{}"/>"#,
        fmt_real(DEFAULT_STOP_TIME),
        fmt_real(DEFAULT_STEP_SIZE)
    );
    // FMI 2.0's min is inclusive; the variables that refuse their min itself (a CFL number,
    // a density, γ: "> 0", "> 1") say so to tools that read this annotation (the Python
    // package checks values before a run); masters ignore it.
    let _ = writeln!(w, "  <VendorAnnotations>");
    // The XSD lets a Tool hold one element (xs:any, maxOccurs 1): one <Bounds> around them.
    let _ = writeln!(w, r#"    <Tool name="{VENDOR_TOOL}">"#);
    let _ = writeln!(w, "      <Bounds>");
    for d in variables() {
        if let Kind::Real { min: Some(m), min_exclusive: true, .. } = d.kind {
            let _ = writeln!(w, r#"        <ExclusiveMin name="{}" value="{}"/>"#, esc(&d.name), fmt_real(m));
        }
    }
    // Integers that refuse the values first..=last inside [min, max] (particles: 0 and 1,
    // between -1 = the scene's default and 2).
    for d in variables() {
        if let Some((first, last)) = crate::fmi::variables::integer_gap(d.var) {
            let _ = writeln!(w, r#"        <Gap name="{}" first="{first}" last="{last}"/>"#, esc(&d.name));
        }
    }
    let _ = writeln!(w, "      </Bounds>");
    let _ = writeln!(w, "    </Tool>");
    let _ = writeln!(w, "  </VendorAnnotations>");
    let _ = writeln!(w, "  <ModelVariables>");
    let mut outputs = Vec::new();
    for (i, d) in variables().iter().enumerate() {
        let index = i + 1;
        let _ = writeln!(w, "    <!-- index {index} -->");
        let causality = match d.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => {
                outputs.push(index);
                "output"
            }
        };
        let variability = match d.variability {
            Variability::Fixed => "fixed",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        };
        let initial = match d.initial {
            Some(Initial::Exact) => r#" initial="exact""#,
            Some(Initial::Calculated) => r#" initial="calculated""#,
            None => "",
        };
        let _ = writeln!(
            w,
            r#"    <ScalarVariable name="{}" valueReference="{}" description="{}" causality="{causality}" variability="{variability}"{initial}>"#,
            esc(&d.name),
            d.vr,
            esc(&d.description)
        );
        match &d.kind {
            Kind::Real { start, min, max, unit, .. } => {
                let mut a = String::new();
                if let Some(u) = unit {
                    let _ = write!(a, r#" unit="{}""#, esc(u));
                }
                if let Some(m) = min {
                    let _ = write!(a, r#" min="{}""#, fmt_real(*m));
                }
                if let Some(m) = max {
                    let _ = write!(a, r#" max="{}""#, fmt_real(*m));
                }
                if let Some(s) = start {
                    let _ = write!(a, r#" start="{}""#, fmt_real(*s));
                }
                let _ = writeln!(w, "      <Real{a}/>");
            }
            Kind::Integer { start, min, max } => {
                let mut a = String::new();
                if let Some(m) = min {
                    let _ = write!(a, r#" min="{m}""#);
                }
                if let Some(m) = max {
                    let _ = write!(a, r#" max="{m}""#);
                }
                if let Some(s) = start {
                    let _ = write!(a, r#" start="{s}""#);
                }
                let _ = writeln!(w, "      <Integer{a}/>");
            }
            Kind::Enumeration { ty, start } => {
                let _ = writeln!(w, r#"      <Enumeration declaredType="{}" start="{start}"/>"#, ty.type_name());
            }
        }
        let _ = writeln!(w, "    </ScalarVariable>");
    }
    let _ = writeln!(w, "  </ModelVariables>");
    let _ = writeln!(w, "  <ModelStructure>");
    let _ = writeln!(w, "    <Outputs>");
    for i in &outputs {
        // No direct feedthrough: an input set at t acts over the following step only.
        let _ = writeln!(w, r#"      <Unknown index="{i}" dependencies=""/>"#);
    }
    let _ = writeln!(w, "    </Outputs>");
    let _ = writeln!(w, "    <InitialUnknowns>");
    for i in &outputs {
        // During initialisation the outputs depend on the parameters and on charge_energy
        // (deposited at the start time): no dependencies attribute = depends on all knowns.
        let _ = writeln!(w, r#"      <Unknown index="{i}"/>"#);
    }
    let _ = writeln!(w, "    </InitialUnknowns>");
    let _ = writeln!(w, "  </ModelStructure>");
    let _ = writeln!(w, "</fmiModelDescription>");
    x
}

fn fnv1a64(seed: u64, bytes: &[u8]) -> u64 {
    let mut h = seed;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Stable 128-bit hash of `bytes`: FNV-1a 64 from the standard offset basis and from a second
/// fixed seed.
pub fn stable_hash128(bytes: &[u8]) -> u128 {
    let a = fnv1a64(0xcbf2_9ce4_8422_2325, bytes);
    let b = fnv1a64(0x6c62_272e_07bb_0142, bytes);
    ((a as u128) << 64) | b as u128
}

/// The GUID: the stable hash of the XML rendered with `guid=""`, as `{8-4-4-4-12}`.
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| {
        let h = stable_hash128(render("").as_bytes());
        let s = format!("{h:032x}");
        format!("{{{}-{}-{}-{}-{}}}", &s[0..8], &s[8..12], &s[12..16], &s[16..20], &s[20..32])
    })
}

/// The final `modelDescription.xml`.
pub fn model_description() -> String {
    render(guid())
}
