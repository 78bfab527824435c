//! X3D statements a scene keeps when X3D content is allowed (`Options::allow_x3d`): IMPORT and
//! EXPORT (ISO/IEC 19775-1 4.9.3, 19776-2 4.3.6) and the ROUTEs that name IMPORTed nodes,
//! which only an X3D browser binds (once the Inline has loaded). Their nodes are ids like any
//! others, so that the printers name them as they name routed nodes.

use super::{NodeId, Scene};

/// One kept X3D statement, in file order among the others.
#[derive(Clone, Debug, PartialEq)]
pub enum X3dStatement {
    /// `IMPORT inline.exported AS name`.
    Import {
        /// The Inline node.
        inline: NodeId,
        /// The name the Inline's file EXPORTs.
        exported: String,
        /// The local name (the exported one when there is no `AS`).
        name: String,
    },
    /// `EXPORT node [AS name]`.
    Export {
        /// The node exported.
        node: NodeId,
        /// The name it is exported as, when not its own.
        name: Option<String>,
    },
    /// `ROUTE from.event TO to.event` with at least one end an IMPORTed name.
    Route {
        /// The eventOut end.
        from: RouteEnd,
        /// The eventIn end.
        to: RouteEnd,
    },
}

/// One end of an [`X3dStatement::Route`].
#[derive(Clone, Debug, PartialEq)]
pub enum RouteEnd {
    /// A node of this scene and its event.
    Node(NodeId, String),
    /// An IMPORTed name and its event.
    Imported(String, String),
}

impl X3dStatement {
    /// The nodes of this scene it names.
    pub fn nodes(&self) -> Vec<NodeId> {
        let mut out = Vec::new();
        match self {
            X3dStatement::Import { inline, .. } => out.push(*inline),
            X3dStatement::Export { node, .. } => out.push(*node),
            X3dStatement::Route { from, to } => {
                for end in [from, to] {
                    if let RouteEnd::Node(id, _) = end {
                        out.push(*id);
                    }
                }
            }
        }
        out
    }

    /// The statement in the classic encoding, on one line, its nodes named by `name`; `None`
    /// when a node has no name (an edit removed it).
    pub fn classic<'n>(&self, name: impl Fn(NodeId) -> Option<&'n str>) -> Option<String> {
        Some(match self {
            X3dStatement::Import {
                inline,
                exported,
                name: local,
            } => {
                let inline = name(*inline)?;
                if local == exported {
                    format!("IMPORT {inline}.{exported}")
                } else {
                    format!("IMPORT {inline}.{exported} AS {local}")
                }
            }
            X3dStatement::Export {
                node,
                name: as_name,
            } => match as_name {
                Some(as_name) => format!("EXPORT {} AS {as_name}", name(*node)?),
                None => format!("EXPORT {}", name(*node)?),
            },
            X3dStatement::Route { from, to } => {
                let end = |end: &RouteEnd| -> Option<String> {
                    Some(match end {
                        RouteEnd::Node(id, event) => format!("{}.{event}", name(*id)?),
                        RouteEnd::Imported(node, event) => format!("{node}.{event}"),
                    })
                };
                format!("ROUTE {} TO {}", end(from)?, end(to)?)
            }
        })
    }
}

impl Scene {
    /// The X3D statements kept with `allow_x3d` (IMPORT, EXPORT, ROUTEs to IMPORTed nodes), in
    /// file order; empty for a VRML97 scene.
    pub fn x3d_statements(&self) -> &[X3dStatement] {
        &self.x3d
    }
}
