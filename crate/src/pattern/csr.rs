//! Compressed sparse rows: the pattern's adjacency lists, flat.

/// Compressed rows from (row, value) pairs, values kept in input order within a row.
pub(super) fn csr(
    rows: usize,
    pairs: impl Iterator<Item = (u32, u32)> + Clone,
) -> (Vec<u32>, Vec<u32>) {
    let starts = row_starts(rows, pairs.clone().map(|(r, _)| r));
    let mut items = vec![0u32; starts[rows] as usize];
    let mut fill = starts.clone();
    for (r, v) in pairs {
        items[fill[r as usize] as usize] = v;
        fill[r as usize] += 1;
    }
    (starts, items)
}

/// Compressed rows of the positions of `items` under the `K` rows `rows_of` gives each,
/// positions in order within a row: [`csr`] of `(rows_of(item)[k], position)` pairs, in
/// loops the compiler keeps tight (half the instructions of the pairs' iterator).
pub(super) fn csr_of<T, const K: usize>(
    rows: usize,
    items: &[T],
    rows_of: impl Fn(&T) -> [u32; K],
) -> (Vec<u32>, Vec<u32>) {
    let mut starts = vec![0u32; rows + 1];
    for item in items {
        for r in rows_of(item) {
            starts[r as usize + 1] += 1;
        }
    }
    for i in 0..rows {
        starts[i + 1] += starts[i];
    }
    let mut values = vec![0u32; K * items.len()];
    let mut fill = starts.clone();
    for (i, item) in items.iter().enumerate() {
        for r in rows_of(item) {
            let f = &mut fill[r as usize];
            values[*f as usize] = i as u32;
            *f += 1;
        }
    }
    (starts, values)
}

/// Where each of `rows` rows starts (`rows + 1` offsets) for items in the rows given.
pub(super) fn row_starts(rows: usize, row_of: impl Iterator<Item = u32>) -> Vec<u32> {
    let mut starts = vec![0u32; rows + 1];
    for r in row_of {
        starts[r as usize + 1] += 1;
    }
    for i in 0..rows {
        starts[i + 1] += starts[i];
    }
    starts
}
