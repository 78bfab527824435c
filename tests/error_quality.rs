//! Error quality against the peers that quote theirs: for each file of OpenVRML's bad suite
//! (and the other `invalid` files whose fault `EXPECT.tsv` names), our first error must say
//! what was expected and what was found, name the things involved, and point at the second
//! place that matters. The position is checked in `corpus_resolve.rs`; this checks the words.
//! Each row lists what our rendered diagnostic (message and labels) must contain; the test
//! prints ours next to OpenVRML's so the two can be read side by side.

mod common;

/// (file, strict, what our first diagnostic must contain).
const CASES: &[(&str, bool, &[&str])] = &[
    (
        "bradenmcd+openvrml/tests/vrml97/bad/exposedfield-in-script.wrl",
        false,
        &[
            "a Script node cannot declare an exposedField",
            "declare a field, an eventIn or an eventOut",
        ],
    ),
    (
        "bradenmcd+openvrml/tests/vrml97/bad/is-outside-proto.wrl",
        false,
        &["IS is allowed only inside a PROTO body"],
    ),
    (
        "bradenmcd+openvrml/tests/vrml97/bad/is-value-type-mismatch.wrl",
        false,
        &[
            "IS connects MFNode `children` to SFBool `val`",
            "exposedField SFBool `val` declared here",
        ],
    ),
    (
        "bradenmcd+openvrml/tests/vrml97/bad/proto-eventin-conflict.wrl",
        false,
        &[
            "`foo` (MFNode) conflicts with the eventIn SFBool `set_foo`",
            "`set_foo` declared here",
        ],
    ),
    (
        "bradenmcd+openvrml/tests/vrml97/bad/proto-eventout-conflict.wrl",
        false,
        &[
            "`foo_changed` (SFColor) conflicts with the exposedField MFVec3f `foo`",
            "`foo` declared here",
        ],
    ),
    (
        "bradenmcd+openvrml/tests/vrml97/bad/route-from-field.wrl",
        false,
        &[
            "expected an eventOut of `FROM-NODE`, found the field `val` of PROTO `FromNode`",
            "`FROM-NODE` DEF here",
        ],
    ),
    (
        "bradenmcd+openvrml/tests/vrml97/bad/route-sfint32-to-sfbool.wrl",
        false,
        // OpenVRML reads `val` as the eventOut `val_changed`; 4.7 allows that only for
        // exposedFields (see corpus_resolve.rs, REJECTED_EARLIER).
        &[
            "expected an eventOut of `FROM-NODE`, found `val` (did you mean `val_changed`?)",
            "`FROM-NODE` DEF here",
        ],
    ),
    (
        "bradenmcd+openvrml/tests/vrml97/bad/route-to-field.wrl",
        false,
        // The same first error as above; OpenVRML's (the route to a field) is our second.
        &[
            "expected an eventOut of `FROM-NODE`, found `val` (did you mean `val_changed`?)",
            "`FROM-NODE` DEF here",
        ],
    ),
    (
        "bradenmcd+openvrml/tests/vrml97/bad/unrecognized-field.wrl",
        false,
        &["EXTERNPROTO `Node` has no field `wrong`", "declared here"],
    ),
    (
        "bradenmcd+openvrml/tests/vrml97/bad/unrecognized-node.wrl",
        true,
        &["unknown node type `UnrecognizedNode`"],
    ),
    (
        "bradenmcd+openvrml/tests/vrml97/bad/use-def-in-different-proto-default-value.wrl",
        false,
        &["USE `G` names no node", "DEF `G` here is in another scope"],
    ),
    (
        "bradenmcd+openvrml/tests/vrml97/bad/value-for-eventin-in-proto.wrl",
        false,
        &[
            "`set_children` is an eventIn of Group: events take no value",
            "the eventIn `set_children`",
        ],
    ),
    (
        "castle-engine+demo-models/prototypes/warnings/errors/proto_invalid_field.wrl",
        false,
        &["PROTO `MySphere` has no field `whatever`", "declared here"],
    ),
    (
        "castle-engine+demo-models/prototypes/warnings/errors/proto_separate_namespace.wrl",
        false,
        &[
            "USE `MySphere` names no node",
            "DEF `MySphere` here is in another scope",
        ],
    ),
    (
        "coin3d+coin/models/io/incorrect/bug055.wrl",
        false,
        &["expected MFNode (a node), found number `0`"],
    ),
    (
        "coin3d+coin/models/io/incorrect/bug055-8.wrl",
        false,
        &["expected a value for `children`, found `}`", "found here"],
    ),
    (
        "coin3d+coin/models/io/incorrect/bug199-error-3.wrl",
        false,
        &["unterminated string: no closing `\"` before the end of the file"],
    ),
    (
        "create3000+titania/Library/Tests/Errors/PROTO2.wrl",
        false,
        &["PROTO `Cubes` is used in its own body: recursive PROTOs are illegal"],
    ),
    (
        "create3000+titania/Library/Tests/Errors/Parser.wrl",
        false,
        &[
            "USE `Group` names no node",
            "DEF `Group` here is in another scope",
        ],
    ),
    (
        "create3000+titania/Library/Tests/Errors/error.wrl",
        false,
        &[
            "expected a value for `asd`",
            "the numbers of `size` end here: `asd` is not a number",
        ],
    ),
];

/// The first diagnostic for a corpus file, rendered: its parse error, or its first resolve error.
fn first_error(root: &std::path::Path, path: &str, strict: bool) -> Option<String> {
    let raw = std::fs::read(root.join(path)).ok()?;
    let text = vrml_parser::decode(&raw, &vrml_parser::Options::default())
        .ok()?
        .text;
    if let Err(e) = vrml_parser::parse(&text) {
        return Some(e.render((path, &text)));
    }
    let (text, result) = common::resolve(root, path, strict)?;
    let e = result.err()?;
    Some(e.errors[0].render((path, &text), &e.sources))
}

#[test]
fn first_errors_name_what_was_expected_found_and_the_places_involved() {
    let Some(root) = common::corpus() else { return };
    let reasons: std::collections::HashMap<String, String> = common::expectations(&root)
        .into_iter()
        .map(|row| (row.path, row.reason))
        .collect();
    let mut failures = Vec::new();
    for &(path, strict, wanted) in CASES {
        let Some(rendered) = first_error(&root, path, strict) else {
            failures.push(format!("{path}: no error"));
            continue;
        };
        // OpenVRML's own message where EXPECT.tsv quotes it, else the fault it names.
        let theirs = reasons
            .get(path)
            .map_or("", |r| match r.find("(error at ") {
                Some(at) => &r[at..],
                None => r,
            });
        let ours = rendered.lines().next().unwrap_or("");
        common::report(&format!("{path}\n  theirs: {theirs}\n  ours:   {ours}"));
        for phrase in wanted {
            if !rendered.contains(phrase) {
                failures.push(format!("{path}: lacks `{phrase}`:\n{rendered}"));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
