//! Arbitrary bytes as an image to trace: a size, a threshold and a tolerance from the
//! first bytes, the rest as RGBA pixels (any length: the tracer must refuse a wrong one).
//! Nothing may panic; an error has words; what is traced is valid rings — each island an
//! outline with holes that builds a fracture object — within the image and the same
//! from both tracers.
#![no_main]

use kiretsu::{islands_from_alpha, outline_from_alpha, Error, Fracture, Options, Outline};
use kiretsu_fuzz::check_pattern;
use libfuzzer_sys::fuzz_target;

/// The widest and tallest image a fuzz input makes (iterations stay fast).
const MAX_SIDE: u32 = 64;

fuzz_target!(|data: &[u8]| {
    let [w, h, threshold, tolerance, mode, rest @ ..] = data else {
        return;
    };
    let (width, height) = (u32::from(*w) % (MAX_SIDE + 1), u32::from(*h) % (MAX_SIDE + 1));
    // Tolerances from 0 to about 8 pixels, and the odd ones a caller might pass.
    let tolerance = match *tolerance {
        255 => f64::INFINITY,
        254 => f64::NAN,
        253 => -1.0,
        t => f64::from(t) / 32.0,
    };
    // Mode 0: the bytes as given (usually the wrong length); else sized to the image,
    // repeated or cut, so most inputs trace.
    let rgba: Vec<u8> = if *mode == 0 || rest.is_empty() {
        rest.to_vec()
    } else {
        rest.iter().copied().cycle().take((4 * width * height) as usize).collect()
    };
    let one = outline_from_alpha(&rgba, width, height, *threshold, tolerance);
    let all = islands_from_alpha(&rgba, width, height, *threshold, tolerance);
    let islands = match (one, all) {
        (Ok(rings), Ok(islands)) => {
            assert_eq!(rings, islands[0], "the largest island differs");
            islands
        }
        (Err(a), Err(b)) => {
            assert_eq!(a.to_string(), b.to_string());
            assert!(!a.to_string().is_empty());
            return;
        }
        (one, all) => panic!("the tracers disagree: {one:?} / {all:?}"),
    };
    for island in &islands {
        for ring in island {
            assert!(ring.len() >= 3, "a ring of {} points", ring.len());
            for p in ring {
                assert!(
                    (0.0..=width as f64).contains(&p[0]) && (0.0..=height as f64).contains(&p[1]),
                    "{p:?} outside the {width}×{height} image"
                );
            }
        }
        let outline = Outline::from_rings(island).unwrap_or_else(|e| panic!("{e}: {island:?}"));
        assert!(outline.area() > 0.0);
    }
    // The largest island builds an object, holes and all, at a cell size of a few pixels
    // — or is refused as a degenerate arrangement (rounding in a sliver), the one refusal
    // a valid outline may meet.
    let options = Options {
        cell_size: 2.0 + (tolerance.abs() % 4.0),
        ..Options::default()
    };
    if options.cell_size.is_finite() {
        match Fracture::new(&islands[0], &options) {
            Ok(f) => check_pattern(&f),
            Err(Error::Pattern { .. }) => {}
            Err(e) => panic!("{e}: {:?}", islands[0]),
        }
    }
});
