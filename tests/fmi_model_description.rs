//! The committed `modelDescription/modelDescription.xml` and `VARIABLES.md` are the ones the
//! table generates (UPDATE_GOLDEN=1 rewrites them), value references and names are unique,
//! and the XML parses with fmi-schema and agrees with the table.

use sphblast::fmi::model_description::{MODEL_IDENTIFIER, guid, model_description, render};
use sphblast::fmi::variables::{BaseType, Causality, Kind, variables, variables_markdown};
use std::collections::HashSet;
use std::path::PathBuf;

fn golden(name: &str, generated: &str) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("modelDescription").join(name);
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, generated).unwrap();
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "{} differs from the table in src/fmi/variables.rs; review the change and run \
         `UPDATE_GOLDEN=1 cargo test --test fmi_model_description` (or `cargo fmu -- write-docs`)",
        path.display()
    );
}

#[test]
fn committed_model_description_is_the_generated_one() {
    golden("modelDescription.xml", &model_description());
}

#[test]
fn committed_variable_table_is_the_generated_one() {
    golden("VARIABLES.md", &variables_markdown());
}

#[test]
fn value_references_and_names_are_unique() {
    let mut vrs = HashSet::new();
    let mut names = HashSet::new();
    for d in variables() {
        assert!(vrs.insert(d.vr), "value reference {} used twice (second: {})", d.vr, d.name);
        assert!(names.insert(d.name.clone()), "name {} used twice", d.name);
    }
}

#[test]
fn guid_is_a_stable_hash_of_the_xml() {
    let g = guid();
    assert_eq!(g.len(), 38);
    assert!(model_description().contains(&format!("guid=\"{g}\"")));
    assert_eq!(render("").replace("guid=\"\"", &format!("guid=\"{g}\"")), model_description());
    assert_eq!(sphblast::fmi::model_description::stable_hash128(b""), 0xcbf29ce484222325_6c62272e07bb0142, "FNV-1a offsets");
}

#[test]
fn issue_variable_names_are_present() {
    let mut want: Vec<String> = [
        "scene",
        "riemann_solver",
        "mode",
        "particles",
        "cfl",
        "gamma",
        "left.density",
        "left.velocity",
        "left.pressure",
        "right.density",
        "right.velocity",
        "right.pressure",
        "diaphragm_position",
        "charge.width",
        "ambient.density",
        "ambient.pressure",
        "tube.length",
        "charge_energy",
        "total_mass",
        "total_momentum",
        "total_energy",
        "interface_position",
        "particle_count",
        "step_count",
        "clipped_pairs",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for k in 1..=8 {
        want.push(format!("probe[{k}].position"));
        for f in ["pressure", "density", "velocity", "peak_pressure", "impulse", "arrival_time"] {
            want.push(format!("probe[{k}].{f}"));
        }
    }
    let have: HashSet<&str> = variables().iter().map(|d| d.name.as_str()).collect();
    for w in &want {
        assert!(have.contains(w.as_str()), "missing variable {w}");
    }
}

#[test]
fn xml_parses_with_fmi_schema_and_matches_the_table() {
    use fmi_schema::fmi2::{Fmi2ModelDescription, ScalarVariableElement};
    let xml = model_description();
    let md: Fmi2ModelDescription = fmi_schema::deserialize(&xml).expect("fmi-schema parses our XML");
    assert_eq!(md.guid, guid());
    assert_eq!(md.fmi_version, "2.0");
    let cs = md.co_simulation.as_ref().expect("CoSimulation element");
    assert_eq!(cs.model_identifier, MODEL_IDENTIFIER);
    let vars = &md.model_variables.variables;
    assert_eq!(vars.len(), variables().len());
    for (sv, d) in vars.iter().zip(variables()) {
        assert_eq!(sv.name, d.name);
        assert_eq!(sv.value_reference, d.vr);
        let base = match &sv.elem {
            ScalarVariableElement::Real(_) => BaseType::Real,
            ScalarVariableElement::Integer(_) | ScalarVariableElement::Enumeration => BaseType::Integer,
            other => panic!("{}: unexpected element {other:?}", d.name),
        };
        assert_eq!(base, d.kind.base(), "{}", d.name);
        if let Kind::Enumeration { .. } = d.kind {
            assert!(matches!(sv.elem, ScalarVariableElement::Enumeration), "{}", d.name);
        }
        let c = format!("{:?}", sv.causality).to_lowercase();
        let want = match d.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        };
        assert!(c.contains(want), "{}: causality {c} vs {want}", d.name);
    }
    let n_out = variables().iter().filter(|d| d.causality == Causality::Output).count();
    assert_eq!(md.model_structure.outputs.unknowns.len(), n_out);
    assert_eq!(md.model_structure.initial_unknowns.unknowns.len(), n_out);
}
