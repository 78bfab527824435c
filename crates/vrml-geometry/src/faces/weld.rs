//! Corners become vertices: corners of the same point that agree on normal, colour and texture
//! coordinate share one vertex. The vertices of each point form a short chain (`head`, `next`),
//! searched a few links deep; no hashing.

use crate::mesh::Vertices;

/// How many vertices of one point are compared before a new one is made regardless (a point
/// with hundreds of differing corners, e.g. a flat-shaded fan centre, must not cost a square).
pub(crate) const CHAIN: usize = 12;

const NONE: u32 = u32::MAX;

pub(crate) struct Weld {
    head: Vec<u32>,
    next: Vec<u32>,
    pub positions: Vec<[f32; 3]>,
    normals: Vec<[f32; 3]>,
    colors: Vec<[f32; 3]>,
    tex_coords: Vec<[f32; 2]>,
}

impl Weld {
    /// A weld of `points` points into at most `most` vertices (one per corner at most, or a
    /// tighter bound the caller knows). The arrays are reserved whole: a big one is never
    /// copied as it grows (which would hold the old and the new array at once), and the room
    /// no vertex takes costs address space only, since only the pages written are ever
    /// touched; `finish` gives it back. Where the system refuses that much address space (a
    /// huge mesh on a small machine: the bound may be six times the vertices a smooth mesh
    /// with colours makes), the arrays start at a point and a quarter each and grow.
    pub fn new(points: usize, most: usize, colors: bool, tex: bool) -> Weld {
        let guess = points.saturating_add(points / 4).min(most);
        Weld {
            head: vec![NONE; points],
            next: reserved(most, guess),
            positions: reserved(most, guess),
            normals: reserved(most, guess),
            colors: if colors {
                reserved(most, guess)
            } else {
                Vec::new()
            },
            tex_coords: if tex {
                reserved(most, guess)
            } else {
                Vec::new()
            },
        }
    }

    /// The vertex of point `v` with these attributes (`color` and `tex` are `Some` exactly when
    /// the mesh has them).
    #[inline]
    pub fn vertex(
        &mut self,
        v: usize,
        position: [f32; 3],
        normal: [f32; 3],
        color: Option<[f32; 3]>,
        tex: Option<[f32; 2]>,
    ) -> u32 {
        let head = self.head[v];
        let mut at = head;
        let mut links = 0;
        while at != NONE && links < CHAIN {
            let i = at as usize;
            if self.normals[i] == normal
                && color.is_none_or(|c| self.colors[i] == c)
                && tex.is_none_or(|t| self.tex_coords[i] == t)
            {
                return at;
            }
            at = self.next[i];
            links += 1;
        }
        let id = self.positions.len() as u32;
        self.positions.push(position);
        self.normals.push(normal);
        if let Some(c) = color {
            self.colors.push(c);
        }
        if let Some(t) = tex {
            self.tex_coords.push(t);
        }
        self.next.push(head);
        self.head[v] = id;
        id
    }

    /// The one vertex of point `v`, for meshes without colours or texture coordinates whose
    /// corners at `v` all take the same normal: no comparison needed.
    #[inline]
    pub fn only(&mut self, v: usize, position: [f32; 3], normal: [f32; 3]) -> u32 {
        let head = self.head[v];
        if head != NONE {
            return head;
        }
        let id = self.positions.len() as u32;
        self.positions.push(position);
        self.normals.push(normal);
        self.next.push(NONE);
        self.head[v] = id;
        id
    }

    /// The vertex arrays.
    pub fn finish(mut self) -> Vertices {
        self.positions.shrink_to_fit();
        self.normals.shrink_to_fit();
        self.colors.shrink_to_fit();
        self.tex_coords.shrink_to_fit();
        Vertices {
            positions: self.positions,
            normals: self.normals,
            colors: self.colors,
            tex_coords: self.tex_coords,
        }
    }
}

/// A vector with room for `most` items, or for `guess` when the system refuses that much.
fn reserved<T>(most: usize, guess: usize) -> Vec<T> {
    let mut v = Vec::new();
    if v.try_reserve_exact(most).is_err() {
        v.reserve_exact(guess);
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Room the system cannot give (here more than the address space) falls back to the
    /// guess instead of aborting the process.
    #[test]
    fn refused_room_falls_back_to_the_guess() {
        let v: Vec<[f32; 3]> = reserved(usize::MAX / 8, 10);
        assert!(v.capacity() >= 10 && v.capacity() < 1000);
        let v: Vec<[f32; 3]> = reserved(100, 10);
        assert!(v.capacity() >= 100);
    }
}
