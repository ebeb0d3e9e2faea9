//! Writing the .fmu archive, reproducibly: fixed entry order, fixed timestamps
//! (1980-01-01, `zip::DateTime::default()`), fixed permissions, forward slashes.
//! Shared with `tests/fmi_importer.rs` through `#[path]`.

#![allow(dead_code)]

use std::io::{Cursor, Write};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// FMI 2.0 platform folder of this machine.
pub fn platform_folder() -> &'static str {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", _) => "linux64",
        ("windows", _) => "win64",
        ("macos", _) => "darwin64",
        _ => "unknown",
    }
}

/// Shared-library suffix of this machine.
pub fn library_suffix() -> &'static str {
    match std::env::consts::OS {
        "windows" => "dll",
        "macos" => "dylib",
        _ => "so",
    }
}

/// `documentation/index.html`, the entry point FMI 2.0 (§2.3) names for an FMU's
/// documentation: the variable table (the same text as `variables.md`) in a `<pre>` block.
pub fn index_html(model_identifier: &str, variables_md: &str) -> String {
    use sphblast::fmi::model_description::esc;
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{id} FMU</title></head>\n<body>\n\
         <h1>{id}</h1>\n<p>FMI 2.0 Co-Simulation FMU. The variables (also in <a href=\"variables.md\">variables.md</a>):</p>\n\
         <pre>\n{body}</pre>\n</body>\n</html>\n",
        id = esc(model_identifier),
        body = esc(variables_md)
    )
}

/// The bytes of an .fmu: `modelDescription.xml`, `binaries/<platform>/<id>.<suffix>`,
/// `resources/` and `documentation/` (`index.html`, `variables.md`), with this machine's platform folder.
pub fn fmu_bytes(xml: &str, library: &[u8], model_identifier: &str, variables_md: &str) -> std::io::Result<Vec<u8>> {
    fmu_bytes_multi(xml, &[(platform_folder(), library_suffix(), library)], model_identifier, variables_md)
}

/// The bytes of an .fmu with one library per platform: `(folder, suffix, bytes)`, e.g.
/// `("linux64", "so", ..)` and `("win64", "dll", ..)`, in the order given.
pub fn fmu_bytes_multi(
    xml: &str,
    libraries: &[(&str, &str, &[u8])],
    model_identifier: &str,
    variables_md: &str,
) -> std::io::Result<Vec<u8>> {
    let mut z = ZipWriter::new(Cursor::new(Vec::new()));
    let file = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .compression_level(Some(9))
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    let exe = file.unix_permissions(0o755);
    let dir = SimpleFileOptions::default().last_modified_time(DateTime::default()).unix_permissions(0o755);
    z.start_file("modelDescription.xml", file)?;
    z.write_all(xml.as_bytes())?;
    z.add_directory("binaries/", dir)?;
    for (plat, suffix, library) in libraries {
        z.add_directory(format!("binaries/{plat}/"), dir)?;
        z.start_file(format!("binaries/{plat}/{model_identifier}.{suffix}"), exe)?;
        z.write_all(library)?;
    }
    z.add_directory("documentation/", dir)?;
    z.start_file("documentation/index.html", file)?;
    z.write_all(index_html(model_identifier, variables_md).as_bytes())?;
    z.start_file("documentation/variables.md", file)?;
    z.write_all(variables_md.as_bytes())?;
    z.add_directory("resources/", dir)?;
    Ok(z.finish()?.into_inner())
}
