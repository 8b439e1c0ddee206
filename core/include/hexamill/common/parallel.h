#pragma once

#include <cstddef>
#include <functional>

namespace hexamill {

/// The number of workers parallelFor() uses for `count` items on `threads` (0 = all cores):
/// at most one per 256 items (small jobs are not worth a thread), at least one.
unsigned workerCount(std::size_t count, unsigned threads);

/// Like parallelFor(), also telling each chunk its worker index (0 ... workerCount − 1).
void parallelForWorkers(std::size_t count, unsigned threads,
                        const std::function<void(unsigned, std::size_t, std::size_t)> &fn);

/// Runs `fn(begin, end)` over [0, count) split into contiguous chunks on `threads` threads
/// (0 = all cores); the calling thread takes the first chunk. Returns when every chunk is done.
void parallelFor(std::size_t count, unsigned threads,
                 const std::function<void(std::size_t, std::size_t)> &fn);

} // namespace hexamill
