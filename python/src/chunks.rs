//! Long element loops in chunks: the GIL released for each, Ctrl-C honoured between them.
//!
//! Why: a 2·10⁶-angle numeric call used to run with the GIL released from start to end, so
//! SIGINT was seen only when it returned (14.5 s later). Python handles a signal only in
//! the main thread with the GIL held, so the loop hands it back between chunks and asks
//! ([`Python::check_signals`]), which raises `KeyboardInterrupt`. The chunk grows from
//! [`FIRST`] elements while a chunk takes under [`TARGET`] / 4 and shrinks above [`TARGET`],
//! so fast kernels pay the hand-over once per few thousand elements and slow numeric paths
//! still see Ctrl-C within ~[`TARGET`]. Tested by `python/tests/test_interrupt.py` (SIGINT
//! 1 s into a long call raises within ~1 s).

use pyo3::prelude::*;
use std::ops::Range;
use std::time::{Duration, Instant};

/// The first chunk's size, in elements.
const FIRST: usize = 64;

/// The largest chunk, in elements.
const LARGEST: usize = 1 << 20;

/// How long one chunk should take at most.
const TARGET: Duration = Duration::from_millis(50);

/// Calls `f` on consecutive ranges covering `0..n`, each with the GIL released, until it
/// returns `false` or the ranges are done; between ranges, a pending signal's exception
/// (`KeyboardInterrupt` for Ctrl-C) is raised.
pub fn for_each_chunk<F>(py: Python<'_>, n: usize, mut f: F) -> PyResult<()>
where
    F: FnMut(Range<usize>) -> bool + Send,
{
    let (mut start, mut size) = (0, FIRST);
    while start < n {
        let end = n.min(start + size);
        let clock = Instant::now();
        let go_on = py.detach(|| f(start..end));
        let took = clock.elapsed();
        py.check_signals()?;
        if !go_on {
            return Ok(());
        }
        start = end;
        if took < TARGET / 4 {
            size = LARGEST.min(size * 2);
        } else if took > TARGET {
            size = 1.max(size / 2);
        }
    }
    Ok(())
}
