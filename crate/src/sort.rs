//! Sorting by integer keys through one copy of the standard library's sort.
//!
//! Every `sort_by` with a closure of its own is a copy of the standard library's sort of its
//! own, 2–12 KB of wasm each. Here a caller says its order as a `u128` key instead, and the
//! keys, each with its element's index, are sorted as plain integers: one copy serves every
//! caller, and the index makes the order stable.

/// `x` as a key that orders as [`f64::total_cmp`] orders the numbers (`!` of it reverses).
pub(crate) fn f64_key(x: f64) -> u64 {
    let bits = x.to_bits();
    if bits >> 63 == 1 {
        !bits
    } else {
        bits | 1 << 63
    }
}

/// Sorts `v` by `key`, elements of equal keys in their order in `v` (a stable sort).
pub(crate) fn sort_by_key<T>(v: &mut [T], key: impl Fn(&T) -> u128) {
    if v.len() < 2 {
        return;
    }
    debug_assert!(v.len() < u32::MAX as usize, "{} elements to sort", v.len());
    let mut order: Vec<(u128, u32)> = v
        .iter()
        .enumerate()
        .map(|(i, x)| (key(x), i as u32))
        .collect();
    sort_keys(&mut order);
    permute(v, &mut order);
}

/// The one sort: the keys are distinct (the indices are), so any sort gives this order.
#[inline(never)]
fn sort_keys(order: &mut [(u128, u32)]) {
    order.sort_unstable();
}

/// Moves `v[order[i].1]` to `v[i]` for every `i`, a cycle of the permutation at a time
/// (`order` is used up: a visited entry's index becomes `u32::MAX`).
fn permute<T>(v: &mut [T], order: &mut [(u128, u32)]) {
    const DONE: u32 = u32::MAX;
    for start in 0..v.len() {
        // Position `at` wants the element at `from`; the one it held is at `from` after
        // the swap, which is where the position that wants it looks next.
        let mut at = start;
        loop {
            let from = std::mem::replace(&mut order[at].1, DONE);
            if from == DONE || from as usize == start {
                break;
            }
            v.swap(at, from as usize);
            at = from as usize;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f64_keys_order_as_total_cmp() {
        let xs = [
            f64::NEG_INFINITY,
            -1e300,
            -1.5,
            -f64::MIN_POSITIVE,
            -0.0,
            0.0,
            f64::MIN_POSITIVE,
            2.0,
            f64::INFINITY,
            f64::NAN,
            -f64::NAN,
        ];
        for a in xs {
            for b in xs {
                assert_eq!(f64_key(a).cmp(&f64_key(b)), a.total_cmp(&b), "{a} {b}");
            }
        }
    }

    #[test]
    fn sorts_as_the_standard_stable_sort() {
        // Many ties (keys 0..7) and every permutation shape the cycles can take.
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        for len in [0, 1, 2, 3, 5, 17, 100, 1000] {
            let v: Vec<(u8, u32)> = (0..len)
                .map(|i| {
                    state ^= state << 13;
                    state ^= state >> 7;
                    state ^= state << 17;
                    ((state % 7) as u8, i)
                })
                .collect();
            let mut want = v.clone();
            want.sort_by_key(|x| x.0);
            let mut got = v;
            sort_by_key(&mut got, |x| u128::from(x.0));
            assert_eq!(got, want, "{len} elements");
        }
    }

    #[test]
    fn sorts_elements_that_are_not_copy() {
        let mut v: Vec<Vec<u8>> = vec![vec![3], vec![1, 1], vec![2], vec![1]];
        sort_by_key(&mut v, |x| u128::from(x[0]));
        assert_eq!(v, [vec![1, 1], vec![1], vec![2], vec![3]]);
    }
}
