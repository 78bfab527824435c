//! `Options::allow_x3d` (`--allow-x3d`): X3D content in a VRML97 file is an error by default,
//! naming the switch, and a warning with it; it is then carried through expansion and X3D
//! conversion as written (an SFDouble stays an SFDouble, an IMPORT stays an IMPORT), and the
//! expansion is a fixpoint. One test per construct: X3D field types in Script, PROTO and
//! EXTERNPROTO declarations and their values, X3D's access keywords, exposedField in a Script,
//! fields an EXTERNPROTO does not declare, NULL in MFNode, IMPORT/EXPORT and ROUTEs to imported
//! nodes, X3D's SFInt32 `LOD.level_changed`; then the corpus files that are X3D content.

mod common;

const X3D_IN_VRML: &str = "#VRML V2.0 utf8
DEF T TimeSensor { loop TRUE }
DEF S Script {
  field SFDouble precise 0.123456789012345
  exposedField SFVec3f position 1 2 3
  eventIn SFFloat set_fraction
  url \"javascript: function set_fraction(f) { position = new SFVec3f(f, 0, 0); }\"
}
DEF X Transform { children Shape { geometry Box {} } }
ROUTE T.fraction_changed TO S.set_fraction
ROUTE S.position_changed TO X.set_translation
";

fn resolve(
    text: &str,
    allow_x3d: bool,
) -> Result<vrml_runtime::Resolved, vrml_runtime::ResolveError> {
    let document = vrml_parser::parse(text).expect("parses");
    let options = vrml_runtime::Options {
        allow_x3d,
        ..vrml_runtime::Options::default()
    };
    vrml_runtime::resolve(&document, &options)
}

#[test]
fn x3d_content_is_an_error_that_names_the_switch() {
    let e = resolve(X3D_IN_VRML, false).expect_err("VRML97 rejects X3D content");
    let messages: Vec<&str> = e.errors.iter().map(|d| d.message.as_str()).collect();
    // One error each (the exposedField is read on, so the ROUTE from it is not another).
    assert_eq!(messages.len(), 2, "{messages:?}");
    assert!(
        messages[0].starts_with("`SFDouble` is not a VRML97 field type"),
        "{messages:?}"
    );
    assert!(messages[1].starts_with("a Script node cannot declare an exposedField (6.40)"));
    assert!(
        messages[..2].iter().all(|m| m.contains("--allow-x3d")),
        "{messages:?}"
    );
}

#[test]
fn allowed_x3d_content_is_kept_through_expand_and_convert() {
    let resolved = resolve(X3D_IN_VRML, true).expect("resolves with allow_x3d");
    assert_eq!(resolved.warnings.len(), 2);
    assert!(
        resolved
            .warnings
            .iter()
            .all(|w| w.message.contains("X3D content"))
    );
    // The routes through the exposedField are bound.
    assert_eq!(resolved.scene.routes().len(), 2);
    let flat = vrml_runtime::write(&resolved.scene, &Default::default());
    assert!(
        flat.contains("field SFDouble precise 0.123456789012345"),
        "{flat}"
    );
    assert!(
        flat.contains("exposedField SFVec3f position 1 2 3"),
        "{flat}"
    );
    // The expansion reads back the same with the switch.
    let again = resolve(&flat, true).expect("the expansion resolves");
    assert_eq!(vrml_runtime::write(&again.scene, &Default::default()), flat);

    let document = vrml_parser::parse(X3D_IN_VRML).expect("parses");
    let converted = vrml_x3d::convert(&document, &vrml_x3d::Options::default());
    let flat_x3d = vrml_x3d::flatten(&resolved.scene, &vrml_x3d::Options::default());
    for x3d in [&converted.x3d, &flat_x3d] {
        let xml = vrml_x3d::write(x3d, vrml_x3d::Encoding::Xml);
        assert!(
            xml.contains(r#"<field accessType="initializeOnly" type="SFDouble" name="precise" value="0.123456789012345"/>"#),
            "{xml}"
        );
        assert!(
            xml.contains(
                r#"<field accessType="inputOutput" type="SFVec3f" name="position" value="1 2 3"/>"#
            ),
            "{xml}"
        );
        let classic = vrml_x3d::write(x3d, vrml_x3d::Encoding::Classic);
        assert!(
            classic.contains("initializeOnly SFDouble precise 0.123456789012345"),
            "{classic}"
        );
    }
}

/// Resolve `text` without and with the switch: without, every error is about X3D content and
/// names the switch, and there is at least one; with, it resolves, with a warning containing
/// `warned`. Returns the expansion, checked to be a fixpoint (it resolves again, with the
/// switch, to the same text).
fn allowed(text: &str, warned: &str) -> (vrml_runtime::Resolved, String) {
    let e = resolve(text, false).expect_err("X3D content is an error without the switch");
    assert!(
        e.errors.iter().all(|d| d.message.contains("--allow-x3d")),
        "{:?}",
        e.errors.iter().map(|d| &d.message).collect::<Vec<_>>()
    );
    let resolved = match resolve(text, true) {
        Ok(r) => r,
        Err(e) => panic!(
            "{:?}",
            e.errors.iter().map(|d| &d.message).collect::<Vec<_>>()
        ),
    };
    assert!(
        resolved.warnings.iter().any(|w| w.message.contains(warned)),
        "{:?}",
        resolved
            .warnings
            .iter()
            .map(|w| &w.message)
            .collect::<Vec<_>>()
    );
    let flat = vrml_runtime::write(&resolved.scene, &Default::default());
    let again = resolve(&flat, true).unwrap_or_else(|e| panic!("{flat}\n{:?}", e.errors));
    assert_eq!(vrml_runtime::write(&again.scene, &Default::default()), flat);
    (resolved, flat)
}

/// The X3D outputs of `text`, as written (`convert`) and expanded (`flatten`), in both
/// encodings; the XML is well-formed.
fn x3d_outputs(text: &str, resolved: &vrml_runtime::Resolved) -> Vec<String> {
    let document = vrml_parser::parse(text).expect("parses");
    let converted = vrml_x3d::convert(&document, &vrml_x3d::Options::default()).x3d;
    let flat = vrml_x3d::flatten(&resolved.scene, &vrml_x3d::Options::default());
    let mut out = Vec::new();
    for x3d in [&converted, &flat] {
        let xml = vrml_x3d::write(x3d, vrml_x3d::Encoding::Xml);
        let options = roxmltree::ParsingOptions {
            allow_dtd: true,
            ..roxmltree::ParsingOptions::default()
        };
        roxmltree::Document::parse_with_options(&xml, options).expect("well-formed XML");
        out.push(xml);
        out.push(vrml_x3d::write(x3d, vrml_x3d::Encoding::Classic));
    }
    out
}

#[test]
fn x3d_types_in_proto_interfaces_are_typed_routed_and_kept() {
    let text = "#VRML V2.0 utf8
PROTO Body [
  exposedField SFDouble mass 299792458.123
  field MFVec3d path [ 1 2 3, 4 5 6 ]
  eventIn SFDouble set_speed
  eventOut SFDouble speed_changed
]
{
  DEF S Script {
    field SFDouble mass IS mass
    field MFVec3d path IS path
    eventIn SFDouble set_speed IS set_speed
    eventOut SFDouble speed_changed IS speed_changed
  }
}
DEF A Body { mass 1.0000000000000002 }
DEF B Body { }
ROUTE A.speed_changed TO B.set_speed
";
    let (resolved, flat) = allowed(text, "`SFDouble` is not a VRML97 field type");
    // The instance's value and the default, as read (f64: no digit lost), and the route.
    assert!(
        flat.contains("field SFDouble mass 1.0000000000000002"),
        "{flat}"
    );
    assert!(flat.contains("field SFDouble mass 299792458.123"), "{flat}");
    assert!(
        flat.contains("field MFVec3d path [ 1 2 3, 4 5 6 ]"),
        "{flat}"
    );
    assert_eq!(resolved.scene.routes().len(), 1);
    let scripts: Vec<_> = resolved
        .scene
        .nodes()
        .filter(|(_, n)| n.type_name() == "Script")
        .collect();
    let value = scripts[0].1.field("mass").expect("typed member");
    assert_eq!(value.field_type(), vrml_parser::FieldType::SFDouble);
    for out in x3d_outputs(text, &resolved) {
        assert!(out.contains("SFDouble"), "{out}");
        assert!(out.contains("MFVec3d"), "{out}");
    }
    // A wrong count is an error like any other type's, with or without the switch.
    let bad = text.replace("mass 1.0000000000000002", "mass 1 2");
    let e = resolve(&bad, true).expect_err("two numbers are not an SFDouble");
    assert!(
        e.errors[0]
            .message
            .contains("expected SFDouble (a number), found 2")
    );
}

#[test]
fn every_x3d_type_reads_and_prints_back() {
    let values = [
        ("SFDouble", "0.1"),
        ("MFDouble", "[ 1 2.5 ]"),
        ("SFColorRGBA", "1 0 0 0.5"),
        ("MFColorRGBA", "[ 1 0 0 1, 0 1 0 0.5 ]"),
        ("SFVec2d", "1 2"),
        ("MFVec2d", "[ 1 2, 3 4 ]"),
        ("SFVec3d", "1 2 3"),
        ("MFVec3d", "[ 1 2 3 ]"),
        ("SFVec4f", "1 2 3 4"),
        ("MFVec4f", "[ 1 2 3 4 ]"),
        ("SFVec4d", "1 2 3 4"),
        ("MFVec4d", "[ 1 2 3 4 ]"),
        ("SFMatrix3f", "1 0 0 0 1 0 0 0 1"),
        ("MFMatrix3f", "[ 1 0 0 0 1 0 0 0 1 ]"),
        ("SFMatrix3d", "1 0 0 0 1 0 0 0 2"),
        ("MFMatrix3d", "[]"),
        ("SFMatrix4f", "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"),
        ("MFMatrix4f", "[]"),
        ("SFMatrix4d", "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 3"),
        ("MFMatrix4d", "[]"),
        ("MFBool", "[ TRUE FALSE ]"),
        ("MFImage", "[ 1 1 1 255, 2 1 3 16711680 65280 ]"),
    ];
    assert_eq!(values.len(), vrml_parser::FieldType::X3D.len());
    for (ty, value) in values {
        let text = format!("#VRML V2.0 utf8\nScript {{ field {ty} v {value} }}\n");
        let (_, flat) = allowed(&text, &format!("`{ty}` is not a VRML97 field type"));
        assert!(
            flat.contains(&format!("field {ty} v {value}")),
            "{ty}: {flat}"
        );
    }
    // Each with too few numbers (or a bad item) is an error.
    for (ty, bad) in [
        ("SFColorRGBA", "1 0 0"),
        ("MFVec3d", "[ 1 2 ]"),
        ("MFBool", "[ 1 ]"),
        ("MFImage", "[ 2 2 1 255 ]"),
    ] {
        let text = format!("#VRML V2.0 utf8\nScript {{ field {ty} v {bad} }}\n");
        assert!(resolve(&text, true).is_err(), "{ty} {bad}");
    }
}

#[test]
fn x3d_access_keywords_are_declarations() {
    let text = "#VRML V2.0 utf8
PROTO P [
  inputOutput SFFloat size 2
  initializeOnly SFColor tint 1 0 0
  inputOnly SFFloat set_scale
  outputOnly SFBool done
]
{ Shape { geometry Sphere { radius IS size } } }
EXTERNPROTO E [ inputOutput SFVec3f where ] \"nowhere.wrl\"
P { size 3 }
Foo { inputOnly 3 }
";
    let (resolved, flat) = allowed(text, "`inputOutput` is X3D's name for `exposedField`");
    assert!(flat.contains("radius 3"), "{flat}");
    assert_eq!(
        resolved
            .warnings
            .iter()
            .filter(|w| w.message.contains("X3D's name"))
            .count(),
        5
    );
    // `inputOnly 3` in an unknown node is a field, not a declaration.
    assert!(flat.contains("inputOnly 3"), "{flat}");
    for out in x3d_outputs(text, &resolved) {
        assert!(!out.contains("exposedField"), "{out}");
    }
}

#[test]
fn fields_an_externproto_does_not_declare_are_kept() {
    let text = "#VRML V2.0 utf8
EXTERNPROTO Editable [ exposedField SFVec3f translation ] \"missing.x3dv#Editable\"
Editable { translation 1 2 3 rotation 1 0 0 1.5 }
";
    let (resolved, flat) = allowed(
        text,
        "EXTERNPROTO `Editable` does not declare a field `rotation`",
    );
    assert!(flat.contains("rotation 1 0 0 1.5"), "{flat}");
    for out in x3d_outputs(text, &resolved) {
        assert!(out.contains("rotation"), "{out}");
    }
}

#[test]
fn null_in_an_mfnode_list_is_left_out() {
    let text = "#VRML V2.0 utf8
Group { children [ Shape { } NULL Group { } ] }
";
    let (resolved, flat) = allowed(text, "NULL in an MFNode list");
    let root = resolved.scene.roots()[0];
    assert_eq!(resolved.scene.children(root).count(), 2);
    assert!(!flat.contains("NULL"), "{flat}");
    // The converter leaves it out too (with a warning), in a Script's MFNode field as well.
    let script = "#VRML V2.0 utf8\nDEF S Script { field MFNode n [ USE S NULL ] }\n";
    let document = vrml_parser::parse(script).expect("parses");
    let converted = vrml_x3d::convert(&document, &vrml_x3d::Options::default());
    assert!(
        converted
            .warnings
            .iter()
            .any(|w| w.message.contains("NULL"))
    );
    for encoding in [vrml_x3d::Encoding::Xml, vrml_x3d::Encoding::Classic] {
        let out = vrml_x3d::write(&converted.x3d, encoding);
        assert!(!out.contains("NULL"), "{out}");
        assert!(out.contains("USE"), "{out}");
    }
    for out in x3d_outputs(text, &resolved) {
        assert!(!out.contains("NULL"), "{out}");
    }
}

#[test]
fn import_export_and_routes_to_imported_nodes_are_kept() {
    let text = "#VRML V2.0 utf8
DEF Lamp Inline { url \"lamp.wrl\" }
DEF Clock TimeSensor { loop TRUE }
DEF Spin OrientationInterpolator { key [ 0 1 ] keyValue [ 0 1 0 0, 0 1 0 3 ] }
IMPORT Lamp.Bulb AS Light
ROUTE Clock.fraction_changed TO Spin.set_fraction
ROUTE Spin.value_changed TO Light.set_rotation
EXPORT Spin AS Spinner
";
    let (resolved, flat) = allowed(text, "which an X3D IMPORT names");
    assert_eq!(resolved.scene.x3d_statements().len(), 3);
    assert!(flat.contains("IMPORT Lamp.Bulb AS Light\n"), "{flat}");
    assert!(
        flat.contains("ROUTE Spin.value_changed TO Light.set_rotation\n"),
        "{flat}"
    );
    assert!(flat.contains("EXPORT Spin AS Spinner\n"), "{flat}");
    let outs = x3d_outputs(text, &resolved);
    for xml in [&outs[0], &outs[2]] {
        assert!(
            xml.contains(r#"<IMPORT inlineDEF="Lamp" importedDEF="Bulb" AS="Light"/>"#),
            "{xml}"
        );
        assert!(
            xml.contains(r#"toNode="Light" toField="set_rotation""#),
            "{xml}"
        );
        assert!(
            xml.contains(r#"<EXPORT localDEF="Spin" AS="Spinner"/>"#),
            "{xml}"
        );
    }
    // Without a ROUTE to an imported node, IMPORT and EXPORT alone stay warnings: valid
    // VRML97 files from Castle carry EXPORTs.
    let exports = "#VRML V2.0 utf8\nDEF T Transform { }\nEXPORT T\n";
    assert!(resolve(exports, false).is_ok());
    let kept = resolve(exports, true).expect("resolves");
    let flat = vrml_runtime::write(&kept.scene, &Default::default());
    assert!(flat.ends_with("DEF T Transform {}\nEXPORT T\n"), "{flat}");
}

#[test]
fn x3d_lod_level_changed_is_the_sfint32_event() {
    let text = "#VRML V2.0 utf8
DEF L LOD { level [ Shape { } Group { } ] range [ 10 ] }
DEF S Script { eventIn SFInt32 set_level url \"javascript: function set_level(l) { }\" }
ROUTE L.level_changed TO S.set_level
";
    let (resolved, flat) = allowed(text, "X3D's SFInt32 `LOD.level_changed`");
    assert!(
        flat.contains("ROUTE L.level_changed TO S.set_level"),
        "{flat}"
    );
    for out in x3d_outputs(text, &resolved) {
        assert!(!out.contains("children_changed"), "{out}");
        assert!(out.contains("level_changed"), "{out}");
    }
}

#[test]
fn fmt_keeps_x3d_content_as_written() {
    let text = "#VRML V2.0 utf8
PROTO P [ inputOutput SFDouble d 0.30000000000000004 ] { Group { } }
IMPORT I.X AS Y
";
    let document = vrml_parser::parse(text).expect("parses without the switch: fmt is syntax");
    let pretty = vrml_parser::canonical(&document);
    assert!(
        pretty.contains("inputOutput SFDouble d 0.30000000000000004"),
        "{pretty}"
    );
    assert!(pretty.contains("IMPORT I.X AS Y"), "{pretty}");
    let again = vrml_parser::parse(&pretty).expect("parses");
    assert_eq!(vrml_parser::canonical(&again), pretty);
}

/// The corpus files that are X3D content under a VRML97 header (`tests/corpus_resolve.rs`
/// lists them): each is rejected without the switch, with a message naming it, and resolves
/// with it, with warnings only; expanded, it resolves again to the same text; converted, its
/// XML is well-formed.
#[test]
fn corpus_x3d_content_resolves_with_the_switch() {
    let Some(root) = common::corpus() else { return };
    let files = common::X3D_CONTENT;
    let mut failures = Vec::new();
    for &path in files {
        let resolve = |allow_x3d: bool| {
            let (text, result) = common::resolve_with(&root, path, allow_x3d).expect("parses");
            (text, result)
        };
        let (_, strict) = resolve(false);
        match strict {
            Ok(_) => failures.push(format!("{path}: resolves without the switch")),
            Err(e) if !e.errors.iter().any(|d| d.message.contains("--allow-x3d")) => {
                failures.push(format!("{path}: no error names the switch"))
            }
            Err(_) => {}
        }
        let (text, allowed) = resolve(true);
        let resolved = match allowed {
            Ok(r) => r,
            Err(e) => {
                failures.push(format!("{path}: {}", e.errors[0].message));
                continue;
            }
        };
        let flat = vrml_runtime::write(&resolved.scene, &Default::default());
        let document = vrml_parser::parse(&flat).expect("the expansion parses");
        match common::resolve_at(&document, &root, path, false, true) {
            Ok(again) if vrml_runtime::write(&again.scene, &Default::default()) == flat => {}
            Ok(_) => failures.push(format!("{path}: the expansion is not a fixpoint")),
            Err(e) => failures.push(format!("{path}: the expansion: {}", e.errors[0].message)),
        }
        x3d_outputs(&text, &resolved);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
