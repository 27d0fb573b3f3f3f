//! The JavaScript-facing API (`src/wasm.rs`), run in headless Chromium:
//! `wasm-pack test --headless --chrome crate` (scripts/test-wasm.sh).
//!
//! Every method is called through the same Rust functions the JS glue calls, with JS
//! values made here; the JS-level behaviour (thrown `Error`s, `Symbol.dispose`, the
//! object surviving a caught error) is checked again from JS by `tests/wasm/*.test.mjs`.
#![cfg(target_arch = "wasm32")]

use js_sys::{Array, Float64Array, Object, Reflect, Uint32Array, Uint8Array};
use kiretsu::wasm::Fracture;
use wasm_bindgen::{JsCast, JsError, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

const SLAB: [f64; 8] = [0.0, 0.0, 400.0, 0.0, 400.0, 200.0, 0.0, 200.0];

fn flat(points: &[f64]) -> JsValue {
    Float64Array::from(points).into()
}

fn pairs(points: &[f64]) -> JsValue {
    points
        .chunks(2)
        .map(|p| JsValue::from(Array::of2(&p[0].into(), &p[1].into())))
        .collect::<Array>()
        .into()
}

fn obj(fields: &[(&str, JsValue)]) -> JsValue {
    let o = Object::new();
    for (k, v) in fields {
        Reflect::set(&o, &JsValue::from_str(k), v).unwrap();
    }
    o.into()
}

fn get(o: &JsValue, key: &str) -> JsValue {
    Reflect::get(o, &JsValue::from_str(key)).unwrap()
}

fn message(e: JsError) -> String {
    let v: JsValue = e.into();
    v.dyn_into::<js_sys::Error>()
        .expect("a JS Error")
        .message()
        .into()
}

fn slab() -> Fracture {
    let opts = obj(&[("cellSize", 20.0.into()), ("seed", 7.0.into())]);
    Fracture::new(flat(&SLAB), Some(opts)).expect("the slab builds")
}

/// Builds with `options` and returns the error message.
fn build_error(outline: JsValue, options: JsValue) -> String {
    match Fracture::new(outline, Some(options)) {
        Ok(_) => panic!("expected an error"),
        Err(e) => message(e),
    }
}

#[wasm_bindgen_test]
fn builds_from_a_float64array_or_pairs_with_the_same_result() {
    let a = slab();
    let opts = obj(&[("cellSize", 20.0.into()), ("seed", 7.0.into())]);
    let b = Fracture::new(pairs(&SLAB), Some(opts)).unwrap();
    assert_eq!(a.state_json(), b.state_json());
    assert!(a.cell_count() > 100);
    assert!(a.node_count() > a.cell_count());
    assert!(a.edge_count() > a.node_count());
    assert_eq!(a.body_count(), 1);
    assert_eq!(a.time(), 0.0);
    assert_eq!(a.step_size(), 4.0);
    assert_eq!(a.tip_count(), 0);
}

#[wasm_bindgen_test]
fn options_default_when_absent_and_are_read_when_given() {
    let d = Fracture::new(flat(&SLAB), None).unwrap();
    let n = Fracture::new(flat(&SLAB), Some(JsValue::NULL)).unwrap();
    let e = Fracture::new(flat(&SLAB), Some(obj(&[]))).unwrap();
    assert_eq!(d.state_json(), n.state_json());
    assert_eq!(d.state_json(), e.state_json());
    let all = obj(&[
        ("cellSize", 25.0.into()),
        ("seed", 3.0.into()),
        ("alpha", 2.0.into()),
        ("beta", 0.2.into()),
        ("gamma", 1.5.into()),
        ("model", "nodes".into()),
        ("stepSize", 2.5.into()),
        ("anchors", pairs(&[200.0, 5.0])),
    ]);
    let mut f = Fracture::new(flat(&SLAB), Some(all)).unwrap();
    assert_eq!(f.step_size(), 2.5);
    f.strike(200.0, 195.0, 0.0, -1.0, None).unwrap();
    f.propagate(60.0).unwrap();
    assert_eq!(f.tip_count(), 0, "the node model has no tips");
    assert!(f.crack_segments().length() > 0);
    let anchors = obj(&[("anchors", flat(&[200.0, 5.0, 10.0, 10.0]))]);
    Fracture::new(flat(&SLAB), Some(anchors)).unwrap();
}

#[wasm_bindgen_test]
fn bad_inputs_throw_errors_that_name_the_problem() {
    let cases: Vec<(JsValue, JsValue, &str)> = vec![
        (flat(&SLAB[..5]), obj(&[]), "odd length"),
        (flat(&SLAB[..4]), obj(&[]), "at least 3 points"),
        ("square".into(), obj(&[]), "outline must be"),
        (with_junk(pairs(&SLAB)), obj(&[]), "outline point 4"),
        (
            flat(&[0.0, 0.0, 10.0, 10.0, 10.0, 0.0, 0.0, 10.0]),
            obj(&[]),
            "intersects itself",
        ),
        (flat(&SLAB), "big".into(), "options must be an object"),
        (
            flat(&SLAB),
            obj(&[("cellsize", 5.0.into())]),
            "unknown option \"cellsize\"",
        ),
        (
            flat(&SLAB),
            obj(&[("cellSize", "20".into())]),
            "cellSize must be a number",
        ),
        (
            flat(&SLAB),
            obj(&[("cellSize", (-1.0).into())]),
            "cell size",
        ),
        (flat(&SLAB), obj(&[("cellSize", 0.01.into())]), "too small"),
        (
            flat(&SLAB),
            obj(&[("seed", 1.5.into())]),
            "seed must be an integer",
        ),
        (
            flat(&SLAB),
            obj(&[("seed", (-1.0).into())]),
            "seed must be an integer",
        ),
        (
            flat(&SLAB),
            obj(&[("alpha", 0.0.into())]),
            "alpha must be a positive",
        ),
        (flat(&SLAB), obj(&[("gamma", f64::NAN.into())]), "gamma"),
        (
            flat(&SLAB),
            obj(&[("model", "fast".into())]),
            "model must be",
        ),
        (flat(&SLAB), obj(&[("stepSize", 0.0.into())]), "step size"),
        (flat(&SLAB), obj(&[("step", 0.0.into())]), "step size"),
        (
            flat(&SLAB),
            obj(&[("anchors", pairs(&[900.0, 5.0]))]),
            "anchor 0",
        ),
        (flat(&SLAB), obj(&[("anchors", flat(&[1.0]))]), "anchors"),
    ];
    for (outline, options, expected) in cases {
        let m = build_error(outline, options);
        assert!(m.contains(expected), "{m:?} should contain {expected:?}");
    }
}

/// `points` with a string appended.
fn with_junk(points: JsValue) -> JsValue {
    points.unchecked_ref::<Array>().push(&"x".into());
    points
}

#[wasm_bindgen_test]
fn a_caught_error_leaves_the_object_unchanged_and_working() {
    let mut f = slab();
    f.strike(200.0, 195.0, 0.0, -1.0, Some(80.0)).unwrap();
    for _ in 0..5 {
        f.step();
    }
    let before = f.state_json();
    let errors = [
        f.strike(900.0, 0.0, 0.0, -1.0, None).map(|_| ()),
        f.strike(f64::NAN, 10.0, 0.0, -1.0, None).map(|_| ()),
        f.strike(200.0, 100.0, 0.0, 0.0, None).map(|_| ()),
        f.strike(200.0, 100.0, 0.0, -1.0, Some(-3.0)).map(|_| ()),
        f.strike(200.0, 100.0, 0.0, -1.0, Some(f64::NAN))
            .map(|_| ()),
        f.propagate(-1.0),
        f.propagate(f64::INFINITY),
        f.seek(-2.0),
        f.seek(f64::NAN),
        f.set_step_size(0.0),
        f.set_step_size(f64::NAN),
        f.set_material(1.0, -1.0, 1.0),
        f.render(0, 10, None).map(|_| ()),
        f.render(100_000, 100_000, None).map(|_| ()),
    ];
    let messages: Vec<String> = errors
        .into_iter()
        .map(|r| message(r.expect_err("an error")))
        .collect();
    for (m, expected) in messages.iter().zip([
        "outside",
        "strike x",
        "direction",
        "reach",
        "reach",
        "propagation distance",
        "propagation distance",
        "seek time",
        "seek time",
        "step",
        "step",
        "beta",
        "pixels",
        "pixels",
    ]) {
        assert!(m.contains(expected), "{m:?} should contain {expected:?}");
    }
    assert_eq!(f.state_json(), before, "nothing changed");
    assert_eq!(f.step_size(), 4.0);
    f.step();
    assert_eq!(f.time(), 24.0);
    assert!(f.strike(100.0, 150.0, 1.0, 0.0, None).is_ok());
}

#[wasm_bindgen_test]
fn time_moves_by_step_propagate_and_seek() {
    let mut f = slab();
    f.strike(200.0, 195.0, 0.0, -1.0, None).unwrap();
    f.step();
    f.step();
    assert_eq!(f.time(), 8.0);
    f.propagate(12.0).unwrap();
    assert_eq!(f.time(), 20.0);
    f.set_step_size(0.5).unwrap();
    assert_eq!(f.step_size(), 0.5);
    f.step();
    assert_eq!(f.time(), 20.5);
    let at = f.state_json();
    f.seek(100.0).unwrap();
    assert_eq!(f.time(), 100.0);
    f.seek(20.5).unwrap();
    assert_eq!(f.state_json(), at, "seeking back shows the earlier state");
    f.set_material(2.0, 0.2, 1.0).unwrap();
    assert_eq!(f.strike(300.0, 100.0, -1.0, 0.0, Some(30.0)).unwrap(), 1);
}

#[wasm_bindgen_test]
fn cell_geometry_views_are_consistent() {
    let mut f = slab();
    let offsets = f.cell_offsets().to_vec();
    let coords = f.cell_coords().to_vec();
    assert_eq!(offsets.len() as u32, f.cell_count() + 1);
    assert_eq!(offsets[0], 0);
    assert_eq!(*offsets.last().unwrap() as usize * 2, coords.len());
    assert!(offsets.windows(2).all(|w| w[1] >= w[0] + 3));
    // The polygons partition the slab: their areas add up to 400 × 200.
    let mut area = 0.0;
    for w in offsets.windows(2) {
        let poly = &coords[w[0] as usize * 2..w[1] as usize * 2];
        let n = poly.len() / 2;
        for i in 0..n {
            let j = (i + 1) % n;
            area += poly[2 * i] * poly[2 * j + 1] - poly[2 * j] * poly[2 * i + 1];
        }
    }
    assert!((area / 2.0 - 80_000.0).abs() < 1e-6, "{area}");
    let b = f.bounds().to_vec();
    assert_eq!(b, vec![0.0, 0.0, 400.0, 200.0]);
    let o = f.outline().to_vec();
    assert_eq!(o.len(), 8);
}

#[wasm_bindgen_test]
fn per_frame_queries_follow_the_cracks() {
    let mut f = slab();
    assert_eq!(f.crack_segments().length(), 0);
    assert_eq!(f.tips().length(), 0);
    assert_eq!(f.cell_bodies().length(), f.cell_count());
    assert_eq!(f.body_main().to_vec(), vec![1]);
    f.strike(200.0, 195.0, 0.0, -1.0, Some(60.0)).unwrap();
    for _ in 0..5 {
        f.step();
    }
    let tips = f.tips().to_vec();
    assert_eq!(tips.len() as u32, 3 * f.tip_count());
    assert!(f.tip_count() > 0);
    assert_eq!(f.active_tip_count(), f.tip_count(), "all still moving");
    assert!(tips.chunks(3).all(|t| t[2] == 1.0));
    let segments = f.crack_segments().to_vec();
    assert_eq!(segments.len() % 4, 0);
    assert!(segments.len() / 4 >= f.tip_count() as usize);
    // Each tip is the end of a partial segment.
    for t in tips.chunks(3) {
        assert!(segments
            .chunks(4)
            .any(|s| (s[2] - t[0]).abs() < 1e-9 && (s[3] - t[1]).abs() < 1e-9));
    }
    f.propagate(200.0).unwrap();
    assert_eq!(f.active_tip_count(), 0, "reach used up");
    assert!(f.tip_count() > 0, "partial cracks remain");
}

#[wasm_bindgen_test]
fn fragments_show_in_bodies_views_and_events() {
    let mut f = slab();
    f.strike(200.0, 195.0, 0.0, -1.0, None).unwrap();
    f.propagate(400.0).unwrap();
    let n = f.body_count();
    assert!(n > 1, "an unlimited strike breaks the slab");
    let bodies = f.bodies();
    assert_eq!(bodies.length(), n);
    let main = f.body_main().to_vec();
    assert_eq!(main.len() as u32, n);
    assert_eq!(main.iter().filter(|&&m| m == 1).count(), 1);
    let cell_bodies = f.cell_bodies().to_vec();
    let mut total = 0.0;
    for (b, body) in bodies.iter().enumerate() {
        let cells: Uint32Array = get(&body, "cells").dyn_into().unwrap();
        assert!(cells.length() > 0);
        for c in cells.to_vec() {
            assert_eq!(cell_bodies[c as usize] as usize, b);
        }
        total += get(&body, "area").as_f64().unwrap();
        let centroid: Array = get(&body, "centroid").dyn_into().unwrap();
        assert_eq!(centroid.length(), 2);
        let is_main = get(&body, "main").as_bool().unwrap();
        assert_eq!(is_main, main[b] == 1);
        let detached = get(&body, "detachedAt");
        assert_eq!(detached.is_null(), is_main);
        if !is_main {
            assert!(detached.as_f64().unwrap() <= f.time());
        }
    }
    assert!((total - 80_000.0).abs() < 1e-6);

    let events = f.drain_events();
    assert!(events.length() > 0);
    let mut kinds = std::collections::BTreeMap::new();
    let mut last = 0.0;
    for ev in events.iter() {
        let kind = get(&ev, "kind").as_string().unwrap();
        let time = get(&ev, "time").as_f64().unwrap();
        assert!(time >= last);
        last = time;
        match kind.as_str() {
            "node_reached" => {
                assert!(get(&ev, "node").as_f64().is_some());
                assert_eq!(get(&ev, "strike").as_f64(), Some(0.0));
                assert_eq!(get(&ev, "pos").unchecked_into::<Array>().length(), 2);
            }
            "edge_cracked" => {
                assert!(get(&ev, "edge").as_f64().is_some());
                assert_eq!(get(&ev, "point").unchecked_into::<Array>().length(), 2);
            }
            "fragment_detached" => {
                assert!(get(&ev, "body").as_f64().unwrap() < n as f64);
                assert!(get(&ev, "cells").dyn_into::<Uint32Array>().is_ok());
                assert!(get(&ev, "area").as_f64().unwrap() > 0.0);
                assert_eq!(get(&ev, "centroid").unchecked_into::<Array>().length(), 2);
            }
            other => panic!("unknown event kind {other}"),
        }
        *kinds.entry(kind).or_insert(0) += 1;
    }
    assert_eq!(kinds.len(), 3, "{kinds:?}");
    assert_eq!(kinds["fragment_detached"], n - 1);
    assert_eq!(f.drain_events().length(), 0, "drained");
    assert_eq!(
        f.crack_segments().length() / 4,
        kinds["edge_cracked"] + partial_count(&f)
    );
}

fn partial_count(f: &Fracture) -> u32 {
    let state: serde_json::Value = serde_json::from_str(&f.state_json()).unwrap();
    state["edges"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|e| e["cracked_at"].is_null())
        .map(|e| {
            e["front"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|x| x.as_f64().unwrap() > 0.0)
                .count() as u32
        })
        .sum()
}

#[wasm_bindgen_test]
fn state_json_is_the_cli_format() {
    let mut f = slab();
    f.strike(200.0, 195.0, 0.0, -1.0, Some(50.0)).unwrap();
    f.propagate(30.0).unwrap();
    let ours = f.state_json();
    let scenario = kiretsu::scenario::Scenario::from_json(
        r#"{"outline": [[0,0],[400,0],[400,200],[0,200]], "cell_size": 20, "seed": 7,
            "actions": [{"strike": {"point": [200, 195], "direction": [0, -1], "reach": 50}},
                        {"propagate": 30}]}"#,
    )
    .unwrap();
    let cli = kiretsu::scenario::state_json(&scenario.run().unwrap());
    assert_eq!(ours, cli);
    let v: serde_json::Value = serde_json::from_str(&ours).unwrap();
    assert_eq!(v["time"], 30.0);
}

#[wasm_bindgen_test]
fn views_look_into_wasm_memory_until_the_next_call() {
    let mut f = slab();
    f.strike(200.0, 195.0, 0.0, -1.0, None).unwrap();
    f.propagate(20.0).unwrap();
    let view = f.crack_segments();
    let memory: js_sys::WebAssembly::Memory = wasm_bindgen::memory().unchecked_into();
    assert!(
        JsValue::from(view.buffer()) == memory.buffer(),
        "a view, not a copy"
    );
    let copy = view.to_vec();
    assert_eq!(
        f.crack_segments().to_vec(),
        copy,
        "same state, same contents"
    );
}

#[wasm_bindgen_test]
fn render_fills_an_rgba_picture() {
    let mut f = slab();
    f.strike(200.0, 195.0, 0.0, -1.0, None).unwrap();
    f.propagate(80.0).unwrap();
    let view = f.render(160, 90, None).unwrap();
    assert!(JsValue::from(&view).is_instance_of::<js_sys::Uint8ClampedArray>());
    let px = view.to_vec();
    assert_eq!(px.len(), 160 * 90 * 4);
    assert!(px.chunks(4).all(|p| p[3] == 255), "opaque");
    let centre = (45 * 160 + 80) * 4;
    assert!(
        px[centre + 1] > px[centre + 2],
        "greenish middle: {:?}",
        &px[centre..centre + 4]
    );
    let again = f.render(160, 90, None).unwrap().to_vec();
    assert_eq!(px, again, "deterministic");
    assert_eq!(
        f.render(32, 32, None).unwrap().length(),
        32 * 32 * 4,
        "resizes"
    );
}

#[wasm_bindgen_test]
fn views_kept_between_frames_match_a_fresh_object_through_seeks_and_strikes() {
    type Act = fn(&mut Fracture);
    let acts: [Act; 8] = [
        |f| {
            f.strike(200.0, 195.0, 0.0, -1.0, None).unwrap();
        },
        |f| f.step(),
        |f| f.propagate(37.5).unwrap(),
        |f| f.seek(12.0).unwrap(),
        |f| {
            f.strike(50.0, 100.0, 1.0, 0.0, Some(90.0)).unwrap();
        },
        |f| f.propagate(60.0).unwrap(),
        |f| f.seek(200.0).unwrap(),
        |f| f.seek(80.0).unwrap(),
    ];
    // `None` is a step; every operation is logged and replayed on a fresh object that is
    // never queried in between.
    let mut log: Vec<Option<usize>> = Vec::new();
    let mut watched = slab();
    for (i, act) in acts.iter().enumerate() {
        act(&mut watched);
        log.push(Some(i));
        for _ in 0..3 {
            watched.step();
            log.push(None);
            // Views are copied on the JS side before Rust allocates (see `views` below).
            let seen = Float64Array::new(&watched.crack_segments()).to_vec();
            let mut fresh = slab();
            for op in &log {
                match op {
                    Some(k) => acts[*k](&mut fresh),
                    None => fresh.step(),
                }
            }
            assert_eq!(fresh.time(), watched.time());
            let now = Float64Array::new(&fresh.crack_segments()).to_vec();
            assert_eq!(now, seen, "after action {i}");
            let views = |f: &mut Fracture| {
                // Copied on the JS side first: a Rust copy allocates, which may grow the
                // memory under the views it has yet to read.
                let edges = Uint32Array::new(&f.crack_edges());
                let bodies = Uint32Array::new(&f.crack_bodies());
                let cells = Uint32Array::new(&f.cell_bodies());
                let main = Uint8Array::new(&f.body_main());
                let tips = Float64Array::new(&f.tips());
                (
                    edges.to_vec(),
                    bodies.to_vec(),
                    cells.to_vec(),
                    main.to_vec(),
                    tips.to_vec(),
                )
            };
            assert_eq!(views(&mut fresh), views(&mut watched), "after action {i}");
        }
    }
}

#[wasm_bindgen_test]
fn frames_rendered_in_a_sequence_equal_a_fresh_render() {
    let mut f = slab();
    f.strike(200.0, 195.0, 0.0, -1.0, None).unwrap();
    let times = [10.0, 30.0, 60.0, 20.0, 90.0, 200.0];
    for (i, &t) in times.iter().enumerate() {
        if i == 3 {
            f.strike(60.0, 100.0, 1.0, 0.0, Some(50.0)).unwrap();
        }
        f.seek(t).unwrap();
        let kept = f.render(200, 100, None).unwrap().to_vec();
        let mut fresh = slab();
        fresh.strike(200.0, 195.0, 0.0, -1.0, None).unwrap();
        for &u in &times[..i.min(3)] {
            fresh.seek(u).unwrap();
        }
        if i >= 3 {
            fresh.strike(60.0, 100.0, 1.0, 0.0, Some(50.0)).unwrap();
        }
        fresh.seek(t).unwrap();
        assert_eq!(
            fresh.state_json(),
            f.state_json(),
            "same state at frame {i}"
        );
        assert!(
            fresh.render(200, 100, None).unwrap().to_vec() == kept,
            "frame {i}"
        );
    }
}

#[wasm_bindgen_test]
fn holes_build_from_rings_and_come_back_as_rings() {
    let window = [150.0, 60.0, 250.0, 60.0, 250.0, 140.0, 150.0, 140.0];
    let rings: JsValue = Array::of2(&flat(&SLAB), &pairs(&window)).into();
    let opts = obj(&[("cellSize", 20.0.into()), ("seed", 7.0.into())]);
    let f = Fracture::new(rings, Some(opts.clone())).expect("the framed slab builds");
    let back = f.outline_rings();
    assert_eq!(back.length(), 2);
    let hole = Float64Array::from(back.get(1)).to_vec();
    assert_eq!(hole.len(), 8);
    assert_eq!(
        f.outline().to_vec(),
        Float64Array::from(back.get(0)).to_vec()
    );
    let g = Fracture::new(back.into(), Some(opts)).expect("the rings build again");
    assert_eq!(f.state_json(), g.state_json());
    let e = build_error(
        Array::of2(
            &flat(&SLAB),
            &pairs(&[500.0, 50.0, 510.0, 50.0, 510.0, 60.0]),
        )
        .into(),
        obj(&[]),
    );
    assert_eq!(e, "hole 1 is not inside the outer ring");
}

#[wasm_bindgen_test]
fn outline_from_alpha_traces_a_ring_with_its_hole() {
    // A 40 × 30 sprite: an opaque frame two pixels wide around a transparent middle.
    let (w, h) = (40u32, 30u32);
    let mut rgba = vec![0u8; (4 * w * h) as usize];
    for y in 0..h {
        for x in 0..w {
            let frame = x < 8 || x >= 32 || y < 8 || y >= 22;
            rgba[(4 * (y * w + x) + 3) as usize] = if frame { 255 } else { 0 };
        }
    }
    let bytes: JsValue = js_sys::Uint8Array::from(&rgba[..]).into();
    let rings = kiretsu::wasm::outline_from_alpha(bytes.clone(), w.into(), h.into(), None, None)
        .expect("the frame traces");
    assert_eq!(rings.length(), 2);
    let f = Fracture::new(rings.into(), Some(obj(&[("cellSize", 3.0.into())])))
        .expect("the traced frame builds");
    assert_eq!(f.outline_rings().length(), 2);
    let e = kiretsu::wasm::outline_from_alpha(bytes, w.into(), (h + 1).into(), None, None)
        .map(|_| ())
        .map_err(message)
        .unwrap_err();
    assert_eq!(
        e,
        "the RGBA buffer has 4800 bytes, a 40×31 image needs 4 × 40 × 31 = 4960"
    );
}
