//! What a game asks of the API (issue 17, item 2): strikes that land on the surface, where
//! physics contacts are; fragments that say which body they left and which strike broke
//! them off; the cell and body at a point; strikes on a piece the game has moved; anchors
//! along a wall's foot.
// Native only: `wasm-pack test` builds every test target for wasm32, where the
// browser tests live in tests/wasm.rs.
#![cfg(not(target_arch = "wasm32"))]
mod common;

use common::*;
use glam::DVec2;
use kiretsu::scenario::{state_json, Scenario};
use kiretsu::{Anchor, Error, EventKind, Fracture, Model, Options, SURFACE_TOLERANCE};

const CELL: f64 = 12.0;

fn options(model: Model) -> Options {
    Options {
        cell_size: CELL,
        seed: 7,
        model,
        step_size: 4.0,
        ..Options::default()
    }
}

fn wall(model: Model) -> Fracture {
    Fracture::new(&rect(400.0, 200.0), &options(model)).unwrap()
}

/// The nearest point to `p` of the 400 × 200 wall's outline.
fn on_wall(p: [f64; 2]) -> [f64; 2] {
    let [x, y] = [p[0].clamp(0.0, 400.0), p[1].clamp(0.0, 200.0)];
    if (x, y) != (p[0], p[1]) {
        return [x, y]; // outside: clamped onto the outline
    }
    p
}

#[test]
fn a_strike_on_the_outline_or_just_outside_lands_at_the_nearest_surface_point() {
    let slack = SURFACE_TOLERANCE * CELL;
    assert_eq!(slack, 6.0);
    for model in [Model::Nodes, Model::BreakPoints] {
        // The issue's case: the top edge of a 0..200-high wall, struck downward.
        let mut f = wall(model);
        f.strike([200.0, 200.0], [0.0, -1.0], None).unwrap();
        f.propagate(300.0).unwrap();
        assert!(
            f.body_count() > 1,
            "{model:?}: the top edge's strike broke nothing"
        );
        for point in [
            [200.0, 200.0],
            [0.0, 100.0],
            [400.0, 100.0],
            [200.0, 0.0],
            [0.0, 0.0],
            [400.0, 200.0],
            [200.0, 205.9],
            [-5.9, 100.0],
            [404.0, -4.0],
        ] {
            let surface = on_wall(point);
            let (mut a, mut b) = (wall(model), wall(model));
            a.strike(point, [0.3, -1.0], Some(80.0)).unwrap();
            b.strike(surface, [0.3, -1.0], Some(80.0)).unwrap();
            assert_eq!(
                a.strikes()[0].point,
                DVec2::from(surface),
                "{model:?} {point:?}"
            );
            assert_eq!(a.cell_at(point), b.cell_at(surface), "{model:?} {point:?}");
            a.propagate(60.0).unwrap();
            b.propagate(60.0).unwrap();
            // Exactly the strike at the surface point.
            assert!(state_json(&a) == state_json(&b), "{model:?} {point:?}");
            assert!(!a.cracked_edges().is_empty(), "{model:?} {point:?}");
        }
        // Farther out: the error it always was, and nothing changes.
        let mut f = wall(model);
        let before = state_json(&f);
        for (point, text) in [
            (
                [200.0, 206.5],
                "the strike point (200, 206.5) is outside the object",
            ),
            (
                [-7.0, 100.0],
                "the strike point (-7, 100) is outside the object",
            ),
            (
                [405.0, -5.0],
                "the strike point (405, -5) is outside the object",
            ),
        ] {
            let e = f.strike(point, [0.0, -1.0], None).unwrap_err();
            assert_eq!(e.to_string(), text);
            assert_eq!(f.cell_at(point), None);
        }
        assert!(state_json(&f) == before);
    }
}

#[test]
fn a_strike_on_a_holes_rim_lands_there_but_one_inside_the_hole_is_a_miss() {
    let rings = [
        rect(400.0, 200.0),
        vec![[150.0, 50.0], [250.0, 50.0], [250.0, 150.0], [150.0, 150.0]],
    ];
    let mut f = Fracture::new(&rings[..], &options(Model::BreakPoints)).unwrap();
    let before = state_json(&f);
    for (point, text) in [
        (
            [200.0, 51.0],
            "the strike point (200, 51) is outside the object",
        ),
        (
            [200.0, 100.0],
            "the strike point (200, 100) is outside the object",
        ),
    ] {
        let e = f.strike(point, [0.0, -1.0], None).unwrap_err();
        assert_eq!(e.to_string(), text);
    }
    assert!(state_json(&f) == before);
    // On the hole's top rim, struck upward: cracks run into the material above it.
    f.strike([200.0, 150.0], [0.0, 1.0], Some(40.0)).unwrap();
    f.propagate(60.0).unwrap();
    let p = f.pattern();
    let cracked = f.cracked_edges();
    assert!(!cracked.is_empty());
    for e in cracked {
        let [a, b] = p.edges()[e as usize].nodes.map(|n| p.node(n));
        assert!(
            a.y >= 150.0 - 1e-9 && b.y >= 150.0 - 1e-9,
            "edge {e} below the rim"
        );
    }
}

#[test]
fn the_cell_and_body_at_a_point_are_those_a_strike_there_hits() {
    let mut f = wall(Model::BreakPoints);
    f.strike([200.0, 199.0], [0.0, -1.0], None).unwrap();
    f.propagate(400.0).unwrap();
    assert!(f.body_count() > 20);
    let p = f.pattern();
    for c in (0..p.cells().len() as u32).step_by(7) {
        let centroid = p.cells()[c as usize].centroid.into();
        assert_eq!(f.cell_at(centroid), Some(c));
        assert_eq!(f.body_at(centroid), Some(f.cell_body(c)));
    }
    assert_eq!(f.body_at([200.0, 250.0]), None);
    assert_eq!(f.body_at([f64::INFINITY, 0.0]), None);
    // A strike at a point goes to the body there.
    let at = [200.0, 200.0];
    let body = f.body_at(at).unwrap();
    let k = f.strike(at, [0.0, -1.0], None).unwrap();
    assert_eq!(f.strikes()[k as usize].body, body);
}

/// The cells of each body at time `t` of a twin of `f`'s strikes (seeking a copy).
fn bodies_at(f: &Fracture, t: f64) -> Vec<Vec<u32>> {
    let mut twin = f.clone();
    twin.seek(t).unwrap();
    twin.bodies().into_iter().map(|b| b.cells).collect()
}

#[test]
fn a_detached_fragment_names_the_body_it_left_and_the_strike_that_broke_it_off() {
    for model in [Model::Nodes, Model::BreakPoints] {
        let foot = Anchor::Polyline(vec![[0.0, 0.0], [400.0, 0.0]]);
        let o = Options {
            anchors: vec![foot],
            ..options(model)
        };
        let mut f = Fracture::new(&rect(400.0, 200.0), &o).unwrap();
        // Two strikes far apart, the second later: each breaks pieces off its own side.
        f.strike([80.0, 200.0], [0.0, -1.0], Some(90.0)).unwrap();
        f.propagate(40.0).unwrap();
        f.strike([320.0, 200.0], [0.0, -1.0], Some(90.0)).unwrap();
        let mut fragments = Vec::new();
        for _ in 0..60 {
            f.step();
            for ev in f.drain_events().to_vec() {
                if let EventKind::FragmentDetached { body, parent, .. } = ev.kind {
                    // One call after the frame gives the parent's new area and centroid.
                    let now = f.body(parent).expect("the parent exists");
                    assert_eq!(Some(&now), f.bodies().get(parent as usize));
                    assert!(f.body(body).is_some() && !f.body(body).unwrap().main);
                    fragments.push(ev);
                }
            }
        }
        assert!(
            fragments.len() > 4,
            "{model:?}: {} fragments",
            fragments.len()
        );
        let (mut left, mut right) = (0, 0);
        for ev in &fragments {
            let EventKind::FragmentDetached {
                body,
                parent,
                strike,
                ref cells,
                centroid,
                ..
            } = ev.kind
            else {
                unreachable!()
            };
            assert_ne!(body, parent);
            // Just after the split, the fragment and its parent are bodies that hold
            // cells of the body they were a moment before.
            let (before, after) = (bodies_at(&f, ev.time), bodies_at(&f, ev.time.next_up()));
            assert_eq!(&after[body as usize], cells, "{model:?}");
            let whole = before
                .iter()
                .find(|b| b.contains(&cells[0]))
                .expect("the cells had a body");
            for c in cells.iter().chain(&after[parent as usize]) {
                assert!(whole.contains(c), "{model:?}: cell {c} was elsewhere");
            }
            // The strike landed on that body (or the one it came from).
            let s = &f.strikes()[strike as usize];
            assert!(s.time <= ev.time);
            assert!(bodies_at(&f, s.time)[s.body as usize].contains(&cells[0]));
            // Each side's pieces are its own strike's.
            if centroid.x < 150.0 {
                assert_eq!(strike, 0, "{model:?}: a left piece at {centroid}");
                left += 1;
            } else if centroid.x > 250.0 {
                assert_eq!(strike, 1, "{model:?}: a right piece at {centroid}");
                right += 1;
            }
        }
        assert!(
            left > 0 && right > 0,
            "{model:?}: {left} left, {right} right"
        );
        // The state JSON carries them.
        let json = state_json(&f);
        assert!(json.contains(r#""kind":"fragment_detached","time""#));
        assert!(
            json.contains(r#","parent":0,"strike":1,"cells":["#),
            "{model:?}"
        );
    }
}

/// Where the renderer draws `p` of a body turned by `angle` about `centre`, moved by `offset`.
fn moved(p: DVec2, centre: DVec2, offset: DVec2, angle: f64) -> DVec2 {
    DVec2::from_angle(angle).rotate(p - centre) + centre + offset
}

/// A low wall anchored at its left end, cut through in the middle so that its right half
/// falls off as a piece of many cells; returns it and the piece.
fn with_a_piece() -> (Fracture, u32) {
    let o = Options {
        anchors: vec![[5.0, 5.0].into()],
        // Bridson's pattern of this seed: the cut leaves its right half whole.
        sampler: kiretsu::Sampler::Bridson,
        ..options(Model::BreakPoints)
    };
    let mut f = Fracture::new(&rect(400.0, 60.0), &o).unwrap();
    f.strike([200.0, 60.0], [0.0, -1.0], Some(70.0)).unwrap();
    f.propagate(400.0).unwrap();
    let piece = f
        .bodies()
        .iter()
        .enumerate()
        .filter(|(_, b)| !b.main)
        .max_by_key(|(_, b)| b.cells.len())
        .map(|(i, _)| i as u32)
        .expect("a fragment");
    assert!(f.bodies()[piece as usize].cells.len() >= 20);
    (f, piece)
}

#[test]
fn a_strike_on_a_moved_piece_lands_where_the_piece_is_drawn() {
    let (f, piece) = with_a_piece();
    let info = f.body(piece).unwrap();
    let (offset, angle) = (DVec2::new(37.5, -80.25), 0.7);
    let direction = DVec2::new(0.2, -1.0);
    for &c in &info.cells {
        let p = f.pattern().cells()[c as usize].centroid;
        let world = moved(p, info.centroid, offset, angle);
        let turned = DVec2::from_angle(angle).rotate(direction);
        let (mut a, mut b) = (f.clone(), f.clone());
        let k = a
            .strike_moved(
                piece,
                offset.into(),
                angle,
                world.into(),
                turned.into(),
                None,
            )
            .unwrap();
        b.strike(p.into(), direction.into(), None).unwrap();
        let (sa, sb) = (&a.strikes()[k as usize], &b.strikes()[k as usize]);
        assert_eq!(sa.body, piece);
        assert_eq!(sa.root, sb.root, "cell {c}");
        assert!(sa.point.distance(p) < 1e-9, "{} vs {p}", sa.point);
        assert!(sa.direction.distance(sb.direction) < 1e-12);
    }
    // Unmoved, it is exactly an ordinary strike.
    let p = f.pattern().cells()[info.cells[0] as usize].centroid;
    let (mut a, mut b) = (f.clone(), f.clone());
    a.strike_moved(piece, [0.0, 0.0], 0.0, p.into(), [0.0, -1.0], None)
        .unwrap();
    b.strike(p.into(), [0.0, -1.0], None).unwrap();
    a.propagate(100.0).unwrap();
    b.propagate(100.0).unwrap();
    assert!(state_json(&a) == state_json(&b));
}

#[test]
fn a_contact_on_a_moved_pieces_rim_strikes_that_piece_not_its_neighbour() {
    let (f, piece) = with_a_piece();
    let info = f.body(piece).unwrap();
    let p = f.pattern();
    // A point just off the piece's rim, over a cell of another body: where a ball
    // touching the moved piece reports its contact.
    let mut tried = 0;
    for &c in &info.cells {
        for &e in p.cell_edges(c) {
            let [x, y] = p.edges()[e as usize].cells;
            let other = if x == c { y } else { x };
            if f.cell_body(other) == piece {
                continue;
            }
            let [n0, n1] = p.edges()[e as usize].nodes;
            let mid = (p.node(n0) + p.node(n1)) * 0.5;
            let out = (p.cells()[other as usize].centroid - mid).normalize();
            let rim = mid + out * (0.3 * CELL);
            let Some(neighbour) = f.body_at(rim.into()) else {
                continue;
            };
            assert_ne!(neighbour, piece);
            let (offset, angle) = (DVec2::new(-20.0, 55.0), -1.1);
            let world = moved(rim, info.centroid, offset, angle);
            let mut g = f.clone();
            let k = g
                .strike_moved(piece, offset.into(), angle, world.into(), [0.0, -1.0], None)
                .unwrap();
            assert_eq!(g.strikes()[k as usize].body, piece);
            tried += 1;
        }
    }
    assert!(tried > 0);
}

#[test]
fn a_strike_off_the_moved_piece_or_on_no_piece_is_refused_and_changes_nothing() {
    let (mut f, piece) = with_a_piece();
    let before = state_json(&f);
    let centroid = f.body(piece).unwrap().centroid;
    let far = moved(centroid + DVec2::new(0.0, 80.0), centroid, DVec2::ZERO, 0.0);
    let count = f.body_count();
    let cases: [(Result<u32, Error>, String); 5] = [
        (
            f.strike_moved(piece, [0.0, 0.0], 0.0, far.into(), [0.0, -1.0], None),
            format!(
                "the strike point ({}, {}) is not on body {piece} where its transform puts it",
                far.x, far.y
            ),
        ),
        (
            f.strike_moved(count as u32, [0.0, 0.0], 0.0, [1.0, 1.0], [0.0, -1.0], None),
            format!(
                "body {count} does not exist: there are {count} bodies now (ids 0 to {})",
                count - 1
            ),
        ),
        (
            f.strike_moved(piece, [f64::NAN, 0.0], 0.0, [1.0, 1.0], [0.0, -1.0], None),
            "transform dx is not a finite number".into(),
        ),
        (
            f.strike_moved(
                piece,
                [0.0, 0.0],
                f64::INFINITY,
                [1.0, 1.0],
                [0.0, -1.0],
                None,
            ),
            "transform angle is not a finite number".into(),
        ),
        (
            f.strike_moved(piece, [0.0, 0.0], 0.5, centroid.into(), [0.0, 0.0], None),
            "the strike direction must be a non-zero, finite vector".into(),
        ),
    ];
    for (result, text) in cases {
        assert_eq!(result.unwrap_err().to_string(), text);
    }
    assert!(state_json(&f) == before);
}

#[test]
fn a_polyline_anchor_along_the_foot_anchors_every_cell_there() {
    let foot = Anchor::Polyline(vec![[0.0, 0.0], [400.0, 0.0]]);
    let o = Options {
        anchors: vec![foot],
        ..options(Model::BreakPoints)
    };
    let mut f = Fracture::new(&rect(400.0, 200.0), &o).unwrap();
    let p = f.pattern().clone();
    let lowest = |c: u32| {
        p.polygon(c)
            .iter()
            .map(|&k| p.points()[k as usize].y)
            .fold(f64::INFINITY, f64::min)
    };
    let mut foot_cells = 0;
    for c in 0..p.cells().len() as u32 {
        assert_eq!(f.is_anchored(c), lowest(c) == 0.0, "cell {c}");
        foot_cells += usize::from(lowest(c) == 0.0);
    }
    assert!(
        foot_cells as f64 > 400.0 / (2.0 * CELL),
        "{foot_cells} cells on the foot"
    );
    // A shattering leaves the main body on the foot.
    f.strike([200.0, 200.0], [0.0, -1.0], None).unwrap();
    f.propagate(1000.0).unwrap();
    let main = f.bodies().into_iter().find(|b| b.main).unwrap();
    assert!(main.cells.iter().any(|&c| f.is_anchored(c)));
    // The point form is as it was: the cell under the point.
    let point = Options {
        anchors: vec![[200.0, 2.0].into()],
        ..options(Model::BreakPoints)
    };
    let g = Fracture::new(&rect(400.0, 200.0), &point).unwrap();
    let c = p.cell_at(DVec2::new(200.0, 2.0)).unwrap();
    assert!((0..p.cells().len() as u32).all(|d| g.is_anchored(d) == (d == c)));
}

#[test]
fn scenarios_take_point_and_polyline_anchors_and_both_names_of_the_step_size() {
    let text = |anchors: &str, step: &str| {
        format!(
            r#"{{"outline": [[0,0],[400,0],[400,200],[0,200]], "cell_size": 12, {step},
            "anchors": {anchors}, "actions": [{{"strike": {{"point": [200, 200],
            "direction": [0, -1]}}}}, {{"steps": 100}}]}}"#
        )
    };
    let foot = Scenario::from_json(&text(
        r#"[[200, 2], [[0, 0], [400, 0]]]"#,
        r#""step_size": 4"#,
    ))
    .unwrap();
    let old =
        Scenario::from_json(&text(r#"[[200, 2], [[0, 0], [400, 0]]]"#, r#""step": 4"#)).unwrap();
    assert_eq!(foot, old, "`step` is read as `step_size`");
    let f = foot.run().unwrap();
    assert!(f.body_count() > 1);
    assert_eq!(f.step_size(), 4.0);
    assert!(f.anchors().len() == 2 && f.is_anchored(f.cell_at([200.0, 2.0]).unwrap()));
    // Written back, the scenario names the step size once, by its name.
    let json = serde_json::to_string(&foot).unwrap();
    assert!(
        json.contains(r#""step_size":4.0"#) && !json.contains(r#""step":"#),
        "{json}"
    );
    assert!(
        json.contains(r#""anchors":[[200.0,2.0],[[0.0,0.0],[400.0,0.0]]]"#),
        "{json}"
    );
    assert_eq!(Scenario::from_json(&json).unwrap(), foot);
}
