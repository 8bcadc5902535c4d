#pragma once
// retainFreedHeap: configures the C library's allocator so that memory freed by an evaluation
// stays in the process for the next allocation instead of going back to the kernel.
//
// Why: an evaluation allocates and frees blocks of megabytes many times (the 540 x 540 FET
// Jacobian and its factorisation, 2.3 MB each; the memory-tangent blocks, about 9 MB per
// build; the free wake's influence matrices). glibc returns the free top of its heap to the
// kernel once it exceeds its trim threshold (128 kB, raised dynamically up to twice the
// largest freed mmap'd block), and every page of the next such allocation then costs a page
// fault, which is expensive on a virtual machine: on the workplace VM the unsteady
// linear-inflow baseline took 92-95 ms instead of 74-76 ms that way (CHANGELOG.md,
// 0.3.8). With glibc this fixes the mmap threshold at 32 MiB (its largest allowed value;
// blocks below it come from the heap) and the trim threshold at 256 MiB: at most that much free
// memory is held per heap, in practice no more than the largest amount the program had in use
// (one evaluation needs tens of megabytes). Elsewhere, and under AddressSanitizer (whose
// allocator replaces glibc's and refuses mallopt), it does nothing.
//
// Call once at the start of main(), before any thread starts; the executables that run
// evaluations do (rotorstudio, rotorstudio-cli, the benchmarks). Returns whether the settings
// were applied.
namespace rotorstudio::numerics {

bool retainFreedHeap();

}  // namespace rotorstudio::numerics
