//! The win64 DLLs of the built .fmu (`cargo fmu` first): `binaries/win64/<id>.dll` is a PE32+
//! x86-64 DLL that exports exactly the fmi2* functions of `binaries/linux64/<id>.so` (nothing
//! else) and imports only Windows system DLLs; and, where wine is installed, a small C host
//! (fmu/host/fmi_host.c, cross-compiled with zig) loads it, runs one fmi2DoStep and reads the
//! same output as the same host built natively on the .so.
//!
//! Without binaries/win64 in the .fmu the tests print why and pass, unless
//! `SPHBLAST_REQUIRE_WIN64=1` (scripts/test.sh): then they fail. The wine run is skipped with
//! a message where `wine` or zig is missing (also under `SPHBLAST_REQUIRE_WIN64=1`).

use object::{Architecture, BinaryFormat, Object};
use std::collections::BTreeSet;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

fn require() -> bool {
    std::env::var("SPHBLAST_REQUIRE_WIN64").is_ok_and(|v| v == "1")
}

/// `(modelDescription.xml, linux .so, win64 .dll)` of target/fmu/<id>.fmu; None (with the
/// reason printed) where the .fmu or its win64 binary is missing and win64 is not required.
fn fmu_parts(id: &str) -> Option<(String, Vec<u8>, Vec<u8>)> {
    let path = root().join("target/fmu").join(format!("{id}.fmu"));
    let Ok(file) = std::fs::File::open(&path) else {
        assert!(!require(), "{} is missing: run `cargo fmu` first", path.display());
        eprintln!("SKIP: {} is missing (run `cargo fmu` first)", path.display());
        return None;
    };
    let mut z = zip::ZipArchive::new(file).expect("the .fmu is a zip archive");
    let mut read = |name: &str| -> Option<Vec<u8>> {
        let mut e = z.by_name(name).ok()?;
        let mut v = Vec::new();
        e.read_to_end(&mut v).unwrap();
        Some(v)
    };
    let xml = String::from_utf8(read("modelDescription.xml").expect("modelDescription.xml")).unwrap();
    let so = read(&format!("binaries/linux64/{id}.so")).expect("binaries/linux64");
    let Some(dll) = read(&format!("binaries/win64/{id}.dll")) else {
        assert!(!require(), "{} has no binaries/win64/{id}.dll (SPHBLAST_REQUIRE_WIN64=1)", path.display());
        eprintln!("SKIP: {} has no binaries/win64/{id}.dll (cargo fmu warned why)", path.display());
        return None;
    };
    Some((xml, so, dll))
}

/// Exported symbol names of a shared library (ELF: the dynamic symbols it defines; PE: the
/// export table).
fn exports(bytes: &[u8]) -> BTreeSet<String> {
    let f = object::File::parse(bytes).expect("an object file");
    f.exports()
        .expect("exports")
        .map(|e| String::from_utf8(e.unwrap().name().name().expect("exported by name").to_vec()).unwrap())
        .collect()
}

/// Windows system DLLs (lower case) that the DLL may import; `api-ms-win-*` API sets too.
const SYSTEM_DLLS: &[&str] = &[
    "kernel32.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "ucrtbase.dll",
    "bcrypt.dll",
    "bcryptprimitives.dll",
    "advapi32.dll",
    "userenv.dll",
    "ws2_32.dll",
    "synchronization.dll",
];

fn check_dll(id: &str) {
    let Some((xml, so, dll)) = fmu_parts(id) else { return };
    let pe = object::File::parse(&*dll).expect("the DLL parses");
    assert_eq!(pe.format(), BinaryFormat::Pe, "{id}.dll is a PE file");
    assert!(pe.is_64(), "{id}.dll is PE32+");
    assert_eq!(pe.architecture(), Architecture::X86_64, "{id}.dll is x86-64");
    assert!(matches!(pe, object::File::Pe64(_)));
    // The link time is cleared (`cargo fmu`), so every build of the same sources packs the
    // same bytes: the COFF header's TimeDateStamp, 4 bytes after the PE signature's 4.
    let e_lfanew = u32::from_le_bytes(dll[0x3c..0x40].try_into().unwrap()) as usize;
    assert_eq!(&dll[e_lfanew..e_lfanew + 4], b"PE\0\0");
    assert_eq!(&dll[e_lfanew + 8..e_lfanew + 12], &[0u8; 4], "{id}.dll carries a link time");

    let linux: BTreeSet<String> = exports(&so).into_iter().filter(|n| n.starts_with("fmi2")).collect();
    let win = exports(&dll);
    assert!(linux.contains("fmi2Instantiate") && linux.contains("fmi2DoStep"), "{id}.so exports {linux:?}");
    assert_eq!(win, linux, "{id}.dll exports exactly the fmi2* functions of {id}.so");
    assert!(xml.contains(&format!("modelIdentifier=\"{id}\"")));

    let imports: BTreeSet<String> = pe
        .imports()
        .expect("imports")
        .map(|i| i.unwrap())
        .map(|i| String::from_utf8(i.library().to_vec()).unwrap().to_ascii_lowercase())
        .collect();
    let foreign: Vec<&String> = imports.iter().filter(|l| !l.starts_with("api-ms-win-") && !SYSTEM_DLLS.contains(&l.as_str())).collect();
    assert!(foreign.is_empty(), "{id}.dll imports non-system DLLs {foreign:?} (all: {imports:?})");
    eprintln!("{id}.dll: PE32+ x86-64, {} bytes, exports {} fmi2 functions (= {id}.so), imports {imports:?}", dll.len(), win.len());
}

#[test]
fn sphblast_dll_exports_the_fmi2_set_and_imports_system_dlls_only() {
    check_dll("SphBlast");
}

#[test]
fn sdof_dll_exports_the_fmi2_set_and_imports_system_dlls_only() {
    check_dll("Sdof");
}

fn guid(xml: &str) -> String {
    let i = xml.find("guid=\"").expect("guid") + 6;
    xml[i..i + xml[i..].find('"').unwrap()].to_string()
}

fn have(cmd: &str, arg: &str) -> bool {
    Command::new(cmd).arg(arg).output().is_ok_and(|o| o.status.success())
}

fn output(c: &mut Command) -> String {
    let o = c.output().unwrap_or_else(|e| panic!("cannot run {c:?}: {e}"));
    assert!(o.status.success(), "{c:?} failed: {}\n{}", o.status, String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).unwrap().trim().to_string()
}

/// One fmi2DoStep of `id` through fmu/host/fmi_host.c: on the DLL under wine and on the .so
/// natively; the output `vr` agrees.
fn host_run(id: &str, host_args: &[&str]) {
    let Some((xml, so, dll)) = fmu_parts(id) else { return };
    if !have("wine", "--version") {
        eprintln!("SKIP: wine is not installed (Debian: apt-get install wine64 wine): the DLL was not loaded");
        return;
    }
    // zig from the ziglang wheel (the venv that has cargo-zigbuild, first on PATH).
    if !Command::new("python3").args(["-c", "import ziglang"]).status().is_ok_and(|s| s.success()) {
        eprintln!("SKIP: python3 has no ziglang (scripts/fmu_env.sh): cannot cross-compile the host");
        return;
    }
    let dir = root().join("target/fmu-host").join(id);
    std::fs::create_dir_all(&dir).unwrap();
    let src = root().join("fmu/host/fmi_host.c");
    let exe = dir.join("fmi_host.exe");
    output(Command::new("python3").args(["-m", "ziglang", "cc", "-target", "x86_64-windows-gnu", "-O2", "-o"]).arg(&exe).arg(&src));
    let native = dir.join("fmi_host");
    output(Command::new("cc").args(["-O2", "-o"]).arg(&native).arg(&src).arg("-ldl"));
    let dll_path = dir.join(format!("{id}.dll"));
    let so_path = dir.join(format!("{id}.so"));
    std::fs::write(&dll_path, &dll).unwrap();
    std::fs::write(&so_path, &so).unwrap();
    let g = guid(&xml);
    // A prefix of its own, kept in target/ (its first creation takes a while); no Mono/Gecko.
    let prefix = root().join("target/wine-prefix");
    let wine = |args: &[&std::ffi::OsStr]| {
        let mut c = Command::new("wine");
        c.args(args)
            .current_dir(&dir)
            .env("WINEPREFIX", &prefix)
            .env("WINEDEBUG", "-all")
            .env("WINEDLLOVERRIDES", "mscoree,mshtml=")
            .env_remove("DISPLAY");
        c
    };
    if !prefix.join("system.reg").is_file() {
        output(&mut wine(&["wineboot".as_ref(), "-i".as_ref()]));
    }
    // Windows 10+ always has bcryptprimitives.dll (Rust's std imports ProcessPrng from it);
    // older wine (8.0) has not: a test-only stand-in next to the host (fmu/host/bcryptprimitives.c).
    if !prefix.join("drive_c/windows/system32/bcryptprimitives.dll").is_file() {
        eprintln!("{id}: this wine has no bcryptprimitives.dll: the test-only stand-in fmu/host/bcryptprimitives.c is used");
        let stub = root().join("fmu/host/bcryptprimitives.c");
        output(
            Command::new("python3")
                .args(["-m", "ziglang", "cc", "-target", "x86_64-windows-gnu", "-O2", "-shared", "-o"])
                .arg(dir.join("bcryptprimitives.dll"))
                .arg(&stub)
                .arg("-ladvapi32"),
        );
    }
    let dll_name = format!("{id}.dll");
    let mut run_args: Vec<&std::ffi::OsStr> = vec![exe.as_os_str(), dll_name.as_ref(), g.as_ref()];
    run_args.extend(host_args.iter().map(|a| std::ffi::OsStr::new(*a)));
    let on_wine = output(&mut wine(&run_args));
    let on_linux = output(Command::new(&native).arg(&so_path).arg(&g).args(host_args));
    let w: f64 = on_wine.lines().last().unwrap().trim().parse().unwrap_or_else(|_| panic!("wine printed {on_wine:?}"));
    let l: f64 = on_linux.parse().unwrap();
    eprintln!("{id}: fmi_host {host_args:?}: win64 DLL under wine {w:e}, linux64 .so {l:e}");
    assert!(w.is_finite() && w != 0.0, "{id}: a nonzero output");
    assert!((w - l).abs() <= 1e-12 * l.abs(), "{id}: win64 {w:e} vs linux64 {l:e}");
}

#[test]
fn sphblast_dll_runs_a_step_under_wine() {
    // total_energy (VR 202) after one communication step of 1e-5 s of the default scene.
    host_run("SphBlast", &["202", "1e-5"]);
}

#[test]
fn sdof_dll_runs_a_step_under_wine() {
    // displacement (VR 200) after 1 ms under a constant pressure (VR 100) of 1e5 Pa.
    host_run("Sdof", &["200", "1e-3", "100", "1e5"]);
}
