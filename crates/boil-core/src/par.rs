//! The one place that switches between rayon and serial loops.
//!
//! Every parallel loop in the crate writes disjoint outputs per item or per
//! fixed-size chunk and does its reductions serially, so results do not
//! depend on the thread count or on whether the `parallel` feature is on.

/// Runs `f(chunk_index, chunk)` over `data.chunks_mut(chunk_len)`, in
/// parallel when the `parallel` feature is on.
pub(crate) fn for_chunks_mut<T, F>(data: &mut [T], chunk_len: usize, f: F)
where
    T: Send,
    F: Fn(usize, &mut [T]) + Sync + Send,
{
    let chunk_len = chunk_len.max(1);
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        data.par_chunks_mut(chunk_len).enumerate().for_each(|(i, c)| f(i, c));
    }
    #[cfg(not(feature = "parallel"))]
    {
        data.chunks_mut(chunk_len).enumerate().for_each(|(i, c)| f(i, c));
    }
}

/// Runs `f(chunk_index, a_chunk, b_chunk)` over matching chunks of two
/// slices of equal length, in parallel when the `parallel` feature is on.
pub(crate) fn for_chunks_mut2<A, B, F>(a: &mut [A], b: &mut [B], chunk_len: usize, f: F)
where
    A: Send,
    B: Send,
    F: Fn(usize, &mut [A], &mut [B]) + Sync + Send,
{
    debug_assert_eq!(a.len(), b.len());
    let chunk_len = chunk_len.max(1);
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        a.par_chunks_mut(chunk_len)
            .zip(b.par_chunks_mut(chunk_len))
            .enumerate()
            .for_each(|(i, (x, y))| f(i, x, y));
    }
    #[cfg(not(feature = "parallel"))]
    {
        a.chunks_mut(chunk_len).zip(b.chunks_mut(chunk_len)).enumerate().for_each(|(i, (x, y))| f(i, x, y));
    }
}

/// Runs `f(chunk_index, a_chunk, b_chunk)` over `a.chunks_mut(a_len)` and
/// `b.chunks_mut(b_len)` taken pairwise (chunk `i` of each), in parallel when
/// the `parallel` feature is on. For two outputs of different strides over
/// the same rows, e.g. heights (1 float per node) and normals (3 per node).
pub(crate) fn for_chunk_pairs_mut<A, B, F>(a: &mut [A], a_len: usize, b: &mut [B], b_len: usize, f: F)
where
    A: Send,
    B: Send,
    F: Fn(usize, &mut [A], &mut [B]) + Sync + Send,
{
    let (a_len, b_len) = (a_len.max(1), b_len.max(1));
    debug_assert_eq!(a.len().div_ceil(a_len), b.len().div_ceil(b_len));
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        a.par_chunks_mut(a_len).zip(b.par_chunks_mut(b_len)).enumerate().for_each(|(i, (x, y))| f(i, x, y));
    }
    #[cfg(not(feature = "parallel"))]
    {
        a.chunks_mut(a_len).zip(b.chunks_mut(b_len)).enumerate().for_each(|(i, (x, y))| f(i, x, y));
    }
}

/// Number of worker threads the parallel loops may use (1 without the
/// `parallel` feature). Used to size chunks, never to shape results.
pub(crate) fn threads() -> usize {
    #[cfg(feature = "parallel")]
    {
        rayon::current_num_threads()
    }
    #[cfg(not(feature = "parallel"))]
    {
        1
    }
}

/// Runs `f(k, part)` over the consecutive parts `k = 0..parts` of `data`,
/// part `k` being `data[end(k − 1)..end(k)]` (from 0 for `k = 0`; `end`
/// must not decrease), in parallel when the `parallel` feature is on. For
/// outputs of a different length per item, e.g. one table per wave.
pub(crate) fn for_parts_mut<T, E, F>(data: &mut [T], parts: usize, end: E, f: F)
where
    T: Send,
    E: Fn(usize) -> usize + Sync,
    F: Fn(usize, &mut [T]) + Sync + Send,
{
    /// Runs parts `lo..hi` of `data` (which starts at part `lo`'s start
    /// `start`) one after the other.
    fn serial<T, E: Fn(usize) -> usize, F: Fn(usize, &mut [T])>(
        mut data: &mut [T],
        lo: usize,
        hi: usize,
        mut start: usize,
        end: &E,
        f: &F,
    ) {
        for k in lo..hi {
            let (part, rest) = std::mem::take(&mut data).split_at_mut(end(k) - start);
            f(k, part);
            data = rest;
            start = end(k);
        }
    }
    let total = if parts == 0 { 0 } else { end(parts - 1) };
    let data = &mut data[..total];
    #[cfg(feature = "parallel")]
    {
        /// Splits parts `lo..hi` in halves down to `grain` parts per task.
        #[allow(clippy::too_many_arguments)]
        fn split<T: Send, E: Fn(usize) -> usize + Sync, F: Fn(usize, &mut [T]) + Sync>(
            data: &mut [T],
            lo: usize,
            hi: usize,
            start: usize,
            grain: usize,
            end: &E,
            f: &F,
        ) {
            if hi - lo <= grain {
                return serial(data, lo, hi, start, end, f);
            }
            let mid = lo + (hi - lo) / 2;
            let cut = end(mid - 1);
            let (a, b) = data.split_at_mut(cut - start);
            rayon::join(|| split(a, lo, mid, start, grain, end, f), || split(b, mid, hi, cut, grain, end, f));
        }
        /// Tasks per worker thread, for load balance.
        const TASKS_PER_THREAD: usize = 8;
        let grain = parts.div_ceil(threads() * TASKS_PER_THREAD).max(1);
        split(data, 0, parts, 0, grain, &end, &f);
    }
    #[cfg(not(feature = "parallel"))]
    {
        serial(data, 0, parts, 0, &end, &f);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_cover_their_ranges_once_in_order() {
        // Parts of lengths 0, 3, 0, 0, 5, 1, ... (some empty), on 1, 2 and
        // 5 threads: every element is written by its own part only.
        let lens: Vec<usize> = (0..97).map(|k| (k * 7 % 5) * (k % 3)).collect();
        let ends: Vec<usize> = lens
            .iter()
            .scan(0, |e, l| {
                *e += l;
                Some(*e)
            })
            .collect();
        let total = *ends.last().unwrap();
        for threads in [1, 2, 5] {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            let mut data = vec![usize::MAX; total + 3];
            pool.install(|| {
                for_parts_mut(
                    &mut data,
                    lens.len(),
                    |k| ends[k],
                    |k, part| {
                        assert_eq!(part.len(), lens[k], "part {k}");
                        part.iter_mut().enumerate().for_each(|(i, d)| *d = k * 1000 + i);
                    },
                )
            });
            let mut want = Vec::new();
            for (k, &l) in lens.iter().enumerate() {
                want.extend((0..l).map(|i| k * 1000 + i));
            }
            assert_eq!(&data[..total], &want[..]);
            assert!(data[total..].iter().all(|&d| d == usize::MAX), "past the last part");
        }
    }
}
