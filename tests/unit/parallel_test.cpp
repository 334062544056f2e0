// util/parallel: every item once, the budget scoped to its thread, errors
// carried back; and the reference built on several threads is the one built
// on one, bit for bit (rasteriser bands, set-up ranges, shading chunks).
#include <algorithm>
#include <atomic>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "reference/reference_renderer.hpp"
#include "util/parallel.hpp"
#include "test_support.hpp"

namespace glint {
namespace {

TEST(ParallelFor, OutsideAnyScopeRunsOneChunkOnTheCallingThread) {
    EXPECT_EQ(parallel_threads(), 1u);
    const auto caller = std::this_thread::get_id();
    size_t calls = 0;
    parallel_for(100000, 1, [&](size_t chunk, size_t begin, size_t end) {
        EXPECT_EQ(std::this_thread::get_id(), caller);
        EXPECT_EQ(chunk, 0u);
        EXPECT_EQ(begin, 0u);
        EXPECT_EQ(end, 100000u);
        ++calls;
    });
    EXPECT_EQ(calls, 1u);
}

TEST(ParallelFor, EveryItemExactlyOnceInContiguousChunks) {
    const ParallelScope scope(3);
    for (size_t n : {0u, 1u, 7u, 4096u, 100003u}) {
        std::vector<std::atomic<int>> seen(n);
        const size_t chunks = parallel_chunks(n, 64);
        std::vector<std::pair<size_t, size_t>> bounds(chunks, {1, 0});
        parallel_for(n, 64, [&](size_t chunk, size_t begin, size_t end) {
            ASSERT_LT(chunk, chunks);
            bounds[chunk] = {begin, end};
            for (size_t i = begin; i < end; ++i) seen[i]++;
        });
        for (size_t i = 0; i < n; ++i) ASSERT_EQ(seen[i].load(), 1) << "item " << i << " of " << n;
        for (size_t k = 0; n > 0 && k < chunks; ++k) {
            EXPECT_EQ(bounds[k].first, n * k / chunks);
            EXPECT_EQ(bounds[k].second, n * (k + 1) / chunks);
        }
    }
}

TEST(ParallelFor, UsesMoreThanOneThreadAndNothingNests) {
    const ParallelScope scope(2);
    EXPECT_EQ(parallel_threads(), 2u);
    std::mutex m;
    std::vector<std::thread::id> ids;
    std::atomic<unsigned> inner_budget_max{0};
    parallel_for(64, 1, [&](size_t, size_t, size_t) {
        inner_budget_max = std::max(inner_budget_max.load(), parallel_threads());
        std::this_thread::sleep_for(std::chrono::milliseconds(2));  // long enough for the pool to take a chunk
        const std::lock_guard lock(m);
        ids.push_back(std::this_thread::get_id());
    });
    std::sort(ids.begin(), ids.end());
    EXPECT_GE(std::unique(ids.begin(), ids.end()) - ids.begin(), 2);
    EXPECT_EQ(inner_budget_max.load(), 1u);
    EXPECT_EQ(parallel_threads(), 2u);  // restored on the caller after the loop
}

TEST(ParallelFor, AnExceptionInAChunkReachesTheCallerAfterAllChunksEnd) {
    const ParallelScope scope(2);
    std::atomic<int> finished{0};
    EXPECT_THROW(parallel_for(64, 1,
                              [&](size_t chunk, size_t, size_t) {
                                  if (chunk == 3) throw std::runtime_error("chunk 3");
                                  ++finished;
                              }),
                 std::runtime_error);
    EXPECT_EQ(finished.load(), int(parallel_chunks(64, 1)) - 1);
}

TEST(ParallelFor, AForkedChildStartsItsOwnPool) {
    const ParallelScope scope(2);
    parallel_for(64, 1, [](size_t, size_t, size_t) {});  // the parent's pool is running
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        alarm(20);  // a pool inherited without its threads would wait for ever
        std::atomic<int> sum{0};
        parallel_for(64, 1, [&](size_t, size_t begin, size_t end) { sum += int(end - begin); });
        _exit(sum == 64 ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status)) << "child killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    EXPECT_EQ(WEXITSTATUS(status), 0);
}


template <typename T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

TEST(ParallelReference, SeveralThreadsGiveTheOneThreadReferenceBitForBit) {
    for (Task task : {Task::phong, Task::gouraud, Task::flat}) {
        // 4.5k triangles, seen from close: the sphere fills the frame and is clipped at its sides.
        const Scene scene = test::lit_sphere(task, 96, 48, 200, 150, {0.4, 0.7, 2.2});
        const ReferenceImage one = render_reference(scene);
        ReferenceImage three;
        {
            const ParallelScope scope(3);
            three = render_reference(scene);
        }
        const RasterResult& a = *one.raster;
        const RasterResult& b = *three.raster;
        ASSERT_GT(a.candidates.size(), 10000u);
        EXPECT_TRUE(same_bytes(a.coverage.pixels, b.coverage.pixels));
        EXPECT_TRUE(same_bytes(a.first, b.first));
        EXPECT_TRUE(same_bytes(a.has_winner, b.has_winner));
        EXPECT_TRUE(same_bytes(a.background_possible, b.background_possible));
        ASSERT_EQ(a.candidates.size(), b.candidates.size());
        for (size_t i = 0; i < a.candidates.size(); ++i) {
            const Candidate &x = a.candidates[i], &y = b.candidates[i];
            ASSERT_TRUE(x.triangle == y.triangle && x.depth == y.depth && x.weights == y.weights) << "candidate " << i;
        }
        EXPECT_TRUE(same_bytes(one.candidate_colour, three.candidate_colour)) << task_info(task).name;
        EXPECT_TRUE(same_bytes(one.candidate_undefined, three.candidate_undefined));
        EXPECT_TRUE(same_bytes(exact_image(one).pixels, exact_image(three).pixels));
    }
}

bool same_raster(const RasterResult& a, const RasterResult& b) {
    if (!same_bytes(a.coverage.pixels, b.coverage.pixels) || !same_bytes(a.first, b.first) ||
        !same_bytes(a.has_winner, b.has_winner) || !same_bytes(a.background_possible, b.background_possible) ||
        a.candidates.size() != b.candidates.size())
        return false;
    for (size_t i = 0; i < a.candidates.size(); ++i) {
        const Candidate &x = a.candidates[i], &y = b.candidates[i];
        if (x.triangle != y.triangle || x.depth != y.depth || x.weights != y.weights) return false;
    }
    return true;
}

// The scan works a tile of rows at a time, each triangle binned into the tiles
// it reaches: one row per tile, an odd height that splits triangles anywhere,
// and the whole image as one tile must give the same rasterisation, on one
// thread and on three (whose bands split the tiles again).
TEST(ParallelReference, TilesOfAnySizeGiveTheSameRasterisation) {
    // Seen from close, clipped at its sides; and from afar, small in the frame.
    for (const glm::dvec3& camera : {glm::dvec3{0.4, 0.7, 2.2}, glm::dvec3{0.0, 0.0, 9.0}}) {
        const Scene scene = test::lit_sphere(Task::phong, 96, 48, 200, 150, camera);
        const glm::dmat4 clip_from_object = scene.projection_matrix() * scene.view_matrix() * scene.model_matrix();
        RasterInput in;
        in.width = scene.width;
        in.height = scene.height;
        in.indices = scene.mesh->indices;
        for (const auto& p : scene.mesh->positions) in.clip.push_back(clip_from_object * glm::dvec4(p, 1.0));
        in.tile_pixels = size_t(in.width) * size_t(in.height);
        const RasterResult whole = rasterise(in);
        ASSERT_GT(whole.candidates.size(), 1000u);
        for (const size_t tile : {size_t(1), size_t(in.width), size_t(7 * in.width + 3), size_t(1) << 20}) {
            in.tile_pixels = tile;
            EXPECT_TRUE(same_raster(whole, rasterise(in))) << "tiles of " << tile << " px";
            const ParallelScope scope(3);
            EXPECT_TRUE(same_raster(whole, rasterise(in))) << "tiles of " << tile << " px, three threads";
        }
    }
}

}  // namespace
}  // namespace glint
