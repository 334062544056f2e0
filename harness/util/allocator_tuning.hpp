#pragma once

namespace glint {

// Keep freed memory in the process instead of handing it back to the kernel.
// Judging a case shades and compares dozens of formulations, each allocating
// and freeing arrays of a megabyte or so; with glibc's defaults those pages go
// back to the kernel (trimmed or unmapped) and fault in again on the next
// formulation, which cost about half of a failing check's time (docs/performance.md).
// Call once, first thing in main; forked children inherit it.
void keep_freed_memory();

}  // namespace glint
