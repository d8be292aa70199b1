//! Independent runs on several threads: the α-β map's cells, the report's α sweeps, noise
//! seeds and hands.

/// `f` over every item, on up to `threads` threads (1: in this thread, as the page runs it;
/// wasm32 has no threads). Each thread takes the next item from a shared counter, so a run
/// that ends early frees its thread at once. The results are in the order of `items` and do
/// not depend on the thread count.
pub fn map<T: Sync, R: Send>(items: &[T], threads: usize, f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let threads = threads.clamp(1, items.len().max(1));
    if threads == 1 {
        return items.iter().map(f).collect();
    }
    let next = std::sync::atomic::AtomicUsize::new(0);
    let work = || {
        let mut done = Vec::new();
        loop {
            let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let Some(item) = items.get(k) else {
                return done;
            };
            done.push((k, f(item)));
        }
    };
    let parts: Vec<Vec<(usize, R)>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads).map(|_| s.spawn(work)).collect();
        handles
            .into_iter()
            // The model's runs do not panic; were one to, the panic is the bug to see.
            .map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
            .collect()
    });
    // Back in the order of `items`: the threads' lists are in the order each took its items,
    // which depends on timing. Every item was taken by exactly one thread.
    let mut all: Vec<(usize, R)> = parts.into_iter().flatten().collect();
    all.sort_by_key(|(k, _)| *k);
    all.into_iter().map(|(_, r)| r).collect()
}

/// The threads this machine offers (1 where it cannot say, as on wasm32).
pub fn available() -> usize {
    std::thread::available_parallelism().map_or(1, usize::from)
}
