//! Baked patterns (issue 20, item 3): `Pattern::to_bytes` and `Pattern::from_bytes` give
//! back the pattern bit for bit, a loaded pattern behaves exactly as the built one, and
//! bytes that are not a baked pattern — cut short, flipped, or made to break one rule at
//! a time — are refused with an error naming the byte, never a panic. The "Baked
//! patterns" rows of `docs/hostile-input.md` are the cases here; the same mutations run
//! in the fuzz target `pattern_bytes`.
// Native only: `wasm-pack test` builds every test target for wasm32, where the
// browser tests live in tests/wasm.rs.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use common::*;
use glam::DVec2;
use kiretsu::render::{render, Style, View};
use kiretsu::scenario::state_json;
use kiretsu::{Fracture, Material, Model, Options, Outline, Pattern, Sampler};

fn build(rings: &[Vec<[f64; 2]>], r: f64, seed: u64) -> Pattern {
    Pattern::new(Outline::from_rings(rings).unwrap(), r, seed).unwrap()
}

fn build_with(rings: &[Vec<[f64; 2]>], r: f64, seed: u64, sampler: Sampler) -> Pattern {
    Pattern::with_sampler(Outline::from_rings(rings).unwrap(), r, seed, sampler).unwrap()
}

/// A small pattern whose bytes the hostile cases change (a few dozen cells, both kinds of
/// node, cells cut by a concave outline).
fn small() -> Pattern {
    // With this seed, flipping bit 0 of byte 115 (in an outline corner's y exponent)
    // loads a pattern 2·10⁷ tall with 18 nodes: its nearest-node queries cross millions
    // of empty grid squares.
    build(&[l_shape()], 60.0, 3)
}

/// Everything a pattern answers, as text that shows every bit of every number.
fn everything(p: &Pattern) -> String {
    let (poly, starts) = p.polygons();
    let nodes: Vec<_> = (0..p.node_count() as u32)
        .map(|n| (p.node(n), p.is_surface(n), p.node_edges(n)))
        .collect();
    let cells: Vec<_> = (0..p.cells().len() as u32)
        .map(|c| p.cell_edges(c))
        .collect();
    let outline = (
        p.outline().points(),
        p.outline().area(),
        p.outline().bounds(),
    );
    format!(
        "{:?}",
        (
            outline,
            (p.cell_size(), p.seed(), p.sampler()),
            (p.sites(), p.points(), p.cells(), p.edges()),
            (poly, starts, nodes, cells),
        )
    )
}

/// The cell at and the node nearest to `n + 1` × `n + 1` points over the pattern's box and
/// beyond.
fn answers(p: &Pattern, n: usize) -> Vec<(Option<u32>, Option<u32>)> {
    let (min, max) = p.outline().bounds();
    let mut out = Vec::new();
    for i in 0..=n {
        for j in 0..=n {
            let t = DVec2::new(i as f64, j as f64) / n as f64 * 1.2 - 0.1;
            let q = min + (max - min) * t;
            out.push((p.cell_at(q), p.nearest_node(q, |_| true)));
        }
    }
    out
}

fn options() -> Options {
    Options {
        cell_size: 0.0, // from_pattern takes the pattern's
        seed: 0,
        material: Material {
            alpha: 2.0,
            beta: 0.2,
            gamma: 1.0,
        },
        model: Model::BreakPoints,
        step_size: 3.0,
        anchors: Vec::new(),
        ..Options::default()
    }
}

/// Strikes, steps and a seek back and forth, then the state and a picture of it.
fn run(mut f: Fracture) -> (String, Vec<u8>) {
    let (cells, sites) = (f.pattern().cells(), f.pattern().sites());
    let [p, q] =
        [cells.len() / 3, 2 * cells.len() / 3].map(|c| sites[cells[c].site as usize].to_array());
    f.strike(p, [0.3, 1.0], None).unwrap();
    for _ in 0..25 {
        f.step();
    }
    f.seek(f.time() / 2.0).unwrap();
    f.strike(q, [-1.0, 0.2], Some(80.0)).unwrap();
    f.propagate(500.0).unwrap();
    let picture = render(&f, &Style::default(), &View::of(&f, 160, 120), &[]).unwrap();
    (state_json(&f), picture.data().to_vec())
}

/// A named outline (its rings) and a cell size.
type Shape = (&'static str, Vec<Vec<[f64; 2]>>, f64);

fn shapes() -> Vec<Shape> {
    let mut clockwise = star(7, 170.0, 60.0);
    clockwise.reverse();
    let mut comb = vec![[0.0, 0.0], [200.0, 0.0], [200.0, 60.0]];
    for k in (0..10).rev() {
        let x = 20.0 * k as f64;
        comb.extend([
            [x + 15.0, 60.0],
            [x + 15.0, 20.0],
            [x + 5.0, 20.0],
            [x + 5.0, 60.0],
        ]);
    }
    comb.push([0.0, 60.0]);
    let square = |x: f64, y: f64, side: f64| {
        vec![[x, y], [x + side, y], [x + side, y + side], [x, y + side]]
    };
    // Holes given either way round, one far smaller than a cell (cut to its cell's rim).
    let mut hole = square(60.0, 40.0, 50.0);
    hole.reverse();
    let plate = vec![
        rect(400.0, 200.0),
        hole,
        square(250.0, 90.0, 60.0),
        square(330.0, 30.0, 2.0),
    ];
    vec![
        ("rectangle", vec![rect(400.0, 200.0)], 12.0),
        ("L", vec![l_shape()], 15.0),
        ("U", vec![u_shape()], 9.0),
        ("clockwise star", vec![clockwise], 11.0),
        ("comb", vec![comb], 30.0),
        ("disc", vec![disc(90, 100.0)], 7.0),
        ("one cell", vec![rect(50.0, 20.0)], 500.0),
        ("plate with holes", plate, 10.0),
    ]
}

#[test]
fn a_loaded_pattern_is_the_baked_one_bit_for_bit() {
    for (name, outline, r) in shapes() {
        for (seed, sampler) in [(0, Sampler::Darts), (11, Sampler::Bridson)] {
            let built = build_with(&outline, r, seed, sampler);
            let bytes = built.to_bytes();
            let loaded = Pattern::from_bytes(&bytes).unwrap_or_else(|e| panic!("{name}: {e}"));
            loaded.check_invariants().unwrap();
            assert_eq!(loaded.outline().area(), built.outline().area(), "{name}");
            assert_eq!(
                everything(&loaded),
                everything(&built),
                "{name}, seed {seed}"
            );
            assert_eq!(
                answers(&loaded, 60),
                answers(&built, 60),
                "{name}, seed {seed}"
            );
            assert!(
                loaded.to_bytes() == bytes,
                "{name}: baked again, other bytes"
            );
        }
    }
}

#[test]
fn a_loaded_pattern_cracks_as_the_built_one() {
    for (name, outline, r) in shapes() {
        let options = Options {
            cell_size: r,
            ..options()
        };
        let built = Fracture::new(&outline[..], &options).unwrap();
        let loaded = Pattern::from_bytes(&built.pattern().to_bytes()).unwrap();
        let loaded = Fracture::from_pattern(loaded, &options).unwrap();
        let (state, picture) = run(built);
        let (loaded_state, loaded_picture) = run(loaded);
        assert!(loaded_state == state, "{name}: the states differ");
        assert!(loaded_picture == picture, "{name}: the pictures differ");
    }
}

#[test]
fn the_format_is_as_documented() {
    // docs/baked-format.md, field by field, read back from a pattern's bytes.
    let p = small();
    let b = p.to_bytes();
    let l = Layout::of(&b);
    assert_eq!(&b[..4], b"KPAT");
    assert_eq!(u32_at(&b, 4), 2);
    assert_eq!(f64_at(&b, 8), p.cell_size());
    assert_eq!(u64::from_le_bytes(b[16..24].try_into().unwrap()), p.seed());
    assert_eq!(u32_at(&b, 24), 1); // darts
    let bridson = build_with(&[l_shape()], 60.0, 3, Sampler::Bridson);
    assert_eq!(u32_at(&bridson.to_bytes(), 24), 0);
    assert_eq!(u32_at(&b, 28), 1);
    assert_eq!(u32_at(&b, 32) as usize, p.outline().points().len());
    assert_eq!(f64_at(&b, l.outline + 16), p.outline().points()[1].x);
    assert_eq!(l.site_count, p.sites().len());
    assert_eq!(f64_at(&b, l.sites + 8), p.sites()[0].y);
    assert_eq!(l.node_count, p.node_count());
    assert_eq!(f64_at(&b, l.nodes + 16 * 4), p.node(4).x);
    assert_eq!(l.cell_count, p.cells().len());
    let last = p.cells().len() - 1;
    assert_eq!(u32_at(&b, l.cell_sites + 4 * last), p.cells()[last].site);
    assert_eq!(u32_at(&b, l.lengths) as usize, p.polygon(0).len());
    assert_eq!(u32_at(&b, l.polygons + 4), p.polygon(0)[1]);
    assert_eq!(l.edge_count, p.edges().len());
    let e = p.edges()[2];
    let at = l.edges + 32;
    let stored = [0, 1, 2, 3].map(|k| u32_at(&b, at + 4 * k));
    assert_eq!(stored, [e.nodes[0], e.nodes[1], e.cells[0], e.cells[1]]);
    assert_eq!(l.end, b.len());
}

#[test]
fn version_1_loads_as_drawn_by_bridson() {
    // Version 1 is version 2 without the sampler field; its patterns were Bridson's.
    let p = build_with(&[l_shape()], 60.0, 3, Sampler::Bridson);
    let mut b = p.to_bytes();
    put_u32(&mut b, 4, 1);
    b.drain(24..28);
    let loaded = Pattern::from_bytes(&b).unwrap();
    assert_eq!(loaded.sampler(), Sampler::Bridson);
    assert_eq!(everything(&loaded), everything(&p));
}

/// Where each section of a baked pattern starts, and its counts (a second reading of
/// docs/baked-format.md, independent of the loader's).
#[derive(Debug)]
struct Layout {
    outline: usize,
    corner_count: usize,
    sites: usize,
    site_count: usize,
    nodes: usize,
    node_count: usize,
    cell_sites: usize,
    cell_count: usize,
    lengths: usize,
    polygons: usize,
    edges: usize,
    edge_count: usize,
    end: usize,
}

impl Layout {
    fn of(b: &[u8]) -> Layout {
        let rings = u32_at(b, 28) as usize;
        let corner_count: usize = (0..rings).map(|i| u32_at(b, 32 + 4 * i) as usize).sum();
        let outline = 32 + 4 * rings;
        let site_count = u32_at(b, outline + 16 * corner_count) as usize;
        let sites = outline + 16 * corner_count + 4;
        let node_count = u32_at(b, sites + 16 * site_count) as usize;
        let nodes = sites + 16 * site_count + 4;
        let cell_count = u32_at(b, nodes + 16 * node_count) as usize;
        let cell_sites = nodes + 16 * node_count + 4;
        let lengths = cell_sites + 4 * cell_count;
        let polygons = lengths + 4 * cell_count;
        let corners: usize = (0..cell_count)
            .map(|c| u32_at(b, lengths + 4 * c) as usize)
            .sum();
        let edge_count = u32_at(b, polygons + 4 * corners) as usize;
        let edges = polygons + 4 * corners + 4;
        Layout {
            outline,
            corner_count,
            sites,
            site_count,
            nodes,
            node_count,
            cell_sites,
            cell_count,
            lengths,
            polygons,
            edges,
            edge_count,
            end: edges + 16 * edge_count,
        }
    }
}

fn u32_at(b: &[u8], at: usize) -> u32 {
    u32::from_le_bytes(b[at..at + 4].try_into().unwrap())
}

fn f64_at(b: &[u8], at: usize) -> f64 {
    f64::from_le_bytes(b[at..at + 8].try_into().unwrap())
}

fn put_u32(b: &mut [u8], at: usize, v: u32) {
    b[at..at + 4].copy_from_slice(&v.to_le_bytes());
}

fn put_f64(b: &mut [u8], at: usize, v: f64) {
    b[at..at + 8].copy_from_slice(&v.to_le_bytes());
}

/// Loads `bytes`; if they load, the pattern keeps its invariants and takes a strike and
/// steps and answers queries without panicking. Whether they loaded.
fn survive(bytes: &[u8]) -> bool {
    let Ok(p) = Pattern::from_bytes(bytes) else {
        return false;
    };
    p.check_invariants().unwrap();
    answers(&p, 6);
    let site = p.sites()[p.cells()[p.cells().len() / 2].site as usize];
    let mut f = Fracture::from_pattern(p, &options()).unwrap();
    f.strike(site.to_array(), [0.0, -1.0], None).unwrap();
    for _ in 0..5 {
        f.step();
    }
    f.propagate(100.0).unwrap();
    state_json(&f);
    true
}

#[test]
fn every_prefix_is_refused() {
    let bytes = small().to_bytes();
    for len in 0..bytes.len() {
        let e = Pattern::from_bytes(&bytes[..len]).unwrap_err();
        assert!(
            matches!(e, kiretsu::Error::BadPatternBytes { .. }),
            "{len}: {e}"
        );
    }
}

#[test]
fn flipped_bytes_are_refused_or_load_a_sound_pattern() {
    let bytes = small().to_bytes();
    let masks = [0x01, 0x80, 0xff];
    let mut loaded = 0;
    for at in 0..bytes.len() {
        for mask in masks {
            let mut b = bytes.clone();
            b[at] ^= mask;
            let sound = survive(&b);
            assert!(
                !(sound && at < 8),
                "a flip at byte {at} of the header loaded"
            );
            loaded += sound as usize;
        }
    }
    // Coordinates' low bits may change and still make a sound pattern; indices rarely.
    let tried = masks.len() * bytes.len();
    assert!(loaded > 0 && loaded < tried, "{loaded} of {tried} loaded");
}

#[test]
fn overwritten_words_are_refused_or_load_a_sound_pattern() {
    let bytes = small().to_bytes();
    let l = Layout::of(&bytes);
    let values = [
        0,
        1,
        2,
        l.node_count as u32 - 1,
        l.node_count as u32,
        l.cell_count as u32,
        0x7fff_ffff,
        0x8000_0000,
        u32::MAX,
    ];
    for at in (0..bytes.len() - 3).step_by(4) {
        for v in values {
            let mut b = bytes.clone();
            put_u32(&mut b, at, v);
            survive(&b);
        }
    }
}

/// The bytes of [`small`] changed by `change`, loaded: the error's text.
fn refused(change: impl FnOnce(&mut Vec<u8>, &Layout, &Pattern)) -> String {
    let p = small();
    let mut b = p.to_bytes();
    let l = Layout::of(&b);
    change(&mut b, &l, &p);
    match Pattern::from_bytes(&b) {
        Ok(_) => panic!("loaded"),
        Err(e) => e.to_string(),
    }
}

/// `refused`, with the pattern's own numbers (counts, offsets) in the expected text.
macro_rules! refuses {
    ($name:ident, $change:expr, $expect:expr) => {
        #[test]
        fn $name() {
            let p = small();
            let l = Layout::of(&p.to_bytes());
            #[allow(clippy::redundant_closure_call)]
            let expect: String = ($expect)(&l, &p);
            assert_eq!(refused($change), expect);
        }
    };
}

const PREFIX: &str = "not a baked pattern this build can load: at byte";

refuses!(no_bytes, |b, _, _| b.clear(), |_, _| format!(
    "{PREFIX} 0, the bytes end in the magic: 4 bytes are needed, 0 remain"
));
refuses!(
    another_format,
    |b, _, _| b[..4].copy_from_slice(b"\x89PNG"),
    |_, _| format!(
        "{PREFIX} 0, not a baked kiretsu pattern: it starts with 89 50 4e 47, not \"KPAT\""
    )
);
refuses!(another_version, |b, _, _| put_u32(b, 4, 3), |_, _| format!(
    "{PREFIX} 4, format version 3; this build of kiretsu reads versions 1 and 2"
));
refuses!(
    an_unknown_sampler,
    |b, _, _| put_u32(b, 24, 2),
    |_, _| format!("{PREFIX} 24, the sampler must be 0 (Bridson's) or 1 (darts), got 2")
);
refuses!(
    cut_in_the_cell_size,
    |b, _, _| b.truncate(12),
    |_, _| format!("{PREFIX} 8, the bytes end in the cell size: 8 bytes are needed, 4 remain")
);
refuses!(
    cut_in_the_last_edge,
    |b, _, _| {
        b.pop();
    },
    |l: &Layout, _| format!(
        "{PREFIX} {}, {} edges need at least {} bytes, {} remain",
        l.edges - 4,
        l.edge_count,
        16 * l.edge_count,
        16 * l.edge_count - 1
    )
);
refuses!(
    a_byte_after_the_last_edge,
    |b, _, _| b.push(0),
    |l: &Layout, _| format!("{PREFIX} {}, 1 bytes follow the last edge", l.end)
);
refuses!(
    a_count_beyond_the_bytes,
    |b, l, _| put_u32(b, l.sites - 4, u32::MAX),
    |l: &Layout, _| format!(
        "{PREFIX} {}, 4294967295 sites need at least 68719476720 bytes, {} remain",
        l.sites - 4,
        l.end - l.sites
    )
);
refuses!(
    a_cell_size_of_nan,
    |b, _, _| put_f64(b, 8, f64::NAN),
    |_, _| format!("{PREFIX} 8, the cell size: the cell size must be a positive number, got NaN")
);
refuses!(
    a_cell_size_too_small,
    |b, _, _| put_f64(b, 8, 0.01),
    |_, _| format!(
        "{PREFIX} 8, the cell size: the cell size is too small: the pattern would have about \
         350000000 cells, more than the limit of 2000000"
    )
);
refuses!(no_rings, |b, _, _| put_u32(b, 28, 0), |_, _| format!(
    "{PREFIX} 28, an outline has at least one ring, this has none"
));
refuses!(
    an_outline_that_crosses_itself,
    |b, l, _| {
        // Swap the first two corners: a bow tie.
        let (first, second) = (l.outline, l.outline + 16);
        let corner: Vec<u8> = b[first..first + 16].to_vec();
        b.copy_within(second..second + 16, first);
        b[second..second + 16].copy_from_slice(&corner);
    },
    |l: &Layout, _| format!(
        "{PREFIX} {}, the outline: the outline intersects itself: edge 1 crosses edge 5",
        l.outline
    )
);
refuses!(
    an_outline_stored_clockwise,
    |b, l, _| {
        let ring: Vec<[u8; 16]> = (0..l.corner_count)
            .map(|k| b[l.outline + 16 * k..][..16].try_into().unwrap())
            .collect();
        for (k, corner) in ring.iter().rev().enumerate() {
            b[l.outline + 16 * k..][..16].copy_from_slice(corner);
        }
    },
    |l: &Layout, _| format!(
        "{PREFIX} {}, the outline is not stored as an outline keeps it (its outer ring \
         counter-clockwise and its holes clockwise, no ring's last point a repeat of its \
         first)",
        l.outline
    )
);
refuses!(
    a_site_outside_the_outlines_box,
    |b, l, _| put_f64(b, l.sites + 16 * 3, 350.0),
    |l: &Layout, p: &Pattern| format!(
        "{PREFIX} {}, site 3 at (350, {}) is outside the outline's bounding box",
        l.sites + 48,
        p.sites()[3].y
    )
);
refuses!(
    two_sites_in_one_square,
    |b, l, _| b.copy_within(l.sites..l.sites + 16, l.sites + 16),
    |l: &Layout, _| format!(
        "{PREFIX} {}, sites 0 and 1 are closer than the cell size allows (one square of the \
         sampler's grid holds both)",
        l.sites + 16
    )
);
refuses!(
    a_node_at_nan,
    |b, l, _| put_f64(b, l.nodes + 16 * 5 + 8, f64::NAN),
    |l: &Layout, p: &Pattern| format!(
        "{PREFIX} {}, node 5 at ({}, NaN) is far outside the outline",
        l.nodes + 80,
        p.node(5).x
    )
);
refuses!(
    cells_out_of_site_order,
    |b, l, p| put_u32(b, l.cell_sites + 4, p.cells()[0].site + 5),
    |l: &Layout, p: &Pattern| format!(
        "{PREFIX} {}, cell 2's site is {}; there are {} sites, and cells come in site order \
         (the cell before has site {})",
        l.cell_sites + 8,
        p.cells()[2].site,
        p.sites().len(),
        p.cells()[0].site + 5
    )
);
refuses!(
    a_polygon_of_two_points,
    |b, l, _| put_u32(b, l.lengths + 4, 2),
    |l: &Layout, _| format!(
        "{PREFIX} {}, cell 1's polygon has 2 points, fewer than 3",
        l.lengths + 4
    )
);
refuses!(
    a_polygon_point_out_of_range,
    |b, l, _| put_u32(b, l.polygons + 8, (l.node_count + l.corner_count) as u32),
    |l: &Layout, _| format!(
        "{PREFIX} {}, a polygon names point {}; there are {} (nodes, then the outline's corners)",
        l.polygons + 8,
        l.node_count + l.corner_count,
        l.node_count + l.corner_count
    )
);
refuses!(
    a_polygon_run_backwards,
    |b, l, p| {
        for (k, &v) in p.polygon(0).iter().rev().enumerate() {
            put_u32(b, l.polygons + 4 * k, v);
        }
    },
    |l: &Layout, p: &Pattern| {
        let e = p.cell_edges(0)[0];
        let edge = p.edges()[e as usize];
        let [a, z] = if edge.cells[0] == 0 {
            edge.nodes
        } else {
            [edge.nodes[1], edge.nodes[0]]
        };
        format!(
            "{PREFIX} {}, edge {e} is not a side of cell 0's polygon (from node {a} to node {z})",
            l.edges + 16 * e as usize
        )
    }
);
refuses!(
    a_polygon_passing_a_point_twice,
    |b, l, p| {
        let poly = p.polygon(0);
        put_u32(b, l.polygons + 4 * (poly.len() - 1), poly[0]);
    },
    |l: &Layout, p: &Pattern| format!(
        "{PREFIX} {}, cell 0's polygon passes point {} twice",
        l.polygons + 4 * (p.polygon(0).len() - 1),
        p.polygon(0)[0]
    )
);

#[test]
fn a_cell_run_clockwise() {
    // One cell, the outline's corners: no edge runs along it, and its sides, the outline's
    // pieces, run round the ring the wrong way.
    let p = build(&[rect(50.0, 20.0)], 500.0, 0);
    let mut b = p.to_bytes();
    let l = Layout::of(&b);
    for (k, &v) in p.polygon(0).iter().rev().enumerate() {
        put_u32(&mut b, l.polygons + 4 * k, v);
    }
    assert_eq!(
        Pattern::from_bytes(&b).unwrap_err().to_string(),
        format!(
            "{PREFIX} {}, the outline's pieces reach corner 3 of the outline where corner 1 \
             comes next",
            l.polygons
        )
    );
}

#[test]
fn cells_that_do_not_cover_the_outline() {
    // A surface node moved off the outline: its two cells grow by a sliver outside.
    let p = small();
    let mut b = p.to_bytes();
    let l = Layout::of(&b);
    let n = (0..p.node_count() as u32)
        .find(|&n| p.is_surface(n) && p.node(n).y == 0.0)
        .unwrap();
    put_f64(&mut b, l.nodes + 16 * n as usize + 8, -5.0);
    let e = Pattern::from_bytes(&b).unwrap_err().to_string();
    let start = format!("{PREFIX} {}, the cells' areas sum to ", l.polygons);
    assert!(e.starts_with(&start), "{e}");
    assert!(e.ends_with(", the outline's area is 50000"), "{e}");
}

refuses!(
    an_edge_naming_a_node_out_of_range,
    |b, l, _| put_u32(b, l.edges + 16 * 2 + 4, l.node_count as u32),
    |l: &Layout, p: &Pattern| format!(
        "{PREFIX} {}, edge 2 names node [{}, {}]; there are {}",
        l.edges + 32,
        p.edges()[2].nodes[0],
        l.node_count,
        l.node_count
    )
);
refuses!(
    an_edge_between_a_cell_and_itself,
    |b, l, p| put_u32(b, l.edges + 16 * 2 + 12, p.edges()[2].cells[0]),
    |l: &Layout, p: &Pattern| format!(
        "{PREFIX} {}, edge 2 joins nodes {:?} between cells {:?}: each pair must be two",
        l.edges + 32,
        p.edges()[2].nodes,
        [p.edges()[2].cells[0]; 2]
    )
);
refuses!(
    an_edge_of_zero_length,
    |b, l, p| {
        let [a, z] = p.edges()[2].nodes.map(|n| l.nodes + 16 * n as usize);
        b.copy_within(a..a + 16, z);
    },
    |l: &Layout, p: &Pattern| format!(
        "{PREFIX} {}, edge 2's nodes {:?} are at the same point",
        l.edges + 32,
        p.edges()[2].nodes
    )
);
refuses!(
    an_edge_with_its_cells_swapped,
    |b, l, p| {
        let [left, right] = p.edges()[2].cells;
        put_u32(b, l.edges + 16 * 2 + 8, right);
        put_u32(b, l.edges + 16 * 2 + 12, left);
    },
    |l: &Layout, p: &Pattern| {
        let e = p.edges()[2];
        let c = e.cells[0].min(e.cells[1]);
        let [a, z] = if c == e.cells[1] {
            e.nodes
        } else {
            [e.nodes[1], e.nodes[0]]
        };
        format!(
            "{PREFIX} {}, edge 2 is not a side of cell {c}'s polygon (from node {a} to node {z})",
            l.edges + 32
        )
    }
);

const SCENARIO: &str = r#"{"outline": [[0,0],[200,0],[200,100],[0,100]], "cell_size": 9,
 "seed": 7, "material": {"alpha": 2, "beta": 0.2, "gamma": 1}, "anchors": [[5,5]],
 "actions": [{"strike": {"point": [100,99], "direction": [0,-1], "reach": null}},
             {"steps": 30}, {"seek": 50.0}]}"#;

#[test]
fn the_cli_bakes_a_scenarios_pattern() {
    let input = scratch_file("baked", "wall.json", SCENARIO);
    let out = scratch_file("baked", "wall.kpat", "");
    let (code, stdout, stderr) = kiretsu(&["bake", &input, "--out", &out]);
    assert_eq!((code, stdout.as_str()), (0, ""), "{stderr}");
    let scenario = kiretsu::scenario::Scenario::from_json(SCENARIO).unwrap();
    let built = scenario.build().unwrap();
    let bytes = std::fs::read(&out).unwrap();
    assert!(bytes == built.pattern().to_bytes());
    // The scenario run over the baked pattern ends where `simulate` does.
    let mut f =
        Fracture::from_pattern(Pattern::from_bytes(&bytes).unwrap(), &scenario.options()).unwrap();
    for i in 0..scenario.actions.len() {
        scenario.apply(&mut f, i).unwrap();
    }
    let (_, simulated, _) = kiretsu(&["simulate", &input]);
    assert_eq!(state_json(&f), simulated.trim_end());
    let bad = scratch_file(
        "baked",
        "bad.json",
        r#"{"outline": [[0,0],[1,0]], "cell_size": 1}"#,
    );
    for (args, exit, needle) in [
        (vec!["bake", &input], 2, "bake needs --out FILE.kpat"),
        (vec!["bake", &bad, "--out", &out], 1, "at least 3 points"),
        (
            vec!["bake", &input, "--out", "/nonexistent/x.kpat"],
            1,
            "cannot write",
        ),
    ] {
        let (code, _, stderr) = kiretsu(&args);
        assert_eq!(code, exit, "{args:?}: {stderr}");
        assert!(stderr.contains(needle), "{stderr}");
    }
}

#[test]
fn a_hole_moved_out_of_its_outline() {
    let p = &shapes()[7];
    let pattern = build(&p.1, p.2, 0);
    let mut b = pattern.to_bytes();
    let l = Layout::of(&b);
    // The first hole's points start after the outer ring's four.
    for k in 0..4 {
        let at = l.outline + 16 * (4 + k);
        let x = f64_at(&b, at);
        put_f64(&mut b, at, x + 1000.0);
    }
    assert_eq!(
        Pattern::from_bytes(&b).unwrap_err().to_string(),
        format!(
            "{PREFIX} {}, the outline: hole 1 is not inside the outer ring",
            l.outline
        )
    );
}
