#pragma once
// The memory allocator of a run's own process. A video pipeline allocates the same large buffers
// for every frame (a decoded image, its depth in metres, SURF's response layers, the depth
// surface's grids: each 0.3-2 MB). glibc hands blocks above its mmap threshold (128 KB at first,
// then as large as the largest block freed) straight back to the kernel, and trims its heaps
// once 2x that is free at their top, so each frame's buffers are new pages, each page faulted in
// again: 9 % of the rgbd pipeline's CPU on 7-Scenes (measured: docs/pipelines.md, rgbd).
namespace bench {

// Blocks below 32 MB (glibc's largest mmap threshold) come from the heaps, and up to 256 MB freed
// at a heap's top is kept for the next allocation. False when the allocator refused a setting
// (the run goes on with glibc's own: only its speed differs).
bool keepFreedMemory();

}  // namespace bench
