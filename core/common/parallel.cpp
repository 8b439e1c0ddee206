#include "hexamill/common/parallel.h"

#include <algorithm>
#include <thread>
#include <vector>

namespace hexamill {

unsigned workerCount(std::size_t count, unsigned threads)
{
    if (threads == 0)
        threads = std::max(1u, std::thread::hardware_concurrency());
    // Small jobs are not worth a thread.
    return std::max(
        1u, unsigned(std::min<std::size_t>(threads, std::max<std::size_t>(1, count / 256))));
}

void parallelForWorkers(std::size_t count, unsigned threads,
                        const std::function<void(unsigned, std::size_t, std::size_t)> &fn)
{
    threads = workerCount(count, threads);
    if (threads <= 1) {
        fn(0, 0, count);
        return;
    }
    std::vector<std::thread> workers;
    const std::size_t chunk = (count + threads - 1) / threads;
    for (unsigned t = 1; t < threads; ++t) {
        const std::size_t begin = std::min(count, t * chunk);
        const std::size_t end = std::min(count, begin + chunk);
        workers.emplace_back([&fn, t, begin, end] { fn(t, begin, end); });
    }
    fn(0, 0, std::min(count, chunk));
    for (std::thread &w : workers)
        w.join();
}

void parallelFor(std::size_t count, unsigned threads,
                 const std::function<void(std::size_t, std::size_t)> &fn)
{
    parallelForWorkers(count, threads,
                       [&fn](unsigned, std::size_t begin, std::size_t end) { fn(begin, end); });
}

} // namespace hexamill
