//! Typed field values (clause 5), packed for big arrays: an MFVec3f is one `Vec<[f32; 3]>`.

use crate::scene::NodeId;
use vrml_parser::FieldType;

/// An SFImage (5.5): `width height components` and `width * height` pixels, each one integer
/// with its components packed from the high byte down (hex pixels above `i32::MAX` are read as
/// `u32` bits, ambiguity A6).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Image {
    /// Pixels per row.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// Components per pixel, 0..=4 (0 only for the empty image `0 0 0`).
    pub components: u32,
    /// Left to right, bottom row first.
    pub pixels: Vec<u32>,
}

/// A typed value of one of the 20 field types.
#[allow(missing_docs)]
#[derive(Clone, Debug, PartialEq)]
pub enum FieldValue {
    SFBool(bool),
    SFColor([f32; 3]),
    SFFloat(f32),
    SFImage(Image),
    SFInt32(i32),
    /// `NULL` is `None`.
    SFNode(Option<NodeId>),
    SFRotation([f32; 4]),
    SFString(String),
    SFTime(f64),
    SFVec2f([f32; 2]),
    SFVec3f([f32; 3]),
    MFColor(Vec<[f32; 3]>),
    MFFloat(Vec<f32>),
    MFInt32(Vec<i32>),
    MFNode(Vec<NodeId>),
    MFRotation(Vec<[f32; 4]>),
    MFString(Vec<String>),
    MFTime(Vec<f64>),
    MFVec2f(Vec<[f32; 2]>),
    MFVec3f(Vec<[f32; 3]>),
}

impl FieldValue {
    /// The type of this value.
    pub fn field_type(&self) -> FieldType {
        match self {
            FieldValue::SFBool(_) => FieldType::SFBool,
            FieldValue::SFColor(_) => FieldType::SFColor,
            FieldValue::SFFloat(_) => FieldType::SFFloat,
            FieldValue::SFImage(_) => FieldType::SFImage,
            FieldValue::SFInt32(_) => FieldType::SFInt32,
            FieldValue::SFNode(_) => FieldType::SFNode,
            FieldValue::SFRotation(_) => FieldType::SFRotation,
            FieldValue::SFString(_) => FieldType::SFString,
            FieldValue::SFTime(_) => FieldType::SFTime,
            FieldValue::SFVec2f(_) => FieldType::SFVec2f,
            FieldValue::SFVec3f(_) => FieldType::SFVec3f,
            FieldValue::MFColor(_) => FieldType::MFColor,
            FieldValue::MFFloat(_) => FieldType::MFFloat,
            FieldValue::MFInt32(_) => FieldType::MFInt32,
            FieldValue::MFNode(_) => FieldType::MFNode,
            FieldValue::MFRotation(_) => FieldType::MFRotation,
            FieldValue::MFString(_) => FieldType::MFString,
            FieldValue::MFTime(_) => FieldType::MFTime,
            FieldValue::MFVec2f(_) => FieldType::MFVec2f,
            FieldValue::MFVec3f(_) => FieldType::MFVec3f,
        }
    }

    /// The initial value of a member of type `ty` that has no default (eventOuts, 5.x table):
    /// FALSE, 0, "", NULL, `0 0 1 0`, -1 for SFTime, empty lists.
    pub fn initial(ty: FieldType) -> FieldValue {
        match ty {
            FieldType::SFBool => FieldValue::SFBool(false),
            FieldType::SFColor => FieldValue::SFColor([0.0; 3]),
            FieldType::SFFloat => FieldValue::SFFloat(0.0),
            FieldType::SFImage => FieldValue::SFImage(Image::default()),
            FieldType::SFInt32 => FieldValue::SFInt32(0),
            FieldType::SFNode => FieldValue::SFNode(None),
            FieldType::SFRotation => FieldValue::SFRotation([0.0, 0.0, 1.0, 0.0]),
            FieldType::SFString => FieldValue::SFString(String::new()),
            FieldType::SFTime => FieldValue::SFTime(-1.0),
            FieldType::SFVec2f => FieldValue::SFVec2f([0.0; 2]),
            FieldType::SFVec3f => FieldValue::SFVec3f([0.0; 3]),
            FieldType::MFColor => FieldValue::MFColor(Vec::new()),
            FieldType::MFFloat => FieldValue::MFFloat(Vec::new()),
            FieldType::MFInt32 => FieldValue::MFInt32(Vec::new()),
            FieldType::MFNode => FieldValue::MFNode(Vec::new()),
            FieldType::MFRotation => FieldValue::MFRotation(Vec::new()),
            FieldType::MFString => FieldValue::MFString(Vec::new()),
            FieldType::MFTime => FieldValue::MFTime(Vec::new()),
            FieldType::MFVec2f => FieldValue::MFVec2f(Vec::new()),
            FieldType::MFVec3f => FieldValue::MFVec3f(Vec::new()),
        }
    }

    /// The nodes this value refers to (SFNode, MFNode), in order.
    pub fn nodes(&self) -> &[NodeId] {
        match self {
            FieldValue::SFNode(Some(id)) => std::slice::from_ref(id),
            FieldValue::MFNode(ids) => ids,
            _ => &[],
        }
    }
}
