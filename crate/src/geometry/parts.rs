//! Convex parts of a body: every cell becomes one or more convex pieces, then neighbouring
//! pieces are merged while their union stays convex and within the vertex limit.
//!
//! - A convex cell within the limit is one piece.
//! - A convex cell with more corners is cut by diagonals from one corner into pieces of
//!   `max_vertices` corners (the fewest pieces a limit allows).
//! - A non-convex cell (a concave outline corner cuts it) is triangulated and its
//!   triangles merged back across their diagonals, longest first (Hertel–Mehlhorn).
//!
//! Then pieces of neighbouring cells are merged across the body's inner edges. Corners are
//! counted without flat vertices, which are dropped from what comes out, so every part is
//! strictly convex (within the tolerance of [`super::turn`]) and counter-clockwise.

use glam::DVec2;

use super::polygons::Polygons;
use super::shapes::CellShapes;
use super::triangulate::{Diagonal, Triangulator};
use super::turn::{clean, Keep, Points, Turn};
use super::Body;
use crate::sort::{f64_key, sort_by_key};

/// Working memory of the decomposition, kept between bodies.
#[derive(Clone, Debug, Default)]
pub(super) struct PartScratch {
    /// Every version of every piece's corners (point indices), one after another.
    arena: Vec<u32>,
    /// Per piece: where its current version starts in `arena`, and its length.
    pieces: Vec<[u32; 2]>,
    /// Union-find over pieces: a merged piece points at the one it joined.
    parent: Vec<u32>,
    /// Per piece: whether it is still a whole cell known to be strictly convex (it comes
    /// out as it is, without its turns tested again).
    whole: Vec<bool>,
    /// Per cell of the body (by position in its list): its first piece; one more at the end.
    cell_first: Vec<u32>,
    turns: Vec<Turn>,
    merged: Vec<u32>,
    triangles: Vec<[u32; 3]>,
    diagonals: Vec<Diagonal>,
    triangulator: Triangulator,
    cleaned: Vec<u32>,
}

/// Writes the convex parts of `body` into `out`, shifted by `-origin`.
pub(super) fn convex_parts(
    s: &mut PartScratch,
    body: &Body,
    shapes: &mut CellShapes,
    max_vertices: usize,
    origin: DVec2,
    out: &mut Polygons,
) {
    let (pattern, cells, points) = (body.pattern, body.cells, body.points);
    s.arena.clear();
    s.pieces.clear();
    s.parent.clear();
    s.whole.clear();
    s.cell_first.clear();
    for &c in cells {
        s.cell_first.push(s.pieces.len() as u32);
        let poly = pattern.polygon(c);
        if shapes
            .convex_corners(pattern, points, c)
            .is_some_and(|n| n <= max_vertices)
        {
            s.add(poly.iter().copied());
            s.whole[s.pieces.len() - 1] = true;
        } else {
            s.split_cell(points, poly, max_vertices);
        }
    }
    s.cell_first.push(s.pieces.len() as u32);
    if cells.len() > 1 {
        for (i, &c) in cells.iter().enumerate() {
            for &e in pattern.cell_edges(c) {
                let edge = &pattern.edges()[e as usize];
                // Each inner edge once, from the cell on its left (which runs n0 → n1).
                if edge.cells[0] != c {
                    continue;
                }
                let Some(j) = body.members.get(edge.cells[1]) else {
                    continue;
                };
                let [n0, n1] = edge.nodes;
                if surely_reflex(body, shapes, e, n0) || surely_reflex(body, shapes, e, n1) {
                    continue;
                }
                let (Some(p), Some(q)) =
                    (s.piece_with(i, n0, n1), s.piece_with(j as usize, n1, n0))
                else {
                    continue;
                };
                if p != q {
                    s.try_merge(points, [p, q], [n0, n1], max_vertices);
                }
            }
        }
    }
    out.clear();
    for id in 0..s.pieces.len() as u32 {
        if s.parent[id as usize] != id {
            continue;
        }
        let [start, len] = s.pieces[id as usize];
        let corners = &s.arena[start as usize..(start + len) as usize];
        if s.whole[id as usize] {
            out.push(points.at, corners, origin);
            continue;
        }
        clean(points, corners, Keep::LeftTurns, &mut s.cleaned);
        if s.cleaned.len() >= 3 {
            out.push(points.at, &s.cleaned, origin);
        }
    }
}

/// Whether the union of the two cells of edge `e` surely turns right at its end node `n`:
/// `n` is an inner node where three cells meet and the third is strictly convex. Their
/// three angles at `n` make 360°, so the two of `e` make more than 180°. This settles
/// almost every inner edge of a Voronoi body without looking at the pieces.
fn surely_reflex(body: &Body, shapes: &mut CellShapes, e: u32, n: u32) -> bool {
    let pattern = body.pattern;
    let around = pattern.node_edges(n);
    if pattern.is_surface(n) || around.len() != 3 {
        return false;
    }
    let [l, r] = pattern.edges()[e as usize].cells;
    let third = around
        .iter()
        .flat_map(|&f| pattern.edges()[f as usize].cells)
        .find(|&c| c != l && c != r);
    third.is_some_and(|t| shapes.convex_corners(pattern, body.points, t).is_some())
}

impl PartScratch {
    /// Adds a piece with the given corners.
    fn add(&mut self, corners: impl IntoIterator<Item = u32>) {
        let start = self.arena.len();
        self.arena.extend(corners);
        self.pieces
            .push([start as u32, (self.arena.len() - start) as u32]);
        self.parent.push(self.parent.len() as u32);
        self.whole.push(false);
    }

    fn corners(&self, piece: u32) -> &[u32] {
        let [start, len] = self.pieces[piece as usize];
        &self.arena[start as usize..(start + len) as usize]
    }

    /// The piece a piece has been merged into, by now.
    fn find(&mut self, mut p: u32) -> u32 {
        while self.parent[p as usize] != p {
            let up = self.parent[self.parent[p as usize] as usize];
            self.parent[p as usize] = up;
            p = up;
        }
        p
    }

    /// The piece (as merged by now) of the body's `i`-th cell that has the side `x → y`.
    fn piece_with(&mut self, i: usize, x: u32, y: u32) -> Option<u32> {
        for id in self.cell_first[i]..self.cell_first[i + 1] {
            let r = self.find(id);
            if side_index(self.corners(r), x, y).is_some() {
                return Some(r);
            }
        }
        None
    }

    /// Turns one cell into pieces (see the module's comment).
    fn split_cell(&mut self, points: Points, poly: &[u32], max: usize) {
        self.turns.clear();
        self.turns
            .extend((0..poly.len()).map(|k| points.turn_at(poly, k)));
        let left = self.turns.iter().filter(|&&t| t == Turn::Left).count();
        let convex = !self.turns.contains(&Turn::Right);
        if convex && (left <= max || left < 3) {
            self.add(poly.iter().copied());
        } else if convex {
            self.split_convex(poly, max);
        } else {
            let first = self.pieces.len() as u32;
            self.triangles.clear();
            self.diagonals.clear();
            self.triangulator
                .triangulate(points, poly, &mut self.triangles, &mut self.diagonals);
            for k in 0..self.triangles.len() {
                let t = self.triangles[k];
                self.add(t);
            }
            let length = |d: &Diagonal| points.get(d.x).distance_squared(points.get(d.y));
            let mut diagonals = std::mem::take(&mut self.diagonals);
            // Longest first, then by their ends.
            sort_by_key(&mut diagonals, |d| {
                u128::from(!f64_key(length(d))) << 64 | u128::from(d.x) << 32 | u128::from(d.y)
            });
            for d in &diagonals {
                let (p, q) = (self.find(first + d.with), self.find(first + d.against));
                if p != q {
                    self.try_merge(points, [p, q], [d.x, d.y], max);
                }
            }
            self.diagonals = diagonals;
        }
    }

    /// Cuts a convex polygon with more than `max` corners (turns in `self.turns`) by
    /// diagonals from its first corner into pieces of `max` corners, the last one with
    /// what is left; flat vertices stay on the side they lie on.
    fn split_convex(&mut self, poly: &[u32], max: usize) {
        let n = poly.len();
        let corner = |k: usize| self.turns[k] == Turn::Left;
        let r = (0..n).find(|&k| corner(k)).unwrap_or(0);
        // Positions (counted from the first corner, r) of the corners.
        let at: Vec<usize> = (0..n).filter(|&k| corner((r + k) % n)).collect();
        let vertex = |k: usize| poly[(r + k) % n];
        let mut lo = 0; // the piece's first corner after the shared one
        loop {
            let hi = lo + max - if lo == 0 { 1 } else { 2 };
            if hi >= at.len() - 1 {
                let from = at[lo];
                let piece: Vec<u32> = std::iter::once(vertex(0))
                    .filter(|_| lo > 0)
                    .chain((from..n).map(vertex))
                    .collect();
                self.add(piece);
                break;
            }
            let (from, to) = (at[lo], at[hi]);
            let piece: Vec<u32> = std::iter::once(vertex(0))
                .filter(|_| lo > 0)
                .chain((from..=to).map(vertex))
                .collect();
            self.add(piece);
            lo = hi;
        }
    }

    /// Merges piece `q` into piece `p` across their shared side (`x → y` in `p`, `y → x`
    /// in `q`, with any straight run of shared sides next to it) if the union is convex
    /// and has at most `max` corners. Returns whether it did.
    fn try_merge(&mut self, points: Points, [p, q]: [u32; 2], side: [u32; 2], max: usize) -> bool {
        let mut merged = std::mem::take(&mut self.merged);
        let merge = self.merged_corners(points, [p, q], side, max, &mut merged);
        if merge {
            let start = self.arena.len() as u32;
            self.arena.extend_from_slice(&merged);
            self.pieces[p as usize] = [start, merged.len() as u32];
            self.parent[q as usize] = p;
            self.whole[p as usize] = false;
        }
        self.merged = merged;
        merge
    }

    /// Writes the union of pieces `p` and `q` (see [`try_merge`](Self::try_merge)) into
    /// `merged`; returns whether it is convex with at most `max` corners.
    fn merged_corners(
        &self,
        points: Points,
        [p, q]: [u32; 2],
        [x, y]: [u32; 2],
        max: usize,
        merged: &mut Vec<u32>,
    ) -> bool {
        let (pc, qc) = (self.corners(p), self.corners(q));
        let (np, nq) = (pc.len(), qc.len());
        let (Some(i), Some(j)) = (side_index(pc, x, y), side_index(qc, y, x)) else {
            return false;
        };
        // The shared run: pc[ps..=pe] forwards is qc[qs..=qe] backwards.
        let (mut ps, mut pe, mut qs, mut qe) = (i, (i + 1) % np, j, (j + 1) % nq);
        let mut shared = 1;
        while shared + 2 < np.min(nq) && pc[(pe + 1) % np] == qc[(qs + nq - 1) % nq] {
            pe = (pe + 1) % np;
            qs = (qs + nq - 1) % nq;
            shared += 1;
        }
        while shared + 2 < np.min(nq) && pc[(ps + np - 1) % np] == qc[(qe + 1) % nq] {
            ps = (ps + np - 1) % np;
            qe = (qe + 1) % nq;
            shared += 1;
        }
        // The union's corners where the run ends: it is convex iff neither turns right.
        let at_start = points.turn(pc[(ps + np - 1) % np], pc[ps], qc[(qe + 1) % nq]);
        let at_end = points.turn(qc[(qs + nq - 1) % nq], pc[pe], pc[(pe + 1) % np]);
        if at_start == Turn::Right || at_end == Turn::Right {
            return false;
        }
        merged.clear();
        let mut k = pe;
        loop {
            merged.push(pc[k]);
            if k == ps {
                break;
            }
            k = (k + 1) % np;
        }
        let mut k = (qe + 1) % nq;
        while k != qs {
            merged.push(qc[k]);
            k = (k + 1) % nq;
        }
        // Every other corner keeps its neighbours, and so its turn.
        let left = (0..merged.len())
            .filter(|&k| points.turn_at(merged, k) == Turn::Left)
            .count();
        left <= max
    }
}

/// Where the cyclic polygon `corners` has the side `x → y`.
fn side_index(corners: &[u32], x: u32, y: u32) -> Option<usize> {
    let n = corners.len();
    (0..n).find(|&k| corners[k] == x && corners[(k + 1) % n] == y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Outline, Pattern};

    /// `surely_reflex` says so only where the two cells' union really turns right, and
    /// settles most inner edges of a Voronoi body.
    #[test]
    fn surely_reflex_is_sure_and_usually_says_so() {
        let slab = [[0.0, 0.0], [300.0, 0.0], [300.0, 200.0], [0.0, 200.0]];
        let pattern = Pattern::new(Outline::new(&slab).unwrap(), 15.0, 3).unwrap();
        let mut shapes = CellShapes::default();
        let points = shapes.for_pattern(&pattern);
        let body = Body {
            pattern: &pattern,
            cells: &[],
            members: &Default::default(),
            points,
        };
        let (mut sure, mut ends) = (0, 0);
        for (e, edge) in pattern.edges().iter().enumerate() {
            let [l, r] = edge.cells;
            for (k, n) in edge.nodes.into_iter().enumerate() {
                ends += 1;
                if !surely_reflex(&body, &mut shapes, e as u32, n) {
                    continue;
                }
                sure += 1;
                // The union at n: in from l's corner before n (l runs n0 → n1), out to
                // r's corner after n (r runs n1 → n0) — or the other way at n1.
                let (first, second) = if k == 0 { (l, r) } else { (r, l) };
                let around = |c: u32, step: usize| {
                    let poly = pattern.polygon(c);
                    let i = poly.iter().position(|&v| v == n).unwrap();
                    poly[(i + step) % poly.len()]
                };
                let before = around(first, pattern.polygon(first).len() - 1);
                let after = around(second, 1);
                assert_eq!(
                    points.turn(before, n, after),
                    Turn::Right,
                    "edge {e} at node {n}"
                );
            }
        }
        assert!(
            sure * 10 > ends * 8,
            "only {sure} of {ends} edge ends settled"
        );
    }
}
