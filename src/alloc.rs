//! Process-wide tuning of the system allocator (glibc's malloc).
//!
//! A command allocates large arrays, frees some and allocates others of similar
//! sizes (a pass's intermediates, then its output). Fresh memory costs a page fault
//! per 4 KiB when first written (about 0.5 ms per MB on the machines we measure,
//! as much as the arithmetic of a pass), so memory the process already touched
//! should serve the next allocation. glibc's defaults do not: each block above a
//! dynamic threshold (128 KiB at first) gets its own map, returned to the kernel
//! on free, and each thread allocates from its own arena, whose free memory other
//! threads cannot take. So: one arena for all threads (allocations of the parallel
//! passes are few and large; small ones are served by per-thread caches anyway),
//! blocks below 32 MiB (glibc's largest threshold) from the heap, and the heap
//! never trimmed: freed memory is reused, not faulted in again.
//!
//! With `mapped`, one of the two modules that use `unsafe` (calls into the C library).
#![allow(unsafe_code)]

/// Sets glibc's malloc up as the module doc says. Call once, first thing in `main`,
/// before any thread exists. Elsewhere (other C libraries) it does nothing.
pub fn tune() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only sets allocator parameters; no other thread exists yet.
    unsafe {
        libc::mallopt(libc::M_ARENA_MAX, 1);
        libc::mallopt(libc::M_MMAP_THRESHOLD, 32 << 20);
        libc::mallopt(libc::M_TRIM_THRESHOLD, i32::MAX);
    }
}
