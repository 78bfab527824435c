//! Spec vocabulary shared by the parser and the runtime: the 20 field types (A.4 `fieldType`)
//! and the four access kinds of an interface member (4.7).

use std::fmt;

/// One of the 20 VRML97 field types (clause 5). There are no others: no MFBool, no SFDouble.
#[allow(missing_docs)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FieldType {
    SFBool,
    SFColor,
    SFFloat,
    SFImage,
    SFInt32,
    SFNode,
    SFRotation,
    SFString,
    SFTime,
    SFVec2f,
    SFVec3f,
    MFColor,
    MFFloat,
    MFInt32,
    MFNode,
    MFRotation,
    MFString,
    MFTime,
    MFVec2f,
    MFVec3f,
}

impl FieldType {
    /// All 20 types, in the order of this enum.
    pub const ALL: [FieldType; 20] = [
        FieldType::SFBool,
        FieldType::SFColor,
        FieldType::SFFloat,
        FieldType::SFImage,
        FieldType::SFInt32,
        FieldType::SFNode,
        FieldType::SFRotation,
        FieldType::SFString,
        FieldType::SFTime,
        FieldType::SFVec2f,
        FieldType::SFVec3f,
        FieldType::MFColor,
        FieldType::MFFloat,
        FieldType::MFInt32,
        FieldType::MFNode,
        FieldType::MFRotation,
        FieldType::MFString,
        FieldType::MFTime,
        FieldType::MFVec2f,
        FieldType::MFVec3f,
    ];

    /// The type named exactly `name` (type names are case-sensitive, 4.3.1).
    pub fn from_name(name: &str) -> Option<FieldType> {
        FieldType::ALL.into_iter().find(|t| t.name() == name)
    }

    /// The spec's name of the type, e.g. `"SFVec3f"`.
    pub fn name(self) -> &'static str {
        match self {
            FieldType::SFBool => "SFBool",
            FieldType::SFColor => "SFColor",
            FieldType::SFFloat => "SFFloat",
            FieldType::SFImage => "SFImage",
            FieldType::SFInt32 => "SFInt32",
            FieldType::SFNode => "SFNode",
            FieldType::SFRotation => "SFRotation",
            FieldType::SFString => "SFString",
            FieldType::SFTime => "SFTime",
            FieldType::SFVec2f => "SFVec2f",
            FieldType::SFVec3f => "SFVec3f",
            FieldType::MFColor => "MFColor",
            FieldType::MFFloat => "MFFloat",
            FieldType::MFInt32 => "MFInt32",
            FieldType::MFNode => "MFNode",
            FieldType::MFRotation => "MFRotation",
            FieldType::MFString => "MFString",
            FieldType::MFTime => "MFTime",
            FieldType::MFVec2f => "MFVec2f",
            FieldType::MFVec3f => "MFVec3f",
        }
    }

    /// True for the MF (multiple-valued) types.
    pub fn is_mf(self) -> bool {
        self.name().starts_with('M')
    }

    /// True for SFNode and MFNode.
    pub fn is_node(self) -> bool {
        matches!(self, FieldType::SFNode | FieldType::MFNode)
    }
}

impl fmt::Display for FieldType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The access kind of an interface member (4.7): `field`, `exposedField`, `eventIn`, `eventOut`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AccessKind {
    /// `field`: a value, never routed.
    Field,
    /// `exposedField zzz`: field `zzz` plus eventIn `set_zzz` and eventOut `zzz_changed`.
    ExposedField,
    /// `eventIn`: receives events, has no value in a file.
    EventIn,
    /// `eventOut`: sends events, has no value in a file.
    EventOut,
}

impl AccessKind {
    /// The kind named by the keyword `word` (`field`, `exposedField`, `eventIn`, `eventOut`).
    pub fn from_keyword(word: &str) -> Option<AccessKind> {
        match word {
            "field" => Some(AccessKind::Field),
            "exposedField" => Some(AccessKind::ExposedField),
            "eventIn" => Some(AccessKind::EventIn),
            "eventOut" => Some(AccessKind::EventOut),
            _ => None,
        }
    }

    /// The keyword that declares this kind.
    pub fn keyword(self) -> &'static str {
        match self {
            AccessKind::Field => "field",
            AccessKind::ExposedField => "exposedField",
            AccessKind::EventIn => "eventIn",
            AccessKind::EventOut => "eventOut",
        }
    }

    /// True when a member of this kind carries a value (field, exposedField).
    pub fn has_value(self) -> bool {
        matches!(self, AccessKind::Field | AccessKind::ExposedField)
    }
}

impl fmt::Display for AccessKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.keyword())
    }
}
