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
