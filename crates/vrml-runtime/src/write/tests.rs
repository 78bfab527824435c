use super::*;
use crate::nodes;
use crate::scene::{Declaration, Kept, Node, NodeId, NodeKind, Scene};
use crate::scene::{ExternProtoDecl, Field, Route};
use crate::value::{FieldValue, Image};
use std::borrow::Cow;
use vrml_parser::write::layout::WIDTH;
use vrml_parser::{AccessKind, FieldType};

/// Add a built-in node as the resolver leaves it: the given values (the rest default).
fn add(
    scene: &mut Scene,
    ty: &str,
    name: Option<&str>,
    set: Vec<(&'static str, FieldValue)>,
) -> NodeId {
    let iface = nodes::builtin(ty).unwrap();
    let mut node = Node {
        name: name.map(String::from),
        ..Node::builtin(iface)
    };
    for (field, value) in set {
        node.set(Cow::Borrowed(field), value);
    }
    push(scene, node)
}

fn push(scene: &mut Scene, node: Node) -> NodeId {
    scene.nodes.push(node);
    NodeId::new(scene.nodes.len() - 1)
}

/// An IndexedFaceSet of `points` and `index` (with `more` fields), its Coordinate added first.
fn face_set(
    scene: &mut Scene,
    points: Vec<[f32; 3]>,
    index: Vec<i32>,
    more: Vec<(&'static str, FieldValue)>,
) -> NodeId {
    let coord = add(
        scene,
        "Coordinate",
        None,
        vec![("point", FieldValue::MFVec3f(points))],
    );
    let mut fields = vec![
        ("coord", FieldValue::SFNode(Some(coord))),
        ("coordIndex", FieldValue::MFInt32(index)),
    ];
    fields.extend(more);
    add(scene, "IndexedFaceSet", None, fields)
}

/// A Shape of `geometry`, as a root.
fn shape_root(scene: &mut Scene, geometry: NodeId) {
    let shape = add(
        scene,
        "Shape",
        None,
        vec![("geometry", FieldValue::SFNode(Some(geometry)))],
    );
    scene.roots.push(shape);
}

fn children(ids: &[NodeId]) -> FieldValue {
    FieldValue::MFNode(ids.to_vec())
}

fn route(from: NodeId, from_field: &'static str, to: NodeId, to_field: &'static str) -> Route {
    Route {
        from,
        from_field: Cow::Borrowed(from_field),
        to,
        to_field: Cow::Borrowed(to_field),
    }
}

/// Write with default options, check that the output parses, and that writing is
/// deterministic.
fn written(scene: &Scene) -> String {
    written_with(scene, &WriteOptions::default())
}

fn written_with(scene: &Scene, options: &WriteOptions) -> String {
    let text = write(scene, options);
    if let Err(e) = vrml_parser::parse(&text) {
        panic!(
            "output does not parse: {}\n{text}",
            e.render(("out.wrl", &text))
        );
    }
    assert_eq!(write(scene, options), text);
    text
}

#[test]
fn write_shared_node_is_def_then_use() {
    let mut s = Scene::default();
    let red = add(
        &mut s,
        "Material",
        None,
        vec![("diffuseColor", FieldValue::SFColor([1.0, 0.0, 0.0]))],
    );
    let look = add(
        &mut s,
        "Appearance",
        None,
        vec![("material", FieldValue::SFNode(Some(red)))],
    );
    let bx = add(&mut s, "Box", None, vec![]);
    let ball = add(
        &mut s,
        "Sphere",
        None,
        vec![("radius", FieldValue::SFFloat(2.5))],
    );
    let a = add(
        &mut s,
        "Shape",
        None,
        vec![
            ("appearance", FieldValue::SFNode(Some(look))),
            ("geometry", FieldValue::SFNode(Some(bx))),
        ],
    );
    let b = add(
        &mut s,
        "Shape",
        None,
        vec![
            ("appearance", FieldValue::SFNode(Some(look))),
            ("geometry", FieldValue::SFNode(Some(ball))),
        ],
    );
    let group = add(&mut s, "Group", None, vec![("children", children(&[a, b]))]);
    s.roots.push(group);
    assert_eq!(
        written(&s),
        "#VRML V2.0 utf8
Group {
  children [
    Shape {
      appearance DEF _1 Appearance {
        material Material {
          diffuseColor 1 0 0
        }
      }
      geometry Box {}
    }
    Shape {
      appearance USE _1
      geometry Sphere {
        radius 2.5
      }
    }
  ]
}
"
    );
}

#[test]
fn write_names_kept_when_unique_and_renamed_when_not() {
    let mut s = Scene::default();
    // Two different shared nodes both named A, and an unshared node named A_2: the second
    // A may not become A_2.
    let a1 = add(&mut s, "Box", Some("A"), vec![]);
    let a2 = add(&mut s, "Sphere", Some("A"), vec![]);
    let other = add(&mut s, "Cone", Some("A_2"), vec![]);
    let solo = add(&mut s, "Cylinder", Some("Solo"), vec![]);
    let lone_a = add(&mut s, "Sphere", Some("A"), vec![]);
    let shape = |s: &mut Scene, g| {
        add(
            s,
            "Shape",
            None,
            vec![("geometry", FieldValue::SFNode(Some(g)))],
        )
    };
    let roots = [
        shape(&mut s, a1),
        shape(&mut s, lone_a),
        shape(&mut s, a2),
        shape(&mut s, a1),
        shape(&mut s, a2),
        shape(&mut s, other),
        shape(&mut s, solo),
    ];
    s.roots.extend(roots);
    let text = written(&s);
    let geometry: Vec<&str> = text
        .lines()
        .filter_map(|l| l.trim().strip_prefix("geometry "))
        .collect();
    assert_eq!(
        geometry,
        [
            "DEF A Box {}",
            // Unshared and its name is taken by a node that needs it: written without.
            "Sphere {}",
            "DEF A_3 Sphere {}",
            "USE A",
            "USE A_3",
            // Neither shared nor routed: no name, whatever it had.
            "Cone {}",
            "Cylinder {}",
        ]
    );
}

#[test]
fn write_routed_nodes_get_names_and_routes_come_last() {
    let mut s = Scene::default();
    let clock = add(
        &mut s,
        "TimeSensor",
        Some("Clock"),
        vec![("loop", FieldValue::SFBool(true))],
    );
    let mover = add(
        &mut s,
        "PositionInterpolator",
        None,
        vec![
            ("key", FieldValue::MFFloat(vec![0.0, 1.0])),
            (
                "keyValue",
                FieldValue::MFVec3f(vec![[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),
            ),
        ],
    );
    let moved = add(&mut s, "Transform", None, vec![]);
    s.roots.extend([clock, mover, moved]);
    s.routes
        .push(route(clock, "fraction_changed", mover, "set_fraction"));
    s.routes
        .push(route(mover, "value_changed", moved, "set_translation"));
    assert_eq!(
        written(&s),
        "#VRML V2.0 utf8
DEF Clock TimeSensor {
  loop TRUE
}
DEF _1 PositionInterpolator {
  key [ 0 1 ]
  keyValue [ 0 0 0, 0 1 0 ]
}
DEF _2 Transform {}
ROUTE Clock.fraction_changed TO _1.set_fraction
ROUTE _1.value_changed TO _2.set_translation
"
    );
}

#[test]
fn write_defaults_left_out_unless_kept() {
    let mut s = Scene::default();
    let bx = add(&mut s, "Box", None, vec![]);
    let v = add(
        &mut s,
        "Viewpoint",
        None,
        vec![
            ("description", FieldValue::SFString("front".into())),
            // Given, but equal to the default: left out all the same.
            ("jump", FieldValue::SFBool(true)),
            // -0 is not the default 0.
            ("position", FieldValue::SFVec3f([-0.0, 0.0, 10.0])),
        ],
    );
    let shape = add(
        &mut s,
        "Shape",
        None,
        vec![("geometry", FieldValue::SFNode(Some(bx)))],
    );
    s.roots.extend([shape, v]);
    assert_eq!(
        written(&s),
        "#VRML V2.0 utf8
Shape {
  geometry Box {}
}
Viewpoint {
  position -0 0 10
  description \"front\"
}
"
    );
    let all = written_with(
        &s,
        &WriteOptions {
            keep_defaults: true,
            ..WriteOptions::default()
        },
    );
    assert!(
        all.contains("  geometry Box {\n    size 2 2 2\n  }\n"),
        "{all}"
    );
    assert!(all.contains("  appearance NULL\n"), "{all}");
    assert!(
        all.contains("  fieldOfView 0.785398\n  jump TRUE\n"),
        "{all}"
    );
    assert!(all.contains("  orientation 0 0 1 0\n"), "{all}");
}

fn decl(access: AccessKind, ty: FieldType, name: &str) -> Declaration {
    Declaration {
        access,
        ty,
        name: name.into(),
    }
}

#[test]
fn write_script_declarations_then_builtin_fields() {
    let mut s = Scene::default();
    let target = add(&mut s, "Transform", Some("T"), vec![]);
    let script = NodeId::new(s.nodes.len());
    let decls = vec![
        decl(AccessKind::EventIn, FieldType::SFTime, "touch"),
        decl(AccessKind::Field, FieldType::SFNode, "target"),
        decl(AccessKind::Field, FieldType::SFNode, "me"),
        decl(AccessKind::Field, FieldType::SFFloat, "speed"),
        // A declared field without a value in the node still gets one written.
        decl(AccessKind::Field, FieldType::MFInt32, "none"),
        decl(AccessKind::EventOut, FieldType::SFBool, "done"),
    ];
    let field = |name: &'static str, value| Field {
        name: Cow::Borrowed(name),
        value,
    };
    push(
        &mut s,
        Node {
            type_name: Cow::Borrowed("Script"),
            kind: NodeKind::Script(decls),
            name: None,
            fields: vec![
                field(
                    "url",
                    FieldValue::MFString(vec![
                        "javascript:\nfunction touch(v, t) {\n  done = \"yes\";\n}".into(),
                    ]),
                ),
                field("directOutput", FieldValue::SFBool(true)),
                field("mustEvaluate", FieldValue::SFBool(false)),
                field("target", FieldValue::SFNode(Some(target))),
                field("me", FieldValue::SFNode(Some(script))),
                field("speed", FieldValue::SFFloat(1.5)),
            ],
            location: None,
            extensions: Vec::new(),
        },
    );
    s.roots.extend([target, script]);
    assert_eq!(
        written(&s),
        "#VRML V2.0 utf8
DEF T Transform {}
DEF _1 Script {
  eventIn SFTime touch
  field SFNode target USE T
  field SFNode me USE _1
  field SFFloat speed 1.5
  field MFInt32 none []
  eventOut SFBool done
  url [
    \"javascript:
function touch(v, t) {
  done = \\\"yes\\\";
}\"
  ]
  directOutput TRUE
}
"
    );
}

#[test]
fn write_hidden_nodes_under_a_switch_that_shows_none() {
    let mut s = Scene::default();
    let bx = add(&mut s, "Box", None, vec![]);
    let shape = add(
        &mut s,
        "Shape",
        None,
        vec![("geometry", FieldValue::SFNode(Some(bx)))],
    );
    let clock = add(&mut s, "TimeSensor", None, vec![]);
    let stray = add(
        &mut s,
        "TimeSensor",
        None,
        vec![("loop", FieldValue::SFBool(true))],
    );
    let lonely = add(&mut s, "ScalarInterpolator", None, vec![]);
    s.roots.push(shape);
    s.hidden.extend([clock, shape]);
    // A route end that is nowhere else goes under the Switch too.
    s.routes
        .push(route(stray, "fraction_changed", lonely, "set_fraction"));
    let text = written(&s);
    assert_eq!(
        text,
        "#VRML V2.0 utf8
DEF _1 Shape {
  geometry Box {}
}
Switch {
  choice [
    TimeSensor {}
    USE _1
    DEF _2 TimeSensor {
      loop TRUE
    }
    DEF _3 ScalarInterpolator {}
  ]
}
ROUTE _2.fraction_changed TO _3.set_fraction
"
    );
    let all = written_with(
        &s,
        &WriteOptions {
            keep_defaults: true,
            ..WriteOptions::default()
        },
    );
    assert!(all.contains("  ]\n  whichChoice -1\n}\n"), "{all}");
}

#[test]
fn write_hidden_nodes_that_are_not_children_in_holders_of_their_type() {
    // One row per holder kind: the hidden node's type and the choice written for it.
    let cases = [
        ("Box", "Shape {\n      geometry Box {}\n    }"),
        (
            "Appearance",
            "Shape {\n      appearance Appearance {}\n    }",
        ),
        (
            "Material",
            "Shape {\n      appearance Appearance {\n        material Material {}\n      }\n    }",
        ),
        (
            "ImageTexture",
            "Shape {\n      appearance Appearance {\n        texture ImageTexture {}\n      }\n    }",
        ),
        (
            "MovieTexture",
            "Shape {\n      appearance Appearance {\n        texture MovieTexture {}\n      }\n    }",
        ),
        (
            "TextureTransform",
            "Shape {\n      appearance Appearance {\n        textureTransform TextureTransform {}\n      }\n    }",
        ),
        (
            "Coordinate",
            "Shape {\n      geometry IndexedFaceSet {\n        coord Coordinate {}\n      }\n    }",
        ),
        (
            "Color",
            "Shape {\n      geometry IndexedFaceSet {\n        color Color {}\n      }\n    }",
        ),
        (
            "Normal",
            "Shape {\n      geometry IndexedFaceSet {\n        normal Normal {}\n      }\n    }",
        ),
        (
            "TextureCoordinate",
            "Shape {\n      geometry IndexedFaceSet {\n        texCoord TextureCoordinate {}\n      }\n    }",
        ),
        (
            "FontStyle",
            "Shape {\n      geometry Text {\n        fontStyle FontStyle {}\n      }\n    }",
        ),
        ("AudioClip", "Sound {\n      source AudioClip {}\n    }"),
        ("TimeSensor", "TimeSensor {}"),
    ];
    for (ty, held) in cases {
        let mut s = Scene::default();
        let group = add(&mut s, "Group", None, vec![]);
        let hidden = add(&mut s, ty, None, vec![]);
        s.roots.push(group);
        s.hidden.push(hidden);
        let text = written(&s);
        assert_eq!(
            text,
            format!("#VRML V2.0 utf8\nGroup {{}}\nSwitch {{\n  choice [\n    {held}\n  ]\n}}\n"),
            "{ty}"
        );
        // Valid where it stands: it resolves without a warning, and writes the same again.
        let document = vrml_parser::parse(&text).unwrap();
        let again = crate::resolve(&document, &Default::default()).unwrap();
        assert_eq!(again.warnings, [], "{ty}: {text}");
        assert_eq!(written(&again.scene), text, "{ty}");
    }
}

#[test]
fn write_hidden_material_of_a_proto_body_is_routed_and_round_trips() {
    let source = "#VRML V2.0 utf8
PROTO P [] {
  Group {}
  DEF M Material {}
  DEF T TimeSensor { loop TRUE }
  DEF C ColorInterpolator { key [ 0 1 ] keyValue [ 1 0 0, 0 0 1 ] }
  ROUTE T.fraction_changed TO C.set_fraction
  ROUTE C.value_changed TO M.set_diffuseColor
}
P {}
";
    let document = vrml_parser::parse(source).unwrap();
    let first = crate::resolve(&document, &Default::default()).unwrap();
    let text = written(&first.scene);
    assert!(
        text.contains(
            "    Shape {\n      appearance Appearance {\n        material DEF M Material {}\n"
        ),
        "{text}"
    );
    assert!(
        text.contains("ROUTE C.value_changed TO M.set_diffuseColor\n"),
        "{text}"
    );
    let again = vrml_parser::parse(&text).unwrap();
    let second = crate::resolve(&again, &Default::default()).unwrap();
    assert_eq!(second.warnings, [], "{text}");
    assert_eq!(written(&second.scene), text);
    assert_eq!(second.scene.routes().len(), 2);
}

#[test]
fn write_unloaded_externproto_and_its_instances_but_not_unused_ones() {
    let mut s = Scene::default();
    s.extern_protos.push(ExternProtoDecl {
        name: "Torus".into(),
        interface: vec![
            decl(AccessKind::Field, FieldType::SFFloat, "inner"),
            decl(AccessKind::ExposedField, FieldType::MFVec3f, "points"),
            decl(AccessKind::EventIn, FieldType::SFTime, "spin"),
        ],
        urls: vec![
            "urn:inet:example.org:Torus".into(),
            "torus.wrl#Torus".into(),
        ],
        location: None,
    });
    s.extern_protos.push(ExternProtoDecl {
        name: "Empty".into(),
        interface: vec![],
        urls: vec![],
        location: None,
    });
    let field = |name: &'static str, value| Field {
        name: Cow::Borrowed(name),
        value,
    };
    let torus = push(
        &mut s,
        Node {
            type_name: Cow::Borrowed("Torus"),
            kind: NodeKind::ExternProto(0),
            name: None,
            fields: vec![field("inner", FieldValue::SFFloat(0.0))],
            location: None,
            extensions: Vec::new(),
        },
    );
    let shape = add(
        &mut s,
        "Shape",
        None,
        vec![("geometry", FieldValue::SFNode(Some(torus)))],
    );
    s.roots.push(shape);
    assert_eq!(
        written(&s),
        "#VRML V2.0 utf8
EXTERNPROTO Torus [
  field SFFloat inner
  exposedField MFVec3f points
  eventIn SFTime spin
] [ \"urn:inet:example.org:Torus\" \"torus.wrl#Torus\" ]
Shape {
  geometry Torus {
    inner 0
  }
}
"
    );
}

#[test]
fn write_unknown_nodes_fields_as_kept_and_their_names_avoided() {
    let mut s = Scene::default();
    let shared = add(&mut s, "WorldInfo", None, vec![]);
    let body = vec![
        Kept::Text("size 1 2   3".into()),
        Kept::Text("field SFNode inner DEF _1 Foo {}".into()),
        Kept::Field(Field {
            name: Cow::Borrowed("info"),
            value: FieldValue::SFNode(Some(shared)),
        }),
    ];
    let blob = push(
        &mut s,
        Node {
            type_name: Cow::Borrowed("Blob"),
            kind: NodeKind::Unknown { body },
            name: None,
            fields: vec![],
            location: None,
            extensions: Vec::new(),
        },
    );
    let group = add(&mut s, "Group", None, vec![("children", children(&[blob]))]);
    s.roots.extend([group, shared, blob]);
    // `_1` is DEFined by the kept text: the generated names skip it. The node in the kept
    // field is named and written like any other, its first occurrence a DEF.
    assert_eq!(
        written(&s),
        "#VRML V2.0 utf8
Group {
  children [
    DEF _2 Blob {
      size 1 2   3
      field SFNode inner DEF _1 Foo {}
      info DEF _3 WorldInfo {}
    }
  ]
}
USE _3
USE _2
"
    );
}

#[test]
fn write_lists_wrap_at_80_columns_and_faces_break_after_minus_one() {
    let mut s = Scene::default();
    let points: Vec<[f32; 3]> = (0..12)
        .map(|i| [i as f32 * 0.5, 0.0 - i as f32, 0.125])
        .collect();
    let mut index = Vec::new();
    for f in 0..3 {
        index.extend([f, f + 1, f + 2, -1]);
    }
    // A face too long for one line wraps inside.
    index.extend(100..130);
    index.push(-1);
    let ifs = face_set(
        &mut s,
        points,
        index,
        vec![("creaseAngle", FieldValue::SFFloat(0.5))],
    );
    shape_root(&mut s, ifs);
    let text = written(&s);
    assert_eq!(
        text,
        "#VRML V2.0 utf8
Shape {
  geometry IndexedFaceSet {
    coord Coordinate {
      point [
        0 0 0.125, 0.5 -1 0.125, 1 -2 0.125, 1.5 -3 0.125, 2 -4 0.125,
        2.5 -5 0.125, 3 -6 0.125, 3.5 -7 0.125, 4 -8 0.125, 4.5 -9 0.125,
        5 -10 0.125, 5.5 -11 0.125
      ]
    }
    coordIndex [
      0 1 2 -1
      1 2 3 -1
      2 3 4 -1
      100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117
      118 119 120 121 122 123 124 125 126 127 128 129 -1
    ]
    creaseAngle 0.5
  }
}
"
    );
    assert!(text.lines().all(|l| l.len() <= WIDTH));
}

#[test]
fn write_numbers_without_brackets_room_and_small_lists_inline() {
    let mut s = Scene::default();
    let one_face = add(
        &mut s,
        "IndexedLineSet",
        None,
        vec![("coordIndex", FieldValue::MFInt32(vec![0, 1, 2, -1]))],
    );
    let floats: Vec<f32> = (0..40).map(|i| i as f32 / 8.0).collect();
    let ints: Vec<i32> = (0..30).map(|i| i * 1000).collect();
    let elevation = add(
        &mut s,
        "ElevationGrid",
        None,
        vec![("height", FieldValue::MFFloat(floats))],
    );
    let switch = add(
        &mut s,
        "Switch",
        None,
        vec![
            ("choice", children(&[])),
            ("whichChoice", FieldValue::SFInt32(3)),
        ],
    );
    let pixel = add(
        &mut s,
        "PixelTexture",
        None,
        vec![(
            "image",
            FieldValue::SFImage(Image {
                width: 2,
                height: 2,
                components: 3,
                pixels: vec![0xFF0000, 0xFF00, 0, 0xFFFFFF],
            }),
        )],
    );
    let grey = add(
        &mut s,
        "PixelTexture",
        None,
        vec![(
            "image",
            FieldValue::SFImage(Image {
                width: 1,
                height: 2,
                components: 1,
                pixels: vec![0x7, 0xFF],
            }),
        )],
    );
    let nav = add(
        &mut s,
        "NavigationInfo",
        None,
        vec![(
            "type",
            FieldValue::MFString(vec!["FLY".into(), "ANY".into()]),
        )],
    );
    let ts = add(
        &mut s,
        "TimeSensor",
        None,
        vec![("startTime", FieldValue::SFTime(1_700_000_000.25))],
    );
    let shape = add(
        &mut s,
        "Shape",
        None,
        vec![("geometry", FieldValue::SFNode(Some(one_face)))],
    );
    let shape2 = add(
        &mut s,
        "Shape",
        None,
        vec![("geometry", FieldValue::SFNode(Some(elevation)))],
    );
    s.roots
        .extend([shape, shape2, switch, pixel, grey, nav, ts]);
    let text = written(&s);
    assert!(text.contains("    coordIndex [ 0 1 2 -1 ]\n"), "{text}");
    assert!(
        text.contains(
            "    height [
      0 0.125 0.25 0.375 0.5 0.625 0.75 0.875 1 1.125 1.25 1.375 1.5 1.625 1.75
      1.875 2 2.125 2.25 2.375 2.5 2.625 2.75 2.875 3 3.125 3.25 3.375 3.5 3.625
      3.75 3.875 4 4.125 4.25 4.375 4.5 4.625 4.75 4.875
    ]
"
        ),
        "{text}"
    );
    assert!(text.contains("Switch {\n  whichChoice 3\n}\n"), "{text}");
    assert!(
        text.contains("  image 2 2 3 0xFF0000 0x00FF00 0x000000 0xFFFFFF\n"),
        "{text}"
    );
    assert!(text.contains("  image 1 2 1 0x07 0xFF\n"), "{text}");
    assert!(text.contains("  type [ \"FLY\" \"ANY\" ]\n"), "{text}");
    assert!(text.contains("  startTime 1700000000.25\n"), "{text}");
    let _ = ints;
}

#[test]
fn write_strings_escape_quotes_and_backslashes_and_keep_newlines() {
    let mut s = Scene::default();
    let strings = vec![
        "say \"hi\"".to_string(),
        "C:\\path\\".into(),
        "two\nlines".into(),
        "".into(),
        "#not a comment".into(),
    ];
    let info = add(
        &mut s,
        "WorldInfo",
        None,
        vec![
            ("info", FieldValue::MFString(strings.clone())),
            ("title", FieldValue::SFString("a \\\" b".into())),
        ],
    );
    s.roots.push(info);
    let text = written(&s);
    assert_eq!(
        text,
        "#VRML V2.0 utf8
WorldInfo {
  info [
    \"say \\\"hi\\\"\"
    \"C:\\\\path\\\\\"
    \"two
lines\"
    \"\"
    \"#not a comment\"
  ]
  title \"a \\\\\\\" b\"
}
"
    );
    // The parser reads the strings back as they were.
    let doc = vrml_parser::parse(&text).unwrap();
    let mut found = Vec::new();
    collect_strings(&doc.statements, &mut found);
    let mut expected = strings;
    expected.push("a \\\" b".into());
    assert_eq!(found, expected);
}

fn collect_strings(statements: &[vrml_parser::Statement<'_>], found: &mut Vec<String>) {
    use vrml_parser::{BodyElement, NodeStatement, Statement, Value};
    fn value(v: &Value<'_>, found: &mut Vec<String>) {
        match v {
            Value::String(t) => found.push(vrml_parser::write::unquote(t.text)),
            Value::List(list) => list.items.iter().for_each(|i| value(i, found)),
            _ => {}
        }
    }
    for st in statements {
        if let Statement::Node(NodeStatement::Node(node)) = st {
            for e in &node.body {
                if let BodyElement::Field { value: v, .. } = e {
                    value(v, found);
                }
            }
        }
    }
}

#[test]
fn write_invalid_or_keyword_names_are_replaced() {
    let mut s = Scene::default();
    let a = add(&mut s, "WorldInfo", Some("USE"), vec![]);
    let b = add(&mut s, "WorldInfo", Some("1st"), vec![]);
    let c = add(&mut s, "WorldInfo", Some("has space"), vec![]);
    let d = add(&mut s, "WorldInfo", Some("ok-2+"), vec![]);
    s.roots.extend([a, a, b, c, c, d]);
    assert_eq!(
        written(&s),
        "#VRML V2.0 utf8
DEF _1 WorldInfo {}
USE _1
WorldInfo {}
DEF _2 WorldInfo {}
USE _2
WorldInfo {}
"
    );
}

#[test]
fn write_ids_outside_the_arena_are_skipped() {
    let mut s = Scene::default();
    let bad = NodeId::new(99);
    let shape = add(
        &mut s,
        "Shape",
        None,
        vec![("geometry", FieldValue::SFNode(Some(bad)))],
    );
    let group = add(
        &mut s,
        "Group",
        None,
        vec![("children", children(&[bad, shape]))],
    );
    s.roots.extend([bad, group]);
    s.hidden.push(bad);
    s.routes.push(route(bad, "x", shape, "y"));
    assert_eq!(
        written(&s),
        "#VRML V2.0 utf8
Group {
  children [
    Shape {
      geometry NULL
    }
  ]
}
"
    );
}

#[test]
fn write_deep_scene_without_recursion() {
    let mut s = Scene::default();
    let mut inner = add(&mut s, "WorldInfo", None, vec![]);
    let depth = 2000;
    for _ in 0..depth {
        inner = add(
            &mut s,
            "Group",
            None,
            vec![("children", children(&[inner]))],
        );
    }
    s.roots.push(inner);
    // A recursive printer would need far more than this stack for 2000 levels.
    let text = std::thread::Builder::new()
        .stack_size(128 << 10)
        .spawn(move || write(&s, &WriteOptions::default()))
        .unwrap()
        .join()
        .unwrap();
    assert_eq!(text.matches("Group {").count(), depth);
    assert!(text.ends_with("\n  ]\n}\n"));
}

#[test]
fn write_non_finite_floats_as_finite_numbers() {
    let mut s = Scene::default();
    let t = add(
        &mut s,
        "Transform",
        None,
        vec![("scale", FieldValue::SFVec3f([f32::INFINITY, f32::NAN, 1.0]))],
    );
    s.roots.push(t);
    assert!(written(&s).contains("  scale 3.4028235e38 0 1\n"));
}

#[test]
fn write_round_trip_through_resolve_is_idempotent() {
    let source = r#"#VRML V2.0 utf8
PROTO Blinker [ exposedField SFTime cycle 2 field SFColor tint 1 0 0 ] {
  Shape { appearance Appearance { material DEF Mat Material { diffuseColor IS tint } } }
  DEF Clock TimeSensor { cycleInterval IS cycle loop TRUE }
  DEF Logic Script {
    eventIn SFFloat tick
    eventOut SFColor color
    field SFNode target USE Mat
    field SFNode me USE Logic
    url "javascript:
      function tick(f) { color = new SFColor(f, f, f); }"
  }
  ROUTE Clock.fraction_changed TO Logic.tick
  ROUTE Logic.color TO Mat.set_diffuseColor
}
EXTERNPROTO Missing [ field SFFloat size ] [ "nowhere.wrl#Missing" ]
DEF Top Transform {
  translation 0 -0 1e-9
  children [
    Blinker {}
    Blinker { cycle 4 tint 0 0.5 1 }
    DEF A Shape {
      geometry IndexedFaceSet {
        coord DEF C Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] }
        coordIndex [ 0 1 2 -1 0 2 3 -1 ]
      }
    }
    Transform { children USE A }
    Missing { size 3 }
  ]
}
DEF A Transform {}
ROUTE Top.translation_changed TO A.set_translation
"#;
    let document = vrml_parser::parse(source).unwrap();
    let first = crate::resolve(&document, &Default::default())
        .unwrap()
        .scene;
    let text = written(&first);
    let again = vrml_parser::parse(&text).unwrap();
    let second = crate::resolve(&again, &Default::default()).unwrap().scene;
    assert_eq!(written(&second), text);
    // The two nodes named A both need their name: the second is renamed.
    assert!(text.contains("DEF A Shape {"), "{text}");
    assert!(text.contains("DEF A_2 Transform {}"), "{text}");
    assert!(
        text.contains("ROUTE Top.translation_changed TO A_2.set_translation"),
        "{text}"
    );
    assert!(
        text.contains("EXTERNPROTO Missing [\n  field SFFloat size\n] ["),
        "{text}"
    );
    assert!(text.contains("field SFNode me USE Logic\n"), "{text}");
    let keep = WriteOptions {
        keep_defaults: true,
        ..WriteOptions::default()
    };
    let all = written_with(&first, &keep);
    let again = vrml_parser::parse(&all).unwrap();
    let third = crate::resolve(&again, &Default::default()).unwrap().scene;
    assert_eq!(written_with(&third, &keep), all);
}

/// Throughput on a mesh of a million points and two million triangles; run with
/// `cargo test --release -p vrml-runtime write_speed -- --ignored --nocapture`.
#[test]
#[ignore]
fn write_speed_of_a_big_mesh() {
    let n = 1000usize;
    let mut s = Scene::default();
    let mut seed = 1u32;
    let points: Vec<[f32; 3]> = (0..n * n)
        .map(|i| {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            let h = (seed >> 8) as f32 / (1u32 << 24) as f32;
            [
                (i % n) as f32 / n as f32,
                h * 0.3,
                (i / n) as f32 / n as f32,
            ]
        })
        .collect();
    let mut index = Vec::with_capacity(8 * n * n);
    for r in 0..n as i32 - 1 {
        for c in 0..n as i32 - 1 {
            let a = r * n as i32 + c;
            index.extend([
                a,
                a + 1,
                a + n as i32,
                -1,
                a + 1,
                a + n as i32 + 1,
                a + n as i32,
                -1,
            ]);
        }
    }
    let ifs = face_set(&mut s, points, index, Vec::new());
    shape_root(&mut s, ifs);
    let mut text = String::new();
    // The best of a few runs: the machine may be busy with other work.
    let mut secs = f64::INFINITY;
    for _ in 0..7 {
        let start = std::time::Instant::now();
        text = write(&s, &WriteOptions::default());
        secs = secs.min(start.elapsed().as_secs_f64());
    }
    println!(
        "wrote {:.1} MB in {:.3} s: {:.0} MB/s",
        text.len() as f64 / 1e6,
        secs,
        text.len() as f64 / 1e6 / secs
    );
    assert!(vrml_parser::parse(&text).is_ok());
}

#[test]
fn write_big_arrays_the_same_with_one_thread_and_spawn_none() {
    let mut s = Scene::default();
    let n = 3 * super::chunks::CHUNK + 17;
    let points: Vec<[f32; 3]> = (0..n).map(|i| [i as f32 * 0.25, -1.5, 2.0]).collect();
    let mut index = Vec::new();
    for i in 0..n as i32 / 3 {
        index.extend([3 * i, 3 * i + 1, 3 * i + 2, -1]);
    }
    let faces = face_set(&mut s, points, index, Vec::new());
    s.roots.push(faces);
    let one = WriteOptions {
        threads: 1,
        ..WriteOptions::default()
    };
    let before = crate::workers::spawned();
    let alone = write(&s, &one);
    assert_eq!(
        crate::workers::spawned(),
        before,
        "threads: 1 spawned a thread"
    );
    let two = WriteOptions {
        threads: 2,
        ..WriteOptions::default()
    };
    assert_eq!(write(&s, &two), alone);
    // Four chunks of points and three of faces, two at a time: a worker per pair.
    assert!(crate::workers::spawned() > before);
    assert_eq!(write(&s, &WriteOptions::default()), alone);
    assert!(alone.contains("\n  coordIndex [\n    0 1 2 -1\n    3 4 5 -1\n"));
}

/// A worker that panics while formatting a chunk of a big array: `write_to` fails with an error
/// that says so, and never gives a file with the chunk missing.
#[test]
fn a_panicking_chunk_worker_fails_the_write() {
    let mut s = Scene::default();
    let n = 3 * super::chunks::CHUNK + 17;
    let points: Vec<[f32; 3]> = (0..n).map(|i| [i as f32, 0.5, 2.0]).collect();
    let coord = add(
        &mut s,
        "Coordinate",
        None,
        vec![("point", FieldValue::MFVec3f(points))],
    );
    let set = add(
        &mut s,
        "PointSet",
        None,
        vec![("coord", FieldValue::SFNode(Some(coord)))],
    );
    s.roots.push(set);
    let two = WriteOptions {
        threads: 2,
        ..WriteOptions::default()
    };
    crate::workers::PANIC.with(|p| p.set(true));
    let mut out = Vec::new();
    let result = super::write_to(&s, &two, &mut out);
    crate::workers::PANIC.with(|p| p.set(false));
    let e = result.expect_err("the panic fails the write");
    assert!(e.to_string().contains("panicked"), "{e}");
}
