//! Each edit, its layout and each of its errors. Every edited text must parse again.

use crate::{Document, EditError, Edits, NodeStatement, Span, Statement, parse};

const H: &str = "#VRML V2.0 utf8\n";

/// The edited text, checked to parse.
fn applied(edits: &Edits<'_, '_>) -> String {
    let text = edits.apply();
    if let Err(e) = parse(&text) {
        panic!("the edited text does not parse: {e}\n{text}");
    }
    text
}

fn node<'d, 's>(document: &'d Document<'s>, def: &str) -> &'d crate::Node<'s> {
    document.find_def(def).expect("the DEF is there").node
}

/// Set one field of DEF `def` and return the result.
fn set(source: &str, def: &str, field: &str, value: &str) -> String {
    let document = parse(source).unwrap();
    let mut edits = Edits::new(&document);
    edits.set_field(node(&document, def), field, value).unwrap();
    applied(&edits)
}

#[test]
fn a_new_value_replaces_only_the_old_values_bytes() {
    let source =
        format!("{H}# lamp\nDEF T Transform {{\n  translation 0 1 0 # up, up\n  children []\n}}\n");
    let out = set(&source, "T", "translation", " 1.5   -2 3e2 ");
    assert_eq!(out, source.replace("0 1 0 #", "1.5   -2 3e2 #"));
}

#[test]
fn the_last_of_a_field_given_twice_is_set() {
    let source = format!("{H}DEF M Material {{ shininess 0.1 shininess 0.2 }}\n");
    let out = set(&source, "M", "shininess", "0.9");
    assert_eq!(
        out,
        format!("{H}DEF M Material {{ shininess 0.1 shininess 0.9 }}\n")
    );
}

#[test]
fn setting_a_field_again_replaces_the_earlier_edit() {
    let source = format!("{H}DEF M Material {{\n  shininess 0.1\n}}\n");
    let document = parse(&source).unwrap();
    let mut edits = Edits::new(&document);
    let m = node(&document, "M");
    edits.set_field(m, "shininess", "0.5").unwrap();
    edits.set_field(m, "shininess", "0.6").unwrap();
    edits.set_field(m, "transparency", "0.1").unwrap();
    edits.set_field(m, "transparency", "0.2").unwrap();
    assert_eq!(
        applied(&edits),
        format!("{H}DEF M Material {{\n  shininess 0.6\n  transparency 0.2\n}}\n")
    );
}

#[test]
fn a_scripts_declared_field_gets_a_new_initial_value() {
    let source = format!(
        "{H}DEF S Script {{\n  eventIn SFTime go\n  field SFFloat speed 1 # m/s\n  url \"s.js\"\n}}\n"
    );
    let out = set(&source, "S", "speed", "2.5");
    assert_eq!(out, source.replace("speed 1 #", "speed 2.5 #"));
}

#[test]
fn values_of_every_kind_are_accepted() {
    let source = format!("{H}DEF S Shape {{ geometry Box {{}} }}\nDEF W WorldInfo {{}}\n");
    let out = set(&source, "S", "geometry", "DEF B Sphere { radius 2 }");
    assert!(
        out.contains("geometry DEF B Sphere { radius 2 } }"),
        "{out}"
    );
    let out = set(&source, "S", "geometry", "USE W");
    assert!(out.contains("geometry USE W }"), "{out}");
    let out = set(&source, "W", "info", "[ \"a\" \"b\" ]");
    assert!(
        out.contains("DEF W WorldInfo {\n  info [ \"a\" \"b\" ]\n}"),
        "{out}"
    );
    let out = set(&source, "S", "geometry", "NULL");
    assert!(out.contains("geometry NULL }"), "{out}");
}

#[test]
fn a_value_that_would_run_into_its_neighbour_gets_a_space() {
    let source = format!("{H}DEF G Group {{ children[] }}\nDEF B Group {{}}\n");
    let out = set(&source, "G", "children", "USE B");
    assert!(out.contains("{ children USE B }"), "{out}");
    let source = format!("{H}DEF W WorldInfo {{ title\"a\"info[] }}\n");
    let out = set(&source, "W", "title", "\"b\"");
    assert!(out.contains("title\"b\"info[]"), "{out}");
}

#[test]
fn an_added_field_is_indented_like_the_nodes_other_fields() {
    let source = format!(
        "{H}Group {{\n    children [\n        DEF T Transform {{\n            translation 1 0 0\n            children [] # none yet\n        }}\n    ]\n}}\n"
    );
    let out = set(&source, "T", "scale", "2 2 2");
    assert_eq!(
        out,
        source.replace(
            "children [] # none yet\n",
            "children [] # none yet\n            scale 2 2 2\n"
        )
    );
}

#[test]
fn a_node_on_one_line_gets_the_field_on_its_own_line_and_its_brace_too() {
    let source =
        format!("{H}Group {{\n  children [\n    DEF T Transform {{ children [] }}\n  ]\n}}\n");
    let out = set(&source, "T", "translation", "1 2 3");
    assert_eq!(
        out,
        source.replace(
            "    DEF T Transform { children [] }\n",
            "    DEF T Transform { children []\n      translation 1 2 3\n    }\n"
        )
    );
    // Two fields: both on lines of their own, one brace.
    let document = parse(&source).unwrap();
    let mut edits = Edits::new(&document);
    let t = node(&document, "T");
    edits.set_field(t, "translation", "1 2 3").unwrap();
    edits.set_field(t, "scale", "2 2 2").unwrap();
    assert_eq!(
        applied(&edits),
        source.replace(
            "    DEF T Transform { children [] }\n",
            "    DEF T Transform { children []\n      translation 1 2 3\n      scale 2 2 2\n    }\n"
        )
    );
}

#[test]
fn an_empty_node_gets_one_indentation_step_more_than_its_line() {
    let source = format!("{H}Group {{\n    children DEF T Transform {{}}\n}}\n");
    let out = set(&source, "T", "scale", "2 2 2");
    assert_eq!(
        out,
        source.replace("Transform {}", "Transform {\n        scale 2 2 2\n    }")
    );
    let source = format!("{H}DEF T Transform {{\n}}\n");
    assert_eq!(
        set(&source, "T", "scale", "2 2 2"),
        format!("{H}DEF T Transform {{\n  scale 2 2 2\n}}\n")
    );
    let source = format!("{H}DEF T Transform {{ # empty\n}}\n");
    assert_eq!(
        set(&source, "T", "scale", "2 2 2"),
        format!("{H}DEF T Transform {{ # empty\n  scale 2 2 2\n}}\n")
    );
}

#[test]
fn added_lines_use_the_files_line_terminator_and_tabs() {
    let source = "#VRML V2.0 utf8\r\nGroup {\r\n\tchildren DEF T Transform { }\r\n}\r\n";
    assert_eq!(
        set(source, "T", "scale", "2 2 2"),
        "#VRML V2.0 utf8\r\nGroup {\r\n\tchildren DEF T Transform {\r\n\t\tscale 2 2 2\r\n\t}\r\n}\r\n"
    );
    let source = "#VRML V2.0 utf8\rDEF T Transform {\r  children []\r}";
    assert_eq!(
        set(source, "T", "scale", "2 2 2"),
        "#VRML V2.0 utf8\rDEF T Transform {\r  children []\r  scale 2 2 2\r}"
    );
}

#[test]
fn a_brace_on_the_last_fields_line_moves_to_its_own() {
    let source = format!("{H}DEF M Material {{\n  diffuseColor 1 0 0 }}\n");
    assert_eq!(
        set(&source, "M", "shininess", "0.5"),
        format!("{H}DEF M Material {{\n  diffuseColor 1 0 0\n  shininess 0.5\n}}\n")
    );
}

#[test]
fn a_field_alone_on_its_line_is_removed_with_the_line() {
    let source = format!(
        "{H}DEF M Material {{\n  diffuseColor 1 0 0\n  shininess 0.5\n  transparency 0.1\n}}\n"
    );
    let document = parse(&source).unwrap();
    let mut edits = Edits::new(&document);
    edits
        .remove_field(node(&document, "M"), "shininess")
        .unwrap();
    assert_eq!(applied(&edits), source.replace("  shininess 0.5\n", ""));
}

#[test]
fn a_field_among_others_on_a_line_is_removed_with_the_space_before_it() {
    let source = format!("{H}DEF M Material {{ diffuseColor 1 0 0 shininess 0.5 }}\n");
    let document = parse(&source).unwrap();
    let mut edits = Edits::new(&document);
    let m = node(&document, "M");
    edits.remove_field(m, "shininess").unwrap();
    assert_eq!(
        applied(&edits),
        format!("{H}DEF M Material {{ diffuseColor 1 0 0 }}\n")
    );
    let mut edits = Edits::new(&document);
    edits.remove_field(m, "diffuseColor").unwrap();
    assert_eq!(
        applied(&edits),
        format!("{H}DEF M Material {{ shininess 0.5 }}\n")
    );
}

#[test]
fn a_comment_after_a_removed_field_stays() {
    let source = format!("{H}DEF M Material {{\n  shininess 0.5 # shiny\n}}\n");
    let document = parse(&source).unwrap();
    let mut edits = Edits::new(&document);
    edits
        .remove_field(node(&document, "M"), "shininess")
        .unwrap();
    assert_eq!(
        applied(&edits),
        format!("{H}DEF M Material {{\n  # shiny\n}}\n")
    );
}

#[test]
fn every_copy_of_a_field_given_twice_is_removed() {
    let source = format!("{H}DEF M Material {{ shininess 0.1 shininess 0.2 }}\n");
    let document = parse(&source).unwrap();
    let mut edits = Edits::new(&document);
    edits
        .remove_field(node(&document, "M"), "shininess")
        .unwrap();
    assert_eq!(applied(&edits), format!("{H}DEF M Material {{ }}\n"));
}

#[test]
fn removing_and_adding_fields_of_one_node_go_together() {
    let source = format!("{H}DEF M Material {{\n  shininess 0.5\n}}\n");
    let document = parse(&source).unwrap();
    let mut edits = Edits::new(&document);
    let m = node(&document, "M");
    edits.remove_field(m, "shininess").unwrap();
    edits.set_field(m, "transparency", "0.5").unwrap();
    assert_eq!(
        applied(&edits),
        format!("{H}DEF M Material {{\n  transparency 0.5\n}}\n")
    );
}

#[test]
fn a_top_level_node_is_removed_with_its_line() {
    let source = format!("{H}Group {{}}\nDEF T Transform {{\n  children []\n}}\n# end\n");
    let document = parse(&source).unwrap();
    let mut edits = Edits::new(&document);
    edits
        .remove_node(document.find_def("T").unwrap().statement)
        .unwrap();
    assert_eq!(applied(&edits), format!("{H}Group {{}}\n# end\n"));
}

#[test]
fn a_list_item_is_removed_and_the_list_stays() {
    let source = format!("{H}Group {{ children [ DEF A Group {{}} USE A DEF B Group {{}} ] }}\n");
    let document = parse(&source).unwrap();
    let mut edits = Edits::new(&document);
    edits
        .remove_node(document.find_def("B").unwrap().statement)
        .unwrap();
    assert_eq!(
        applied(&edits),
        format!("{H}Group {{ children [ DEF A Group {{}} USE A ] }}\n")
    );
    // A USE is a node statement too.
    let Statement::Node(NodeStatement::Node(group)) = &document.statements[0] else {
        panic!()
    };
    let crate::BodyElement::Field {
        value: crate::Value::List(list),
        ..
    } = &group.body[0]
    else {
        panic!()
    };
    let crate::Value::Node(use_a) = &list.items[1] else {
        panic!()
    };
    let mut edits = Edits::new(&document);
    edits.remove_node(use_a).unwrap();
    assert_eq!(
        applied(&edits),
        format!("{H}Group {{ children [ DEF A Group {{}} DEF B Group {{}} ] }}\n")
    );
}

#[test]
fn a_node_that_is_a_field_value_goes_with_its_field() {
    let source =
        format!("{H}Shape {{\n  appearance Appearance {{}}\n  geometry DEF B Box {{}}\n}}\n");
    let document = parse(&source).unwrap();
    let mut edits = Edits::new(&document);
    edits
        .remove_node(document.find_def("B").unwrap().statement)
        .unwrap();
    assert_eq!(
        applied(&edits),
        format!("{H}Shape {{\n  appearance Appearance {{}}\n}}\n")
    );
}

#[test]
fn a_node_that_is_a_declarations_value_becomes_null_or_an_empty_list() {
    let source = format!(
        "{H}Script {{\n  field SFNode a DEF A Group {{}}\n  field MFNode b DEF B Group {{}}\n}}\n"
    );
    let document = parse(&source).unwrap();
    let mut edits = Edits::new(&document);
    let defs = document.defs();
    edits.remove_node(defs[0].statement).unwrap();
    edits.remove_node(defs[1].statement).unwrap();
    assert_eq!(
        applied(&edits),
        format!("{H}Script {{\n  field SFNode a NULL\n  field MFNode b []\n}}\n")
    );
}

#[test]
fn a_node_whose_def_is_still_used_is_not_removed() {
    let source = format!(
        "{H}DEF G Group {{ children DEF T TouchSensor {{}} }}\nDEF C Script {{ eventIn SFTime go }}\nROUTE T.touchTime TO C.go\n"
    );
    let document = parse(&source).unwrap();
    let mut edits = Edits::new(&document);
    let e = edits
        .remove_node(document.find_def("G").unwrap().statement)
        .unwrap_err();
    let at = source.find("T.touchTime").unwrap();
    assert_eq!(
        e,
        EditError::StillUsed {
            name: "T".into(),
            span: Span::new(at, at + 1)
        }
    );
    // A USE inside the removed node is no obstacle.
    let source = format!("{H}DEF G Group {{ children [ DEF A Group {{}} USE A ] }}\n");
    let document = parse(&source).unwrap();
    let mut edits = Edits::new(&document);
    edits
        .remove_node(document.find_def("G").unwrap().statement)
        .unwrap();
    assert_eq!(applied(&edits), H);
}

#[test]
fn a_rename_reaches_every_use_and_route_of_that_def_and_no_other() {
    let source = format!(
        "{H}DEF A TouchSensor {{}}\nGroup {{ children USE A }}\nDEF S Script {{ eventIn SFTime go }}\nROUTE A.touchTime TO S.go\n\
         DEF A Group {{}}\nShape {{ geometry USE A }}\nPROTO P [] {{ DEF A Group {{ children USE A }} }}\n"
    );
    let document = parse(&source).unwrap();
    let first = document.defs()[0];
    let mut edits = Edits::new(&document);
    edits.rename_def(&first, "Touch").unwrap();
    assert_eq!(
        applied(&edits),
        format!(
            "{H}DEF Touch TouchSensor {{}}\nGroup {{ children USE Touch }}\nDEF S Script {{ eventIn SFTime go }}\nROUTE Touch.touchTime TO S.go\n\
             DEF A Group {{}}\nShape {{ geometry USE A }}\nPROTO P [] {{ DEF A Group {{ children USE A }} }}\n"
        )
    );
}

#[test]
fn a_rename_inside_a_proto_stays_in_its_body() {
    let source = format!(
        "{H}DEF A Group {{}}\nPROTO P [ field SFNode n USE A ] {{ DEF A Group {{ children USE A }} }}\nGroup {{ children USE A }}\n"
    );
    let document = parse(&source).unwrap();
    let defs = document.defs();
    let mut edits = Edits::new(&document);
    edits.rename_def(&defs[1], "B").unwrap();
    assert_eq!(
        applied(&edits),
        source.replace(
            "DEF A Group { children USE A }",
            "DEF B Group { children USE B }"
        )
    );
    // An interface default sees the file's names made before the PROTO.
    let mut edits = Edits::new(&document);
    edits.rename_def(&defs[0], "B").unwrap();
    assert_eq!(
        applied(&edits),
        format!(
            "{H}DEF B Group {{}}\nPROTO P [ field SFNode n USE B ] {{ DEF A Group {{ children USE A }} }}\nGroup {{ children USE B }}\n"
        )
    );
}

#[test]
fn a_rename_to_a_name_in_use_is_refused() {
    let source =
        format!("{H}DEF A Group {{}}\nDEF B Group {{}}\nPROTO P [] {{ DEF C Group {{}} }}\n");
    let document = parse(&source).unwrap();
    let defs = document.defs();
    let mut edits = Edits::new(&document);
    let at = source.find("B Group").unwrap();
    assert_eq!(
        edits.rename_def(&defs[0], "B").unwrap_err(),
        EditError::NameTaken {
            name: "B".into(),
            span: Span::new(at, at + 1)
        }
    );
    // A name of another scope is free.
    edits.rename_def(&defs[0], "C").unwrap();
    assert_eq!(
        edits.rename_def(&defs[1], "9x").unwrap_err(),
        EditError::Name("9x".into())
    );
    assert_eq!(
        edits.rename_def(&defs[1], "USE").unwrap_err(),
        EditError::Name("USE".into())
    );
}

#[test]
fn top_level_defs_are_bound_as_the_resolver_binds_them() {
    let source = format!(
        "{H}DEF A Group {{}}\nDEF A Transform {{ children DEF A Shape {{}} }}\nPROTO P [ field SFNode n DEF D Group {{}} ] {{ DEF B Group {{}} }}\n\
         DEF S Script {{ field SFNode k DEF K Group {{}} }}\n"
    );
    let document = parse(&source).unwrap();
    let a = document.find_def("A").unwrap();
    assert_eq!(a.node.type_name(), "Transform");
    assert!(a.proto.is_none());
    assert!(document.find_def("B").is_none());
    assert!(document.find_def("D").is_none());
    assert_eq!(document.find_def("K").unwrap().node.type_name(), "Group");
    let top = document.top_level_defs();
    let mut names: Vec<&str> = top.keys().copied().collect();
    names.sort();
    assert_eq!(names, ["A", "K", "S"]);
    assert!(std::ptr::eq(top["A"].node, a.node));
    let defs = document.defs();
    let names: Vec<(&str, Option<&str>)> = defs
        .iter()
        .map(|d| (d.name.text, d.proto.map(|p| p.name.text)))
        .collect();
    assert_eq!(
        names,
        [
            ("A", None),
            ("A", None),
            ("A", None),
            ("D", Some("P")),
            ("B", Some("P")),
            ("S", None),
            ("K", None)
        ]
    );
}

#[test]
fn a_value_that_is_not_one_value_is_refused() {
    let source = format!("{H}DEF T Transform {{}}\n");
    let document = parse(&source).unwrap();
    let mut edits = Edits::new(&document);
    let t = node(&document, "T");
    for bad in ["", "1 2 x", "\"a\" \"b\"", "1 2 } Group {", "[ 1", "IS x"] {
        let e = edits.set_field(t, "translation", bad).unwrap_err();
        assert!(matches!(e, EditError::Value(_)), "{bad}: {e}");
    }
    // A comment at the end of the value is trivia, left out (it would swallow the brace).
    edits.set_field(t, "translation", "1 2 3 # x").unwrap();
    assert_eq!(
        applied(&edits),
        format!("{H}DEF T Transform {{\n  translation 1 2 3\n}}\n")
    );
    assert_eq!(
        edits.set_field(t, "a b", "1").unwrap_err(),
        EditError::Name("a b".into())
    );
}

#[test]
fn an_is_connected_field_is_not_set_or_removed() {
    let source = format!(
        "{H}PROTO P [ field SFVec3f t 0 0 0 eventIn SFTime go ] {{\n  Transform {{ translation IS t }}\n  Script {{ eventIn SFTime go IS go field SFFloat f 1 eventOut SFTime out }}\n}}\n"
    );
    let document = parse(&source).unwrap();
    let Statement::Proto(p) = &document.statements[0] else {
        panic!()
    };
    let body_node = |i: usize| match &p.body[i] {
        Statement::Node(n) => n.node().unwrap(),
        _ => panic!(),
    };
    let mut edits = Edits::new(&document);
    let e = edits
        .set_field(body_node(0), "translation", "1 2 3")
        .unwrap_err();
    assert!(
        matches!(e, EditError::IsConnected { ref target, .. } if target == "t"),
        "{e}"
    );
    let e = edits.remove_field(body_node(0), "translation").unwrap_err();
    assert!(matches!(e, EditError::IsConnected { .. }), "{e}");
    let e = edits.set_field(body_node(1), "go", "1").unwrap_err();
    assert!(matches!(e, EditError::IsConnected { .. }), "{e}");
    let e = edits.set_field(body_node(1), "out", "1").unwrap_err();
    assert!(matches!(e, EditError::Event { .. }), "{e}");
    let e = edits.remove_field(body_node(1), "f").unwrap_err();
    assert!(matches!(e, EditError::Declared { .. }), "{e}");
    let e = edits.remove_field(body_node(1), "url").unwrap_err();
    assert!(matches!(e, EditError::NoField { .. }), "{e}");
    assert_eq!(edits.apply(), source, "a refused edit changes nothing");
}

#[test]
fn nodes_and_defs_of_another_document_are_refused() {
    let source = format!("{H}DEF T Transform {{}}\n");
    let copy = source.clone();
    let (one, two) = (parse(&source).unwrap(), parse(&copy).unwrap());
    let mut edits = Edits::new(&one);
    let other = two.find_def("T").unwrap();
    assert_eq!(
        edits.set_field(other.node, "scale", "1 1 1"),
        Err(EditError::NotInDocument)
    );
    assert_eq!(
        edits.remove_field(other.node, "scale"),
        Err(EditError::NotInDocument)
    );
    assert_eq!(
        edits.remove_node(other.statement),
        Err(EditError::NotInDocument)
    );
    assert_eq!(edits.rename_def(&other, "U"), Err(EditError::NotInDocument));
}

#[test]
fn edits_of_the_same_bytes_are_refused() {
    let source =
        format!("{H}DEF G Group {{\n  children DEF T Transform {{ translation 1 2 3 }}\n}}\n");
    let document = parse(&source).unwrap();
    let mut edits = Edits::new(&document);
    let t = node(&document, "T");
    edits
        .remove_node(document.find_def("G").unwrap().statement)
        .unwrap();
    for e in [
        edits.set_field(t, "translation", "0 0 0"),
        edits.set_field(t, "scale", "2 2 2"),
        edits.remove_field(t, "translation"),
        edits.rename_def(&document.find_def("T").unwrap(), "U"),
    ] {
        assert!(matches!(e, Err(EditError::Overlap { .. })), "{e:?}");
    }
    assert_eq!(applied(&edits), H);
}

/// The README's example of edits is the one the module docs run as a doc test.
#[test]
fn the_readme_shows_the_example_the_docs_run() {
    let readme = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../README.md");
    let Ok(readme) = std::fs::read_to_string(readme) else {
        // Written to stderr directly: the harness captures the print macros of a passing test.
        use std::io::Write;
        let _ = writeln!(std::io::stderr(), "SKIPPED: no README.md two folders up");
        return;
    };
    // The module docs' first code block, as rustdoc shows it (`## x` is shown as `# x`).
    let docs: Vec<String> = include_str!("mod.rs")
        .lines()
        .filter_map(|l| l.strip_prefix("//!"))
        .map(|l| l.strip_prefix(' ').unwrap_or(l))
        .map(|l| match l.strip_prefix("##") {
            Some(rest) => format!("#{rest}"),
            None => l.to_string(),
        })
        .collect();
    let start = docs.iter().position(|l| l == "```").expect("a code block") + 1;
    let end = start + docs[start..].iter().position(|l| l == "```").unwrap();
    let example = format!("```rust\n{}\n```", docs[start..end].join("\n"));
    assert!(
        readme.contains(&example),
        "README.md must show the example of src/edit/mod.rs:\n{example}"
    );
}
