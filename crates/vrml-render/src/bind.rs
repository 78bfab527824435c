//! The bindable nodes a static picture uses (4.6.10): at load time the first Viewpoint,
//! NavigationInfo, Background and Fog met in file order are bound; an empty stack means that
//! node type's defaults.

use glam::Mat4;
use vrml_runtime::{Edge, NodeId, NodeKind, Scene};

/// A bindable node in the place where it was first met.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Placed {
    pub node: NodeId,
    /// From the node's coordinate system to the world.
    pub world: Mat4,
}

/// The bound nodes, and every Viewpoint (for choosing one by DEF name or index).
#[derive(Clone, Debug, Default)]
pub(crate) struct Bound {
    /// Every Viewpoint once (a USE'd one at its first place), in file order.
    pub viewpoints: Vec<Placed>,
    pub navigation_info: Option<Placed>,
    pub background: Option<Placed>,
    pub fog: Option<Placed>,
}

/// Find the bindable nodes. File order is the depth-first pre-order of the transformation
/// hierarchy, every Switch choice and LOD level included (a Viewpoint under a Switch is still
/// used with its transform, geometry.md 10.1); nodes of inlined files, below the Groups that
/// `vrml_runtime::inline` put in place of Inline nodes ([`Scene::inlined`]), are never bound
/// (4.6.10, 6.25). At most `max_visits` places are looked at.
pub(crate) fn bindables(scene: &Scene, max_visits: usize) -> Bound {
    let mut bound = Bound::default();
    let mut seen = std::collections::HashSet::new();
    let inlined: std::collections::HashSet<_> = scene.inlined().iter().copied().collect();
    let outside_inlines = |_: &Scene, edge: &Edge<'_>| !inlined.contains(&edge.parent);
    for visit in scene.walk_with(outside_inlines).take(max_visits) {
        let placed = Placed {
            node: visit.node,
            world: visit.world,
        };
        let node = scene.node(visit.node);
        if !matches!(node.kind(), NodeKind::Builtin(_)) {
            continue;
        }
        let slot = match node.type_name() {
            "Viewpoint" => {
                if seen.insert(visit.node) {
                    bound.viewpoints.push(placed);
                }
                continue;
            }
            "NavigationInfo" => &mut bound.navigation_info,
            "Background" => &mut bound.background,
            "Fog" => &mut bound.fog,
            _ => continue,
        };
        slot.get_or_insert(placed);
    }
    bound
}
