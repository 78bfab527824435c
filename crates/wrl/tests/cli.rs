//! The `wrl` command as a user runs it: exit codes, messages, files in and out.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn wrl(args: &[&str], stdin: Option<&[u8]>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_wrl"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("wrl runs");
    if let Some(input) = stdin {
        use std::io::Write;
        child
            .stdin
            .take()
            .expect("stdin")
            .write_all(input)
            .expect("stdin accepts input");
    }
    drop(child.stdin.take());
    child.wait_with_output().expect("wrl finishes")
}

fn fixture(path: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(path)
        .to_string_lossy()
        .into_owned()
}

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("wrl-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn check_exits_0_on_clean_files_and_1_with_the_error_place() {
    let clean = [
        fixture("resolve/is-kinds.wrl"),
        fixture("resolve/def-scopes.wrl"),
    ];
    let ok = wrl(&["check", &clean[0], &clean[1]], None);
    assert_eq!(ok.status.code(), Some(0), "{}", stderr(&ok));
    assert!(ok.stderr.is_empty(), "{}", stderr(&ok));

    let bad = fixture("parse-errors/unterminated-string.wrl");
    let out = wrl(&["check", &clean[0], &bad], None);
    assert_eq!(out.status.code(), Some(1));
    let err = stderr(&out);
    assert!(
        err.starts_with(&format!("{bad}:3:9: error: unterminated string")),
        "{err}"
    );
    assert!(err.contains("3 |   title \"never closed"), "{err}");
}

#[test]
fn check_prints_warnings_but_exits_0() {
    let out = wrl(
        &["check", "--syntax", &fixture("parse/x3d-extensions.wrl")],
        None,
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("warning: `PROFILE` is an X3D statement"),
        "{}",
        stderr(&out)
    );
    let out = wrl(&["check", &fixture("resolve/unknown-nodes.wrl")], None);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("warning: unknown node type `CustomThing`"),
        "{}",
        stderr(&out)
    );
    // --strict turns the warning into an error.
    let out = wrl(
        &["check", "--strict", &fixture("resolve/unknown-nodes.wrl")],
        None,
    );
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
}

#[test]
fn check_reports_every_semantic_error_in_one_run() {
    let out = wrl(
        &["check", &fixture("resolve-errors/value-errors.wrl")],
        None,
    );
    assert_eq!(out.status.code(), Some(1));
    let err = stderr(&out);
    assert!(err.matches(": error: ").count() >= 4, "{err}");
    assert!(
        err.contains("expected SFVec3f (3 numbers), found 2"),
        "{err}"
    );
}

#[test]
fn expand_writes_a_flat_scene_that_checks_clean() {
    let out = wrl(&["expand", &fixture("resolve/route-rewiring.wrl")], None);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(!text.contains("PROTO") && !text.contains(" IS "), "{text}");
    let again = wrl(&["check", "-"], Some(text.as_bytes()));
    assert_eq!(again.status.code(), Some(0), "{}", stderr(&again));
}

#[test]
fn check_exits_2_on_io_errors_and_usage_errors() {
    let out = wrl(&["check", "/no/such/file.wrl"], None);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("cannot read /no/such/file.wrl"),
        "{}",
        stderr(&out)
    );
    assert_eq!(wrl(&["check"], None).status.code(), Some(2));
    assert_eq!(wrl(&["frobnicate"], None).status.code(), Some(2));
}

#[test]
fn files_that_are_not_utf8_are_read_with_one_warning_and_their_bytes_kept() {
    for (name, line) in [("shift_jis", 2), ("latin1", 2)] {
        let input = fixture(&format!("encoding/{name}.wrl"));
        let raw = std::fs::read(&input).unwrap();
        let out = wrl(&["check", &input], None);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        let err = stderr(&out);
        assert_eq!(err.matches("warning:").count(), 1, "{err}");
        assert!(
            err.starts_with(&format!("{input}:{line}:")) && err.contains("not UTF-8"),
            "{err}"
        );
        assert!(err.contains("--encoding"), "names the flag: {err}");
        // fmt keeps the bytes: the canonical form in the file's own encoding.
        let out = wrl(&["fmt", &input], None);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        let expected = std::fs::read(fixture(&format!("encoding/{name}.expected.wrl"))).unwrap();
        assert_eq!(out.stdout, expected, "{name}: fmt keeps the bytes");
        // The splice rewrites nothing here: every byte comes back.
        let out = wrl(&["expand", "--only", "FractMountain", &input], None);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        assert_eq!(out.stdout, raw, "{name}: the splice gives back the file");
        // So does standard input.
        let out = wrl(&["fmt", "-"], Some(&raw));
        assert_eq!(out.stdout, expected, "{name}: from standard input");
    }
    // `wrl set` changes the value's bytes and keeps every other byte, Shift-JIS included.
    let input = fixture("encoding/shift_jis.wrl");
    let raw = std::fs::read(&input).unwrap();
    let out = wrl(&["set", &input, "ARM.translation=0 0.4 0"], None);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let at = raw.windows(11).position(|w| w == b"0 0.3 0\n   ").unwrap();
    let mut expected = raw.clone();
    expected[at..at + 7].copy_from_slice(b"0 0.4 0");
    assert_eq!(out.stdout, expected);
}

#[test]
fn encoding_decodes_the_bytes_and_the_output_is_utf8() {
    for (name, label, word) in [
        ("shift_jis", "shift_jis", "サンプルロボット"),
        ("shift_jis", "sjis", "サンプルロボット"),
        ("latin1", "latin1", "Café Müller"),
        ("latin1", "iso-8859-1", "Café Müller"),
    ] {
        let input = fixture(&format!("encoding/{name}.wrl"));
        let out = wrl(&["fmt", "--encoding", label, &input], None);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        assert!(out.stderr.is_empty(), "{}", stderr(&out));
        let expected =
            std::fs::read_to_string(fixture(&format!("encoding/{name}.expected.utf8.wrl")))
                .unwrap();
        assert_eq!(String::from_utf8(out.stdout).unwrap(), expected);
        // expand writes the strings as UTF-8 too; without --encoding, as the file's bytes.
        let out = wrl(&["expand", "--encoding", label, &input], None);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        let text = String::from_utf8(out.stdout).expect("expand --encoding writes UTF-8");
        assert!(text.contains(word), "{text}");
        let out = wrl(&["expand", &input], None);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        let kept = vrml_bytes(word, name);
        assert!(
            out.stdout.windows(kept.len()).any(|w| w == kept),
            "{name}: expand keeps the bytes of `{word}`"
        );
        assert!(String::from_utf8(out.stdout).is_err());
    }
    // --check compares in the file's encoding.
    let canonical = fixture("encoding/latin1.expected.wrl");
    assert_eq!(
        wrl(&["fmt", "--check", &canonical], None).status.code(),
        Some(0)
    );
}

/// `word` in the encoding the fixture `name` is written in.
fn vrml_bytes(word: &str, name: &str) -> Vec<u8> {
    match name {
        // Latin-1: one byte per character.
        "latin1" => word.chars().map(|c| c as u32 as u8).collect(),
        // The Shift-JIS of サンプルロボット, as written by the fixture's generator.
        _ => vec![
            0x83, 0x54, 0x83, 0x93, 0x83, 0x76, 0x83, 0x8b, 0x83, 0x8d, 0x83, 0x7b, 0x83, 0x62,
            0x83, 0x67,
        ],
    }
}

#[test]
fn lossy_replaces_the_bytes_and_bad_encoding_flags_are_usage_errors() {
    let path = temp("latin1.wrl");
    std::fs::write(&path, b"#VRML V2.0 utf8\nWorldInfo { title \"caf\xe9\" }\n").unwrap();
    let p = path.to_string_lossy();
    let out = wrl(&["fmt", "--lossy", &p], None);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("replaced with U+FFFD"),
        "{}",
        stderr(&out)
    );
    assert!(
        String::from_utf8(out.stdout)
            .unwrap()
            .contains("caf\u{FFFD}")
    );
    let out = wrl(&["check", "--encoding", "klingon", &p], None);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("unknown encoding `klingon`"),
        "{}",
        stderr(&out)
    );
    let out = wrl(&["check", "--encoding", "latin1", "--lossy", &p], None);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    // Bytes that are not Shift_JIS either are worth a warning.
    let out = wrl(&["check", "--encoding", "shift_jis", &p], None);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("not all of it is Shift_JIS"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn fmt_writes_the_canonical_form_and_check_mode_tells_formatted_from_not() {
    let input = fixture("parse/proto.wrl");
    let out = wrl(&["fmt", &input], None);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let expected = std::fs::read_to_string(fixture("parse/proto.expected.wrl")).unwrap();
    assert_eq!(String::from_utf8(out.stdout).unwrap(), expected);

    assert_eq!(
        wrl(&["fmt", "--check", &input], None).status.code(),
        Some(1)
    );
    assert_eq!(
        wrl(
            &["fmt", "--check", &fixture("parse/proto.expected.wrl")],
            None
        )
        .status
        .code(),
        Some(0)
    );
    // Standard input, and what it formats is already canonical.
    let piped = wrl(&["fmt", "-"], Some(expected.as_bytes()));
    assert_eq!(String::from_utf8(piped.stdout).unwrap(), expected);
}

#[test]
fn fmt_output_ending_in_gz_or_wrz_is_gzip_and_reads_back() {
    for name in ["out.wrl.gz", "out.wrz"] {
        let out_path = temp(name);
        let o = out_path.to_string_lossy();
        let run = wrl(
            &["fmt", &fixture("parse/def-use-route.wrl"), "-o", &o],
            None,
        );
        assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
        let bytes = std::fs::read(&out_path).unwrap();
        assert_eq!(&bytes[..2], &[0x1f, 0x8b], "{name} is gzip");
        assert_eq!(
            wrl(&["fmt", "--check", &o], None).status.code(),
            Some(0),
            "{name} reads back canonical"
        );
    }
}

#[test]
fn fmt_refuses_a_file_with_errors() {
    let out = wrl(&["fmt", &fixture("parse-errors/nested-list.wrl")], None);
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stdout.is_empty());
    assert!(
        stderr(&out).contains("nested-list.wrl:2:22: error:"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn help_says_what_each_command_does() {
    let out = wrl(&["--help"], None);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("check") && text.contains("fmt"), "{text}");
    for cmd in ["check", "fmt"] {
        let out = wrl(&[cmd, "--help"], None);
        assert_eq!(out.status.code(), Some(0));
        assert!(
            String::from_utf8_lossy(&out.stdout).contains("Usage: wrl"),
            "{cmd}"
        );
    }
}

/// A fresh folder for one test.
fn folder(name: &str) -> PathBuf {
    let dir = temp(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn the_sandbox_says_how_to_allow_a_wider_tree_and_a_bad_root_is_a_usage_error() {
    // The common layout: scenes/ beside protos/.
    let dir = folder("sandbox");
    std::fs::create_dir_all(dir.join("scenes")).unwrap();
    std::fs::create_dir_all(dir.join("protos")).unwrap();
    std::fs::write(
        dir.join("protos/ball.wrl"),
        "#VRML V2.0 utf8\nPROTO Ball [] { Shape { geometry Sphere {} } }\n",
    )
    .unwrap();
    let scene = dir.join("scenes/main.wrl");
    std::fs::write(
        &scene,
        "#VRML V2.0 utf8\nEXTERNPROTO Ball [] \"../protos/ball.wrl#Ball\"\nBall {}\n",
    )
    .unwrap();
    let scene = scene.to_string_lossy();
    let out = wrl(&["check", &scene], None);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let err = stderr(&out);
    assert!(err.contains("leaves the allowed tree"), "{err}");
    assert!(err.contains("`--root DIR`"), "says how to allow it: {err}");
    let root = dir.to_string_lossy();
    let out = wrl(&["check", "--root", &root, &scene], None);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(out.stderr.is_empty(), "loaded: {}", stderr(&out));
    // A root that is not a folder is a usage error, before anything is read.
    for bad in [dir.join("nowhere"), dir.join("protos/ball.wrl")] {
        let bad = bad.to_string_lossy();
        for command in ["check", "expand"] {
            let out = wrl(&[command, "--root", &bad, &scene], None);
            assert_eq!(out.status.code(), Some(2), "{command} --root {bad}");
            assert!(stderr(&out).contains("--root"), "{}", stderr(&out));
        }
    }
    assert!(
        stderr(&wrl(
            &[
                "check",
                "--root",
                &format!("{root}/protos/ball.wrl"),
                &scene
            ],
            None
        ))
        .contains("is not a folder")
    );
}

#[test]
fn mountain_flags_are_checked_before_anything_is_written() {
    let dir = folder("mountain");
    let out_path = dir.join("m.wrl");
    let o = out_path.to_string_lossy();
    for (flags, phrase) in [
        (&["--roughness", "nan"][..], "--roughness"),
        (&["--roughness", "inf"], "--roughness"),
        (&["--roughness", "1e39"], "--roughness"),
        (
            &["--roughness", "-1"],
            "--roughness -1: must be finite and > 0",
        ),
        (
            &["--roughness", "0"],
            "--roughness 0: must be finite and > 0",
        ),
        (&["--n", "-3"], "--n -3: must be >= 2"),
        (&["--n", "1"], "--n 1: must be >= 2"),
        (&["--n", "6000"], "--n is at most 5793 for --type 0"),
        (
            &["--type", "1", "--n", "5000"],
            "--n is at most 4097 for --type 1",
        ),
        (&["--type", "2"], "--type 2: must be 0"),
        (&["--type", "-1"], "--type -1: must be 0"),
        (&["--seed", "99999999999"], "--seed"),
        (&["--n", "x"], "--n"),
    ] {
        for keep in [false, true] {
            let mut args = vec!["mountain", "-o", &o];
            args.extend_from_slice(flags);
            if keep {
                args.push("--keep");
            }
            let out = wrl(&args, None);
            assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
            assert!(stderr(&out).contains(phrase), "{args:?}: {}", stderr(&out));
            assert!(!stderr(&out).contains("panicked"), "{}", stderr(&out));
            assert!(!stderr(&out).contains("<mountain>"), "{}", stderr(&out));
            assert!(!out_path.exists(), "{args:?} wrote {o}");
        }
    }
    // Negative seeds are seeds; the scene written checks clean.
    let out = wrl(&["mountain", "--n", "9", "--seed", "-5", "-o", &o], None);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(wrl(&["check", &o], None).status.code(), Some(0));
}

#[test]
fn output_is_written_atomically_and_a_failed_write_leaves_no_partial_file() {
    let dir = folder("atomic");
    let input = fixture("parse/proto.wrl");
    let out_path = dir.join("out.wrl");
    let o = out_path.to_string_lossy().into_owned();
    std::fs::write(&out_path, "the old file\n").unwrap();
    // A file-size limit makes the write fail half-way, as a full disk does. The shell ignores
    // SIGXFSZ, and the command inherits that, so the write fails with EFBIG instead.
    let run = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "trap '' XFSZ; ulimit -f 16; exec \"$0\" mountain --n 65 -o '{o}'"
        ))
        .arg(env!("CARGO_BIN_EXE_wrl"))
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(2), "{}", stderr(&run));
    assert!(
        stderr(&run).contains(&format!("cannot write {o}")),
        "{}",
        stderr(&run)
    );
    assert_eq!(
        std::fs::read_to_string(&out_path).unwrap(),
        "the old file\n"
    );
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left, ["out.wrl"], "no temporary file is left behind");
    // A device is written into, not replaced: /dev/full fails, and says so.
    if Path::new("/dev/full").exists() {
        let out = wrl(&["fmt", &input, "-o", "/dev/full"], None);
        assert_eq!(out.status.code(), Some(2));
        assert!(
            stderr(&out).contains("cannot write /dev/full"),
            "{}",
            stderr(&out)
        );
    }
    let out = wrl(&["fmt", &input, "-o", "/dev/null"], None);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    // A successful write replaces the file; a new file gets the usual permissions.
    let fresh = dir.join("new.wrl");
    let out = wrl(&["fmt", &input, "-o", &fresh.to_string_lossy()], None);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = std::fs::metadata(&fresh).unwrap().permissions().mode() & 0o777;
        assert_ne!(mode, 0o600, "not the temporary file's permissions");
        assert_eq!(mode & 0o600, 0o600);
    }
    // Compressed by name, in any case.
    for name in ["OUT.WRZ", "out.Wrl.GZ", "x.wrz"] {
        let path = dir.join(name);
        let out = wrl(&["fmt", &input, "-o", &path.to_string_lossy()], None);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        assert_eq!(&std::fs::read(&path).unwrap()[..2], &[0x1f, 0x8b], "{name}");
    }
}

#[test]
fn fmt_checks_and_writes_many_files() {
    let dir = folder("fmt-many");
    let messy = std::fs::read(fixture("parse/proto.wrl")).unwrap();
    let canonical = std::fs::read(fixture("parse/proto.expected.wrl")).unwrap();
    let files: Vec<String> = ["a.wrl", "b.wrl", "c.wrl"]
        .iter()
        .map(|n| dir.join(n).to_string_lossy().into_owned())
        .collect();
    std::fs::write(&files[0], &messy).unwrap();
    std::fs::write(&files[1], &canonical).unwrap();
    std::fs::write(&files[2], &messy).unwrap();
    let args = |first: &[&'static str]| -> Vec<String> {
        first
            .iter()
            .map(|s| s.to_string())
            .chain(files.iter().cloned())
            .collect()
    };
    let wrl = |args: &[String], stdin| {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        wrl(&args, stdin)
    };
    // --check names each file that is not canonical, and writes nothing.
    let out = wrl(&args(&["fmt", "--check"]), None);
    assert_eq!(out.status.code(), Some(1));
    let err = stderr(&out);
    assert!(
        err.contains(&format!("{}: not in canonical form", files[0])),
        "{err}"
    );
    assert!(
        err.contains(&format!("{}: not in canonical form", files[2])),
        "{err}"
    );
    assert!(!err.contains(&files[1]), "{err}");
    assert!(out.stdout.is_empty());
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&files[2], std::fs::Permissions::from_mode(0o640)).unwrap();
    }
    let before = std::fs::metadata(&files[1]).unwrap().modified().unwrap();
    // --write formats in place; then every file is canonical.
    let out = wrl(&args(&["fmt", "--write"]), None);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    for f in &files {
        assert_eq!(std::fs::read(f).unwrap(), canonical, "{f}");
    }
    assert_eq!(
        std::fs::metadata(&files[1]).unwrap().modified().unwrap(),
        before,
        "untouched"
    );
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = std::fs::metadata(&files[2]).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o640, "--write keeps the file's permissions");
    }
    assert_eq!(wrl(&args(&["fmt", "--check"]), None).status.code(), Some(0));
    // A file with an error among them: reported, the others still formatted, exit 1.
    std::fs::write(&files[0], &messy).unwrap();
    let broken = dir.join("broken.wrl").to_string_lossy().into_owned();
    std::fs::write(&broken, "#VRML V2.0 utf8\nGroup {\n").unwrap();
    let out = wrl(
        &[
            "fmt".into(),
            "--write".into(),
            broken.clone(),
            files[0].clone(),
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains(&format!("{broken}:")),
        "{}",
        stderr(&out)
    );
    assert_eq!(std::fs::read(&files[0]).unwrap(), canonical);
    // In place through a symbolic link: the link stays, its target is formatted.
    #[cfg(unix)]
    {
        std::fs::write(&files[0], &messy).unwrap();
        let link = dir.join("link.wrl");
        std::os::unix::fs::symlink(&files[0], &link).unwrap();
        let link = link.to_string_lossy().into_owned();
        let out = wrl(&["fmt".into(), "--write".into(), link.clone()], None);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        assert!(
            std::fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(std::fs::read(&files[0]).unwrap(), canonical);
    }
    // Usage errors: --check with -o, --write with -o, several files to standard output,
    // --write of standard input.
    let o = dir.join("o.wrl").to_string_lossy().into_owned();
    for bad in [
        vec!["fmt", "--check", "-o", &o, &files[0]],
        vec!["fmt", "--write", "-o", &o, &files[0]],
        vec!["fmt", "--check", "--write", &files[0]],
        vec!["fmt", &files[0], &files[1]],
        vec!["fmt", "--write", "-"],
    ] {
        let bad: Vec<String> = bad.iter().map(|s| s.to_string()).collect();
        let out = wrl(&bad, None);
        assert_eq!(out.status.code(), Some(2), "{bad:?}: {}", stderr(&out));
        assert!(!Path::new(&o).exists());
    }
}

#[test]
fn check_message_format_json_gives_one_object_per_line() {
    let bad = fixture("resolve-errors/misspellings.wrl");
    let latin1 = fixture("encoding/latin1.wrl");
    let syntax = fixture("parse-errors/unterminated-string.wrl");
    let out = wrl(
        &["check", "--message-format", "json", &bad, &latin1, &syntax],
        None,
    );
    assert_eq!(out.status.code(), Some(1));
    assert!(
        out.stderr.is_empty(),
        "nothing for people on stderr: {}",
        stderr(&out)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("{e}: {l}")))
        .collect();
    for l in &lines {
        for key in [
            "file",
            "line",
            "column",
            "end_line",
            "end_column",
            "severity",
            "code",
        ] {
            assert!(l.get(key).is_some(), "{key} in {l}");
        }
        assert!(l["labels"].is_array() && l.get("help").is_some(), "{l}");
    }
    let first = &lines[0];
    assert_eq!(first["file"], bad.as_str());
    assert_eq!(
        (first["line"].as_u64(), first["column"].as_u64()),
        (Some(5), Some(65))
    );
    assert_eq!(
        (first["end_line"].as_u64(), first["end_column"].as_u64()),
        (Some(5), Some(69))
    );
    assert_eq!(first["severity"], "error");
    assert_eq!(first["code"], "is-member");
    assert_eq!(first["help"], "did you mean `tint`?");
    assert_eq!(first["labels"][0]["message"], "interface declared here");
    assert_eq!(first["labels"][0]["line"].as_u64(), Some(3));
    let codes: Vec<&str> = lines.iter().filter_map(|l| l["code"].as_str()).collect();
    for code in [
        "unknown-field",
        "undefined-name",
        "route-end",
        "not-utf8",
        "unterminated-string",
    ] {
        assert!(codes.contains(&code), "{code} in {codes:?}");
    }
    let not_utf8 = lines.iter().find(|l| l["code"] == "not-utf8").unwrap();
    assert_eq!(
        (not_utf8["file"].as_str(), not_utf8["severity"].as_str()),
        (Some(latin1.as_str()), Some("warning"))
    );
    assert!(!not_utf8["message"].as_str().unwrap().contains('\u{10FFE8}'));

    // Repeats past the first ten of a code: one note with the count.
    let many = temp("many.wrl");
    std::fs::write(
        &many,
        format!("#VRML V2.0 utf8\n{}", "Transform { bogus 1 }\n".repeat(25)),
    )
    .unwrap();
    let out = wrl(
        &["check", "--message-format", "json", &many.to_string_lossy()],
        None,
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 11, "{text}");
    assert_eq!(lines[10]["severity"], "note");
    assert_eq!(lines[10]["code"], "unknown-field");
    assert_eq!(lines[10]["count"].as_u64(), Some(15));
    let out = wrl(
        &[
            "check",
            "--message-format",
            "json",
            "--all-diagnostics",
            &many.to_string_lossy(),
        ],
        None,
    );
    assert_eq!(String::from_utf8(out.stdout).unwrap().lines().count(), 25);
}

#[test]
fn the_readme_documents_every_diagnostic_code() {
    let readme =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../README.md"))
            .unwrap();
    for code in vrml_parser::Code::ALL {
        assert!(
            readme.contains(&format!("| `{code}` |")),
            "README: no row for `{code}`"
        );
    }
}

#[test]
fn convert_writes_x3d_by_extension_and_refuses_unknown_ones() {
    let input = fixture("x3d/proto-is-route.wrl");
    for (ext, gzip) in [
        ("x3d", false),
        ("x3dv", false),
        ("x3dz", true),
        ("x3dvz", true),
    ] {
        let out = temp(&format!("converted.{ext}"));
        let run = wrl(&["convert", &input, "-o", &out.to_string_lossy()], None);
        assert_eq!(run.status.code(), Some(0), "{ext}: {}", stderr(&run));
        let bytes = std::fs::read(&out).expect("written");
        assert_eq!(bytes.starts_with(&[0x1f, 0x8b]), gzip, "{ext}");
        let text = if gzip {
            let mut text = String::new();
            std::io::Read::read_to_string(&mut flate2::read::GzDecoder::new(&bytes[..]), &mut text)
                .expect("gzip");
            text
        } else {
            String::from_utf8(bytes).expect("UTF-8")
        };
        let xml = ext.starts_with("x3dz") || ext == "x3d";
        assert_eq!(text.starts_with("<?xml"), xml, "{ext}");
        assert_eq!(text.starts_with("#X3D V3.3 utf8"), !xml, "{ext}");
        assert!(text.contains("Spinner"), "{ext}: PROTOs kept");
    }
    let flat = temp("flat.x3dv");
    let run = wrl(
        &["convert", "--expand", &input, "-o", &flat.to_string_lossy()],
        None,
    );
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    let text = std::fs::read_to_string(&flat).expect("written");
    assert!(
        !text.contains("PROTO"),
        "--expand writes no prototypes:\n{text}"
    );

    let run = wrl(&["convert", &input, "-o", "out.obj2"], None);
    assert_eq!(run.status.code(), Some(2));
    assert!(
        stderr(&run).contains("cannot tell the format"),
        "{}",
        stderr(&run)
    );

    let bad = fixture("parse-errors/unterminated-string.wrl");
    let run = wrl(
        &["convert", &bad, "-o", &temp("bad.x3d").to_string_lossy()],
        None,
    );
    assert_eq!(
        run.status.code(),
        Some(1),
        "an invalid file is not converted"
    );
}

#[test]
fn allow_x3d_turns_x3d_content_into_warnings() {
    let text = b"#VRML V2.0 utf8\nScript { field SFDouble d 1.5 }\n";
    let strict = wrl(&["check", "-"], Some(text));
    assert_eq!(strict.status.code(), Some(1));
    assert!(
        stderr(&strict).contains("--allow-x3d"),
        "{}",
        stderr(&strict)
    );
    let allowed = wrl(&["check", "--allow-x3d", "-"], Some(text));
    assert_eq!(allowed.status.code(), Some(0), "{}", stderr(&allowed));
    assert!(stderr(&allowed).contains("warning"));
    let expanded = wrl(&["expand", "--allow-x3d", "-"], Some(text));
    assert!(String::from_utf8_lossy(&expanded.stdout).contains("field SFDouble d 1.5"));
}

/// X3D content in PROTO interfaces, X3D access keywords, IMPORT and a ROUTE to an imported
/// node, through every command: `check` fails without `--allow-x3d` (saying so) and passes
/// with warnings with it; `fmt` keeps it as written; `expand` keeps the SFDouble and the IMPORT
/// and its output checks again to the same text; `convert` writes them in both encodings, with
/// and without `--expand`.
#[test]
fn allow_x3d_carries_x3d_content_through_every_command() {
    let text = b"#VRML V2.0 utf8
PROTO Mass [ inputOutput SFDouble kg 1.0000000000000002 ] {
  Script { field SFDouble kg IS kg }
}
Mass { kg 0.30000000000000004 }
DEF Lamp Inline { url \"lamp.wrl\" }
DEF Clock TimeSensor { }
IMPORT Lamp.Bulb AS Light
ROUTE Clock.isActive TO Light.set_on
";
    let strict = wrl(&["check", "-"], Some(text));
    assert_eq!(strict.status.code(), Some(1));
    let errors = stderr(&strict);
    assert_eq!(errors.matches(": error: ").count(), 4, "{errors}");
    assert_eq!(errors.matches("--allow-x3d").count(), 4, "{errors}");
    let allowed = wrl(&["check", "--allow-x3d", "-"], Some(text));
    assert_eq!(allowed.status.code(), Some(0), "{}", stderr(&allowed));
    assert!(stderr(&allowed).contains("X3D content, kept (--allow-x3d)"));

    let pretty = wrl(&["fmt", "-"], Some(text));
    assert_eq!(pretty.status.code(), Some(0), "{}", stderr(&pretty));
    let pretty = String::from_utf8_lossy(&pretty.stdout).into_owned();
    assert!(
        pretty.contains("inputOutput SFDouble kg 1.0000000000000002"),
        "{pretty}"
    );
    assert!(pretty.contains("IMPORT Lamp.Bulb AS Light"), "{pretty}");

    let expanded = wrl(&["expand", "--allow-x3d", "-"], Some(text));
    assert_eq!(expanded.status.code(), Some(0), "{}", stderr(&expanded));
    let flat = String::from_utf8_lossy(&expanded.stdout).into_owned();
    assert!(
        flat.contains("field SFDouble kg 0.30000000000000004"),
        "{flat}"
    );
    assert!(
        flat.contains("IMPORT Lamp.Bulb AS Light\nROUTE Clock.isActive TO Light.set_on\n"),
        "{flat}"
    );
    let again = wrl(&["expand", "--allow-x3d", "-"], Some(flat.as_bytes()));
    assert_eq!(String::from_utf8_lossy(&again.stdout), flat, "a fixpoint");
    let refused = wrl(&["expand", "-"], Some(flat.as_bytes()));
    assert_eq!(
        refused.status.code(),
        Some(1),
        "the expansion is X3D content still"
    );

    let input = temp("x3d-content.wrl");
    std::fs::write(&input, text).expect("writable");
    for expand in [false, true] {
        for ext in ["x3d", "x3dv"] {
            let out = temp(&format!("x3d-content-{expand}.{ext}"));
            let mut args = vec!["convert", "--allow-x3d"];
            if expand {
                args.push("--expand");
            }
            let (input, out_arg) = (input.to_string_lossy(), out.to_string_lossy());
            args.extend([&*input, "-o", &*out_arg]);
            let run = wrl(&args, None);
            assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
            let written = std::fs::read_to_string(&out).expect("written");
            assert!(written.contains("SFDouble"), "{written}");
            assert!(written.contains("IMPORT"), "{written}");
            assert!(written.contains("Light"), "{written}");
        }
        let refused = wrl(
            &[
                "convert",
                &input.to_string_lossy(),
                "-o",
                &temp("no.x3d").to_string_lossy(),
            ],
            None,
        );
        assert_eq!(refused.status.code(), Some(1), "not without the switch");
        assert!(stderr(&refused).contains("--allow-x3d"));
    }
}
