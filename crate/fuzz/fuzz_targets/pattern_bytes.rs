//! Bytes as a baked pattern: arbitrary bytes, or a small valid baked pattern with bytes
//! changed (the first input byte chooses). `Pattern::from_bytes` never panics and refuses
//! with `BadPatternBytes`; what it loads keeps the pattern's invariants, bakes back to the
//! same bytes, answers queries, and takes a strike and steps with the invariants of any
//! fracture object holding throughout.
#![no_main]

use std::sync::OnceLock;

use kiretsu::scenario::state_json;
use kiretsu::{Error, Fracture, Options, Outline, Pattern};
use kiretsu_fuzz::{check_fracture, check_pattern};
use libfuzzer_sys::fuzz_target;

/// The bytes of a small pattern with every kind of part: an L-shaped outline (cells cut by
/// its concave corner), inner and surface nodes.
fn valid() -> &'static [u8] {
    static BYTES: OnceLock<Vec<u8>> = OnceLock::new();
    BYTES.get_or_init(|| {
        let l = [
            [0.0, 0.0],
            [300.0, 0.0],
            [300.0, 100.0],
            [100.0, 100.0],
            [100.0, 300.0],
            [0.0, 300.0],
        ];
        Pattern::new(Outline::new(&l).unwrap(), 45.0, 3)
            .unwrap()
            .to_bytes()
    })
}

fuzz_target!(|data: &[u8]| {
    let bytes = match data.split_first() {
        // Changes to the valid bytes, 3 input bytes each: where (two bytes, spread over
        // the whole pattern), and the byte to XOR there.
        Some((&mode, edits)) if mode & 1 == 1 => {
            let mut bytes = valid().to_vec();
            for edit in edits.chunks_exact(3) {
                let at = u16::from_le_bytes([edit[0], edit[1]]) as usize * bytes.len() / 65536;
                bytes[at] ^= edit[2];
            }
            if mode & 2 == 2 {
                bytes.truncate(edits.len() * bytes.len() / 4096);
            }
            bytes
        }
        _ => data.to_vec(),
    };
    let pattern = match Pattern::from_bytes(&bytes) {
        Ok(p) => p,
        Err(e) => {
            assert!(matches!(e, Error::BadPatternBytes { .. }), "{e:?}");
            assert!(!e.to_string().is_empty());
            return;
        }
    };
    assert!(
        pattern.to_bytes() == bytes,
        "loaded, but bakes back to other bytes"
    );
    let (min, max) = pattern.outline().bounds();
    for k in 0..16 {
        let p = min + (max - min) * glam::DVec2::new((k % 4) as f64 / 3.0, (k / 4) as f64 / 3.0);
        pattern.cell_at(p);
        pattern.nearest_node(p, |_| true);
    }
    let site = pattern.sites()[pattern.cells()[0].site as usize];
    let mut f = Fracture::from_pattern(pattern, &Options::default()).unwrap();
    check_pattern(&f);
    f.strike(site.to_array(), [0.3, -1.0], None).unwrap();
    for _ in 0..10 {
        f.step();
        check_fracture(&f);
    }
    f.propagate(1e3).unwrap();
    check_fracture(&f);
    state_json(&f);
});
