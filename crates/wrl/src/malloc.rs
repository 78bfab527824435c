//! The one setting this process gives the C library's allocator.
//!
//! glibc's malloc serves each allocation above its mmap threshold (128 KiB, rising to at most
//! 32 MiB) with a mapping of its own, and unmaps it when it is freed. A big file's arrays are
//! far above that: the text of a 75 MB mesh is unmapped when `convert` lets go of it, and the
//! face normals, smoothing sums and triangles made next fault in fresh pages instead, about
//! 2 µs a page on the VMs this project is measured on. With mmap off, big allocations come
//! from the heap like small ones, and freed memory stays there for the next allocation: the
//! `.glb` conversion of that mesh faults 38 k pages instead of 63 k and peaks at 136 MB
//! instead of 151 (the check's own peak). The price: memory freed in the middle of the heap
//! stays with the process until it is reused, so a big array that is copied as it grows, or
//! a temporary that is freed too late, leaves a hole the next arrays may not fit. The geometry
//! crate reserves its big arrays whole and frees early for that reason; where the meshes
//! outgrow the freed text the peak still rises (a 321 MB mesh with many creases: 839 to 906 MB,
//! 2.8× the input; the README's geometry section has the figures). A process of this tool is
//! one run over its inputs, so memory kept until it exits costs nothing more; the libraries
//! leave the allocator alone, for the programs that embed them.

/// Serve every allocation from the heap (glibc's `M_MMAP_MAX` = 0). Called first in `main`,
/// before any thread exists. Elsewhere (musl, macOS, Windows) the allocator is left as it is.
pub fn keep_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: `mallopt` only changes the allocator's parameters, and no other thread can be
    // allocating while it does: none has been started yet. A refused setting (return 0)
    // leaves the defaults, which are correct, only slower.
    #[allow(unsafe_code)]
    unsafe {
        libc::mallopt(libc::M_MMAP_MAX, 0);
    }
}
