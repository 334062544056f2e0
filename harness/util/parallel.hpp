#pragma once
// Loops that split over a few threads: the CPU reference's rasterisation and
// shading of one case. llvmpipe renders a case on every core, so a reference
// judged one case at a time (check --repeat) may use them too; when several
// cases are judged at once, each gets its share (RunOptions::reference_threads).
//
// The budget belongs to the calling thread, set by a ParallelScope around the
// work (judge_case), as the undefined operations' scope is: the reference's
// functions keep their signatures, and code outside any scope runs serially.
#include <cstddef>
#include <functional>

namespace glint {

class ParallelScope {
public:
    explicit ParallelScope(unsigned threads);
    ~ParallelScope();
    ParallelScope(const ParallelScope&) = delete;
    ParallelScope& operator=(const ParallelScope&) = delete;

private:
    unsigned outer_;
};

// Threads the calling thread may use (itself included): 1 outside any scope.
unsigned parallel_threads();

// How many chunks parallel_for splits n items into: one when the budget is 1,
// else a few per thread, each of at least `grain` items.
size_t parallel_chunks(size_t n, size_t grain);

// body(chunk, begin, end) over [0, n) in parallel_chunks(n, grain) contiguous
// chunks (chunk k is [n k / chunks, n (k + 1) / chunks)), taken in turn by the
// calling thread and up to parallel_threads() - 1 threads of a shared pool;
// returns when every chunk is done. Inside a chunk the budget is 1 (nothing
// nests). An exception from a chunk is rethrown here, after every chunk has ended.
void parallel_for(size_t n, size_t grain, const std::function<void(size_t chunk, size_t begin, size_t end)>& body);

}  // namespace glint
