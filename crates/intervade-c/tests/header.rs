//! The committed header `include/intervade.h` is what cbindgen generates from the current
//! source. Regenerate it with `INTERVADE_UPDATE_HEADER=1 cargo test -p intervade-c --test header`.

use std::path::Path;

fn generate() -> String {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(dir.join("cbindgen.toml")).expect("cbindgen.toml parses");
    let bindings =
        cbindgen::Builder::new().with_crate(dir).with_config(config).generate().expect("cbindgen generates the header");
    let mut out = Vec::new();
    bindings.write(&mut out);
    String::from_utf8(out).expect("header is UTF-8")
}

#[test]
#[cfg_attr(
    miri,
    ignore = "cbindgen parses the whole source tree (file system access, hours under Miri); no unsafe code of this crate involved"
)]
fn committed_header_is_current() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("include/intervade.h");
    let fresh = generate();
    if std::env::var_os("INTERVADE_UPDATE_HEADER").is_some() {
        std::fs::write(&path, &fresh).expect("write include/intervade.h");
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == fresh,
        "include/intervade.h is stale: run `INTERVADE_UPDATE_HEADER=1 cargo test -p intervade-c --test header`"
    );
}

/// The defaults the header documents for `intervade_config_default` are the core's.
#[test]
#[cfg_attr(
    miri,
    ignore = "cbindgen parses the whole source tree (file system access, hours under Miri); no unsafe code of this crate involved"
)]
fn documented_defaults_are_the_cores() {
    use intervade_core::{Config, Method};
    // What cbindgen writes (the committed header is that, by the test above).
    let header = generate();
    let (before, _) = header.split_once("intervade_config_default(").expect("the header declares it");
    let comment = before.rsplit("/**").next().unwrap_or_default();
    // One line of prose: the comment's lines without their ` * ` prefixes.
    let text: Vec<&str> = comment.lines().map(|l| l.trim().trim_start_matches('*').trim()).collect();
    let text = text.join(" ");
    let c = Config::default();
    assert_eq!(c.method, Method::bisect());
    for fact in [
        format!("dt = horizon = {} s", c.dt),
        format!("bisect with {} steps per dimension", Method::DEFAULT_STEPS[0]),
        format!("{} time slices", c.time.max_slices),
        format!("grid {}", c.grid),
        format!("eps {}, {} boxes", Method::DEFAULT_EPS, Method::DEFAULT_MAX_BOXES),
    ] {
        assert!(text.contains(&fact), "the comment of intervade_config_default lacks {fact:?}: {text}");
    }
    assert!(Method::DEFAULT_STEPS.iter().all(|&n| n == Method::DEFAULT_STEPS[0]));
    assert_eq!(c.horizon, c.dt);
}
