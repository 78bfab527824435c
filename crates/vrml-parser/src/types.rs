//! Spec vocabulary shared by the parser and the runtime: the 20 field types (A.4 `fieldType`),
//! the 22 that X3D adds (read only on request, `allow_x3d`), and the four access kinds of an
//! interface member (4.7) with their X3D names.

use std::fmt;

/// One of the 20 VRML97 field types (clause 5), or one of the 22 that X3D adds (ISO/IEC
/// 19775-1 5.3, 19776-2 5: SFDouble, SFColorRGBA, SFVec3d, SFMatrix4f, MFBool, ...). VRML97 has
/// no others; the X3D ones are there so that X3D content under a VRML97 header can be read on
/// request and carried through as written ([`FieldType::is_x3d`]).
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
    SFDouble,
    MFDouble,
    SFColorRGBA,
    MFColorRGBA,
    SFVec2d,
    MFVec2d,
    SFVec3d,
    MFVec3d,
    SFVec4f,
    MFVec4f,
    SFVec4d,
    MFVec4d,
    SFMatrix3f,
    MFMatrix3f,
    SFMatrix3d,
    MFMatrix3d,
    SFMatrix4f,
    MFMatrix4f,
    SFMatrix4d,
    MFMatrix4d,
    MFBool,
    MFImage,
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

    /// The 22 types X3D adds to VRML97's 20 (ISO/IEC 19775-1 5.3), in the order of this enum.
    pub const X3D: [FieldType; 22] = [
        FieldType::SFDouble,
        FieldType::MFDouble,
        FieldType::SFColorRGBA,
        FieldType::MFColorRGBA,
        FieldType::SFVec2d,
        FieldType::MFVec2d,
        FieldType::SFVec3d,
        FieldType::MFVec3d,
        FieldType::SFVec4f,
        FieldType::MFVec4f,
        FieldType::SFVec4d,
        FieldType::MFVec4d,
        FieldType::SFMatrix3f,
        FieldType::MFMatrix3f,
        FieldType::SFMatrix3d,
        FieldType::MFMatrix3d,
        FieldType::SFMatrix4f,
        FieldType::MFMatrix4f,
        FieldType::SFMatrix4d,
        FieldType::MFMatrix4d,
        FieldType::MFBool,
        FieldType::MFImage,
    ];

    /// The VRML97 type named exactly `name` (type names are case-sensitive, 4.3.1).
    pub fn from_name(name: &str) -> Option<FieldType> {
        FieldType::ALL.into_iter().find(|t| t.name() == name)
    }

    /// The VRML97 or X3D type named exactly `name`.
    pub fn from_any_name(name: &str) -> Option<FieldType> {
        FieldType::from_name(name).or_else(|| FieldType::X3D.into_iter().find(|t| t.name() == name))
    }

    /// True for the types X3D adds (not VRML97).
    pub fn is_x3d(self) -> bool {
        FieldType::X3D.contains(&self)
    }

    /// The numbers in one element of a numeric X3D type (1 for SFDouble and MFBool's elements,
    /// 4 for SFColorRGBA, 16 for SFMatrix4d, ...); 0 for MFImage, whose elements vary.
    pub fn x3d_arity(self) -> usize {
        use FieldType as T;
        match self {
            T::SFDouble | T::MFDouble | T::MFBool => 1,
            T::SFVec2d | T::MFVec2d => 2,
            T::SFVec3d | T::MFVec3d => 3,
            T::SFColorRGBA | T::MFColorRGBA | T::SFVec4f | T::MFVec4f | T::SFVec4d | T::MFVec4d => {
                4
            }
            T::SFMatrix3f | T::MFMatrix3f | T::SFMatrix3d | T::MFMatrix3d => 9,
            T::SFMatrix4f | T::MFMatrix4f | T::SFMatrix4d | T::MFMatrix4d => 16,
            _ => 0,
        }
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
            FieldType::SFDouble => "SFDouble",
            FieldType::MFDouble => "MFDouble",
            FieldType::SFColorRGBA => "SFColorRGBA",
            FieldType::MFColorRGBA => "MFColorRGBA",
            FieldType::SFVec2d => "SFVec2d",
            FieldType::MFVec2d => "MFVec2d",
            FieldType::SFVec3d => "SFVec3d",
            FieldType::MFVec3d => "MFVec3d",
            FieldType::SFVec4f => "SFVec4f",
            FieldType::MFVec4f => "MFVec4f",
            FieldType::SFVec4d => "SFVec4d",
            FieldType::MFVec4d => "MFVec4d",
            FieldType::SFMatrix3f => "SFMatrix3f",
            FieldType::MFMatrix3f => "MFMatrix3f",
            FieldType::SFMatrix3d => "SFMatrix3d",
            FieldType::MFMatrix3d => "MFMatrix3d",
            FieldType::SFMatrix4f => "SFMatrix4f",
            FieldType::MFMatrix4f => "MFMatrix4f",
            FieldType::SFMatrix4d => "SFMatrix4d",
            FieldType::MFMatrix4d => "MFMatrix4d",
            FieldType::MFBool => "MFBool",
            FieldType::MFImage => "MFImage",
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
    /// The kind named by X3D's keyword `word` (`initializeOnly`, `inputOutput`, `inputOnly`,
    /// `outputOnly`; ISO/IEC 19775-1 4.4.2.2), which VRML97 does not have.
    pub fn from_x3d_keyword(word: &str) -> Option<AccessKind> {
        match word {
            "initializeOnly" => Some(AccessKind::Field),
            "inputOutput" => Some(AccessKind::ExposedField),
            "inputOnly" => Some(AccessKind::EventIn),
            "outputOnly" => Some(AccessKind::EventOut),
            _ => None,
        }
    }

    /// X3D's keyword for this kind.
    pub fn x3d_keyword(self) -> &'static str {
        match self {
            AccessKind::Field => "initializeOnly",
            AccessKind::ExposedField => "inputOutput",
            AccessKind::EventIn => "inputOnly",
            AccessKind::EventOut => "outputOnly",
        }
    }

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
