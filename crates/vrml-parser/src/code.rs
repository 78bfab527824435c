//! The stable codes of diagnostics: one list for decoding, parsing and resolving, so that an
//! editor or a CI script can tell kinds apart (`wrl check --message-format json`) without
//! reading messages, whose words may change. A code, once given, keeps its meaning.

/// What kind of finding a diagnostic is. [`Code::as_str`] is the stable, kebab-case name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Code {
    // Reading the bytes.
    /// Bytes that are not UTF-8: kept, replaced, or not valid in the named encoding either.
    NotUtf8,
    /// Bytes that are not UTF-8, refused (`NonUtf8::Refuse`).
    InvalidUtf8,
    /// A gzip stream that could not be inflated.
    Gzip,
    /// The input, its inflated form, a name or a string is larger than its limit.
    TooLarge,
    // The syntax (Annex A).
    /// Not a VRML97 file: no header, VRML 1.0, X3D.
    NotVrml97,
    /// A header that is not exactly `#VRML V2.0 utf8`, or none in an Inline part.
    Header,
    /// A token the grammar does not allow here.
    Syntax,
    /// A string without its closing quote.
    UnterminatedString,
    /// A number that is not a VRML97 float or int32.
    InvalidNumber,
    /// A reserved word where a name is needed (or, with a warning, as a DEF name).
    ReservedWord,
    /// Nesting deeper than the limit.
    TooDeep,
    /// X3D in a VRML97 file: statements, field types.
    X3d,
    /// A field type that is neither VRML97 nor X3D.
    UnknownFieldType,
    /// A bare word in a list (X3D-style enumerations).
    BareWord,
    // Nodes and fields.
    /// A node type that is neither built in nor declared; kept.
    UnknownNode,
    /// A field or member that the node does not have.
    UnknownField,
    /// A browser extension field (X3D, Castle) of a standard node; kept.
    ExtensionField,
    /// A value for an event (events take no value in a file), or an event where a field must be.
    EventValue,
    /// A value of the wrong type or count, or out of range.
    BadValue,
    /// A value accepted with a warning: several values without brackets, an undefined escape,
    /// `NULL` as an MFNode, a list item that is not a node.
    LenientValue,
    /// A field given twice in one node.
    FieldTwice,
    /// A node where its class may not stand (Table 4.3), or a root node that is not a children
    /// node (4.4.1).
    NodeContext,
    /// A node that contains itself.
    Cycle,
    /// Interface declarations where only a Script may have them, an exposedField in a Script,
    /// a Script member declared twice.
    Declaration,
    // DEF, USE, ROUTE.
    /// A USE or ROUTE of a name with no DEF before it in scope.
    UndefinedName,
    /// A ROUTE end that is not an event of that direction (or no member at all).
    RouteEnd,
    /// A ROUTE between events of different types.
    RouteType,
    /// A ROUTE through a PROTO interface event that IS connects to nothing.
    RouteUnconnected,
    // PROTO, EXTERNPROTO, IS.
    /// A PROTO with the name of a built-in node.
    ProtoName,
    /// Interface members that contradict each other.
    ProtoConflict,
    /// An interface member that repeats another.
    ProtoRedundant,
    /// A PROTO body without a node, or whose first node is a USE.
    ProtoEmpty,
    /// A PROTO used in its own body, or EXTERNPROTO files that lead back to themselves.
    ProtoRecursive,
    /// IS outside a PROTO body.
    IsOutsideProto,
    /// IS to a member the PROTO does not declare.
    IsMember,
    /// IS between members of different types.
    IsType,
    /// IS between members whose access Table 4.4 does not pair.
    IsAccess,
    /// An EXTERNPROTO without a URL, or none of whose URLs could be loaded; kept.
    ExternProtoUnloaded,
    /// An EXTERNPROTO member declared as a field or an event of what the PROTO declares as an
    /// exposedField: compatible, used as declared.
    ExternProtoAccess,
    /// An Inline whose world is not read.
    Inline,
    // Natives and limits.
    /// A TriangleGrid or FractMountain that cannot be generated from its fields.
    Native,
    /// A limit of `Options`: nodes, PROTO nesting, Inline nesting, primitives drawn.
    Limit,
    // Drawing.
    /// Geometry that cannot be drawn as given (a bad index, a degenerate face): skipped or
    /// repaired, as the message says.
    Geometry,
    /// A texture that cannot be read or drawn (a file the loader cannot give, an image format
    /// not read, a MovieTexture): drawn without it.
    Texture,
}

impl Code {
    /// Every code, in the order of the documentation.
    pub const ALL: &[Code] = &[
        Code::NotUtf8,
        Code::InvalidUtf8,
        Code::Gzip,
        Code::TooLarge,
        Code::NotVrml97,
        Code::Header,
        Code::Syntax,
        Code::UnterminatedString,
        Code::InvalidNumber,
        Code::ReservedWord,
        Code::TooDeep,
        Code::X3d,
        Code::UnknownFieldType,
        Code::BareWord,
        Code::UnknownNode,
        Code::UnknownField,
        Code::ExtensionField,
        Code::EventValue,
        Code::BadValue,
        Code::LenientValue,
        Code::FieldTwice,
        Code::NodeContext,
        Code::Cycle,
        Code::Declaration,
        Code::UndefinedName,
        Code::RouteEnd,
        Code::RouteType,
        Code::RouteUnconnected,
        Code::ProtoName,
        Code::ProtoConflict,
        Code::ProtoRedundant,
        Code::ProtoEmpty,
        Code::ProtoRecursive,
        Code::IsOutsideProto,
        Code::IsMember,
        Code::IsType,
        Code::IsAccess,
        Code::ExternProtoUnloaded,
        Code::ExternProtoAccess,
        Code::Inline,
        Code::Native,
        Code::Limit,
        Code::Geometry,
        Code::Texture,
    ];

    /// The stable name, e.g. `unknown-node`.
    pub fn as_str(self) -> &'static str {
        match self {
            Code::NotUtf8 => "not-utf8",
            Code::InvalidUtf8 => "invalid-utf8",
            Code::Gzip => "gzip",
            Code::TooLarge => "too-large",
            Code::NotVrml97 => "not-vrml97",
            Code::Header => "header",
            Code::Syntax => "syntax",
            Code::UnterminatedString => "unterminated-string",
            Code::InvalidNumber => "invalid-number",
            Code::ReservedWord => "reserved-word",
            Code::TooDeep => "too-deep",
            Code::X3d => "x3d",
            Code::UnknownFieldType => "unknown-field-type",
            Code::BareWord => "bare-word",
            Code::UnknownNode => "unknown-node",
            Code::UnknownField => "unknown-field",
            Code::ExtensionField => "extension-field",
            Code::EventValue => "event-value",
            Code::BadValue => "bad-value",
            Code::LenientValue => "lenient-value",
            Code::FieldTwice => "field-twice",
            Code::NodeContext => "node-context",
            Code::Cycle => "cycle",
            Code::Declaration => "declaration",
            Code::UndefinedName => "undefined-name",
            Code::RouteEnd => "route-end",
            Code::RouteType => "route-type",
            Code::RouteUnconnected => "route-unconnected",
            Code::ProtoName => "proto-name",
            Code::ProtoConflict => "proto-conflict",
            Code::ProtoRedundant => "proto-redundant",
            Code::ProtoEmpty => "proto-empty",
            Code::ProtoRecursive => "proto-recursive",
            Code::IsOutsideProto => "is-outside-proto",
            Code::IsMember => "is-member",
            Code::IsType => "is-type",
            Code::IsAccess => "is-access",
            Code::ExternProtoUnloaded => "externproto-unloaded",
            Code::ExternProtoAccess => "externproto-access",
            Code::Inline => "inline",
            Code::Native => "native",
            Code::Limit => "limit",
            Code::Geometry => "geometry",
            Code::Texture => "texture",
        }
    }
}

impl std::fmt::Display for Code {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl crate::ErrorKind {
    /// The code of this kind of parse error.
    pub fn code(&self) -> Code {
        use crate::ErrorKind as K;
        match self {
            K::Expected { .. } => Code::Syntax,
            K::UnterminatedString => Code::UnterminatedString,
            K::InvalidNumber(_) => Code::InvalidNumber,
            K::ReservedWord(_) => Code::ReservedWord,
            K::UnknownFieldType(_) => Code::UnknownFieldType,
            K::NotVrml97(_) => Code::NotVrml97,
            K::TooDeep(_) => Code::TooDeep,
            K::TooLarge { .. } => Code::TooLarge,
            K::InvalidUtf8 { .. } => Code::InvalidUtf8,
            K::Gzip(_) => Code::Gzip,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Code;

    #[test]
    fn codes_are_listed_once_and_kebab_case() {
        let mut seen = std::collections::HashSet::new();
        for code in Code::ALL {
            let name = code.as_str();
            assert!(seen.insert(name), "{name} twice");
            assert!(
                name.bytes()
                    .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'-'),
                "{name}"
            );
        }
    }
}
