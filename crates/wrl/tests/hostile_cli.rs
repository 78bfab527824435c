//! `wrl check` on hostile input, as a process: every case ends with exit 0, 1 or 2, quickly,
//! and never with a panic message or a signal.

use std::process::Command;
use std::time::{Duration, Instant};

const H: &str = "#VRML V2.0 utf8\n";

fn cases() -> Vec<(&'static str, Vec<u8>)> {
    let n = 100_000;
    let mut cases: Vec<(&'static str, Vec<u8>)> = vec![
        ("brackets", format!("{H}Group {{ children {} }}", "[".repeat(n)).into_bytes()),
        ("nodes", format!("{H}{}{}", "Group { children ".repeat(n), "}".repeat(n)).into_bytes()),
        ("sfnodes", format!("{H}{}", "Shape { geometry ".repeat(n)).into_bytes()),
        ("protos", format!("{H}{}", "PROTO P [] { ".repeat(n)).into_bytes()),
        ("long name", format!("{H}DEF {} Group {{}}", "n".repeat(1 << 20)).into_bytes()),
        ("1e400", format!("{H}Transform {{ translation 1e400 0 0 }}").into_bytes()),
        ("hex", format!("{H}Switch {{ whichChoice 0x{} }}", "F".repeat(20)).into_bytes()),
        ("use cycle", format!("{H}DEF A Group {{ children [ Group {{ children USE A }} ] }}").into_bytes()),
        ("invalid utf8", b"#VRML V2.0 utf8\nWorldInfo { title \"\xff\xfe\" }\n".to_vec()),
        ("nul", format!("{H}Group {{ \0 }}").into_bytes()),
        ("externproto escape", format!("{H}EXTERNPROTO E [] [ \"../../../../etc/passwd\" \"/etc/passwd\" \"file:///etc/passwd\" \"http://example.com/x.wrl\" ]\nE {{}}").into_bytes()),
        ("empty", Vec::new()),
        ("header only", b"#VRML V2.0 utf8".to_vec()),
    ];
    let mut bomb = String::from(H);
    bomb.push_str("PROTO P0 [] { Group {} }\n");
    for level in 1..=9 {
        bomb.push_str(&format!(
            "PROTO P{level} [] {{ Group {{ children [ {} ] }} }}\n",
            format!("P{} {{}} ", level - 1).repeat(10)
        ));
    }
    bomb.push_str("P9 {}\n");
    cases.push(("proto bomb", bomb.into_bytes()));
    cases
}

#[test]
fn wrl_check_ends_cleanly_on_every_hostile_case() {
    let dir = std::env::temp_dir().join(format!("wrl-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, bytes) in cases() {
        let path = dir.join(format!("{}.wrl", name.replace(' ', "-")));
        std::fs::write(&path, &bytes).unwrap();
        let start = Instant::now();
        let out = Command::new(env!("CARGO_BIN_EXE_wrl"))
            .arg("check")
            .arg(&path)
            .output()
            .expect("wrl runs");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            matches!(out.status.code(), Some(0..=2)),
            "{name}: ended with {:?}: {stderr}",
            out.status
        );
        assert!(!stderr.contains("panicked"), "{name}: {stderr}");
        // Generous for debug builds on a busy machine; release takes a fraction of it.
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "{name} took {:?}",
            start.elapsed()
        );
    }
}
