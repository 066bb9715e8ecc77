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
