//! The typed defaults of the built-in and native interfaces, made once per process from the
//! constant table of `nodes.rs` (no text is parsed), so that a node keeps only the fields a file
//! gave and every other field reads as the one shared `&'static` default.

use crate::nodes::{Member, NodeInterface};
use crate::value::{FieldValue, Image};
use std::sync::OnceLock;
use vrml_parser::FieldType;

/// One interface: the address range of its member table (the tables are statics, so the
/// address is an identity) and its members' defaults.
type Row = (usize, usize, Box<[Option<FieldValue>]>);

/// Every interface's row, sorted by address.
struct Table(Vec<Row>);

fn table() -> &'static Table {
    static TABLE: OnceLock<Table> = OnceLock::new();
    TABLE.get_or_init(|| {
        let natives = [
            &crate::native::wiring::TRIANGLE_GRID,
            &crate::native::wiring::FRACT_MOUNTAIN,
        ];
        let mut rows: Vec<_> = crate::nodes::all()
            .iter()
            .chain(natives)
            .map(|iface| {
                let start = iface.members.as_ptr() as usize;
                let end = start + std::mem::size_of_val(iface.members);
                let values = iface.members.iter().map(|m| m.default.to_value()).collect();
                (start, end, values)
            })
            .collect();
        rows.sort_by_key(|row| row.0);
        Table(rows)
    })
}

/// The default of `member` (a member of a built-in or native interface), `None` for an event
/// or a member of another table.
pub(crate) fn of(member: &'static Member) -> Option<&'static FieldValue> {
    let at = member as *const Member as usize;
    let rows = &table().0;
    let row = rows.partition_point(|r| r.0 <= at).checked_sub(1)?;
    let (start, end, values) = &rows[row];
    if at >= *end {
        return None;
    }
    values
        .get((at - start) / std::mem::size_of::<Member>())?
        .as_ref()
}

/// The default of field `name` of `iface`, `None` when it has no such field.
pub(crate) fn field(iface: &'static NodeInterface, name: &str) -> Option<&'static FieldValue> {
    iface
        .members
        .iter()
        .find(|m| m.name == name && m.access.has_value())
        .and_then(of)
}

/// The initial value of a member of type `ty` that has no default of its own (eventOuts, the
/// fields of unloaded EXTERNPROTOs): FALSE, 0, "", NULL, `0 0 1 0`, -1 for SFTime, empty lists.
pub(crate) fn initial(ty: FieldType) -> &'static FieldValue {
    use FieldValue as V;
    static INITIAL: [FieldValue; 20] = [
        V::SFBool(false),
        V::SFColor([0.0; 3]),
        V::SFFloat(0.0),
        V::SFImage(Image {
            width: 0,
            height: 0,
            components: 0,
            pixels: Vec::new(),
        }),
        V::SFInt32(0),
        V::SFNode(None),
        V::SFRotation([0.0, 0.0, 1.0, 0.0]),
        V::SFString(String::new()),
        V::SFTime(-1.0),
        V::SFVec2f([0.0; 2]),
        V::SFVec3f([0.0; 3]),
        V::MFColor(Vec::new()),
        V::MFFloat(Vec::new()),
        V::MFInt32(Vec::new()),
        V::MFNode(Vec::new()),
        V::MFRotation(Vec::new()),
        V::MFString(Vec::new()),
        V::MFTime(Vec::new()),
        V::MFVec2f(Vec::new()),
        V::MFVec3f(Vec::new()),
    ];
    // X3D types (`allow_x3d`): zeros, the identity for matrices (19775-1 5.3), empty lists.
    static X3D_INITIAL: std::sync::LazyLock<Vec<FieldValue>> = std::sync::LazyLock::new(|| {
        FieldType::X3D
            .into_iter()
            .map(|ty| {
                let n = if ty.is_mf() { 0 } else { ty.x3d_arity() };
                let side = (n as f64).sqrt() as usize;
                let identity = matches!(n, 9 | 16);
                let numbers = (0..n)
                    .map(|i| {
                        if identity && i % (side + 1) == 0 {
                            1.0
                        } else {
                            0.0
                        }
                    })
                    .collect();
                FieldValue::X3d(crate::value::X3dValue { ty, numbers })
            })
            .collect()
    });
    INITIAL
        .iter()
        .chain(X3D_INITIAL.iter())
        .find(|v| v.field_type() == ty)
        .expect("one initial value per type")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_member_with_a_value_has_a_default_of_its_type() {
        let natives = [
            &crate::native::wiring::TRIANGLE_GRID,
            &crate::native::wiring::FRACT_MOUNTAIN,
        ];
        for iface in crate::nodes::all().iter().chain(natives) {
            for m in iface.members {
                match of(m) {
                    Some(v) => assert_eq!(v.field_type(), m.ty, "{}.{}", iface.name, m.name),
                    None => assert!(!m.access.has_value(), "{}.{}", iface.name, m.name),
                }
            }
        }
    }

    #[test]
    fn initial_values_match_their_types() {
        for v in [FieldType::SFTime, FieldType::MFNode, FieldType::SFRotation] {
            assert_eq!(initial(v).field_type(), v);
            assert_eq!(*initial(v), FieldValue::initial(v));
        }
    }

    #[test]
    fn some_defaults() {
        let t = crate::nodes::builtin("Transform").unwrap();
        assert_eq!(field(t, "scale"), Some(&FieldValue::SFVec3f([1.0; 3])));
        assert_eq!(field(t, "addChildren"), None);
        let nav = crate::nodes::builtin("NavigationInfo").unwrap();
        assert_eq!(
            field(nav, "type"),
            Some(&FieldValue::MFString(vec!["WALK".into(), "ANY".into()]))
        );
    }
}
