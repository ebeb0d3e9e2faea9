//! `cargo fmu` — build `target/fmu/SphBlast.fmu` and `target/fmu/Sdof.fmu`.
//!
//! ```text
//! cargo fmu                      build the cdylibs, render the XML, zip the two .fmu
//! cargo fmu -- --native          skip cargo-zigbuild (the .so then needs this machine's glibc; no win64)
//! cargo fmu -- --no-win64        linux64 binaries only (skip the Windows cross build)
//! cargo fmu -- xml               print modelDescription.xml
//! cargo fmu -- sdof-xml          print Sdof's modelDescription.xml
//! cargo fmu -- variables-md      print the variable table (modelDescription/VARIABLES.md)
//! cargo fmu -- write-docs        rewrite modelDescription/modelDescription.xml and VARIABLES.md
//! ```
//!
//! The shared library is built with `cargo zigbuild --release --lib --target
//! x86_64-unknown-linux-gnu.2.17` so that it loads on any Linux with glibc >= 2.17
//! (docs/fmi.md §9). cargo-zigbuild and ziglang are Python packages (python_tests/requirements-main.txt): the tool looks for
//! `cargo-zigbuild` on PATH and in `.venv/bin` (made by `scripts/fmu_env.sh`). Without it
//! the tool falls back to a native `cargo build --release --lib` and says so loudly.
//! The XML comes from the same table as the binary (`sphblast::fmi`), linked in as a library.
//! A build record is written next to each .fmu (`SphBlast.build.txt`, `Sdof.build.txt`) for
//! the tests. `Sdof.fmu` comes from the `sdof/` crate (its own workspace) the same way, its XML
//! from `sdof::model_description`.
//!
//! Each .fmu also gets `binaries/win64/<id>.dll`, cross-compiled with `cargo zigbuild --target
//! x86_64-pc-windows-gnu` and `-C target-feature=+crt-static` (no libgcc_s/libwinpthread DLLs;
//! docs/windows.md). Without the Rust target (`rustup target add x86_64-pc-windows-gnu`, done by
//! scripts/fmu_env.sh) or cargo-zigbuild the .fmu is written without win64 and the tool warns
//! loudly, unless `SPHBLAST_REQUIRE_WIN64=1` (scripts/test.sh sets it): then it fails.

mod pack;

use sphblast::fmi::model_description::{MODEL_IDENTIFIER, model_description};
use sphblast::fmi::variables::variables_markdown;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

const ZIG_TARGET: &str = "x86_64-unknown-linux-gnu.2.17";
const ZIG_TRIPLE: &str = "x86_64-unknown-linux-gnu";
const WIN_TRIPLE: &str = "x86_64-pc-windows-gnu";

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("fmu/ has a parent").to_path_buf()
}

fn find_zigbuild(root: &Path) -> Option<PathBuf> {
    let venv = root.join(".venv/bin/cargo-zigbuild");
    if venv.is_file() {
        return Some(venv);
    }
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path).map(|d| d.join("cargo-zigbuild")).find(|p| p.is_file())
}

fn loud(lines: &[&str]) {
    eprintln!();
    eprintln!("{}", "!".repeat(78));
    for l in lines {
        eprintln!("!! {l}");
    }
    eprintln!("{}", "!".repeat(78));
    eprintln!();
}

/// The cargo feature flags of `manifest`'s cdylib: the solver's package builds its FMI exports
/// only (`--no-default-features --features fmi`: no command line, plotting or bench tooling in
/// the FMU); the other packages (sdof) build with their defaults.
fn feature_args(root: &Path, manifest: &Path) -> &'static [&'static str] {
    if manifest == root.join("Cargo.toml") { &["--no-default-features", "--features", "fmi"] } else { &[] }
}

fn run(cmd: &mut Command) -> Result<(), String> {
    eprintln!("cargo fmu: running {cmd:?}");
    let st = cmd.status().map_err(|e| format!("cannot run {cmd:?}: {e}"))?;
    if st.success() { Ok(()) } else { Err(format!("{cmd:?} failed with {st}")) }
}

/// Build the cdylib of `manifest` (its file name `lib`, e.g. `libsphblast.so`) with
/// cargo-zigbuild `zig`, or natively; returns the library's path and the builder's name.
fn build_lib(root: &Path, target_dir: &Path, manifest: &Path, lib: &str, zig: Option<&Path>) -> Result<(PathBuf, String), String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    if let Some(zb) = zig {
        zigbuild(root, target_dir, manifest, zb, ZIG_TARGET, ZIG_TRIPLE, "")?;
        Ok((target_dir.join(ZIG_TRIPLE).join("release").join(lib), format!("zigbuild {ZIG_TARGET}")))
    } else {
        let mut c = Command::new(&cargo);
        c.args(["build", "--release", "--lib", "--manifest-path"]).arg(manifest).arg("--target-dir").arg(target_dir);
        c.args(feature_args(root, manifest));
        run(&mut c)?;
        Ok((target_dir.join("release").join(lib), "native".to_string()))
    }
}

/// `cargo zigbuild --release --lib --target <target>` of `manifest`, with the reproducibility
/// flags (and `extra` rustflags) for `triple`.
fn zigbuild(root: &Path, target_dir: &Path, manifest: &Path, zb: &Path, target: &str, triple: &str, extra: &str) -> Result<(), String> {
    let mut c = Command::new(zb);
    c.arg("zigbuild").args(["--release", "--lib", "--target", target, "--manifest-path"]).arg(manifest).arg("--target-dir").arg(target_dir);
    c.args(feature_args(root, manifest));
    // zig comes from the ziglang wheel: put the venv first so `python3 -m ziglang` finds it.
    if let Some(bin) = zb.parent() {
        let mut paths = vec![bin.to_path_buf()];
        paths.extend(std::env::split_paths(&std::env::var_os("PATH").unwrap_or_default()));
        c.env("PATH", std::env::join_paths(paths).map_err(|e| e.to_string())?);
    }
    // Reproducible across checkouts: no absolute source paths in the binary; no symbol
    // table beyond the dynamic one.
    let home = std::env::var("CARGO_HOME").unwrap_or_else(|_| format!("{}/.cargo", std::env::var("HOME").unwrap_or_default()));
    c.env(
        format!("CARGO_TARGET_{}_RUSTFLAGS", triple.to_uppercase().replace('-', "_")),
        format!("--remap-path-prefix={}=/sphblast --remap-path-prefix={home}=/cargo -C strip=symbols{extra}", root.display()),
    );
    run(&mut c)
}

/// Whether the Rust standard library for `triple` is installed (rustup's
/// `<sysroot>/lib/rustlib/<triple>/lib`).
fn rust_target_installed(triple: &str) -> bool {
    let rustc = std::env::var_os("RUSTC").unwrap_or_else(|| "rustc".into());
    let Ok(out) = Command::new(rustc).args(["--print", "sysroot"]).output() else { return false };
    let sysroot = String::from_utf8_lossy(&out.stdout).trim().to_string();
    out.status.success() && Path::new(&sysroot).join("lib/rustlib").join(triple).join("lib").is_dir()
}

/// The win64 DLL of `manifest` (its file name `dll`, e.g. `sphblast.dll`), or why there is none.
/// Statically linked C runtime (`+crt-static`): the DLL imports only Windows system DLLs.
fn build_win64(root: &Path, target_dir: &Path, manifest: &Path, dll: &str, id: &str, zig: Option<&Path>) -> Result<PathBuf, String> {
    let Some(zb) = zig else {
        return Err("cargo-zigbuild is not available (or --native was given): it cross-links the win64 DLL with zig".into());
    };
    if !rust_target_installed(WIN_TRIPLE) {
        return Err(format!(
            "the Rust target {WIN_TRIPLE} is not installed: run `rustup target add {WIN_TRIPLE}` (scripts/fmu_env.sh does)"
        ));
    }
    // The export list: rustc's own (-Wl,list.def) does not reach zig's linker (docs/windows.md).
    let def = root.join("fmu/win64").join(format!("{id}.def"));
    let extra = format!(" -C target-feature=+crt-static -C link-arg={}", def.display());
    zigbuild(root, target_dir, manifest, zb, WIN_TRIPLE, WIN_TRIPLE, &extra)?;
    Ok(target_dir.join(WIN_TRIPLE).join("release").join(dll))
}

/// The win64 DLL, or `None` with a loud warning, or an error when `SPHBLAST_REQUIRE_WIN64=1`.
fn win64_or_warn(r: Result<PathBuf, String>, id: &str) -> Result<Option<PathBuf>, String> {
    match r {
        Ok(p) => Ok(Some(p)),
        Err(why) if std::env::var("SPHBLAST_REQUIRE_WIN64").is_ok_and(|v| v == "1") => {
            Err(format!("{id}.fmu needs binaries/win64 (SPHBLAST_REQUIRE_WIN64=1) but {why}"))
        }
        Err(why) => {
            loud(&[
                &format!("{id}.fmu is written WITHOUT binaries/win64 (linux64 only):"),
                &why,
                "Set SPHBLAST_REQUIRE_WIN64=1 to make this an error (scripts/test.sh does).",
            ]);
            Ok(None)
        }
    }
}

/// Set the link time of a PE image (the COFF header's TimeDateStamp, 4 bytes at e_lfanew + 8)
/// to 0, so that the packed DLL, like the .so, is the same bytes on every build of the same
/// sources. The Windows loader does not read it (only bound imports would, and the DLL has
/// none); the optional header's CheckSum stays as the linker wrote it (0: not checked for a
/// user-mode DLL).
fn clear_pe_timestamp(image: &mut [u8]) -> Result<(), String> {
    if image.len() < 0x40 || &image[..2] != b"MZ" {
        return Err("not a PE image (no MZ header)".into());
    }
    let e_lfanew = u32::from_le_bytes([image[0x3c], image[0x3d], image[0x3e], image[0x3f]]) as usize;
    if e_lfanew.checked_add(12).is_none_or(|end| image.len() < end) || &image[e_lfanew..e_lfanew + 4] != b"PE\0\0" {
        return Err(format!("not a PE image (no PE signature at e_lfanew = {e_lfanew:#x})"));
    }
    image[e_lfanew + 8..e_lfanew + 12].fill(0);
    Ok(())
}

/// Zip `target/fmu/<id>.fmu` and write its build record `target/fmu/<id>.build.txt`.
fn write_fmu(root: &Path, id: &str, xml: &str, lib: &Path, builder: &str, win64: Option<&Path>, variables_md: &str) -> Result<(), String> {
    let so = std::fs::read(lib).map_err(|e| format!("cannot read {}: {e}", lib.display()))?;
    let dll = match win64 {
        Some(p) => {
            let mut d = std::fs::read(p).map_err(|e| format!("cannot read {}: {e}", p.display()))?;
            clear_pe_timestamp(&mut d).map_err(|e| format!("{}: {e}", p.display()))?;
            Some(d)
        }
        None => None,
    };
    let mut libs: Vec<(&str, &str, &[u8])> = vec![("linux64", "so", &so)];
    if let Some(d) = &dll {
        libs.push(("win64", "dll", d));
    }
    let bytes = pack::fmu_bytes_multi(xml, &libs, id, variables_md).map_err(|e| format!("zip: {e}"))?;
    let out_dir = root.join("target/fmu");
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let out = out_dir.join(format!("{id}.fmu"));
    std::fs::write(&out, &bytes).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut record =
        format!("builder = {builder}\nlibrary = {}\nlibrary_bytes = {}\nfmu_bytes = {}\n", lib.display(), so.len(), bytes.len());
    match (win64, &dll) {
        (Some(p), Some(d)) => record.push_str(&format!(
            "win64_builder = zigbuild {WIN_TRIPLE} +crt-static\nwin64_library = {}\nwin64_library_bytes = {}\n",
            p.display(),
            d.len()
        )),
        _ => record.push_str("win64_library = none\n"),
    }
    std::fs::write(out_dir.join(format!("{id}.build.txt")), record).map_err(|e| e.to_string())?;
    println!("{}", out.display());
    let win = dll.as_ref().map(|d| format!("; win64 DLL {} bytes", d.len())).unwrap_or_else(|| "; no win64".into());
    eprintln!("cargo fmu: wrote {} ({} bytes; {builder}; library {} bytes{win})", out.display(), bytes.len(), so.len());
    Ok(())
}

fn build(native: bool, no_win64: bool) -> Result<(), String> {
    let root = root();
    let target_dir = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"));
    let zig = if native { None } else { find_zigbuild(&root) };
    if zig.is_none() && !native {
        loud(&[
            "cargo-zigbuild was not found (looked in .venv/bin and on PATH).",
            "Falling back to a NATIVE build: the .so will need this machine's glibc",
            "(GLIBC_2.34 on Debian 12) and will NOT load on older Linux distributions.",
            "Fix: scripts/fmu_env.sh (creates .venv with ziglang and cargo-zigbuild).",
        ]);
    }
    let (lib, builder) = build_lib(&root, &target_dir, &root.join("Cargo.toml"), "libsphblast.so", zig.as_deref())?;
    let xml = model_description();
    let committed = root.join("modelDescription/modelDescription.xml");
    if std::fs::read_to_string(&committed).ok().as_deref() != Some(xml.as_str()) {
        loud(&[
            "modelDescription/modelDescription.xml differs from the table in src/fmi/variables.rs.",
            "The .fmu gets the generated one; update the committed copy with `cargo fmu -- write-docs`",
            "(or UPDATE_GOLDEN=1 cargo test --test fmi_model_description).",
        ]);
    }
    let win = |manifest: &Path, dll: &str, id: &str| {
        let r = if no_win64 {
            Err("--no-win64 was given".to_string())
        } else {
            build_win64(&root, &target_dir, manifest, dll, id, zig.as_deref())
        };
        win64_or_warn(r, id)
    };
    let dll = win(&root.join("Cargo.toml"), "sphblast.dll", MODEL_IDENTIFIER)?;
    write_fmu(&root, MODEL_IDENTIFIER, &xml, &lib, &builder, dll.as_deref(), &variables_markdown())?;
    // Sdof.fmu: the structure to couple (sdof/, its own workspace), built the same way.
    let (lib, builder) = build_lib(&root, &target_dir, &root.join("sdof/Cargo.toml"), "libsdof.so", zig.as_deref())?;
    let xml = sdof::model_description::model_description();
    if std::fs::read_to_string(root.join("sdof/modelDescription.xml")).ok().as_deref() != Some(xml.as_str()) {
        loud(&[
            "sdof/modelDescription.xml differs from the table in sdof/src/variables.rs.",
            "The .fmu gets the generated one; update the committed copy with",
            "UPDATE_GOLDEN=1 cargo test --manifest-path sdof/Cargo.toml --test fmi.",
        ]);
    }
    let sdof_id = sdof::model_description::MODEL_IDENTIFIER;
    let dll = win(&root.join("sdof/Cargo.toml"), "sdof.dll", sdof_id)?;
    write_fmu(&root, sdof_id, &xml, &lib, &builder, dll.as_deref(), &sdof::variables::variables_markdown())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let native = args.iter().any(|a| a == "--native");
    let cmd = args.iter().find(|a| !a.starts_with("--")).map(String::as_str).unwrap_or("build");
    let r = match cmd {
        "build" => build(native, args.iter().any(|a| a == "--no-win64")),
        "xml" => {
            print!("{}", model_description());
            Ok(())
        }
        "variables-md" => {
            print!("{}", variables_markdown());
            Ok(())
        }
        "sdof-xml" => {
            print!("{}", sdof::model_description::model_description());
            Ok(())
        }
        "write-docs" => {
            let dir = root().join("modelDescription");
            std::fs::create_dir_all(&dir)
                .and_then(|_| std::fs::write(dir.join("modelDescription.xml"), model_description()))
                .and_then(|_| std::fs::write(dir.join("VARIABLES.md"), variables_markdown()))
                .map_err(|e| e.to_string())
        }
        other => Err(format!("unknown command {other:?}: use build (default), xml, sdof-xml, variables-md or write-docs")),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cargo fmu: error: {e}");
            ExitCode::FAILURE
        }
    }
}
