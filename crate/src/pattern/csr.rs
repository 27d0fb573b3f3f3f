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
