fn main() {
    use kiretsu::*;
    let s: f64 = std::env::args()
        .nth(1)
        .map(|a| a.parse().unwrap())
        .unwrap_or(1000.0);
    let o = Outline::new(&[[0.0, 0.0], [s, 0.0], [s, s], [0.0, s]]).unwrap();
    let t = std::time::Instant::now();
    let p = Pattern::new(o, 10.0, 1).unwrap();
    println!(
        "{} sites {} cells density {} build {:?} nodes {} edges {}",
        p.sites().len(),
        p.cells().len(),
        p.sites().len() as f64 / (s * s / 100.0),
        t.elapsed(),
        p.node_count(),
        p.edges().len()
    );
    println!(
        "bytes/cell {}",
        p.heap_bytes() as f64 / p.cells().len() as f64
    );
}
