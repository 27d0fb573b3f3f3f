//! The outline's spatial index: a uniform grid over its edges (every ring's), which cells
//! the boundary passes through, and which lie wholly inside or outside.

use glam::DVec2;

use crate::grid::Grid;

/// Where a grid cell lies against the outline.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Place {
    /// Wholly outside the object (beyond the outer ring, or within a hole).
    Outside,
    /// Wholly inside the object.
    Inside,
    /// Some edge's bounding box overlaps it.
    Boundary,
}

/// The edges of the outline's rings, by their start point's index in the outline's
/// points; `ends[e]` is the index of edge `e`'s end point (the next point of its ring).
#[derive(Clone, Copy)]
pub(super) struct Edges<'a> {
    pub(super) points: &'a [DVec2],
    pub(super) ends: &'a [u32],
}

impl Edges<'_> {
    /// Edge `e` as its two end points.
    pub(super) fn get(&self, e: usize) -> (DVec2, DVec2) {
        (self.points[e], self.points[self.ends[e] as usize])
    }
}

#[derive(Clone, Debug)]
pub(super) struct EdgeGrid {
    pub(super) grid: Grid,
    /// CSR: edges whose bounding box overlaps each grid cell.
    starts: Vec<u32>,
    items: Vec<u32>,
    place: Vec<Place>,
    /// CSR: edges whose y-range overlaps each grid row (for crossing-number tests).
    row_starts: Vec<u32>,
    row_items: Vec<u32>,
}

impl EdgeGrid {
    pub(super) fn new(edges: Edges<'_>, min: DVec2, max: DVec2) -> EdgeGrid {
        let n = edges.points.len();
        let size = (max - min).max(DVec2::splat(f64::MIN_POSITIVE));
        let long = ((2.0 * (n as f64).sqrt()) as usize + 16).min(256);
        let (nx, ny) = if size.x >= size.y {
            (
                long,
                ((long as f64 * size.y / size.x).ceil() as usize).clamp(1, long),
            )
        } else {
            (
                ((long as f64 * size.x / size.y).ceil() as usize).clamp(1, long),
                long,
            )
        };
        let mut grid = EdgeGrid {
            grid: Grid::fitted(min, size, nx, ny),
            starts: vec![0; nx * ny + 1],
            items: Vec::new(),
            place: vec![Place::Outside; nx * ny],
            row_starts: vec![0; ny + 1],
            row_items: Vec::new(),
        };
        let boxes: Vec<(usize, usize, usize, usize)> = (0..n)
            .map(|e| {
                let (a, b) = edges.get(e);
                let (x0, y0) = grid.grid.cell_of(a.min(b));
                let (x1, y1) = grid.grid.cell_of(a.max(b));
                (x0, y0, x1, y1)
            })
            .collect();
        for &(x0, y0, x1, y1) in &boxes {
            for y in y0..=y1 {
                grid.row_starts[y + 1] += 1;
                for x in x0..=x1 {
                    grid.starts[y * nx + x + 1] += 1;
                }
            }
        }
        for i in 0..nx * ny {
            grid.starts[i + 1] += grid.starts[i];
        }
        for i in 0..ny {
            grid.row_starts[i + 1] += grid.row_starts[i];
        }
        grid.items = vec![0; grid.starts[nx * ny] as usize];
        grid.row_items = vec![0; grid.row_starts[ny] as usize];
        let mut fill = grid.starts.clone();
        let mut row_fill = grid.row_starts.clone();
        for (e, &(x0, y0, x1, y1)) in boxes.iter().enumerate() {
            #[allow(clippy::needless_range_loop)]
            for y in y0..=y1 {
                grid.row_items[row_fill[y] as usize] = e as u32;
                row_fill[y] += 1;
                for x in x0..=x1 {
                    let c = y * nx + x;
                    grid.items[fill[c] as usize] = e as u32;
                    fill[c] += 1;
                }
            }
        }
        // Classify the cells the boundary does not touch by their centre.
        for y in 0..ny {
            for x in 0..nx {
                let c = y * nx + x;
                grid.place[c] = if grid.starts[c] != grid.starts[c + 1] {
                    Place::Boundary
                } else {
                    let centre = min + DVec2::new(x as f64 + 0.5, y as f64 + 0.5) * grid.grid.cell;
                    if grid.crossing_number(edges, centre) {
                        Place::Inside
                    } else {
                        Place::Outside
                    }
                };
            }
        }
        grid
    }

    /// Where the grid cell at column `x`, row `y` lies.
    pub(super) fn place(&self, x: usize, y: usize) -> Place {
        self.place[y * self.grid.nx + x]
    }

    /// The edges whose bounding box overlaps the grid cell at column `x`, row `y`.
    pub(super) fn cell_edges(&self, x: usize, y: usize) -> &[u32] {
        let c = y * self.grid.nx + x;
        &self.items[self.starts[c] as usize..self.starts[c + 1] as usize]
    }

    /// The edges a ray from `p` towards +x crosses (an edge's lower end counts, its upper
    /// one does not, so a ray through a corner crosses once where the ring passes it).
    pub(super) fn ray_crossings<'a>(
        &'a self,
        edges: Edges<'a>,
        p: DVec2,
    ) -> impl Iterator<Item = u32> + 'a {
        let (_, row) = self.grid.cell_of(p);
        let row = &self.row_items[self.row_starts[row] as usize..self.row_starts[row + 1] as usize];
        row.iter().copied().filter(move |&e| {
            let (a, b) = edges.get(e as usize);
            (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x)
        })
    }

    /// Whether `p` is inside the object by the crossing number: an odd count of ray
    /// crossings over every ring's edges is inside the outer ring and in no hole.
    pub(super) fn crossing_number(&self, edges: Edges<'_>, p: DVec2) -> bool {
        self.ray_crossings(edges, p).count() % 2 == 1
    }
}
