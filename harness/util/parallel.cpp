#include "util/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <pthread.h>
#include <thread>
#include <vector>

namespace glint {
namespace {

thread_local unsigned budget = 1;

// Chunks per thread: enough for uneven chunks to even out, few enough that
// taking one costs nothing.
constexpr unsigned kChunksPerThread = 4;

// Workers started on first use and kept for the process: a case's reference
// is a millisecond or two, so starting threads per call would cost a tenth of it.
// They never exit. A forked child (a worker process) inherits none of them,
// and perhaps a mutex some thread held at the fork, so it starts afresh.
class Pool {
public:
    static Pool& get() {
        static const bool registered = [] {
            pthread_atfork(nullptr, nullptr, [] { instance = nullptr; });
            return true;
        }();
        (void)registered;
        // Never destroyed: its threads may outlive static destruction. Two
        // threads asking at once: one Pool wins (it has no threads until used).
        Pool* pool = instance.load();
        if (!pool) {
            Pool* fresh = new Pool;
            if (instance.compare_exchange_strong(pool, fresh)) pool = fresh;
            else delete fresh;
        }
        return *pool;
    }

    void run(std::function<void()> task) {
        {
            const std::lock_guard lock(mutex_);
            tasks_.push_back(std::move(task));
            if (idle_ == 0 && workers_.size() < kMaxWorkers) start_worker();
        }
        wake_.notify_one();
    }

private:
    static constexpr size_t kMaxWorkers = 8;

    void start_worker() {
        workers_.emplace_back([this] {
            std::unique_lock lock(mutex_);
            for (;;) {
                ++idle_;
                wake_.wait(lock, [this] { return !tasks_.empty(); });
                --idle_;
                std::function<void()> task = std::move(tasks_.front());
                tasks_.pop_front();
                lock.unlock();
                task();
                lock.lock();
            }
        });
        workers_.back().detach();
    }

    static inline std::atomic<Pool*> instance{nullptr};  // the old one, after a fork, is leaked on purpose
    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<std::function<void()>> tasks_;
    std::vector<std::thread> workers_;
    size_t idle_ = 0;
};

}  // namespace

ParallelScope::ParallelScope(unsigned threads) : outer_(budget) { budget = std::max(1u, threads); }
ParallelScope::~ParallelScope() { budget = outer_; }

unsigned parallel_threads() { return budget; }

size_t parallel_chunks(size_t n, size_t grain) {
    if (budget <= 1) return 1;
    return std::clamp<size_t>(n / std::max<size_t>(1, grain), 1, size_t(kChunksPerThread) * budget);
}

void parallel_for(size_t n, size_t grain, const std::function<void(size_t, size_t, size_t)>& body) {
    const size_t chunks = parallel_chunks(n, grain);
    const unsigned threads = unsigned(std::min<size_t>(budget, chunks));
    if (threads <= 1) {
        const ParallelScope serial(1);
        for (size_t k = 0; k < chunks; ++k) body(k, n * k / chunks, n * (k + 1) / chunks);
        return;
    }
    // Each thread takes the next chunk until none is left: uneven chunks (a
    // band of rows the object barely reaches) even out.
    std::atomic<size_t> next{0};
    std::mutex mutex;
    std::condition_variable done;
    unsigned remaining = threads - 1;
    std::exception_ptr error;
    const auto work = [&] {
        const ParallelScope serial(1);
        for (size_t k; (k = next.fetch_add(1)) < chunks;) {
            try {
                body(k, n * k / chunks, n * (k + 1) / chunks);
            } catch (...) {
                const std::lock_guard lock(mutex);
                if (!error) error = std::current_exception();
            }
        }
    };
    for (unsigned t = 1; t < threads; ++t)
        Pool::get().run([&] {
            work();
            const std::lock_guard lock(mutex);
            if (--remaining == 0) done.notify_one();
        });
    work();
    std::unique_lock lock(mutex);
    done.wait(lock, [&] { return remaining == 0; });
    if (error) std::rethrow_exception(error);
}

}  // namespace glint
