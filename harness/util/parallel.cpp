#include "util/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <pthread.h>
#include <thread>

namespace glint {
namespace {

thread_local unsigned budget = 1;

// Chunks per thread: enough for uneven chunks to even out, few enough that
// taking one costs nothing.
constexpr unsigned kChunksPerThread = 4;

// How long an idle worker keeps looking for work before it sleeps: one case's
// reference is a handful of loops a few hundred microseconds apart, and waking
// a sleeping thread costs tens of microseconds on a VM.
constexpr auto kSpin = std::chrono::microseconds(300);

// Workers started on first use and kept for the process. They never exit. A
// forked child (a worker process) inherits none of them, and perhaps a mutex
// some thread held at the fork, so it starts afresh.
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

    // At least n workers (up to kMaxWorkers), started once: a fixed set, so
    // that each keeps its thread-local working memory warm from case to case
    // (a worker started per busy moment would grow its arrays afresh).
    void reserve(unsigned n) {
        const std::lock_guard lock(mutex_);
        while (started_ < std::min(n, kMaxWorkers)) start_worker();
    }

    void run(std::function<void()> task) {
        bool wake = false;
        {
            const std::lock_guard lock(mutex_);
            tasks_.push_back(std::move(task));
            queued_.fetch_add(1);
            wake = sleeping_ > 0;
        }
        if (wake) wake_.notify_one();
    }

private:
    static constexpr unsigned kMaxWorkers = 8;
    static inline std::atomic<Pool*> instance{nullptr};  // the old one, after a fork, is leaked on purpose

    // Under the lock: the next task, if any.
    bool take(std::function<void()>& task) {
        if (tasks_.empty()) return false;
        task = std::move(tasks_.front());
        tasks_.pop_front();
        queued_.fetch_sub(1);
        return true;
    }

    void start_worker() {
        ++started_;
        std::thread([this] {
            std::function<void()> task;
            std::unique_lock lock(mutex_);
            for (;;) {
                if (!take(task)) {
                    lock.unlock();
                    const auto until = std::chrono::steady_clock::now() + kSpin;
                    while (queued_.load() == 0 && std::chrono::steady_clock::now() < until) std::this_thread::yield();
                    lock.lock();
                    if (tasks_.empty()) {
                        ++sleeping_;
                        wake_.wait(lock, [this] { return !tasks_.empty(); });
                        --sleeping_;
                    }
                    continue;
                }
                lock.unlock();
                task();
                task = nullptr;
                lock.lock();
            }
        }).detach();
    }

    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<std::function<void()>> tasks_;
    std::atomic<size_t> queued_{0};
    unsigned started_ = 0, sleeping_ = 0;
};

// One parallel_for's chunks. Shared with the pool's tasks, which may start
// after every chunk is done (the caller took them all) and then touch only this.
struct Loop {
    size_t n = 0, chunks = 0;
    const std::function<void(size_t, size_t, size_t)>* body = nullptr;
    std::atomic<size_t> next{0}, completed{0};
    std::mutex mutex;
    std::exception_ptr error;

    void work() {
        const ParallelScope serial(1);
        for (size_t k; (k = next.fetch_add(1)) < chunks;) {
            try {
                (*body)(k, n * k / chunks, n * (k + 1) / chunks);
            } catch (...) {
                const std::lock_guard lock(mutex);
                if (!error) error = std::current_exception();
            }
            completed.fetch_add(1);
        }
    }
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
    const auto loop = std::make_shared<Loop>();
    loop->n = n;
    loop->chunks = chunks;
    loop->body = &body;
    Pool& pool = Pool::get();
    pool.reserve(threads - 1);
    for (unsigned t = 1; t < threads; ++t) pool.run([loop] { loop->work(); });
    loop->work();
    // Every chunk is taken; wait for those still running on the pool.
    while (loop->completed.load() < chunks) std::this_thread::yield();
    if (loop->error) std::rethrow_exception(loop->error);
}

}  // namespace glint
