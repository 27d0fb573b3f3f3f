//! Work cut into pieces by its size alone and run on threads where there are some
//! (natively), one after the other where there are none (wasm, or a small job). The
//! pieces are the same however many threads run them, and each is a pure function of its
//! range, so the result is too: a pattern is byte-identical on one thread or many.

use std::ops::Range;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Items below which a job is one piece: threads cost tens of microseconds to start.
const SMALL: usize = 8_192;

/// How many pieces a large job is cut into (more than this machine's cores, fewer than
/// would make the per-piece cost show).
const PIECES: usize = 8;

/// The ranges `0..len` is cut into: one below [`SMALL`], else [`PIECES`] of nearly equal
/// length.
fn ranges(len: usize) -> Vec<Range<usize>> {
    let n = if len < SMALL { 1 } else { PIECES };
    (0..n).map(|i| len * i / n..len * (i + 1) / n).collect()
}

/// `f` of each piece of `0..len`, in order.
pub(super) fn map_pieces<T: Send>(len: usize, f: impl Fn(Range<usize>) -> T + Sync) -> Vec<T> {
    let ranges = ranges(len);
    let threads = threads().min(ranges.len());
    if threads <= 1 {
        return ranges.into_iter().map(f).collect();
    }
    let mut out: Vec<Option<T>> = (0..ranges.len()).map(|_| None).collect();
    std::thread::scope(|scope| {
        let (f, ranges) = (&f, &ranges);
        // Worker w takes pieces w, w + threads, …; the calling thread is worker 0.
        let workers: Vec<_> = (1..threads)
            .map(|w| {
                scope.spawn(move || {
                    (w..ranges.len())
                        .step_by(threads)
                        .map(|i| (i, f(ranges[i].clone())))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        for i in (0..ranges.len()).step_by(threads) {
            out[i] = Some(f(ranges[i].clone()));
        }
        for worker in workers {
            // A panic in a piece is a bug; it goes on as the caller's panic.
            let done = worker
                .join()
                .unwrap_or_else(|e| std::panic::resume_unwind(e));
            for (i, value) in done {
                out[i] = Some(value);
            }
        }
    });
    out.into_iter().flatten().collect()
}

/// `f` of each piece of `0..len`, the items of all pieces in order.
pub(super) fn flat_map_pieces<T: Send>(
    len: usize,
    f: impl Fn(Range<usize>) -> Vec<T> + Sync,
) -> Vec<T> {
    let pieces = map_pieces(len, f);
    let mut out = Vec::with_capacity(pieces.iter().map(Vec::len).sum());
    for piece in pieces {
        out.extend(piece);
    }
    out
}

/// A thread count that replaces the cores' (0: none), for the test that builds on one
/// thread and on many.
static THREADS: AtomicUsize = AtomicUsize::new(0);

/// Threads to run pieces on: the cores there are natively, one in wasm.
fn threads() -> usize {
    match THREADS.load(Ordering::Relaxed) {
        _ if cfg!(target_arch = "wasm32") => 1,
        0 => std::thread::available_parallelism().map_or(1, |n| n.get()),
        n => n,
    }
}

/// Runs `f` with pieces on `n` threads (for tests: the result must not change).
#[cfg(test)]
pub(crate) fn with_threads<T>(n: usize, f: impl FnOnce() -> T) -> T {
    THREADS.store(n, Ordering::Relaxed);
    let out = f();
    THREADS.store(0, Ordering::Relaxed);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pieces_cover_the_range_in_order() {
        for len in [0, 1, SMALL - 1, SMALL, 100_003] {
            let items = flat_map_pieces(len, |r| r.collect());
            assert_eq!(items, (0..len).collect::<Vec<_>>());
        }
        assert_eq!(map_pieces(SMALL * 4, |r| r.len()).len(), PIECES);
    }
}
