//! Reading a baked pattern's sections in order, each value checked as it is read, into
//! the parts a pattern's indexes are built from.

use glam::DVec2;

use super::read::{bad, u32_at, Reader};
use super::{sampler_code, MAGIC, VERSION, VERSION_1};
use crate::error::{Error, Num};
use crate::outline::Outline;
use crate::pattern::parts::Parts;
use crate::pattern::rims::Rims;
use crate::pattern::{area_centroid, Cell, Edge, Pattern};
use crate::sampling::{check_size, Sampler, SiteGrid};

/// Where the sections that [`check`](super::check) reports on start.
pub(super) struct Layout {
    /// The polygons' points.
    pub poly: usize,
    /// The edges.
    pub edges: usize,
}

/// The pattern in `bytes`, with every value in range; [`check`](super::check) does the
/// rest, and finds the surface nodes and the rims.
pub(super) fn load(bytes: &[u8]) -> Result<(Pattern, Layout), Error> {
    let mut r = Reader::new(bytes);
    let magic = r.take(4, "the magic")?;
    if magic != MAGIC {
        return Err(bad(
            0,
            format!(
                "not a baked kiretsu pattern: it starts with {:02x} {:02x} {:02x} {:02x}, \
                 not \"KPAT\"",
                magic[0], magic[1], magic[2], magic[3]
            ),
        ));
    }
    let version = r.u32("the version")?;
    if version != VERSION && version != VERSION_1 {
        return Err(bad(
            4,
            format!(
                "format version {version}; this build of kiretsu reads versions {VERSION_1} \
                 and {VERSION}"
            ),
        ));
    }
    let cell_size = r.f64("the cell size")?;
    let seed = r.u64("the seed")?;
    let sampler = if version == VERSION_1 {
        Sampler::Bridson
    } else {
        sampler(&mut r)?
    };
    let outline = outline(&mut r)?;
    check_size(&outline, cell_size).map_err(|e| bad(8, format!("the cell size: {e}")))?;
    let (sites, site_grid) = sites(&mut r, &outline, cell_size)?;
    let (points, node_count) = nodes(&mut r, &outline)?;
    let Polygons {
        cells,
        poly_starts,
        poly,
        at: poly_at,
    } = cells(&mut r, &points, sites.len())?;
    let edges_at = r.at + 4;
    let edges = edges(&mut r, &points, node_count, cells.len())?;
    if r.remaining() > 0 {
        return Err(bad(
            r.at,
            format!("{} bytes follow the last edge", r.remaining()),
        ));
    }
    let parts = Parts {
        outline,
        cell_size,
        seed,
        sampler,
        sites,
        points,
        node_count,
        // Found by `check`, walking the outline's pieces.
        surface: vec![false; node_count as usize],
        edges,
        cells,
        poly_starts,
        poly,
        rims: Rims::default(),
    };
    let layout = Layout {
        poly: poly_at,
        edges: edges_at,
    };
    Ok((parts.index(site_grid), layout))
}

/// The sampler field: a code [`sampler_code`] gives.
fn sampler(r: &mut Reader) -> Result<Sampler, Error> {
    let at = r.at;
    let code = r.u32("the sampler")?;
    Sampler::ALL
        .into_iter()
        .find(|&s| sampler_code(s) == code)
        .ok_or_else(|| {
            bad(
                at,
                format!("the sampler must be 0 (Bridson's) or 1 (darts), got {code}"),
            )
        })
}

/// The outline, which must come back exactly as it was stored (its polygons name its
/// corners by position).
fn outline(r: &mut Reader) -> Result<Outline, Error> {
    let at = r.at;
    let ring_count = r.count("rings", 4)?;
    if ring_count == 0 {
        return Err(bad(
            at,
            "an outline has at least one ring, this has none".into(),
        ));
    }
    let lengths: Vec<usize> = r
        .u32s(ring_count, "the ring lengths")?
        .map(|n| n as usize)
        .collect();
    let points_at = r.at;
    let total: u64 = lengths.iter().map(|&n| n as u64).sum();
    if total.saturating_mul(16) > r.remaining() as u64 {
        return Err(bad(
            points_at,
            format!(
                "the rings' {total} points need {} bytes, {} remain",
                total * 16,
                r.remaining()
            ),
        ));
    }
    let stored: Vec<DVec2> = r.points(total as usize, "the outline")?.collect();
    let mut rings = Vec::with_capacity(ring_count);
    let mut start = 0;
    for n in lengths {
        rings.push(
            stored[start..start + n]
                .iter()
                .map(|p| p.to_array())
                .collect::<Vec<_>>(),
        );
        start += n;
    }
    let outline =
        Outline::from_rings(&rings).map_err(|e| bad(points_at, format!("the outline: {e}")))?;
    let bits = |p: &DVec2| p.to_array().map(f64::to_bits);
    let corners = outline.corners();
    let same = outline.ring_count() == ring_count
        && corners.len() == stored.len()
        && corners.iter().zip(&stored).all(|(a, b)| bits(a) == bits(b));
    if !same {
        return Err(bad(
            points_at,
            "the outline is not stored as an outline keeps it (its outer ring counter-clockwise \
             and its holes clockwise, no ring's last point a repeat of its first)"
                .into(),
        ));
    }
    Ok(outline)
}

/// The sites, each within the outline's bounding box and alone in its square of the
/// sampler's grid, and that grid. (Whether each lies inside the outline is not checked:
/// it costs more than the rest of a site's checks together, and a site outside could only
/// make `cell_at` answer a neighbouring cell near it.)
fn sites(
    r: &mut Reader,
    outline: &Outline,
    cell_size: f64,
) -> Result<(Vec<DVec2>, SiteGrid), Error> {
    let at = r.at;
    let count = r.count("sites", 16)?;
    if count == 0 {
        return Err(bad(
            at,
            "a pattern has at least one site, this has none".into(),
        ));
    }
    let (min, max) = outline.bounds();
    let mut grid = SiteGrid::new(min, max, cell_size);
    if count > grid.slots.len() {
        return Err(bad(
            at,
            format!(
                "{count} sites cannot fit the sampler's grid of {} squares (one site each)",
                grid.slots.len()
            ),
        ));
    }
    let first = r.at;
    let mut sites = Vec::with_capacity(count);
    for (i, p) in r.points(count, "the sites")?.enumerate() {
        let at = first + 16 * i;
        if !(p.cmpge(min).all() && p.cmple(max).all()) {
            return Err(bad(
                at,
                format!(
                    "site {i} at ({}, {}) is outside the outline's bounding box",
                    Num(p.x),
                    Num(p.y)
                ),
            ));
        }
        if let Err(other) = grid.place(i as u32, p) {
            return Err(bad(
                at,
                format!(
                    "sites {other} and {i} are closer than the cell size allows (one square of \
                     the sampler's grid holds both)"
                ),
            ));
        }
        sites.push(p);
    }
    Ok((sites, grid))
}

/// The nodes, each a finite point near the outline, then the outline's corners.
fn nodes(r: &mut Reader, outline: &Outline) -> Result<(Vec<DVec2>, u32), Error> {
    let at = r.at;
    let count = r.count("nodes", 16)?;
    let corners = outline.corners();
    if count as u64 + corners.len() as u64 > u32::MAX as u64 {
        return Err(bad(
            at,
            format!(
                "{count} nodes and {} corners cannot be numbered in 32 bits",
                corners.len()
            ),
        ));
    }
    // Near: within the outline's bounding box grown by its size, so lengths are finite.
    let (min, max) = outline.bounds();
    let margin = (max - min).max_element();
    let (lo, hi) = (min - margin, max + margin);
    let first = r.at;
    let mut points = Vec::with_capacity(count + corners.len());
    for (i, p) in r.points(count, "the nodes")?.enumerate() {
        if !(p.cmpge(lo).all() && p.cmple(hi).all()) {
            return Err(bad(
                first + 16 * i,
                format!(
                    "node {i} at ({}, {}) is far outside the outline",
                    Num(p.x),
                    Num(p.y)
                ),
            ));
        }
        points.push(p);
    }
    points.extend_from_slice(corners);
    Ok((points, count as u32))
}

/// The cells and their polygons.
struct Polygons {
    /// Their areas and centroids computed from the polygons.
    cells: Vec<Cell>,
    poly_starts: Vec<u32>,
    /// Every point in range.
    poly: Vec<u32>,
    /// Where the polygons' points start in the bytes.
    at: usize,
}

/// The cells with their polygons.
fn cells(r: &mut Reader, points: &[DVec2], site_count: usize) -> Result<Polygons, Error> {
    let at = r.at;
    let count = r.count("cells", 8)?;
    if count == 0 {
        return Err(bad(
            at,
            "a pattern has at least one cell, this has none".into(),
        ));
    }
    let sites_at = r.at;
    let mut cells = Vec::with_capacity(count);
    let mut previous = 0;
    for (c, site) in r.u32s(count, "the cells' sites")?.enumerate() {
        if site as usize >= site_count || site < previous {
            return Err(bad(
                sites_at + 4 * c,
                format!(
                    "cell {c}'s site is {site}; there are {site_count} sites, and cells come \
                     in site order (the cell before has site {previous})"
                ),
            ));
        }
        previous = site;
        cells.push(Cell {
            site,
            area: 0.0,
            centroid: DVec2::ZERO,
        });
    }
    let lengths_at = r.at;
    let mut poly_starts = Vec::with_capacity(count + 1);
    poly_starts.push(0u32);
    let mut total = 0u64;
    for (c, len) in r.u32s(count, "the polygon lengths")?.enumerate() {
        if len < 3 {
            return Err(bad(
                lengths_at + 4 * c,
                format!("cell {c}'s polygon has {len} points, fewer than 3"),
            ));
        }
        total += len as u64;
        if total.saturating_mul(4) > r.remaining() as u64 {
            return Err(bad(
                lengths_at + 4 * c,
                format!(
                    "the polygons up to cell {c} have {total} points, which need {} bytes, {} remain",
                    total * 4,
                    r.remaining()
                ),
            ));
        }
        poly_starts.push(total as u32);
    }
    let poly_at = r.at;
    let mut poly = Vec::with_capacity(total as usize);
    for (k, p) in r.u32s(total as usize, "the polygons")?.enumerate() {
        if p as usize >= points.len() {
            return Err(bad(
                poly_at + 4 * k,
                format!(
                    "a polygon names point {p}; there are {} (nodes, then the outline's corners)",
                    points.len()
                ),
            ));
        }
        poly.push(p);
    }
    for (c, cell) in cells.iter_mut().enumerate() {
        let ring = &poly[poly_starts[c] as usize..poly_starts[c + 1] as usize];
        (cell.area, cell.centroid) = area_centroid(points, ring);
    }
    Ok(Polygons {
        cells,
        poly_starts,
        poly,
        at: poly_at,
    })
}

/// The edges: two distinct nodes at a positive distance, two distinct cells.
fn edges(
    r: &mut Reader,
    points: &[DVec2],
    node_count: u32,
    cell_count: usize,
) -> Result<Vec<Edge>, Error> {
    let at = r.at;
    let count = r.count("edges", 16)?;
    // Links pack an edge with one more bit (the Dijkstra's layout).
    if count >= 1 << 31 {
        return Err(bad(at, format!("{count} edges are more than 2^31 - 1")));
    }
    let first = r.at;
    let mut edges = Vec::with_capacity(count);
    for (e, b) in r
        .take(16 * count, "the edges")?
        .chunks_exact(16)
        .enumerate()
    {
        let nodes = [u32_at(b, 0), u32_at(b, 1)];
        let cells = [u32_at(b, 2), u32_at(b, 3)];
        let wrong = if nodes.iter().any(|&n| n >= node_count) {
            Some(format!("names node {:?}; there are {node_count}", nodes))
        } else if cells.iter().any(|&c| c as usize >= cell_count) {
            Some(format!("names cells {cells:?}; there are {cell_count}"))
        } else if nodes[0] == nodes[1] || cells[0] == cells[1] {
            Some(format!(
                "joins nodes {nodes:?} between cells {cells:?}: each pair must be two"
            ))
        } else {
            None
        };
        if let Some(wrong) = wrong {
            return Err(bad(first + 16 * e, format!("edge {e} {wrong}")));
        }
        let length = points[nodes[0] as usize].distance(points[nodes[1] as usize]);
        if length == 0.0 {
            return Err(bad(
                first + 16 * e,
                format!("edge {e}'s nodes {nodes:?} are at the same point"),
            ));
        }
        edges.push(Edge {
            nodes,
            cells,
            length,
        });
    }
    Ok(edges)
}
