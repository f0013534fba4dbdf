//! Marks the tests that need a program this machine lacks, so `cargo test` lists them as
//! ignored instead of passing them unchecked (issue 23, class 9):
//!
//! - `no_chromium` when no Chromium is found (`$HOTADVISOR_CHROMIUM`, `/usr/bin/chromium`):
//!   tests/browser.rs;
//! - `no_slurm` when the Slurm daemons or munge are missing (`slurmctld`, `slurmd`, `munged`
//!   in /usr/sbin or /usr/bin): tests/slurm.rs.
//!
//! `HOTADVISOR_REQUIRE_TOOLS` (comma-separated, e.g. `chromium,slurm`; `.ci/run` sets it)
//! names tools that must be there: their cfg is never set, so the tests run and fail loudly
//! where the tool is missing.
//!
//! The script reruns only when its inputs change: the variables, each program found, or the
//! folder a missing program would be installed in.

use std::path::Path;

/// Where Debian installs each program a tool needs.
const TOOLS: [(&str, &[&str]); 2] = [
    ("chromium", &["/usr/bin/chromium"]),
    (
        "slurm",
        &[
            "/usr/sbin/slurmctld",
            "/usr/sbin/slurmd",
            "/usr/sbin/munged",
        ],
    ),
];

fn main() {
    println!("cargo::rustc-check-cfg=cfg(no_chromium)");
    println!("cargo::rustc-check-cfg=cfg(no_slurm)");
    println!("cargo::rerun-if-changed=build.rs");
    println!("cargo::rerun-if-env-changed=HOTADVISOR_REQUIRE_TOOLS");
    println!("cargo::rerun-if-env-changed=HOTADVISOR_CHROMIUM");
    let required = std::env::var("HOTADVISOR_REQUIRE_TOOLS").unwrap_or_default();
    let required: Vec<&str> = required.split(',').map(str::trim).collect();
    let chromium = std::env::var("HOTADVISOR_CHROMIUM").unwrap_or_else(|_| TOOLS[0].1[0].into());
    for (tool, programs) in TOOLS {
        let programs: Vec<&str> = match tool {
            "chromium" => vec![chromium.as_str()],
            _ => programs.to_vec(),
        };
        let mut present = true;
        for program in programs {
            let path = Path::new(program);
            if path.is_file() {
                println!("cargo::rerun-if-changed={program}");
            } else {
                present = false;
                if let Some(folder) = path.parent().filter(|f| f.is_dir()) {
                    println!("cargo::rerun-if-changed={}", folder.display());
                }
            }
        }
        if !present && !required.contains(&tool) {
            println!("cargo::rustc-cfg=no_{tool}");
        }
    }
}
